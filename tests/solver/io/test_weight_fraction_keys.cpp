// Unit tests: distribution = "weight_fractions" of [particles.random] and the Sauter-mean
// default of cohesion.reference_diameter (solver/io/case_file.cpp, case_validation.cpp;
// docs/case-format.md): the keys parse, and each kind of bad table is an InputError
// naming its key (and the file line where the file has the key).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "solver/io/size_distribution.hpp"
#include "tests/solver/io/case_text.hpp"

namespace fbvv::io::testing {
namespace {

using ::testing::HasSubstr;

const std::string kSizeLines = "distribution = \"constant\"\ndiameter = 1.8e-4";

std::string with_weights(const std::string& lines) {
  return replace_line(kFullCase, kSizeLines, "distribution = \"weight_fractions\"\n" + lines);
}

TEST(WeightFractionKeys, TableParses) {
  const Case c = load_case_string(with_weights("class_diameters = [1.8e-4, 2e-4]\n"
                                               "class_weight_fractions = [0.2, 0.8]"),
                                  "case.toml");
  const auto& r = *c.particles.random;
  EXPECT_EQ(r.distribution, SizeDistribution::weight_fractions);
  EXPECT_EQ(r.class_diameters, (std::vector<double>{1.8e-4, 2e-4}));
  EXPECT_EQ(r.class_weight_fractions, (std::vector<double>{0.2, 0.8}));
  EXPECT_TRUE(r.class_fractions.empty());
  // d32 = 1 / (0.2/1.8e-4 + 0.8/2e-4) m.
  EXPECT_NEAR(sauter_mean_diameter(r), 1.0 / (0.2 / 1.8e-4 + 0.8 / 2e-4), 1e-18);
}

struct BadTable {
  std::string lines;  ///< the distribution's keys
  std::string key;    ///< the key the message must name
  std::string what;   ///< and this text
};

class WeightFractionBadInput : public ::testing::TestWithParam<BadTable> {};

TEST_P(WeightFractionBadInput, NamesTheKey) {
  const auto& p = GetParam();
  const std::string message = load_error(with_weights(p.lines));
  EXPECT_THAT(message, HasSubstr(p.key));
  EXPECT_THAT(message, HasSubstr(p.what));
}

INSTANTIATE_TEST_SUITE_P(
    Tables, WeightFractionBadInput,
    ::testing::Values(
        BadTable{"class_diameters = [1e-4, 2e-4]", "particles.random.class_weight_fractions",
                 "required value is missing"},
        BadTable{"class_weight_fractions = [0.5, 0.5]", "particles.random.class_diameters",
                 "required value is missing"},
        BadTable{"class_diameters = [1e-4, 2e-4]\nclass_weight_fractions = [0.5, 0.5]\n"
                 "class_fractions = [0.5, 0.5]",
                 "particles.random.class_fractions",
                 "distribution = \"weight_fractions\" does not use it"},
        BadTable{"class_diameters = [1e-4, 2e-4]\nclass_weight_fractions = [0.5, 0.5]\n"
                 "diameter = 1e-4",
                 "particles.random.diameter", "does not use it"},
        BadTable{"class_diameters = [1e-4, 2e-4]\nclass_weight_fractions = [1.0]",
                 "particles.random.class_weight_fractions",
                 "has 1 entries but class_diameters has 2"},
        BadTable{"class_diameters = [1e-4, 2e-4]\nclass_weight_fractions = [1.2, -0.2]",
                 "particles.random.class_weight_fractions[1]",
                 "allowed: a mass fraction in [0, 1]"},
        // 1e-9 is the tolerance: 1 + 1e-8 is refused, the rounding of a printed table is not.
        BadTable{"class_diameters = [1e-4, 2e-4]\nclass_weight_fractions = [0.5, 0.50000001]",
                 "particles.random.class_weight_fractions",
                 "the mass fractions sum to 1.00000001; allowed: 1 (within 1e-9)"},
        BadTable{"class_diameters = [1e-4, 2e-4, 1e-4]\nclass_weight_fractions = [0.3, 0.3, 0.4]",
                 "particles.random.class_diameters[2]",
                 "repeats class_diameters[0] = 0.0001 m; allowed: distinct"},
        BadTable{"class_diameters = [1e-4, -2e-4]\nclass_weight_fractions = [0.5, 0.5]",
                 "particles.random.class_diameters[1]", "a class diameter [m] must be"},
        BadTable{"class_diameters = []\nclass_weight_fractions = []",
                 "particles.random.class_diameters", "needs at least one class diameter"}));

TEST(WeightFractionKeys, SumWithinTheToleranceIsAccepted) {
  EXPECT_NO_THROW(load_case_string(with_weights("class_diameters = [1.8e-4, 2e-4]\n"
                                                "class_weight_fractions = [0.5, 0.5000000001]"),
                                   "case.toml"));
}

TEST(WeightFractionKeys, TheOtherDistributionsRefuseTheWeightKey) {
  const std::string text =
      replace_line(kFullCase, kSizeLines, kSizeLines + "\nclass_weight_fractions = [1.0]");
  EXPECT_THAT(load_error(text), HasSubstr("particles.random.class_weight_fractions"));
  EXPECT_THAT(load_error(text), HasSubstr("distribution = \"constant\" does not use it"));
}

// ---------------------------------------------- cohesion.reference_diameter default

/// kHertzCase with a weight-fraction insertion and a Bond-number [cohesion] table.
std::string bond_case(const std::string& cohesion_extra, bool weight_fractions = true) {
  const std::string random =
      weight_fractions ? "\n[particles.random]\ncount = 20\ndistribution = \"weight_fractions\"\n"
                         "class_diameters = [30e-6, 60e-6, 90e-6]\n"
                         "class_weight_fractions = [0.25, 0.5, 0.25]\n"
                         "region_min = [0.0, 0.0015, 0.0]\n"
                       : "\n[particles.random]\ncount = 20\ndiameter = 60e-6\n"
                         "region_min = [0.0, 0.0015, 0.0]\n";
  return kHertzCase + random + "\n[cohesion]\nmodel = \"van_der_waals\"\nbond_number = 25.0\n" +
         cohesion_extra;
}

TEST(WeightFractionKeys, BondReferenceDiameterDefaultsToTheSauterMean) {
  const Case c = load_case_string(bond_case(""), "case.toml");
  // d32 = 1 / (0.25/30 + 0.5/60 + 0.25/90) um = 360/7 um.
  EXPECT_NEAR(c.cohesion.reference_diameter, 360e-6 / 7.0, 1e-18);
  // A reference diameter given in the file wins.
  const Case given = load_case_string(bond_case("reference_diameter = 58e-6\n"), "case.toml");
  EXPECT_EQ(given.cohesion.reference_diameter, 58e-6);
}

TEST(WeightFractionKeys, AMalformedWeightTableIsReportedNotTheReferenceDiameter) {
  std::string text = bond_case("");
  text = replace_line(text, "class_weight_fractions = [0.25, 0.5, 0.25]",
                      "class_weight_fractions = [0.25, 0.5]");
  const std::string message = load_error(text);
  EXPECT_THAT(message, HasSubstr("particles.random.class_weight_fractions"));
  EXPECT_THAT(message, HasSubstr("has 2 entries but class_diameters has 3"));
}

TEST(WeightFractionKeys, BondReferenceDiameterIsRequiredWithoutAWeightTable) {
  const std::string message = load_error(bond_case("", false));
  EXPECT_THAT(message, HasSubstr("cohesion.reference_diameter"));
  EXPECT_THAT(message, HasSubstr("weight_fractions"));
  EXPECT_THAT(load_error(bond_case("reference_diameter = 0.0\n")),
              HasSubstr("cohesion.reference_diameter"));
}

}  // namespace
}  // namespace fbvv::io::testing

namespace fbvv::io::testing {
namespace {

// particles.random.mass: the count is the mass over the mean particle mass of the table,
// by number: E[m] = rho pi/6 sum_i n_i d_i^3 = rho pi/6 / sum_i (w_i / d_i^3).
TEST(BedMassKey, SetsTheCountFromTheTablesMeanParticleMass) {
  const std::string table =
      with_weights("class_diameters = [1.8e-4, 2e-4]\nclass_weight_fractions = [0.2, 0.8]");
  const double mean_mass =
      7800.0 * 3.14159265358979323846 / 6.0 / (0.2 / std::pow(1.8e-4, 3) + 0.8 / std::pow(2e-4, 3));
  const Case c = load_case_string(replace_line(table, "count = 10", "mass = 3.2e-6"), "case.toml");
  EXPECT_EQ(c.particles.random->count, static_cast<std::size_t>(std::round(3.2e-6 / mean_mass)));
  EXPECT_EQ(c.particles.random->mass, 3.2e-6);
}

TEST(BedMassKey, ExactlyOneOfCountAndMassAndAPositiveMass) {
  const std::string both = replace_line(kFullCase, "count = 10", "count = 10\nmass = 1e-6");
  EXPECT_THAT(load_error(both), HasSubstr("particles.random.mass"));
  EXPECT_THAT(load_error(both), HasSubstr("exactly one"));
  EXPECT_THAT(load_error(replace_line(kFullCase, "count = 10", "mass = -1.0")),
              HasSubstr("the bed mass > 0"));
  EXPECT_THAT(load_error(replace_line(kFullCase, "count = 10", "")), HasSubstr("mass"));
  EXPECT_THAT(load_error(replace_line(kFullCase, "count = 10", "mass = 1e9")),
              HasSubstr("1 .. 1e9 particles"));
}

}  // namespace
}  // namespace fbvv::io::testing
