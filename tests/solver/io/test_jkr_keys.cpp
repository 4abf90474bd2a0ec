// Unit tests: contact.model = "jkr" in case files (solver/io/case_file.cpp,
// case_validation.cpp, contact_time_scale.cpp; docs/case-format.md): its keys, their
// defaults, each kind of bad input reported with its key (and file line), and the
// stability rule.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/hertz_mindlin.hpp"
#include "solver/io/contact_time_scale.hpp"
#include "tests/solver/io/case_text.hpp"

namespace fbvv::io::testing {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = 3.14159265358979323846;

/// Two TiO2-like 58 um spheres (S2 Table 5) approaching slowly, JKR contacts.
const std::string kJkrCase = R"(name = "jkr-pair"

[simulation]
time_step = 1e-7
end_time = 2e-4
gravity = [0.0, 0.0, 0.0]

[domain]
min = [0.0, 0.0, 0.0]
max = [0.001, 0.001, 0.001]

[material]
density = 1730.0
youngs_modulus = 1.3e8
poisson_ratio = 0.33

[contact]
model = "jkr"
surface_energy = 0.05
restitution = 0.5
friction = 0.3

[[particles.list]]
position = [0.00047, 0.0005, 0.0005]
velocity = [0.005, 0.0, 0.0]
diameter = 58e-6

[[particles.list]]
position = [0.0005281, 0.0005, 0.0005]
velocity = [-0.005, 0.0, 0.0]
diameter = 58e-6
)";

TEST(JkrKeys, JkrCaseParsesWithDefaults) {
  const Case c = load_case_string(kJkrCase, "case.toml");
  EXPECT_EQ(c.contact.model, std::string("jkr"));
  EXPECT_EQ(c.contact.jkr_energy, 0.05);
  EXPECT_EQ(c.contact.jkr_energy_input, JkrEnergyInput::surface_energy);
  EXPECT_FALSE(c.contact.walls_cohesive);               // walls non-cohesive by default
  EXPECT_EQ(c.contact.reference_impact_velocity, 1.0);  // the Hertz rule's default
  EXPECT_EQ(c.contact.restitution, 0.5);
  EXPECT_EQ(c.contact.friction, 0.3);
}

TEST(JkrKeys, WorkOfAdhesionAndCohesiveWallsAreOptions) {
  const Case c = load_case_string(replace_line(kJkrCase, "surface_energy = 0.05",
                                               "work_of_adhesion = 0.1\nwalls_cohesive = true\n"
                                               "reference_impact_velocity = 0.5"),
                                  "case.toml");
  EXPECT_EQ(c.contact.jkr_energy, 0.1);
  EXPECT_EQ(c.contact.jkr_energy_input, JkrEnergyInput::work_of_adhesion);
  EXPECT_TRUE(c.contact.walls_cohesive);
  EXPECT_EQ(c.contact.reference_impact_velocity, 0.5);
}

TEST(JkrKeys, OutOfRangeEnergiesNameKeyAndLine) {
  struct Bad {
    std::string new_line, key, expected;
  };
  const std::vector<Bad> bad = {
      {"surface_energy = -0.05", "contact.surface_energy", "found -0.05; allowed: Gamma > 0"},
      {"surface_energy = 0.0", "contact.surface_energy", "found 0; allowed: Gamma > 0"},
      {"surface_energy = 0", "contact.surface_energy", "found 0; allowed: Gamma > 0"},
      {"work_of_adhesion = -1e-3", "contact.work_of_adhesion", "found -0.001; allowed: w > 0"},
      {"work_of_adhesion = 0.0", "contact.work_of_adhesion", "found 0; allowed: w > 0"},
  };
  for (const auto& b : bad) {
    const std::string text = replace_line(kJkrCase, "surface_energy = 0.05", b.new_line);
    const std::string msg = load_error(text);
    EXPECT_THAT(msg,
                HasSubstr(at_line(line_number(text, b.new_line)) + " " + b.key + ": " + b.expected))
        << msg;
  }
  // Not finite: the reader refuses inf and nan for this key, naming it.
  for (const char* line : {"surface_energy = inf", "surface_energy = nan"}) {
    const std::string text = replace_line(kJkrCase, "surface_energy = 0.05", line);
    const std::string msg = load_error(text);
    EXPECT_THAT(msg, HasSubstr("contact.surface_energy")) << msg;
    EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, line)))) << msg;
  }
  // Wrong type.
  const std::string text =
      replace_line(kJkrCase, "surface_energy = 0.05", "surface_energy = \"0.05\"");
  EXPECT_THAT(load_error(text), HasSubstr("contact.surface_energy"));
}

TEST(JkrKeys, EnergyIsRequiredOnceOnly) {
  std::string msg = load_error(replace_line(kJkrCase, "surface_energy = 0.05", ""));
  EXPECT_THAT(msg, HasSubstr("contact.surface_energy"));
  EXPECT_THAT(msg, HasSubstr("work_of_adhesion"));
  msg = load_error(replace_line(kJkrCase, "surface_energy = 0.05",
                                "surface_energy = 0.05\nwork_of_adhesion = 0.1"));
  EXPECT_THAT(msg, HasSubstr("contact.work_of_adhesion"));
  EXPECT_THAT(msg, HasSubstr("exactly one"));
}

TEST(JkrKeys, UnknownKeySuggestsTheJkrKey) {
  const std::string text = replace_line(kJkrCase, "surface_energy = 0.05",
                                        "surface_energy = 0.05\nwalls_cohesve = true");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "walls_cohesve = true"))));
  EXPECT_THAT(msg, HasSubstr("contact.walls_cohesve"));
  EXPECT_THAT(msg, HasSubstr("did you mean \"walls_cohesive\"?"));
}

TEST(JkrKeys, KeysOfAnotherModelAreErrors) {
  // Linear keys in a JKR case.
  std::string text =
      replace_line(kJkrCase, "friction = 0.3", "friction = 0.3\nnormal_stiffness = 800.0");
  std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "normal_stiffness = 800.0"))));
  EXPECT_THAT(msg, HasSubstr("contact.normal_stiffness"));
  EXPECT_THAT(msg, HasSubstr("this case uses \"jkr\""));
  msg = load_error(
      replace_line(kJkrCase, "friction = 0.3", "friction = 0.3\ndamping_mass = \"reduced\""));
  EXPECT_THAT(msg, HasSubstr("contact.damping_mass"));
  // JKR keys in Hertz–Mindlin and linear cases.
  text = replace_line(kHertzCase, "friction = 0.1", "friction = 0.1\nsurface_energy = 0.05");
  msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "surface_energy = 0.05"))));
  EXPECT_THAT(msg, HasSubstr("contact.surface_energy"));
  EXPECT_THAT(msg, HasSubstr("contact.model = \"jkr\""));
  EXPECT_THAT(msg, HasSubstr("this case uses \"hertz_mindlin\""));
  msg = load_error(
      replace_line(kMinimalCase, "friction = inf", "friction = inf\nwalls_cohesive = false"));
  EXPECT_THAT(msg, HasSubstr("contact.walls_cohesive"));
  EXPECT_THAT(msg, HasSubstr("this case uses \"linear\""));
}

TEST(JkrKeys, JkrNeedsYoungsModulus) {
  std::string msg = load_error(replace_line(kJkrCase, "youngs_modulus = 1.3e8", ""));
  EXPECT_THAT(msg, HasSubstr("material.youngs_modulus"));
  EXPECT_THAT(msg, HasSubstr("contact.model = \"jkr\""));
  msg = load_error(replace_line(kJkrCase, "youngs_modulus = 1.3e8", "youngs_modulus = 0.0"));
  EXPECT_THAT(msg, HasSubstr("material.youngs_modulus"));
  EXPECT_THAT(msg, HasSubstr("\"jkr\" needs a Young's modulus > 0"));
}

TEST(JkrKeys, CaseBuiltInCodeGetsTheSameChecks) {
  Case c = load_case_string(kJkrCase, "case.toml");
  c.source_path.clear();
  EXPECT_NO_THROW(validate_case(c));
  c.contact.jkr_energy = -1.0;
  try {
    validate_case(c);
    FAIL() << "negative surface energy accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("case \"jkr-pair\": contact.surface_energy: found -1"));
  }
  c.contact.jkr_energy_input = JkrEnergyInput::work_of_adhesion;
  c.contact.jkr_energy = NAN;
  try {
    validate_case(c);
    FAIL() << "nan work of adhesion accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("contact.work_of_adhesion: found nan"));
  }
}

// The stability rule of a JKR case is the Hertz collision's (as for hertz_mindlin) ...
TEST(JkrKeys, StabilityRuleIsTheHertzCollision) {
  const Case jkr = load_case_string(kJkrCase, "case.toml");
  Case hertz = jkr;
  hertz.contact.model = "hertz_mindlin";
  const auto tj = shortest_contact(jkr);
  const auto th = shortest_contact(hertz);
  ASSERT_TRUE(tj && th);
  EXPECT_EQ(tj->duration, th->duration);
  EXPECT_THAT(tj->formula, HasSubstr("Hertz: t_contact = 3.218"));
  // Two moving 58 um spheres at 1 m/s: t_H = 3.218065 (m*^2/(K^2 v))^(1/5) = 1.81 us.
  EXPECT_NEAR(tj->duration, 1.81e-6, 0.01e-6);
  const std::string msg =
      load_error(replace_line(kJkrCase, "time_step = 1e-7", "time_step = 5e-7"));
  EXPECT_THAT(msg, HasSubstr("simulation.time_step"));
  EXPECT_THAT(msg, HasSubstr("is unstable"));
}

// ... unless strong adhesion makes the contact's oscillation about its zero-load
// equilibrium faster: pi sqrt(m*/k_0), k_0 = (6/5) E* a_0.
TEST(JkrKeys, StrongAdhesionShortensTheStabilityLimit) {
  Case c = load_case_string(kJkrCase, "case.toml");
  c.contact.jkr_energy = 2.0;  // w = 4 J/m^2
  const auto t = shortest_contact(c);
  ASSERT_TRUE(t);
  const double e_star = contact::effective_youngs_modulus(1.3e8, 0.33, 1.3e8, 0.33);
  const double r_star = 14.5e-6;
  const double m = 4.0 / 3.0 * kPi * std::pow(29e-6, 3) * 1730;
  const double a0 = std::cbrt(9 * kPi * 4.0 * r_star * r_star / (2 * e_star));
  const double expected = kPi * std::sqrt(0.5 * m / (1.2 * e_star * a0));
  EXPECT_NEAR(t->duration / expected, 1.0, 1e-12);
  EXPECT_LT(t->duration, 0.8 * 1.81e-6);
  EXPECT_THAT(t->formula, HasSubstr("JKR: t_contact = pi sqrt(m*/k_0)"));
  // The same energy given as the work of adhesion (w = 4) is the same contact.
  c.contact.jkr_energy_input = JkrEnergyInput::work_of_adhesion;
  c.contact.jkr_energy = 4.0;
  EXPECT_NEAR(shortest_contact(c)->duration / expected, 1.0, 1e-12);
}

}  // namespace
}  // namespace fbvv::io::testing
