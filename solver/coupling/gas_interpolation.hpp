// Gas fields at the particles: the interstitial velocity and the pressure gradient at
// the cell centres, interpolated to a particle with the particle-cell weights
// (particle_cell_map.hpp: bilinear for cloud_in_cell, exact for linear fields between
// the first and last cell centres; the containing cell's value for cell_centre).
//
// Cell-centre values from the staggered grid:
//   u_c        mean of the two face velocities (GasSolver::cell_velocity)
//   (dp/dx)_c  mean of the gradients (p_hi - p_lo)/delta on the two faces of the cell
//              that separate it from an open neighbour (one face at a boundary or a
//              closed neighbour, 0 with none). With this choice the pressure force on
//              the solids, summed over cells, telescopes with the gas's own pressure
//              term to the boundary pressures (pressure_gradient_force.hpp).
#pragma once
#include <Eigen/Core>

#include "solver/core/vec.hpp"
#include "solver/coupling/particle_cell_map.hpp"
#include "solver/fluid/geometry_mask.hpp"
#include "solver/fluid/simple_solver.hpp"

namespace fbvv::coupling {

struct GasAtCells {
  Eigen::VectorXd velocity[2];           ///< interstitial u_c [m/s]
  Eigen::VectorXd pressure_gradient[2];  ///< dp/dx_a at the centre [Pa/m]
};

/// Cell-centre pressure gradient of a pressure field (see above).
void cell_pressure_gradient(const fluid::StaggeredGrid& grid, const fluid::GeometryMask& mask,
                            const Eigen::VectorXd& pressure, Eigen::VectorXd& dpdx,
                            Eigen::VectorXd& dpdy);

/// Velocity and pressure gradient of the current gas fields.
void sample_gas(const fluid::GasSolver& gas, const fluid::GeometryMask& mask, GasAtCells& out);

/// A cell-centre vector field (x, y components) at particle i; z = 0.
inline Vec3 interpolate_to_particle(const ParticleCellMap& map, std::size_t i,
                                    const Eigen::VectorXd& fx, const Eigen::VectorXd& fy) {
  return Vec3(map.gather(i, fx.data()), map.gather(i, fy.data()), 0.0);
}

}  // namespace fbvv::coupling
