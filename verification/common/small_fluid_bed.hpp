// A small fluidized bed for the coupled verification cases (fluidized-weight, u-mf):
// 1 mm glass spheres (2500 kg/m^3) in air (300 K), 3D DEM in a slab periodic in depth
// (4 mm = 4 d) on a distributor plate that is the gas inlet face itself (a DEM wall at
// y = 0, the uniform inlet on the same face): no plenum row, so no gas face straddles
// the plate with half-bed averages of voidage and drag (docs/coupling.md, "Distributor
// plate"). The bed pressure drop is taken from the plate (the pressure extrapolated
// from the two lowest rows) to the top of the column. Gas cells of 2 mm (cell-centre mapping, about
// 18 particles per dense cell), Kuwagi's gas switches (no viscous stress, no gas gravity), Kuwagi
// drag (Ergun below eps = 0.8, Wen-Yu above) with the resolved pressure-gradient force, so the
// particles carry exactly the gas's pressure drop. Side boundaries: either flat frictional DEM
// walls at x = 0 and x = width, or a DEM bed periodic in x (the gas keeps its free-slip side walls;
// with the cell-centre kernel a particle counts in the cell of its wrapped centre). Flat side walls
// in a bed only 8 d wide leave a looser layer of particles along each wall (voidage -> 1 within d/2
// of a wall); the side columns of a 4-cell grid are half wall layer, so the gas bypasses the
// interior through them. Reductions against a production bed: ~200 particles (a bed ~6-9 d deep), a
// soft spring (k_n = 2000 N/m, contact time ~57 us, DEM step 2.5 us), a gas step of 100 us (40 DEM
// sub-steps), the packing poured and settled for 0.1 s.
#pragma once
#include <memory>

#include "solver/coupling/bed_correlations.hpp"
#include "solver/coupling/cfd_dem_coupler.hpp"
#include "solver/coupling/pressure_drop_probe.hpp"
#include "verification/common/coupled_bed.hpp"

namespace fbvv::verification {

struct SmallFluidBedSpec {
  int particles = 216;
  int nx = 4;                ///< gas cells across (width = nx x 2 mm)
  int ny = 11;               ///< gas cells up (the first row sits on the plate)
  bool periodic_x = false;   ///< DEM periodic in x instead of side walls
  double friction = 0.3;     ///< particle-particle and particle-wall Coulomb coefficient
  double restitution = 0.9;  ///< normal and tangential, all contacts
  double settle_time = 0.1;  ///< gas at rest [s]
  coupling::ParticlePressureForce pressure_force =
      coupling::ParticlePressureForce::k30_effective_buoyancy;
  coupling::MappingKernel kernel = coupling::MappingKernel::cell_centre;
};

struct SmallFluidBed {
  static constexpr double d = 1e-3, rho_p = 2500, mu = 1.8e-5, rho_g = 1.2, g = 9.81;
  static constexpr double depth = 4e-3, cell = 2e-3;
  SmallFluidBedSpec spec;
  double width = 0;  ///< [m]
  std::unique_ptr<GasSetup> gas;
  std::unique_ptr<dem::DemSystem> dem;
  std::unique_ptr<coupling::CfdDemCoupler> coupler;
  std::unique_ptr<coupling::PressureDropProbe> probe;  ///< plate to the top of the column
  double weight = 0;                                   ///< sum m g [N]
  int plate_wall = 0;  ///< index of the distributor plate in the DEM walls
  double area() const { return width * depth; }
  coupling::BedGas bed_gas() const { return {mu, rho_g}; }
  /// Sets the inlet superficial velocity [m/s].
  void set_inlet(double u);
  /// Bed pressure drop: plate to the top of the column [Pa].
  double pressure_drop() const;
  /// Sum over particles of the contact force of DEM wall w (y component) [N].
  double wall_force_y(int w) const;
  /// Sum of the y contact forces of all DEM walls [N].
  double all_walls_force_y() const;
};

/// Builds and settles the bed (gas at rest).
SmallFluidBed make_small_fluid_bed(const SmallFluidBedSpec& spec);

}  // namespace fbvv::verification
