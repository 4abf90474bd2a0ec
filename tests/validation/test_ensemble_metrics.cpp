// The seed-ensemble metric builders (validation/ensemble_metrics.hpp): value = seed mean,
// samples = the finite seeds, the spread in the description, missing seeds counted, the
// result written and read back through the schema; the ordering statement holds only
// beyond the 95 % intervals; a series of means with 95 % half-widths for error bars.
// References by hand: seeds {0.19, 0.20, 0.21}: mean 0.20,
// sd 0.01, se 0.01/sqrt(3), t_{0.975,2} = 4.303 (t table): CI 0.20 +- 0.02484.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "results/results.hpp"
#include "validation/ensemble_metrics.hpp"

namespace fbvv::validation {
namespace {

TEST(EnsembleMetrics, ValueIsTheSeedMeanWithSamplesAndSpread) {
  const results::Metric m =
      seed_ensemble(results::within_rel("u_ms", 0.0, 0.21, 0.1, "m/s", "minimum spouting velocity"),
                    {0.19, 0.20, 0.21});
  EXPECT_NEAR(m.value, 0.20, 1e-15);
  EXPECT_EQ(m.samples, (std::vector<double>{0.19, 0.20, 0.21}));
  EXPECT_EQ(m.reference, 0.21);
  EXPECT_EQ(m.verdict(), results::Verdict::pass);  // the mean is judged: |0.20 - 0.21| < 0.021
  EXPECT_NE(m.description.find("minimum spouting velocity (mean of 3 seeds, sd 0.01, 95 % CI "
                               "[0.1752, 0.2248])"),
            std::string::npos)
      << m.description;
  const stats::Summary s = stats::summarize(m.samples);
  EXPECT_NEAR(s.ci95_high - s.mean, 4.303 * 0.01 / std::sqrt(3.0), 1e-4);
}

TEST(EnsembleMetrics, MissingSeedsAreCountedAndFewSeedsCarryNoSamples) {
  results::Metric m = seed_ensemble_info("u_mb", {0.3, NAN, 0.5, INFINITY}, "m/s", "bubbling");
  EXPECT_NEAR(m.value, 0.4, 1e-15);
  EXPECT_EQ(m.samples.size(), 2u);
  EXPECT_NE(m.description.find("; 2 seeds without a value)"), std::string::npos) << m.description;
  m = seed_ensemble_info("u_mb", {0.3, NAN}, "m/s", "bubbling");
  EXPECT_DOUBLE_EQ(m.value, 0.3);
  EXPECT_TRUE(m.samples.empty());  // one seed: a plain value, no samples
  EXPECT_NE(m.description.find("(one seed; 1 seed without a value)"), std::string::npos);
  m = seed_ensemble(results::within_rel("u_mb", 0, 0.4, 0.1, "m/s", "bubbling"), {NAN, NAN});
  EXPECT_TRUE(std::isnan(m.value));
  EXPECT_EQ(m.verdict(), results::Verdict::fail);
  EXPECT_NE(m.description.find("(no seed; 2 seeds without a value)"), std::string::npos);
}

TEST(EnsembleMetrics, WrittenAndReadBackThroughTheSchema) {
  results::CaseResult r;
  r.suite = "validation/test";
  r.case_id = "analysis";
  r.provenance = results::current_provenance("0", 1);
  r.metrics.push_back(seed_ensemble_info("x", {1.0, 2.0, 4.0}, "1", "x"));
  const auto dir = std::filesystem::path(::testing::TempDir()) / "fbvv-ensemble-metrics";
  std::filesystem::remove_all(dir);
  results::write_case_result(r, dir);
  const results::CaseResult back = results::read_case_result(dir);
  EXPECT_EQ(back.metrics[0].samples, (std::vector<double>{1.0, 2.0, 4.0}));
  EXPECT_NEAR(back.metrics[0].value, 7.0 / 3.0, 1e-15);
  std::filesystem::remove_all(dir);
}

TEST(EnsembleMetrics, OrderingHoldsOnlyBeyondTheIntervals) {
  // Case 2 < 1 < 3 (Kuwagi Fig. 3 style): clear steps are resolved; a step inside the
  // seeds' spread holds on the means only.
  const auto c2 = stats::summarize({1.0, 1.1, 0.9});   // [0.75, 1.25]
  const auto c1 = stats::summarize({2.0, 2.1, 1.9});   // [1.75, 2.25]
  const auto c3 = stats::summarize({3.0, 3.1, 2.9});   // [2.75, 3.25]
  const auto c3n = stats::summarize({2.2, 2.6, 2.4});  // [1.90, 2.90]: overlaps c1
  auto ms = ordering_statement(true, "neck_area_order", {c2, c1, c3}, "Case 2 < 1 < 3");
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_EQ(ms[0].value, 1.0);
  EXPECT_EQ(ms[0].verdict(), results::Verdict::pass);
  EXPECT_EQ(ms[1].name, "neck_area_order_on_means");
  EXPECT_EQ(ms[1].value, 1.0);
  ms = ordering_statement(true, "neck_area_order", {c2, c1, c3n}, "Case 2 < 1 < 3");
  EXPECT_EQ(ms[0].value, 0.0);
  EXPECT_EQ(ms[0].verdict(), results::Verdict::fail);
  EXPECT_EQ(ms[1].value, 1.0);
  // One seed each: never resolved, however far apart.
  ms = ordering_statement(false, "o", {stats::summarize({1.0}), stats::summarize({9.0})}, "a < b");
  EXPECT_EQ(ms[0].value, 0.0);
  EXPECT_EQ(ms[0].comparison, results::Comparison::info);  // not judged in this tier
  EXPECT_EQ(ms[1].value, 1.0);
}

}  // namespace
}  // namespace fbvv::validation

namespace fbvv::validation {
namespace {

TEST(EnsembleMetrics, SeriesOfMeansWithIntervalsForErrorBars) {
  // Three seeds at x = 0, 1; the second point has one seed without a value.
  const EnsembleSeries e = ensemble_series("dp_windows", "t [s]", {0.0, 1.0}, "dP", "Pa",
                                           {{0.19, 10.0}, {0.20, NAN}, {0.21, 12.0}}, "Delta P");
  ASSERT_EQ(e.series.columns.size(), 5u);
  EXPECT_EQ(e.series.columns[1], "dP mean [Pa]");
  EXPECT_EQ(e.line.style, "errorbars");
  EXPECT_EQ(e.line.error, "dP ci95 [Pa]");
  EXPECT_EQ(e.line.y, "dP mean [Pa]");
  ASSERT_EQ(e.series.rows.size(), 2u);
  EXPECT_NEAR(e.series.rows[0][1], 0.20, 1e-15);
  EXPECT_NEAR(e.series.rows[0][2], 4.303 * 0.01 / std::sqrt(3.0), 1e-4);  // t table
  EXPECT_NEAR(e.series.rows[0][3], 0.01, 1e-15);
  EXPECT_EQ(e.series.rows[0][4], 3.0);
  // Two seeds {10, 12}: mean 11, sd sqrt(2), half-width t_{0.975,1} sqrt(2)/sqrt(2) = 12.706.
  EXPECT_DOUBLE_EQ(e.series.rows[1][1], 11.0);
  EXPECT_NEAR(e.series.rows[1][2], 12.706, 1e-3);
  EXPECT_EQ(e.series.rows[1][4], 2.0);
  // One seed: no interval (NaN), the point is not drawn with a bar.
  const EnsembleSeries one = ensemble_series("s", "t [s]", {0.0}, "dP", "Pa", {{5.0}}, "");
  EXPECT_TRUE(std::isnan(one.series.rows[0][2]));
  EXPECT_THROW(ensemble_series("s", "t [s]", {0.0, 1.0}, "dP", "Pa", {{1.0}}, ""), InputError);

  // It is a valid result: written and read back with its plot.
  results::CaseResult r;
  r.suite = "validation/test";
  r.case_id = "series";
  r.provenance = results::current_provenance("0", 1);
  r.metrics.push_back(results::info("n", 1, "1", ""));
  r.series.push_back(e.series);
  r.plots.push_back({"dp", "Delta P", "", "", false, false, {e.line}});
  const auto dir = std::filesystem::path(::testing::TempDir()) / "fbvv-ensemble-series";
  std::filesystem::remove_all(dir);
  results::write_case_result(r, dir);
  const results::CaseResult back = results::read_case_result(dir);
  EXPECT_EQ(back.plots[0].lines[0].error, "dP ci95 [Pa]");
  EXPECT_EQ(back.plots[0].lines[0].style, "errorbars");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fbvv::validation
