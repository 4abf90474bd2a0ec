// Per-wall friction and cohesion (solver/laws/wall_settings.hpp): a wall's own
// friction and cohesion reach its law in every unit that builds per-wall laws; walls
// without settings of their own keep the case-wide wall law.
#include "solver/laws/wall_settings.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "solver/io/case_file.hpp"
#include "solver/laws/registry.hpp"

namespace fbvv::laws {
namespace {

std::string case_text(const std::string& contact, const std::string& walls,
                      const std::string& extra = "") {
  return R"(name = "walls"
[simulation]
dimension = 3
time_step = 1e-7
end_time = 1e-6
[domain]
min = [0, 0, 0]
max = [0.01, 0.01, 0.01]
)" + walls +
         R"(
[material]
density = 2500
youngs_modulus = 1e8
poisson_ratio = 0.3
[contact]
restitution = 0.9
friction = 0.3
wall_friction = 0.4
)" + contact +
         R"(
[[particles.list]]
position = [0.004, 0.005, 0.005]
radius = 0.0005
)" + extra;
}

const std::string kTwoWalls = R"(
[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 1, 0]
friction = 0.1
[[walls]]
name = "side"
point = [0, 0, 0]
normal = [1, 0, 0]
)";

TEST(WallSettings, ResolvesOwnFrictionThenTheCaseDefaults) {
  const auto c = io::load_case_string(case_text("normal_stiffness = 1000", kTwoWalls), "c.toml");
  EXPECT_TRUE(has_wall_of_its_own(c));
  EXPECT_DOUBLE_EQ(wall_friction(c, c.walls[0]), 0.1);
  EXPECT_DOUBLE_EQ(wall_friction(c, c.walls[1]), 0.4);
  EXPECT_DOUBLE_EQ(default_wall_friction(c), 0.4);
  EXPECT_FALSE(wall_cohesive(c.walls[1], false));
}

TEST(WallSettings, LinearAndHertzMindlinCarryOneLawPerWall) {
  const auto linear =
      io::load_case_string(case_text("normal_stiffness = 1000", kTwoWalls), "c.toml");
  const ContactLaws linear_laws = make_contact_laws(linear);
  const auto& lp = std::get<LawPair<contact::LinearSpringDashpot>>(linear_laws);
  ASSERT_EQ(lp.walls.size(), 2u);
  EXPECT_DOUBLE_EQ(lp.wall_law(0).params().friction, 0.1);
  EXPECT_DOUBLE_EQ(lp.wall_law(1).params().friction, 0.4);
  const auto hertz =
      io::load_case_string(case_text("model = \"hertz_mindlin\"", kTwoWalls), "c.toml");
  const ContactLaws hertz_laws = make_contact_laws(hertz);
  const auto& hp = std::get<LawPair<contact::HertzMindlin>>(hertz_laws);
  ASSERT_EQ(hp.walls.size(), 2u);
  EXPECT_DOUBLE_EQ(hp.wall_law(0).params().friction, 0.1);
  EXPECT_DOUBLE_EQ(hp.wall_law(1).params().friction, 0.4);
}

TEST(WallSettings, CohesionOnOneWallOnly) {
  const std::string walls = R"(
[[walls]]
name = "floor"
point = [0, 0, 0]
normal = [0, 1, 0]
cohesive = true
[[walls]]
name = "side"
point = [0, 0, 0]
normal = [1, 0, 0]
)";
  const auto c = io::load_case_string(
      case_text("model = \"hertz_mindlin\"", walls,
                "[cohesion]\nmodel = \"van_der_waals\"\nhamaker_constant = 1e-19\n"),
      "c.toml");
  const ContactLaws built = make_contact_laws(c);
  const auto& laws = std::get<LawPair<HertzMindlinVdw>>(built);
  ASSERT_EQ(laws.walls.size(), 2u);
  EXPECT_TRUE(laws.wall_law(0).vdw.has_value());
  EXPECT_FALSE(laws.wall_law(1).vdw.has_value()) << "walls_cohesive defaults to false";
  EXPECT_GT(laws.wall_law(0).range(), 0.0);
}

TEST(WallSettings, NoWallOfItsOwnKeepsTheSharedWallLaw) {
  const auto c = io::load_case_string(case_text("normal_stiffness = 1000", ""), "c.toml");
  EXPECT_FALSE(has_wall_of_its_own(c));
  const ContactLaws built = make_contact_laws(c);
  const auto& lp = std::get<LawPair<contact::LinearSpringDashpot>>(built);
  EXPECT_TRUE(lp.walls.empty());
  EXPECT_DOUBLE_EQ(lp.wall.params().friction, 0.4);
}

}  // namespace
}  // namespace fbvv::laws
