// [coarse_graining]: its keys, the parcel scaling of the insertion and of the linear
// law's stiffness, and the refusals (explicit particles, sintering, bad factors).
#include "solver/io/coarse_graining_section.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/io/case_file.hpp"
#include "solver/io/size_distribution.hpp"
#include "tests/solver/io/case_text.hpp"

namespace fbvv::io {
namespace {

using ::testing::HasSubstr;
using namespace fbvv::io::testing;

const std::string kRandomCase = R"(name = "cg"

[simulation]
time_step = 5e-7
end_time = 1e-3

[domain]
min = [0.0, 0.0, 0.0]
max = [0.05, 0.05, 0.05]

[material]
density = 7800.0

[contact]
normal_stiffness = 800.0
restitution = 0.9
friction = 0.3

[particles.random]
count = 10
distribution = "gaussian"
diameter = 200e-6
diameter_std = 20e-6
diameter_min = 150e-6
diameter_max = 250e-6
region_min = [0.0, 0.0, 0.0]
region_max = [0.05, 0.05, 0.05]

[coarse_graining]
factor = 4
)";

TEST(CoarseGraining, ABedGivenByItsMassKeepsItAsFewerParcels) {
  // particles.random.mass = 5e-6 kg: at l = 4 the count is that mass over the mean
  // parcel mass, l^3 = 64 times the real particles' (the moments of the l = 1 case).
  const std::string by_mass = replace_line(kRandomCase, "count = 10", "mass = 5e-6");
  const Case real = load_case_string(replace_line(by_mass, "factor = 4", "factor = 1"), "r.toml");
  const Case cg = load_case_string(by_mass, "cg.toml");
  const double m_real =
      7800.0 * 3.14159265358979323846 / 6.0 * diameter_moment(*real.particles.random, 3);
  EXPECT_EQ(real.particles.random->count, static_cast<std::size_t>(std::round(5e-6 / m_real)));
  EXPECT_EQ(cg.particles.random->count, static_cast<std::size_t>(std::round(5e-6 / (64 * m_real))));
}

TEST(CoarseGraining, ScalesTheInsertionAndTheLinearStiffness) {
  const Case c = load_case_string(kRandomCase, "cg.toml");
  EXPECT_DOUBLE_EQ(c.coarse_graining.factor, 4.0);
  EXPECT_EQ(c.coarse_graining.cohesion, CoarseCohesion::tensile_strength);
  const auto& r = *c.particles.random;
  EXPECT_DOUBLE_EQ(r.diameter, 800e-6);
  EXPECT_DOUBLE_EQ(r.diameter_std, 80e-6);
  EXPECT_DOUBLE_EQ(r.diameter_min, 600e-6);
  EXPECT_DOUBLE_EQ(r.diameter_max, 1000e-6);
  EXPECT_DOUBLE_EQ(c.contact.normal_stiffness, 3200.0);
  EXPECT_DOUBLE_EQ(c.contact.tangential_stiffness, 3200.0 * 2.0 / 7.0);
  EXPECT_DOUBLE_EQ(c.coarse_graining.cohesion_factor(), 16.0);
}

TEST(CoarseGraining, FactorOneChangesNothing) {
  const Case c = load_case_string(replace_line(kRandomCase, "factor = 4", "factor = 1"), "cg.toml");
  EXPECT_DOUBLE_EQ(c.particles.random->diameter, 200e-6);
  EXPECT_DOUBLE_EQ(c.contact.normal_stiffness, 800.0);
}

TEST(CoarseGraining, BadInputNamesTheKey) {
  EXPECT_THAT(load_error(replace_line(kRandomCase, "factor = 4", "factor = 0.5")),
              HasSubstr("coarse_graining.factor"));
  EXPECT_THAT(load_error(replace_line(kRandomCase, "factor = 4", "factor = nan")),
              HasSubstr("coarse_graining.factor"));
  EXPECT_THAT(load_error(replace_line(kRandomCase, "factor = 4", "factor = 4\ncohesion = \"l2\"")),
              HasSubstr("coarse_graining.cohesion"));
  EXPECT_THAT(load_error(replace_line(kRandomCase, "factor = 4", "factr = 4")),
              HasSubstr("coarse_graining"));
  // Explicit particles are placed at their own sizes.
  const std::string listed = replace_line(
      kRandomCase, "[coarse_graining]",
      "[[particles.list]]\nposition = [0.01, 0.01, 0.01]\nradius = 1e-4\n\n[coarse_graining]");
  EXPECT_THAT(load_error(listed), HasSubstr("particles.list"));
}

}  // namespace
}  // namespace fbvv::io
