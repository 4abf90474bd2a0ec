// The [cone] table: its keys and defaults, the walls it adds (distributor, frustum,
// column, lid, sector planes), the open top as an outlet, per-wall friction and
// cohesion, and every range error naming its key.
#include "solver/io/cone_section.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/io/case_file.hpp"
#include "tests/solver/io/case_text.hpp"

namespace fbvv::io {
namespace {

using ::testing::HasSubstr;
using namespace fbvv::io::testing;

/// A particle on the axis of the default vessel, 1 cm above the distributor.
const std::string kConeCase = R"(name = "cone"

[simulation]
time_step = 2e-8
end_time = 2e-6

[domain]
min = [-0.06, 0.0, -0.06]
max = [0.06, 0.25, 0.06]

[cone]
inlet_diameter = 0.06
top_diameter = 0.12
included_angle_deg = 30
column_height = 0.25

[material]
density = 1730.0

[contact]
normal_stiffness = 700.0
restitution = 0.95
friction = 0.1

[[particles.list]]
position = [0.0, 0.01, 0.0]
radius = 29e-6
)";

TEST(ConeSection, ReadsTheVesselAndAddsItsWalls) {
  const Case c = load_case_string(kConeCase, "cone.toml");
  ASSERT_TRUE(c.cone.enabled);
  const ConeGeometry& g = c.cone.geometry;
  EXPECT_DOUBLE_EQ(g.inlet_radius, 0.03);
  EXPECT_DOUBLE_EQ(g.top_radius, 0.06);
  EXPECT_NEAR(g.cone_height(), 0.03 / std::tan(15.0 * constants::pi / 180), 1e-15);
  ASSERT_EQ(c.walls.size(), 3u);  // distributor, cone, column (no lid)
  EXPECT_EQ(c.walls[0].name, "distributor");
  EXPECT_FALSE(c.walls[0].frustum.has_value());
  EXPECT_EQ(c.walls[1].name, "cone");
  ASSERT_TRUE(c.walls[1].frustum.has_value());
  EXPECT_DOUBLE_EQ(c.walls[1].frustum->radius, 0.03);
  EXPECT_EQ(c.walls[2].name, "column");
  EXPECT_DOUBLE_EQ(c.walls[2].frustum->tan_half_angle, 0.0);
  EXPECT_NEAR(c.walls[2].frustum->length, 0.25 - g.cone_height(), 1e-15);
  EXPECT_TRUE(c.domain.outlets[3]) << "the open column top is an outlet";
  // S2: non-cohesive walls; the vessel's friction defaults to contact.wall_friction.
  EXPECT_EQ(c.walls[1].cohesive, std::optional<bool>(false));
  EXPECT_LT(c.walls[1].friction, 0);
}

TEST(ConeSection, LidSectorAndFriction) {
  const std::string text = replace_line(kConeCase, "column_height = 0.25",
                                        "column_height = 0.25\nlid = true\nsector_angle_deg = "
                                        "90\nwall_friction = 0.3\nwall_cohesive = true");
  // A particle on the axis would touch both sector planes: move it into the sector.
  const Case c = load_case_string(
      replace_line(text, "position = [0.0, 0.01, 0.0]", "position = [0.01, 0.01, 0.01]"),
      "cone.toml");
  ASSERT_EQ(c.walls.size(), 6u);
  EXPECT_EQ(c.walls[3].name, "lid");
  EXPECT_EQ(c.walls[3].normal, Vec3(0, -1, 0));
  EXPECT_FALSE(c.domain.outlets[3]);
  EXPECT_EQ(c.walls[4].name, "sector_start");
  EXPECT_EQ(c.walls[5].name, "sector_end");
  EXPECT_NEAR((c.walls[5].normal - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);  // azimuth 90 deg
  EXPECT_DOUBLE_EQ(c.walls[4].friction, 0.0) << "sector planes are frictionless";
  EXPECT_EQ(c.walls[4].cohesive, std::optional<bool>(false));
  EXPECT_DOUBLE_EQ(c.walls[1].friction, 0.3);
  EXPECT_EQ(c.walls[1].cohesive, std::optional<bool>(true));
}

TEST(ConeSection, ColumnAsTallAsTheConeHasNoCylinder) {
  ConeVessel v;
  v.enabled = true;
  v.geometry.column_height = v.geometry.cone_height();
  const auto walls = vessel_walls(v);
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[1].name, "cone");
}

TEST(ConeSection, BadValuesNameTheirKey) {
  struct Bad {
    std::string from, to, key, what;
  };
  const Bad bad[] = {
      {"top_diameter = 0.12", "top_diameter = 0.05", "cone.top_diameter", "larger than"},
      {"included_angle_deg = 30", "included_angle_deg = 180", "cone.included_angle_deg",
       "0 < gamma < 180"},
      {"column_height = 0.25", "column_height = 0.05", "cone.column_height", "cone's own height"},
      {"inlet_diameter = 0.06", "inlet_diameter = -0.06", "cone.inlet_diameter", "> 0"},
      {"column_height = 0.25", "column_height = 0.25\nsector_angle_deg = 200",
       "cone.sector_angle_deg", "not convex"},
      {"column_height = 0.25", "column_height = 0.25\nwall_friction = -1", "cone.wall_friction",
       ">= 0"},
      {"column_height = 0.25", "column_height = 0.25\nangle = 30", "cone.angle", ""},
      {"max = [0.06, 0.25, 0.06]", "max = [0.05, 0.25, 0.06]", "domain.min",
       "does not hold the cone"},
  };
  for (const Bad& b : bad) {
    const std::string msg = load_error(replace_line(kConeCase, b.from, b.to));
    EXPECT_THAT(msg, HasSubstr(b.key)) << b.to;
    EXPECT_THAT(msg, HasSubstr(b.what)) << b.to;
  }
}

TEST(ConeSection, NeedsThreeDimensions) {
  const std::string text =
      replace_line(kConeCase, "end_time = 2e-6", "end_time = 2e-6\ndimension = 2");
  EXPECT_THAT(load_error(text), HasSubstr("dimension"));
}

TEST(ConeSection, ParticleOutsideTheConeIsRefused) {
  // At 1 cm above the distributor the cone's radius is 3.27 cm: x = 3.3 cm is outside.
  const std::string text =
      replace_line(kConeCase, "position = [0.0, 0.01, 0.0]", "position = [0.033, 0.01, 0.0]");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr("particles.list[0].position"));
  EXPECT_THAT(msg, HasSubstr("\"cone\""));
}

TEST(WallKeys, FrictionAndCohesionOfOneWall) {
  const std::string text = replace_line(
      kMinimalCase, "[material]",
      "[[walls]]\nname = \"floor\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 1.0, 0.0]\nfriction = "
      "0.2\ncohesive = true\n\n[material]");
  const Case c = load_case_string(text, "w.toml");
  ASSERT_EQ(c.walls.size(), 1u);
  EXPECT_DOUBLE_EQ(c.walls[0].friction, 0.2);
  EXPECT_EQ(c.walls[0].cohesive, std::optional<bool>(true));
  const std::string bad = replace_line(text, "friction = 0.2", "friction = -0.2");
  EXPECT_THAT(load_error(bad), HasSubstr("walls[0].friction"));
}

}  // namespace
}  // namespace fbvv::io
