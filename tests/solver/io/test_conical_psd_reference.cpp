// Unit tests: reference_data/conical_ums/psd.toml, the constructed class tables of the
// conical-bed paper's two PSDs (S2 §3.3, Fig. 3; README.md there), against every number
// the paper states: classes inside 30-90 um, Sauter mean 58 um (to 1e-6 relative), the
// smallest and largest class weight fractions as stated, fractions summing to 1 (to
// 1e-9, the case-file tolerance); and each table, pasted into a case file, loads and
// gives the Bond-number reference diameter d32 = 58 um.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/io/size_distribution.hpp"
#include "solver/io/toml_reader.hpp"
#include "tests/solver/io/case_text.hpp"

namespace fbvv::io::testing {
namespace {

TomlValue reference() {
  const auto path =
      std::filesystem::path(FBVV_SOURCE_DIR) / "reference_data" / "conical_ums" / "psd.toml";
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return parse_toml(text.str(), path.string());
}

std::vector<double> numbers(const TomlValue& v) {
  std::vector<double> out;
  for (const auto& x : v.as_array())
    out.push_back(x.is_integer() ? static_cast<double>(x.as_integer()) : x.as_floating());
  return out;
}

std::string toml_array(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.17g}", i ? ", " : "", v[i]);
  return s + "]";
}

class ConicalPsdReference : public ::testing::TestWithParam<const char*> {};

TEST_P(ConicalPsdReference, TableMeetsEveryStatedNumber) {
  const TomlValue doc = reference();
  const auto& stated = doc.as_table().at("stated");
  const auto& table = doc.as_table().at(GetParam());
  const auto size_range = numbers(stated.as_table().at("size_range"));
  const double d32_stated = stated.as_table().at("sauter_mean_diameter").as_floating();
  const auto fraction_range =
      numbers(stated.as_table().at(std::string(GetParam()) + "_weight_fraction_range"));
  const auto d = numbers(table.as_table().at("class_diameters"));
  const auto w = numbers(table.as_table().at("class_weight_fractions"));
  ASSERT_EQ(d.size(), w.size());
  ASSERT_GE(d.size(), 2u);
  EXPECT_EQ(size_range, (std::vector<double>{30e-6, 90e-6}));
  EXPECT_EQ(d32_stated, 58e-6);

  double sum = 0, inv = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_GE(d[i], size_range[0]) << i;
    EXPECT_LE(d[i], size_range[1]) << i;
    EXPECT_GE(w[i], 0.0) << i;
    sum += w[i];
    inv += w[i] / d[i];
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_NEAR(1 / inv, d32_stated, 1e-6 * d32_stated);  // d32 = 1 / sum(w_i/d_i)
  EXPECT_NEAR(*std::min_element(w.begin(), w.end()), fraction_range[0], 1e-12);
  EXPECT_NEAR(*std::max_element(w.begin(), w.end()), fraction_range[1], 1e-12);
  // The paper has 30 um and 90 um particles in the bed (§4.2.3): both are classes.
  EXPECT_EQ(d.front(), 30e-6);
  EXPECT_EQ(d.back(), 90e-6);

  // As a case file's insertion: it loads (sum, distinct diameters), its Sauter mean is
  // the stated one, and it becomes the Bond number's reference diameter.
  const std::string text =
      kHertzCase + fmt::format(
                       "\n[particles.random]\ncount = 30\ndistribution = \"weight_fractions\"\n"
                       "class_diameters = {}\nclass_weight_fractions = {}\n"
                       "region_min = [0.0, 0.0012, 0.0]\n"
                       "\n[cohesion]\nmodel = \"van_der_waals\"\nbond_number = 25.0\n",
                       toml_array(d), toml_array(w));
  const Case c = load_case_string(text, "psd-case.toml");
  EXPECT_NEAR(sauter_mean_diameter(*c.particles.random), d32_stated, 1e-6 * d32_stated);
  EXPECT_NEAR(c.cohesion.reference_diameter, d32_stated, 1e-6 * d32_stated);
}

INSTANTIATE_TEST_SUITE_P(BothPsds, ConicalPsdReference,
                         ::testing::Values("gaussian", "narrow_cut"));

}  // namespace
}  // namespace fbvv::io::testing
