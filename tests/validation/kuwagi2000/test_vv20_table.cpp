// Unit tests: the kuwagi2000 ASME V&V 20 table and metrics
// (validation/kuwagi2000/vv20_table.hpp). References by hand: seeds {1, 2, 3} against
// D = 1: S = 2, E = 1, sd = 1, u_input = 1 / sqrt(3) = 0.57735 = u_val (u_num not
// estimated, u_D not stated), |E| > u_val; seeds {1.5, 2.5} against D = 2.25: S = 2,
// E = -0.25, sd = sqrt(0.5), u_input = 0.5, |E| <= u_val; one seed: no u_val.
#include "validation/kuwagi2000/vv20_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fbvv::validation::kuwagi2000 {
namespace {

const results::Metric& find(const std::vector<results::Metric>& m, const std::string& name) {
  for (const auto& x : m)
    if (x.name == name) return x;
  throw std::runtime_error("no metric " + name);
}

TEST(Kuwagi2000Vv20Table, ComparisonErrorAndValidationUncertaintyFromTheSeeds) {
  std::vector<results::Metric> m;
  const results::Table t =
      vv20_table({{"contact_points_total", "Table 2: total", "1", "case1", {1, 2, 3}, 1.0},
                  {"mean_bonds_per_particle", "Table 3: bonds", "1", "case3", {1.5, 2.5}, 2.25}},
                 m);
  ASSERT_EQ(m.size(), 6u);
  EXPECT_DOUBLE_EQ(find(m, "vv20_comparison_error_contact_points_total_case1").value, 1.0);
  EXPECT_NEAR(find(m, "vv20_u_val_contact_points_total_case1").value, 1 / std::sqrt(3.0), 1e-15);
  EXPECT_EQ(find(m, "vv20_within_u_val_contact_points_total_case1").value, 0.0);
  EXPECT_DOUBLE_EQ(find(m, "vv20_comparison_error_mean_bonds_per_particle_case3").value, -0.25);
  EXPECT_NEAR(find(m, "vv20_u_val_mean_bonds_per_particle_case3").value, 0.5, 1e-15);
  EXPECT_EQ(find(m, "vv20_within_u_val_mean_bonds_per_particle_case3").value, 1.0);
  for (const auto& x : m) EXPECT_EQ(x.comparison, results::Comparison::info) << x.name;
  EXPECT_EQ(t.name, "vv20");
  ASSERT_EQ(t.rows.size(), 2u);
  for (const auto& row : t.rows) EXPECT_EQ(row.size(), t.columns.size());
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"Table 2: total", "case1", "2 (3 seeds)", "1",
                                                 "+1", "+100.0 %", "not estimated", "0.5774",
                                                 "not stated", "0.5774", "no"}));
  EXPECT_EQ(t.rows[1][4], "-0.25");
  EXPECT_EQ(t.rows[1][10], "yes");
  EXPECT_NE(t.note.find("u_num not estimated"), std::string::npos);
}

TEST(Kuwagi2000Vv20Table, OneSeedHasNoValidationUncertaintyAndNoMetric) {
  std::vector<results::Metric> m;
  const results::Table t =
      vv20_table({{"true_agglomerates", "Fig. 8a", "1", "case2", {30}, 248},
                  {"true_agglomerates", "Fig. 8a", "1", "case3", {NAN, NAN}, 237}},
                 m);
  EXPECT_TRUE(m.empty());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][2], "30 (one seed)");
  EXPECT_EQ(t.rows[0][4], "-218");
  EXPECT_EQ(t.rows[0][9], "not defined");
  EXPECT_EQ(t.rows[1][2], "no seed");
  for (const auto& row : t.rows) EXPECT_EQ(row.size(), t.columns.size());
}

TEST(Kuwagi2000Vv20Table, SeedsWithoutAValueAreLeftOut) {
  std::vector<results::Metric> m;
  vv20_table({{"physical_fraction", "Table 2", "1", "case1", {NAN, 0.3, 0.5}, 0.4}}, m);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_NEAR(m[0].value, 0.0, 1e-15);  // S = 0.4 of the two finite seeds
  EXPECT_NEAR(m[1].value, 0.1, 1e-15);  // sd 0.1414 / sqrt(2)
  EXPECT_NE(m[1].description.find("sqrt(2)"), std::string::npos) << m[1].description;
}

}  // namespace
}  // namespace fbvv::validation::kuwagi2000
