// Gas fields at the particles: the interstitial velocity and the pressure gradient at
// the cell centres, interpolated to a particle with the particle-cell weights
// (particle_cell_map.hpp: bilinear for cloud_in_cell, exact for linear fields between
// the first and last cell centres; the containing cell's value for cell_centre). On an
// axisymmetric grid a field (f_r, f_y) is f_r r_hat + f_y e_y at the particle, with the
// radial part falling linearly to 0 in the half cell next to the axis.
//
// Cell-centre values from the staggered grid:
//   u_c        mean of the two face velocities (GasSolver::cell_velocity)
//   (dp/dx)_c  (G_lo + G_hi) / 2 over the cell's two faces normal to x (or y), with
//              G = (p_hi - p_lo)/delta on a face to an open neighbour, and G = 0 on a
//              face the geometry mask closes (a cut wall: no flow through it, Darcy's
//              dp/dn = 0) and on the axis r = 0 (p is even in r). A face on the domain
//              boundary that is not the axis (inlet, outlet, a side wall of the planar
//              column) does not count: the cell takes its other face's gradient (the
//              one-sided rule of the distributor plate, docs/coupling.md). With this
//              choice each half cell's pressure force on the solids is the (1 - eps)
//              share of the pressure force on the half control volume the gas momentum
//              equation of that face uses (the gas takes eps of it, the wall all of it
//              where the face is closed), so the pressure force on the solids, summed
//              over cells, telescopes with the gas's own pressure term to the boundary
//              pressures and the pressure force on the cut walls
//              (pressure_gradient_force.hpp; the packed-cone case checks it to 1e-6).
#pragma once
#include <Eigen/Core>

#include "solver/core/vec.hpp"
#include "solver/coupling/particle_cell_map.hpp"
#include "solver/fluid/geometry_mask.hpp"
#include "solver/fluid/simple_solver.hpp"

namespace fbvv::coupling {

struct GasAtCells {
  Eigen::VectorXd velocity[2];           ///< interstitial u_c (x or r, y) [m/s]
  Eigen::VectorXd pressure_gradient[2];  ///< dp/dx_a at the centre [Pa/m]
};

/// Cell-centre pressure gradient of a pressure field (see above).
void cell_pressure_gradient(const fluid::StaggeredGrid& grid, const fluid::GeometryMask& mask,
                            const Eigen::VectorXd& pressure, Eigen::VectorXd& dpdx,
                            Eigen::VectorXd& dpdy);

/// Velocity and pressure gradient of the current gas fields.
void sample_gas(const fluid::GasSolver& gas, const fluid::GeometryMask& mask, GasAtCells& out);

/// A cell-centre vector field (x or r, y components) at particle i as a 3D vector
/// (planar: z = 0; axisymmetric: f_r r_hat + f_y e_y).
inline Vec3 interpolate_to_particle(const ParticleCellMap& map, std::size_t i,
                                    const Eigen::VectorXd& fx, const Eigen::VectorXd& fy) {
  return map.gather_vector(i, fx.data(), fy.data());
}

/// The gas velocity of cell `c` seen from slot s of particle i (f_r d_s + f_y e_y).
inline Vec3 slot_gas_velocity(const ParticleCellMap& map, std::size_t i, int s, int c,
                              const GasAtCells& gas) {
  return gas.velocity[0][c] * map.radial_direction(i, s) + gas.velocity[1][c] * Vec3::UnitY();
}

}  // namespace fbvv::coupling
