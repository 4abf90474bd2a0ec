// Unit tests: a coupled case with [cone] (solver/sim/gas_coupling.cpp) builds the
// axisymmetric gas of the vessel: r in [0, R_o] and y from the distributor to the column
// top, the inflow U_in pi R_i^2 over the distributor disc, the sector angle as the
// coupling depth (particle volume conserved), the weight per distributor area, a
// pressure drop across a fixed bed from the distributor; and refuses what a cone case
// cannot have (a DEM box smaller than the vessel, a 2D DEM, nozzles, a probe outside
// the column, gravity off the axis).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "solver/coupling/voidage_mapping.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"
#include "solver/sim/gas_coupling.hpp"

namespace fbvv::sim {
namespace {

using std::numbers::pi;

// A 3D case: box [-6, 6] x [0, 10] x [-6, 6] mm, fixed 1 mm spheres (added in code).
const std::string kConeCase = R"(name = "gas-cone"
[simulation]
dimension = 3
time_step = 1e-5
end_time = 0.01
gravity = [0.0, -9.81, 0.0]
[domain]
min = [-6e-3, 0.0, -6e-3]
max = [6e-3, 10e-3, 6e-3]
[material]
density = 2500.0
[contact]
normal_stiffness = 2000.0
restitution = 0.9
friction = 0.3
[[particles.list]]
position = [0.0, 0.6e-3, 1e-3]
diameter = 1e-3
fixed = true
[gas]
cells = [6, 10]
density = 1.2
viscosity = 1.8e-5
viscous_stress = true
dem_substeps = 10
pressure_force = "resolved_gradient"
[gas.inlet]
superficial_velocity = 0.2
[gas.probe]
y_low = 0.0
y_high = 8e-3
interval = 1e-3
)";

/// The case with [cone] set in code (R_i = 3 mm, R_o = 6 mm, 60 deg, 10 mm column) and
/// a ring of fixed spheres in each of the three lowest millimetre layers.
io::Case cone_case(const std::string& text = kConeCase) {
  io::Case c = io::load_case_string(text, "case.toml");
  c.cone.enabled = true;
  c.cone.geometry.inlet_radius = 3e-3;
  c.cone.geometry.top_radius = 6e-3;
  c.cone.geometry.included_angle_deg = 60;
  c.cone.geometry.column_height = 10e-3;
  c.cone.geometry.base_height = 0;
  io::ParticleSpec one = c.particles.list.front();
  c.particles.list.clear();
  for (int layer = 0; layer < 3; ++layer)
    for (int k = 0; k < 12; ++k) {
      const double phi = 2 * pi * k / 12, r = 2e-3;
      one.position = Vec3(r * std::cos(phi), (layer + 0.5) * 1e-3, r * std::sin(phi));
      c.particles.list.push_back(one);
    }
  return c;
}

TEST(GasCouplingCone, BuildsTheAxisymmetricVesselGasAndCarriesTheInflow) {
  const io::Case c = cone_case();
  dem::DemSystem dem = build_dem_system(c);
  CoupledGas gas(c, dem);
  EXPECT_TRUE(gas.cone());
  const auto& g = gas.grid();
  EXPECT_TRUE(g.axisymmetric());
  EXPECT_EQ(g.nx(), 6);
  EXPECT_EQ(g.ny(), 10);
  EXPECT_EQ(g.spec().x_min, 0.0);
  EXPECT_NEAR(g.spec().x_max, 6e-3, 1e-18);
  EXPECT_NEAR(g.spec().y_min, 0.0, 1e-18);
  EXPECT_NEAR(g.spec().y_max, 10e-3, 1e-18);
  // The mask is the vessel: the open cross-section at the top is pi R_o^2 (per radian
  // R_o^2 / 2), at the distributor pi R_i^2.
  const auto& m = gas.gas_solver().state().metrics;
  double bottom = 0, top = 0;
  for (int i = 0; i < g.nx(); ++i) {
    bottom += m.open_area[1][g.y_face(i, 0)];
    top += m.open_area[1][g.y_face(i, g.ny())];
  }
  EXPECT_NEAR(bottom, 9e-6 / 2, 1e-18);
  EXPECT_NEAR(top, 36e-6 / 2, 1e-17);
  EXPECT_NEAR(gas.depth(), 2 * pi, 1e-15);
  const double area = pi * 9e-6;  // the distributor disc
  EXPECT_NEAR(gas.cross_section(), area, 1e-18);
  double w = 0;
  for (double m : dem.particles().mass) w += m * 9.81;
  EXPECT_NEAR(gas.weight_per_area(), w / area, 1e-9 * w / area);
  // Particle volume is conserved by the mapping over the full cone.
  const auto& v = gas.coupler().voidage();
  double solid = 0, vp = 0;
  for (int k = 0; k < v.solid_volume.size(); ++k) solid += v.solid_volume[k];
  for (double r : dem.particles().radius) vp += coupling::sphere_volume(r);
  EXPECT_NEAR(solid * 2 * pi, vp, 1e-12 * vp);
  for (int k = 0; k < 20; ++k) gas.step();
  // Inflow through the bottom faces = rho U pi R_i^2 (the mask closes r > R_i).
  double inflow = 0;
  for (int i = 0; i < g.nx(); ++i) inflow += gas.gas_solver().state().flux[1][g.y_face(i, 0)];
  EXPECT_NEAR(2 * pi * inflow, 1.2 * 0.2 * area, 1e-12 * 1.2 * 0.2 * area);
  EXPECT_GT(gas.pressure_drop(), 0.0);
  EXPECT_EQ(gas.inlet_velocity(), 0.2);
}

TEST(GasCouplingCone, RefusesWhatAConeCaseCannotHave) {
  {
    io::Case c = cone_case();
    c.domain.max.x() = 5e-3;  // narrower than R_o
    dem::DemSystem dem = build_dem_system(c);
    try {
      CoupledGas gas(c, dem);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("domain"), std::string::npos) << e.what();
    }
  }
  {
    io::Case c = cone_case();
    c.domain.max.y() = 9e-3;  // lower than the column top
    dem::DemSystem dem = build_dem_system(c);
    EXPECT_THROW(CoupledGas(c, dem), InputError);
  }
  {
    io::Case c = cone_case();
    c.gas.inlet.nozzle_cells = {1};
    dem::DemSystem dem = build_dem_system(c);
    EXPECT_THROW(CoupledGas(c, dem), InputError);
  }
  {
    io::Case c = cone_case();
    c.gas.probe_high = 11e-3;
    dem::DemSystem dem = build_dem_system(c);
    EXPECT_THROW(CoupledGas(c, dem), InputError);
  }
  {
    io::Case c = cone_case();
    c.simulation.gravity = Vec3(1.0, -9.81, 0.0);
    dem::DemSystem dem = build_dem_system(c);
    EXPECT_THROW(CoupledGas(c, dem), InputError);
  }
  {
    io::Case c = cone_case();
    c.cone.sector_angle_deg = 400;
    dem::DemSystem dem = build_dem_system(c);
    EXPECT_THROW(CoupledGas(c, dem), InputError);
  }
}

TEST(GasCouplingCone, ParticlesTooLargeForTheAxisCellsAreRefusedWithCellCentreMapping) {
  // The axis cells hold pi x (1 mm)^2 x 1 mm = 3.1e-9 m^3; a 1.6 mm sphere (2.1e-9 m^3)
  // is more than half of that: with cell-centre mapping it would clamp the voidage.
  io::Case c = cone_case();
  for (auto& p : c.particles.list) p.radius = 0.8e-3;
  dem::DemSystem dem = build_dem_system(c);
  try {
    CoupledGas gas(c, dem);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gas.mapping"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cloud_in_cell"), std::string::npos) << e.what();
  }
  c.gas.mapping = "cloud_in_cell";  // spreads the particle: accepted
  dem::DemSystem dem2 = build_dem_system(c);
  EXPECT_NO_THROW(CoupledGas(c, dem2));
}

TEST(GasCouplingCone, SectorAngleIsTheCouplingDepth) {
  io::Case c = cone_case();
  c.cone.sector_angle_deg = 90;
  c.domain.min = Vec3(0.0, 0.0, 0.0);  // the quarter x, z >= 0 holds the sector
  // A quarter of the 1 mm axis cells is 7.9e-10 m^3, less than twice a 1 mm sphere:
  // cell-centre mapping is refused there (see the test above); cloud-in-cell spreads it.
  c.gas.mapping = "cloud_in_cell";
  c.particles.list.resize(3);
  for (int k = 0; k < 3; ++k) c.particles.list[k].position = Vec3(1.5e-3, (k + 0.5) * 1e-3, 1e-3);
  dem::DemSystem dem = build_dem_system(c);
  CoupledGas gas(c, dem);
  EXPECT_NEAR(gas.depth(), pi / 2, 1e-15);
  EXPECT_NEAR(gas.cross_section(), pi / 2 * 9e-6 / 2, 1e-18);
  const auto& v = gas.coupler().voidage();
  double solid = 0, vp = 0;
  for (int k = 0; k < v.solid_volume.size(); ++k) solid += v.solid_volume[k];
  for (double r : dem.particles().radius) vp += coupling::sphere_volume(r);
  EXPECT_NEAR(solid * pi / 2, vp, 1e-12 * vp);
}

}  // namespace
}  // namespace fbvv::sim
