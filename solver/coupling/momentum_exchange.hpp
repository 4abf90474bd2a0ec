// Momentum exchange between the particles and the gas: the drag reaction fed back to
// the gas, equal and opposite to the drag on the particles by construction.
//
// With the slot coefficients c_k and reference velocities v_ref,k of the force laws
// (drag_entries.hpp), the particle-cell weights w_k and the slots' radial directions
// d_k (particle_cell_map.hpp; planar d_k = e_x):
//
//   gas, per cell:  C_c = sum_k w_k c_k / depth,
//                   M_c = sum_k w_k c_k (v_ref,k . d_k, v_ref,k . e_y) / depth
//                   beta_c = C_c / V_c,  v_p,c = M_c / C_c     (GasSolver::set_drag)
//   the gas feels   -V_c beta_c (u_c - v_p,c) = -(C_c u_c - M_c)   [N per m depth / radian]
//   particle i:     F_drag,i = sum_k w_k c_k (u_c(k),r d_k + u_c(k),y e_y - v_ref,k)   [N]
//
// `depth` is the slab thickness of a planar grid [m], or the sector angle Theta [rad]
// of the particle domain on an axisymmetric grid (2 pi for the full cone; V_c and the
// gas's sources are per radian there). Per slot, (F_k . d_k, F_k . e_y) is the r–z
// (x–y) part of the slot's force in its cell's own frame, so
//   sum_k (F_k . d_k, F_k . e_y) / depth = sum_c (C_c u_c - M_c) = -(sum of the gas sources)
// for any gas velocity u_c, in particular for the one the implicit gas step returns
// (the particle forces are evaluated with it). What has no gas counterpart: planar,
// nothing (the depth component of the slip is dropped); axisymmetric, the azimuthal
// part F . phi_hat (the gas has no swirl; the particles' own or mean azimuthal
// velocity is damped by it), reported in the balance. The gas solver applies each
// cell's term to the half control volumes of its faces; faces with a prescribed
// velocity (walls, inlets) have no equation, so beds should not touch them for a
// strict balance (a face the mask closes is harmless for fixed particles: v = v_p = 0).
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

/// Grid components of a force on particle i summed per slot: (sum_k F_k . d_k,
/// sum_k F_k . e_y, sum_k F_k . phi_hat) - the frame the exchange is balanced in.
struct SlotSums {
  Vec3 force = Vec3::Zero();  ///< Cartesian sum_k F_k [N]
  Vec3 grid = Vec3::Zero();   ///< (r or x, y, azimuthal or z) [N]
  void add(const ParticleCellMap& map, std::size_t i, int s, const Vec3& f) {
    force += f;
    grid += Vec3(f.dot(map.radial_direction(i, s)), f.y(), f.dot(map.azimuthal_unit(i)));
  }
};

/// Sum over the slots of particle i of w_k a_k (u_c(k) - v_ref,k) for slot coefficients
/// a (the drag c or the K30 buoyancy b), with the cell velocities `gas`.
inline SlotSums particle_slot_force(const ParticleCellMap& map, std::size_t i,
                                    const std::vector<double>& coefficient,
                                    const std::vector<Vec3>& reference, const GasAtCells& gas) {
  SlotSums out;
  for (int s = 0; s < max_cells_per_particle; ++s) {
    const int c = map.cell(i, s);
    const std::size_t k = i * max_cells_per_particle + s;
    if (c < 0 || coefficient[k] == 0) continue;
    const Vec3 slip = map.in_gas_frame(slot_gas_velocity(map, i, s, c, gas) - reference[k]);
    out.add(map, i, s, map.weight(i, s) * coefficient[k] * slip);
  }
  return out;
}

/// Drag on particle i with the cell velocities `gas` [N].
inline Vec3 particle_drag_force(const ParticleCellMap& map, std::size_t i, const DragEntries& e,
                                const GasAtCells& gas) {
  return particle_slot_force(map, i, e.drag, e.reference_velocity, gas).force;
}

/// K30 effective buoyancy on particle i [N] (zero unless the law filled `buoyancy`).
inline Vec3 particle_effective_buoyancy(const ParticleCellMap& map, std::size_t i,
                                        const DragEntries& e, const GasAtCells& gas) {
  return particle_slot_force(map, i, e.buoyancy, e.reference_velocity, gas).force;
}

/// Sum over cells of the momentum source the gas feels, -V_c beta_c (u_c - v_p,c)
/// [N per m depth, or per radian], x (or r) and y.
Vec3 total_gas_drag_source(const GasDragInput& drag, const std::vector<double>& fluid_volume,
                           const GasAtCells& gas);

}  // namespace fbvv::coupling
