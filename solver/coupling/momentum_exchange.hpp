// Momentum exchange between the particles and the gas: the drag reaction fed back to
// the gas, equal and opposite to the drag on the particles by construction.
//
// With the slot coefficients c_k and reference velocities v_ref,k of the force laws
// (drag_entries.hpp) and the particle-cell weights w_k (particle_cell_map.hpp):
//
//   gas, per cell:  C_c = sum_k w_k c_k / depth,   M_c = sum_k w_k c_k v_ref,k / depth
//                   beta_c = C_c / V_c,  v_p,c = M_c / C_c     (GasSolver::set_drag)
//   the gas feels   -V_c beta_c (u_c - v_p,c) = -(C_c u_c - M_c)      [N per m depth]
//   particle i:     F_drag,i = sum_k w_k c_k (u_c(k) - v_ref,k)        [N]
//
// so sum_i F_drag,i / depth = sum_c (C_c u_c - M_c) = -(sum of the gas sources) for any
// gas velocity u_c, in particular for the one the implicit gas step returns (the
// particle forces are evaluated with it). The gas solver applies each cell's term to
// the half control volumes of its faces; faces with a prescribed velocity (walls,
// inlets) have no equation, so beds should not touch them for a strict balance.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "solver/core/vec.hpp"
#include "solver/coupling/drag_entries.hpp"
#include "solver/coupling/gas_interpolation.hpp"

namespace fbvv::coupling {

struct GasDragInput {
  Eigen::VectorXd beta;                  ///< [kg/(m^3 s)]
  Eigen::VectorXd particle_velocity[2];  ///< v_p,c [m/s]
};

/// Cell coefficients of the gas drag from the slot coefficients.
void assemble_gas_drag(const ParticleCellMap& map, const DragEntries& entries,
                       const std::vector<double>& fluid_volume, double depth, GasDragInput& out);

/// Drag on particle i with the cell velocities `gas` [N].
inline Vec3 particle_drag_force(const ParticleCellMap& map, std::size_t i, const DragEntries& e,
                                const GasAtCells& gas) {
  Vec3 f = Vec3::Zero();
  for (int s = 0; s < max_cells_per_particle; ++s) {
    const int c = map.cell(i, s);
    const std::size_t k = i * max_cells_per_particle + s;
    if (c < 0 || e.drag[k] == 0) continue;
    const Vec3 u(gas.velocity[0][c], gas.velocity[1][c], 0.0);
    Vec3 slip = u - e.reference_velocity[k];
    slip.z() = 0;
    f += map.weight(i, s) * e.drag[k] * slip;
  }
  return f;
}

/// K30 effective buoyancy on particle i [N] (zero unless the law filled `buoyancy`).
inline Vec3 particle_effective_buoyancy(const ParticleCellMap& map, std::size_t i,
                                        const DragEntries& e, const GasAtCells& gas) {
  Vec3 f = Vec3::Zero();
  for (int s = 0; s < max_cells_per_particle; ++s) {
    const int c = map.cell(i, s);
    const std::size_t k = i * max_cells_per_particle + s;
    if (c < 0 || e.buoyancy[k] == 0) continue;
    const Vec3 u(gas.velocity[0][c], gas.velocity[1][c], 0.0);
    Vec3 slip = u - e.reference_velocity[k];
    slip.z() = 0;
    f += map.weight(i, s) * e.buoyancy[k] * slip;
  }
  return f;
}

/// Sum over cells of the momentum source the gas feels, -V_c beta_c (u_c - v_p,c)
/// [N per m depth], x and y.
Vec3 total_gas_drag_source(const GasDragInput& drag, const std::vector<double>& fluid_volume,
                           const GasAtCells& gas);

}  // namespace fbvv::coupling
