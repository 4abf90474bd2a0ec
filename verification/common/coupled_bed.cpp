// Coupled-bed set-up (coupled_bed.hpp).
#include "verification/common/coupled_bed.hpp"

#include "solver/fluid/cut_wall_shear.hpp"
#include "solver/fluid/geometry_mask.hpp"

namespace fbvv::verification {

GasSetup make_gas_column(const GasColumn& col, int max_iterations, double tolerance, bool simplec) {
  fluid::StaggeredGrid grid(col.grid);
  fluid::GeometryMask mask =
      col.profile ? fluid::profile_mask(grid, *col.profile) : fluid::open_mask(grid);
  fluid::BoundaryConditions bc(grid);
  bc.wall(fluid::Side::west, fluid::BoundaryKind::free_slip_wall)
      .wall(fluid::Side::east, fluid::BoundaryKind::free_slip_wall)
      .uniform_inlet(fluid::Side::south, col.inlet_velocity)
      .pressure_outlet(fluid::Side::north, 0.0);
  fluid::GasPhysics physics;
  physics.convection = true;
  physics.viscous_stress = col.viscous;
  physics.gravity = col.gravity;
  physics.cut_walls_no_slip = false;
  fluid::SimpleSettings simple;
  if (simplec) {
    simple.consistent = true;
    simple.pressure_relaxation = 1.0;
    simple.velocity_relaxation = 0.9;
  }
  simple.max_iterations = max_iterations;
  simple.momentum_tolerance = tolerance;
  simple.mass_tolerance = tolerance;
  return GasSetup{grid, mask, bc,
                  fluid::GasSolver(grid, mask, fluid::no_cut_wall_shear(grid), bc,
                                   {col.density, col.viscosity}, physics, simple)};
}

dem::DemSystem make_dem(dem::ParticleStore particles, std::vector<dem::Wall> walls, double k_n,
                        double restitution, double friction, double dt, const Vec3& gravity,
                        const dem::PeriodicBox& box) {
  contact::LinearSpringDashpotParams lp;
  lp.normal_stiffness = k_n;
  lp.tangential_stiffness = 2.0 / 7.0 * k_n;
  lp.restitution = restitution;
  lp.tangential_restitution = restitution;
  lp.friction = friction;
  dem::LawPair<contact::LinearSpringDashpot> laws{contact::LinearSpringDashpot(lp),
                                                  contact::LinearSpringDashpot(lp)};
  dem::DemSettings s;
  s.dimension = 3;
  s.time_step = dt;
  s.gravity = gravity;
  s.box = box;
  s.threads = 1;
  return dem::DemSystem(std::move(particles), std::move(walls), dem::ContactLaws(laws), s);
}

}  // namespace fbvv::verification
