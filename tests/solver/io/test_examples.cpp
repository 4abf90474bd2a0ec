// Every examples/*.toml loads, and the examples hold what their comments say.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "solver/io/case_file.hpp"
#include "solver/io/contact_time_scale.hpp"

namespace fbvv::io {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

fs::path examples_dir() {
  return fs::path(FBVV_SOURCE_DIR) / "examples";
}

TEST(Examples, EveryExampleLoads) {
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(examples_dir())) {
    if (entry.path().extension() != ".toml") continue;
    ++n;
    SCOPED_TRACE(entry.path().string());
    Case c;
    ASSERT_NO_THROW(c = load_case_file(entry.path()));
    EXPECT_EQ(c.source_sha256.size(), 64u);
    EXPECT_FALSE(c.name.empty());
  }
  EXPECT_GE(n, 4u);
}

TEST(Examples, KuwagiSettlingBedHasTheTable1Parameters) {
  const Case c = load_case_file(examples_dir() / "kuwagi_settling_bed_2d.toml");
  EXPECT_EQ(c.simulation.dimension, 2);
  EXPECT_DOUBLE_EQ(c.simulation.time_step, 1e-6);
  EXPECT_DOUBLE_EQ(c.material.density, 7800);
  EXPECT_DOUBLE_EQ(c.contact.normal_stiffness, 800);
  EXPECT_DOUBLE_EQ(c.contact.restitution, 0.9);
  EXPECT_TRUE(std::isinf(c.contact.friction));
  ASSERT_TRUE(c.particles.random.has_value());
  EXPECT_EQ(c.particles.random->count, 400u);
  EXPECT_DOUBLE_EQ(c.particles.random->diameter, 200e-6);
  // The comment's 14 steps per collision: t_contact = pi / sqrt(k/m* - (eta/2m*)^2).
  const double m_star = 4.0 / 3.0 * kPi * 1e-12 * 7800 / 2;
  const double gamma = -std::log(0.9) / std::sqrt(std::pow(std::log(0.9), 2) + kPi * kPi);
  const double eta = 2 * gamma * std::sqrt(800 * m_star);
  const double t_ref = kPi / std::sqrt(800 / m_star - std::pow(eta / (2 * m_star), 2));
  const auto t = shortest_contact(c);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(t->duration, t_ref, 1e-12 * t_ref);
  EXPECT_NEAR(t_ref, 1.42e-5, 0.01e-5);
  EXPECT_EQ(std::floor(t->duration / c.simulation.time_step), 14.0);
}

TEST(Examples, OthersAreWhatTheirNamesSay) {
  const Case head_on = load_case_file(examples_dir() / "head_on_collision.toml");
  EXPECT_EQ(head_on.particles.list.size(), 2u);
  EXPECT_EQ(head_on.particles.list[0].velocity, -head_on.particles.list[1].velocity);

  const Case box = load_case_file(examples_dir() / "box_3d_gaussian.toml");
  EXPECT_EQ(box.simulation.dimension, 3);
  EXPECT_EQ(box.particles.random->distribution, SizeDistribution::gaussian);

  const Case hertz = load_case_file(examples_dir() / "hertz_mindlin_tio2_bed.toml");
  EXPECT_EQ(hertz.contact.model, std::string("hertz_mindlin"));
  EXPECT_EQ(hertz.particles.random->distribution, SizeDistribution::discrete);
  const auto t = shortest_contact(hertz);
  ASSERT_TRUE(t.has_value());
  EXPECT_THAT(t->collision, ::testing::HasSubstr("on a wall"));
  EXPECT_GE(t->duration / hertz.simulation.time_step, 17.0);  // the comment's 17 steps
}

}  // namespace
}  // namespace fbvv::io
