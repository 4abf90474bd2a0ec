// Unit tests: the kuwagi2000 trend of a window series over seeds
// (validation/kuwagi2000/seed_trend.hpp). References: one seed is exactly the single-run
// test (analysis::mann_kendall, itself verified in tests/solver/analysis/
// test_trend_tests.cpp); the seed-mean series is the mean by hand; strictly monotone
// series of 10 windows have Kendall's S = -45, far beyond any 5 % level; the slow wave
// {2, 3, 4, 3, 2, 1, 2, 3, 2, 1} has S = -15 and, with its ties (2 x 1, 4 x 2, 3 x 3),
// Var S = (10 * 9 * 25 - 240) / 18 = 111.7, z = -14 / 10.57 = -1.32, two-sided p = 0.185
// before the AR(1) correction, which only raises it (positively correlated residuals):
// no resolved sign.
#include "validation/kuwagi2000/seed_trend.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace fbvv::validation::kuwagi2000 {
namespace {

std::vector<double> times(int n) {
  std::vector<double> t;
  for (int k = 0; k < n; ++k) t.push_back(0.525 + 0.05 * k);  // window mid-times [s]
  return t;
}

/// y = y0 + slope t with an alternating +-noise (smaller than a step: still monotone).
std::vector<double> ramp(const std::vector<double>& t, double y0, double slope, double noise) {
  std::vector<double> y;
  for (std::size_t k = 0; k < t.size(); ++k)
    y.push_back(y0 + slope * t[k] + (k % 2 ? noise : -noise));
  return y;
}

TEST(Kuwagi2000SeedTrend, OneSeedIsTheSingleRunTest) {
  const auto t = times(10);
  const auto y = ramp(t, 700, -50, 0.5);
  const SeedTrend tr = seed_trend(t, {y});
  const auto direct = analysis::mann_kendall(t, y);
  EXPECT_EQ(tr.seed_mean_series, y);  // bit for bit
  EXPECT_EQ(tr.of_seed_mean.s, direct.s);
  EXPECT_EQ(tr.of_seed_mean.p_decreasing, direct.p_decreasing);
  EXPECT_EQ(tr.of_seed_mean.theil_sen_slope, direct.theil_sen_slope);
  ASSERT_EQ(tr.per_seed.size(), 1u);
  EXPECT_EQ(tr.per_seed[0].p_two_sided, direct.p_two_sided);
  EXPECT_TRUE(tr.decreases_on_means);  // S = -45 of 10 monotone windows
  EXPECT_EQ(tr.sign, -1);
  EXPECT_TRUE(tr.seeds_agree);
  EXPECT_FALSE(tr.sign_resolved);  // one seed never resolves a sign
  EXPECT_FALSE(tr.decrease_resolved());
}

TEST(Kuwagi2000SeedTrend, SeedMeanSeriesIsTheMeanOfEachWindow) {
  const std::vector<double> t = {0.1, 0.2, 0.3, 0.4, 0.5};
  const std::vector<double> a = {10, 8, 9, 4, 2}, b = {12, 10, 5, 6, 0}, c = {11, 9, 7, 5, 1};
  const SeedTrend tr = seed_trend(t, {a, b, c});
  const std::vector<double> mean = {11, 9, 7, 5, 1};  // by hand
  ASSERT_EQ(tr.seed_mean_series.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(tr.seed_mean_series[k], mean[k]);
  const auto direct = analysis::mann_kendall(t, mean);
  EXPECT_EQ(tr.of_seed_mean.s, direct.s);
  EXPECT_DOUBLE_EQ(tr.of_seed_mean.theil_sen_slope, direct.theil_sen_slope);
  EXPECT_DOUBLE_EQ(tr.of_seed_mean.p_two_sided, direct.p_two_sided);
  EXPECT_EQ(tr.of_seed_mean.s, -10);  // strictly decreasing, 5 points
  ASSERT_EQ(tr.per_seed.size(), 3u);
  EXPECT_EQ(tr.per_seed[1].s, analysis::mann_kendall(t, b).s);
}

TEST(Kuwagi2000SeedTrend, ADecreaseInEverySeedIsResolved) {
  const auto t = times(10);
  const SeedTrend tr =
      seed_trend(t, {ramp(t, 700, -50, 0.5), ramp(t, 690, -40, 0.3), ramp(t, 710, -60, 0.2)});
  EXPECT_EQ(tr.of_seed_mean.s, -45);
  EXPECT_LT(tr.of_seed_mean.p_two_sided, 0.05);
  EXPECT_NEAR(tr.of_seed_mean.theil_sen_slope, -50, 1.5);  // the mean ramp, within its noise
  EXPECT_EQ(tr.sign, -1);
  EXPECT_TRUE(tr.seeds_agree);
  EXPECT_TRUE(tr.sign_resolved);
  EXPECT_TRUE(tr.decrease_resolved());
  EXPECT_TRUE(tr.decreases_on_means);
  EXPECT_FALSE(tr.no_seed_decreases);
}

TEST(Kuwagi2000SeedTrend, ASeedOfTheOtherSignLeavesTheSignUnresolved) {
  const auto t = times(10);
  // Two seeds fall, one rises: the seed-mean series still falls significantly, but the
  // noise of the seeds could flip the sign.
  const SeedTrend tr =
      seed_trend(t, {ramp(t, 700, -50, 0.5), ramp(t, 700, -50, 0.3), ramp(t, 700, 5, 0.1)});
  EXPECT_EQ(tr.sign, -1);
  EXPECT_LT(tr.of_seed_mean.p_two_sided, 0.05);
  EXPECT_TRUE(tr.decreases_on_means);
  EXPECT_FALSE(tr.seeds_agree);
  EXPECT_FALSE(tr.sign_resolved);
  EXPECT_FALSE(tr.decrease_resolved());
}

TEST(Kuwagi2000SeedTrend, AgreeingSeedsWithoutASignificantTrendAreUnresolved) {
  const auto t = times(10);
  const std::vector<double> y = {2, 3, 4, 3, 2, 1, 2, 3, 2, 1};  // a slow wave, drifting down
  const SeedTrend tr = seed_trend(t, {y, y});
  EXPECT_EQ(tr.of_seed_mean.s, -15);
  EXPECT_GT(tr.of_seed_mean.variance_ratio, 1.0);  // positively correlated residuals
  EXPECT_GT(tr.of_seed_mean.p_two_sided, 0.185);   // at least the uncorrected p
  EXPECT_EQ(tr.sign, -1);
  EXPECT_TRUE(tr.seeds_agree);
  EXPECT_FALSE(tr.sign_resolved);
  EXPECT_FALSE(tr.decreases_on_means);
  EXPECT_TRUE(tr.no_seed_decreases);
}

TEST(Kuwagi2000SeedTrend, OneDecreasingSeedIsSeenByNoSeedDecreases) {
  const auto t = times(10);
  const std::vector<double> flat = {5, 1, 4, 2, 3, 3, 2, 4, 1, 5};  // S = 0: no trend
  const SeedTrend tr = seed_trend(t, {flat, ramp(t, 700, -50, 0.5)});
  EXPECT_FALSE(tr.per_seed[0].p_decreasing < 0.05);
  EXPECT_LT(tr.per_seed[1].p_decreasing, 0.05);
  EXPECT_FALSE(tr.no_seed_decreases);
  EXPECT_TRUE(seed_trend(t, {flat, flat}).no_seed_decreases);
}

TEST(Kuwagi2000SeedTrend, BadInputIsAnInputError) {
  const auto t = times(5);
  EXPECT_THROW(seed_trend(t, {}), InputError);
  EXPECT_THROW(seed_trend(t, {ramp(t, 1, -1, 0), {1, 2, 3}}), InputError);
  EXPECT_THROW(seed_trend({0.1, 0.2, 0.3}, {{3, 2, 1}}), InputError);  // the test needs 4
  EXPECT_THROW(seed_trend(t, {std::vector<double>{1, 2, NAN, 4, 5}}), InputError);
}

}  // namespace
}  // namespace fbvv::validation::kuwagi2000
