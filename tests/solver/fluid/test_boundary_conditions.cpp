// Boundary-condition builders: Kuwagi's three-nozzle distributor, jet speed, sides and
// validation.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/fluid/boundary_conditions.hpp"

using namespace fbvv::fluid;

namespace {
StaggeredGrid kuwagi_grid() {
  return StaggeredGrid({21, 82, 0, 0.0153, 0, 0.06, CoordinateSystem::planar});
}
}  // namespace

TEST(BoundaryConditions, KuwagiNozzlesAreEvenlySpaced) {
  EXPECT_EQ(evenly_spaced_nozzles(21, 3), (std::vector<int>{3, 10, 17}));
  EXPECT_EQ(evenly_spaced_nozzles(20, 1), (std::vector<int>{10}));
  EXPECT_THROW(evenly_spaced_nozzles(5, 0), fbvv::InputError);
  EXPECT_THROW(evenly_spaced_nozzles(5, 6), fbvv::InputError);
}

TEST(BoundaryConditions, JetSpeedCarriesTheSuperficialFlow) {
  const auto g = kuwagi_grid();
  const auto nozzles = evenly_spaced_nozzles(21, 3);
  // Three of 21 equal faces: the jets carry 7 times the superficial velocity.
  EXPECT_NEAR(nozzle_jet_speed(g, Side::south, nozzles, 0.26), 0.26 * 7.0, 1e-14);
  BoundaryConditions bc(g);
  bc.nozzle_inlet(Side::south, nozzles, 1.82).pressure_outlet(Side::north, 101325.0);
  const auto& s = bc.side(Side::south);
  for (int f = 0; f < 21; ++f) {
    const bool nozzle = f == 3 || f == 10 || f == 17;
    EXPECT_EQ(s.kind[f], nozzle ? BoundaryKind::velocity_inlet : BoundaryKind::no_slip_wall);
    EXPECT_EQ(s.normal_velocity[f], nozzle ? 1.82 : 0.0);  // +y into the domain
  }
  EXPECT_EQ(bc.side(Side::north).pressure[5], 101325.0);
  EXPECT_TRUE(bc.has_pressure_outlet());
  EXPECT_NO_THROW(bc.validate(g));
}

TEST(BoundaryConditions, InletSignPointsIntoTheDomain) {
  const auto g = kuwagi_grid();
  BoundaryConditions bc(g);
  bc.uniform_inlet(Side::north, 0.5).uniform_inlet(Side::east, 0.2);
  EXPECT_EQ(bc.side(Side::north).normal_velocity[0], -0.5);
  EXPECT_EQ(bc.side(Side::east).normal_velocity[0], -0.2);
  bc.uniform_inlet(Side::west, 0.2);
  EXPECT_EQ(bc.side(Side::west).normal_velocity[3], 0.2);
  EXPECT_FALSE(BoundaryConditions(g).has_pressure_outlet());
}

TEST(BoundaryConditions, ValidationNamesTheSide) {
  const auto g = kuwagi_grid();
  BoundaryConditions bc(g);
  bc.side(Side::east).pressure.pop_back();
  try {
    bc.validate(g);
    FAIL();
  } catch (const fbvv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("east"), std::string::npos);
  }
  BoundaryConditions b2(g);
  b2.side(Side::south).tangential_velocity[0] = NAN;
  EXPECT_THROW(b2.validate(g), fbvv::InputError);
  EXPECT_THROW(b2.nozzle_inlet(Side::south, {21}, 1.0), fbvv::InputError);
  EXPECT_THROW(b2.wall(Side::south, BoundaryKind::velocity_inlet), fbvv::InputError);
  EXPECT_THROW(b2.uniform_inlet(Side::south, INFINITY), fbvv::InputError);
}

TEST(BoundaryConditions, AxisMustBeSymmetry) {
  const StaggeredGrid g({4, 4, 0.0, 1.0, 0.0, 1.0, CoordinateSystem::axisymmetric});
  BoundaryConditions bc(g);
  EXPECT_THROW(bc.validate(g), fbvv::InputError);  // default no-slip on the axis
  bc.wall(Side::west, BoundaryKind::free_slip_wall);
  EXPECT_NO_THROW(bc.validate(g));
  // Off the axis (r_min > 0) the west side is an ordinary wall.
  const StaggeredGrid annulus({4, 4, 0.1, 1.0, 0.0, 1.0, CoordinateSystem::axisymmetric});
  EXPECT_NO_THROW(BoundaryConditions(annulus).validate(annulus));
}
