// Unit tests: the [sintering] and [cohesion] case-file tables (solver/io/case_file.cpp,
// case_validation.cpp; docs/case-format.md): defaults (Kuwagi 2000 Table 1), and each
// kind of bad input reported with its key and file line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/solver/io/case_text.hpp"

namespace fbvv::io::testing {
namespace {

using ::testing::HasSubstr;

const std::string kSinteringTables = R"(
[sintering]
start_time = 0.05
temperature = 1273.0
roughness = "three_micro_contacts"
clock = "exact"
k15_catch_up = true

[cohesion]
model = "van_der_waals"
hamaker_constant = 1.2e-19
h_min = 0.5e-9
h_max = 15e-6
walls_cohesive = true
)";

std::string with_tables(const std::string& tables = kSinteringTables) {
  // kMinimalCase has no Young's modulus; the neck clock (K11-K13) needs one.
  return replace_line(kMinimalCase, "density = 7800.0", "density = 7800.0\nyoungs_modulus = 8e10") +
         tables;
}

TEST(SinteringKeys, TablesParse) {
  const Case c = load_case_string(with_tables(), "case.toml");
  EXPECT_TRUE(c.sintering.enabled);  // a [sintering] table turns it on
  EXPECT_EQ(c.sintering.start_time, 0.05);
  EXPECT_EQ(c.sintering.roughness, SinteringRoughness::three_micro_contacts);
  EXPECT_EQ(c.sintering.clock, NeckClockMode::exact);
  EXPECT_TRUE(c.sintering.clock_catch_up);
  // Kuwagi Table 1 defaults for what the file leaves out.
  EXPECT_EQ(c.sintering.surface_tension, 1.72);
  EXPECT_EQ(c.sintering.lattice_constant, 2.89e-10);
  EXPECT_EQ(c.sintering.tensile_strength, 4.0e6);
  EXPECT_EQ(c.sintering.shear_strength, 1.6e7);
  EXPECT_EQ(c.sintering.grain_radius, 10e-6);
  EXPECT_EQ(c.cohesion.model, CohesionModel::van_der_waals);
  EXPECT_EQ(c.cohesion.hamaker_constant, 1.2e-19);
  EXPECT_TRUE(c.cohesion.walls_cohesive);
}

TEST(SinteringKeys, AbsentTablesMeanNoSinteringNoCohesion) {
  const Case c = load_case_string(kMinimalCase, "case.toml");
  EXPECT_FALSE(c.sintering.enabled);
  EXPECT_EQ(c.cohesion.model, CohesionModel::none);
}

TEST(SinteringKeys, UnknownKeyIsAnErrorWithItsLine) {
  const std::string text = replace_line(with_tables(), "clock = \"exact\"", "clok = \"exact\"");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "clok = \"exact\""))));
  EXPECT_THAT(msg, HasSubstr("sintering.clok"));
}

TEST(SinteringKeys, BadChoicesAreErrors) {
  EXPECT_THAT(load_error(replace_line(with_tables(), "clock = \"exact\"", "clock = \"fast\"")),
              HasSubstr("sintering.clock"));
  EXPECT_THAT(load_error(replace_line(with_tables(), "roughness = \"three_micro_contacts\"",
                                      "roughness = \"bumpy\"")),
              HasSubstr("sintering.roughness"));
  EXPECT_THAT(
      load_error(replace_line(with_tables(), "model = \"van_der_waals\"", "model = \"capillary\"")),
      HasSubstr("cohesion.model"));
}

TEST(SinteringKeys, OutOfRangeValuesNameKeyAndLine) {
  struct Bad {
    std::string old_line, new_line, key;
  };
  const std::vector<Bad> bad = {
      {"temperature = 1273.0", "temperature = -5.0", "sintering.temperature"},
      {"start_time = 0.05", "start_time = -1.0", "sintering.start_time"},
      {"h_max = 15e-6", "h_max = 0.1e-9", "cohesion.h_max"},
      {"h_min = 0.5e-9", "h_min = 0.0", "cohesion.h_min"},
      {"hamaker_constant = 1.2e-19", "hamaker_constant = -1e-19", "cohesion.hamaker_constant"},
  };
  for (const auto& b : bad) {
    const std::string text = replace_line(with_tables(), b.old_line, b.new_line);
    const std::string msg = load_error(text);
    EXPECT_THAT(msg, HasSubstr(b.key)) << b.new_line;
    EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, b.new_line)))) << b.new_line;
  }
}

TEST(SinteringKeys, KeysOfAnotherSettingAreErrors) {
  // Rough cases take a = grain_radius: curvature_radius does not apply.
  std::string text = replace_line(with_tables(), "clock = \"exact\"",
                                  "clock = \"exact\"\ncurvature_radius = 5e-6");
  EXPECT_THAT(load_error(text), HasSubstr("sintering.curvature_radius"));
  // Hamaker constant and Bond number are alternatives.
  text = replace_line(with_tables(), "h_min = 0.5e-9", "h_min = 0.5e-9\nbond_number = 10.0");
  EXPECT_THAT(load_error(text), HasSubstr("exactly one"));
  // model = "none" takes no parameters.
  text = with_tables("\n[cohesion]\nmodel = \"none\"\nh_max = 1e-6\n");
  EXPECT_THAT(load_error(text), HasSubstr("cohesion.h_max"));
}

TEST(SinteringKeys, MissingRequirementsAreReported) {
  // Volume diffusion has no built-in diffusivity.
  std::string text = with_tables("\n[sintering]\nmechanism = \"volume_diffusion\"\n");
  EXPECT_THAT(load_error(text), HasSubstr("sintering.diffusivity"));
  // The neck clock needs a Young's modulus.
  text = kMinimalCase + "\n[sintering]\nstart_time = 0.0\n";
  EXPECT_THAT(load_error(text), HasSubstr("material.youngs_modulus"));
  // Bond number needs its reference diameter.
  text = with_tables("\n[cohesion]\nmodel = \"van_der_waals\"\nbond_number = 5.0\n");
  EXPECT_THAT(load_error(text), HasSubstr("cohesion.reference_diameter"));
  // Custom roughness needs n_c.
  text = with_tables("\n[sintering]\nroughness = \"custom\"\ncurvature_radius = 1e-5\n");
  EXPECT_THAT(load_error(text), HasSubstr("sintering.micro_contacts"));
}

TEST(SinteringKeys, SinteringNeedsTheLinearLaw) {
  const std::string msg = load_error(
      replace_line(with_tables(), "normal_stiffness = 800.0", "model = \"hertz_mindlin\""));
  EXPECT_THAT(msg, HasSubstr("contact.model = \"linear\""));
}

TEST(SinteringKeys, KuwagiSinteringExampleIsWhatItSays) {
  const Case c =
      load_case_file(std::string(FBVV_SOURCE_DIR) + "/examples/kuwagi_sintering_2d.toml");
  EXPECT_EQ(c.simulation.dimension, 2);
  EXPECT_TRUE(c.sintering.enabled);
  EXPECT_EQ(c.sintering.start_time, 0.05);
  ASSERT_TRUE(c.particles.random.has_value());
  EXPECT_EQ(c.particles.random->count, 300u);
  EXPECT_EQ(c.cohesion.model, CohesionModel::none);
}

}  // namespace
}  // namespace fbvv::io::testing
