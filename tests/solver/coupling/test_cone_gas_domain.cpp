// The gas domain of a cone vessel (cone_gas_domain.hpp): the r-z grid spans [0, R_o] and
// the column (with an optional inlet pipe below the distributor), the wall profile is
// the pipe, the frustum and the cylinder of ConeGeometry, the mask then has the vessel's
// cross-sections and volume, and bad arguments are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/coupling/cone_gas_domain.hpp"
#include "solver/fluid/flow_metrics.hpp"
#include "solver/fluid/geometry_mask.hpp"

using namespace fbvv;
using namespace fbvv::coupling;

namespace {
ConeGeometry cone() {
  ConeGeometry c;  // R_i 30 mm, R_o 60 mm, 30 deg: H_c = 0.112 m
  c.column_height = 0.15;
  c.base_height = 0.01;
  return c;
}
}  // namespace

TEST(ConeGasDomain, GridAndProfileOfTheVessel) {
  const ConeGeometry c = cone();
  const ConeGasDomain d = cone_gas_domain(c, 20, 40);
  EXPECT_EQ(d.grid.coordinates, fluid::CoordinateSystem::axisymmetric);
  EXPECT_EQ(d.grid.x_min, 0.0);
  EXPECT_EQ(d.grid.x_max, c.top_radius);
  EXPECT_EQ(d.grid.y_min, 0.01);
  EXPECT_DOUBLE_EQ(d.grid.y_max, 0.16);
  ASSERT_EQ(d.wall.y.size(), 3u);  // distributor, top of the frustum, column top
  EXPECT_DOUBLE_EQ(d.wall.y[1], 0.01 + c.cone_height());
  EXPECT_EQ(d.wall.w[0], c.inlet_radius);
  EXPECT_EQ(d.wall.w[2], c.top_radius);
  // The mask's volume is the vessel's (frustum + cylinder), per radian x 2 pi.
  const fluid::StaggeredGrid g(d.grid);
  const auto m = fluid::flow_metrics(g, fluid::profile_mask(g, d.wall));
  double v = 0;
  for (double x : m.fluid_volume) v += x;
  EXPECT_NEAR(2 * constants::pi * v, c.volume_to_height(c.column_height),
              1e-12 * c.volume_to_height(c.column_height));
  // With an inlet pipe: a cylinder of R_i below the distributor.
  const ConeGasDomain p = cone_gas_domain(c, 20, 44, 0.015);
  EXPECT_DOUBLE_EQ(p.grid.y_min, -0.005);
  ASSERT_EQ(p.wall.y.size(), 4u);
  EXPECT_EQ(p.wall.w[0], c.inlet_radius);
  EXPECT_EQ(p.wall.w[1], c.inlet_radius);
  EXPECT_EQ(p.wall.y[1], 0.01);
  // A column lower than the cone ends at the frustum's radius there.
  ConeGeometry low = c;
  low.column_height = 0.05;
  const ConeGasDomain l = cone_gas_domain(low, 20, 10);
  ASSERT_EQ(l.wall.y.size(), 2u);
  EXPECT_DOUBLE_EQ(l.wall.w[1], low.radius_at_height(0.05));
}

TEST(ConeGasDomain, BoundaryConditionsAxisInletOutlet) {
  const fluid::StaggeredGrid g(cone_gas_domain(cone(), 10, 20).grid);
  const auto bc = cone_boundary_conditions(g, 0.3, true);
  EXPECT_EQ(bc.side(fluid::Side::west).kind[0], fluid::BoundaryKind::free_slip_wall);
  EXPECT_EQ(bc.side(fluid::Side::east).kind[0], fluid::BoundaryKind::no_slip_wall);
  EXPECT_EQ(bc.side(fluid::Side::south).kind[3], fluid::BoundaryKind::velocity_inlet);
  EXPECT_EQ(bc.side(fluid::Side::south).normal_velocity[3], 0.3);
  EXPECT_EQ(bc.side(fluid::Side::north).kind[0], fluid::BoundaryKind::pressure_outlet);
  EXPECT_NO_THROW(bc.validate(g));
}

TEST(ConeGasDomain, BadArgumentsRefused) {
  EXPECT_THROW(cone_gas_domain(cone(), 0, 10), InputError);
  EXPECT_THROW(cone_gas_domain(cone(), 10, 10, -1e-3), InputError);
  ConeGeometry c = cone();
  c.top_radius = c.inlet_radius;
  EXPECT_THROW(cone_gas_domain(c, 10, 10), InputError);
  c = cone();
  c.included_angle_deg = 180;
  EXPECT_THROW(cone_gas_domain(c, 10, 10), InputError);
}
