// Shared set-up of the coupled-bed verification cases (packed-bed, fluidized-weight,
// u-mf): a planar gas column (inlet at the bottom, pressure outlet at the top,
// free-slip sides) and a DEM system around a particle store.
#pragma once
#include <vector>

#include "solver/dem/dem_system.hpp"
#include "solver/fluid/simple_solver.hpp"
#include "solver/fluid/wall_profile.hpp"

namespace fbvv::verification {

struct GasColumn {
  fluid::GridSpec grid;
  double inlet_velocity = 0;  ///< superficial [m/s]
  double density = 0, viscosity = 0;
  bool gravity = false;                         ///< gas gravity (Kuwagi: off)
  const fluid::WallProfile* profile = nullptr;  ///< cut-cell walls (free-slip), or none
  /// Viscous stress (Kuwagi: off). A steady solve needs it: without it a gas cell at
  /// rest with no drag has no momentum coefficient.
  bool viscous = false;
};

struct GasSetup {
  fluid::StaggeredGrid grid;
  fluid::GeometryMask mask;
  fluid::BoundaryConditions bc;
  fluid::GasSolver solver;
};

/// Builds the gas solver (direct pressure solve; SIMPLEC with alpha_p = 1, alpha_u = 0.9
/// for time steps, Patankar's SIMPLE with the default relaxation for steady solves).
GasSetup make_gas_column(const GasColumn& column, int max_iterations, double tolerance,
                         bool simplec);

/// Linear spring–dashpot DEM with the given walls.
dem::DemSystem make_dem(dem::ParticleStore particles, std::vector<dem::Wall> walls, double k_n,
                        double restitution, double friction, double dt, const Vec3& gravity,
                        const dem::PeriodicBox& box);

}  // namespace fbvv::verification
