// Seed-ensemble statistics against independent references:
//  - Student-t critical values: the t table of the NIST/SEMATECH e-Handbook of
//    Statistical Methods, 1.3.6.7.2 (three decimals, so tolerance 1e-3);
//  - summary: the textbook sample {2, 4, 4, 4, 5, 5, 7, 9} (mean 5, sum of squares 32,
//    sample sd sqrt(32/7)), interval with the table's t_{0.975,7} = 2.365;
//  - Theil-Sen and Mann-Kendall: the pairwise slopes and signs counted by hand (listed
//    below); the exact p against Kendall's table of P(S' >= S) (Kendall 1975; Gilbert
//    1987, "Statistical Methods for Environmental Pollution Monitoring", Table A18; three
//    decimals, tolerance 1e-3 on the one-sided value), and against the permutations
//    counted by hand for n = 3 and a tied n = 4 series;
//  - Welch: Wikipedia "Welch's t-test", example 1 (t = -2.46, p = 0.021; printed to
//    those digits, so tolerances 5e-3 and 5e-4), its degrees of freedom from the sample
//    variances by hand (7.867429 / 15 and 3.812667 / 15: nu = 24.99);
//  - TOST: a pair built so that the lower one-sided statistic equals the table's
//    t_{0.95,8} = 1.860, so p = 0.050 (tolerance 2e-4 from the table's rounding of
//    1.8595), and the duality with the 90 % interval of the difference;
//  - Cohen's d of a shifted pair by hand;
//  - calibration by simulation: the rate at which Welch's test rejects equal means, and
//    TOST declares equivalence at the margin's edge, is alpha = 0.05 by definition; over
//    20000 pairs of normal samples (fixed seed) the binomial standard error is 0.0015,
//    so the tolerance 0.006 is four of them. (Measured: 0.0447, 0.0466 and 0.0507; the
//    Welch-Satterthwaite degrees of freedom make the test slightly conservative for two
//    small samples of equal spread, a known property of the approximation.)
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/error.hpp"
#include "stats/ensemble_stats.hpp"

namespace fbvv::stats {
namespace {

TEST(TCritical, MatchesThePublishedTable) {
  EXPECT_NEAR(t_critical(1), 12.706, 1e-3);
  EXPECT_NEAR(t_critical(4), 2.776, 1e-3);
  EXPECT_NEAR(t_critical(7), 2.365, 1e-3);
  EXPECT_NEAR(t_critical(9), 2.262, 1e-3);
  EXPECT_NEAR(t_critical(30), 2.042, 1e-3);
  EXPECT_NEAR(t_critical(1e6), 1.960, 1e-3);
  EXPECT_NEAR(t_critical(8, 0.10), 1.860, 1e-3);  // one-sided 5 %
  EXPECT_THROW(t_critical(0), InputError);
}

TEST(Summary, TextbookSample) {
  const Summary s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-14);
  EXPECT_NEAR(s.se, std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-14);
  const double half = 2.365 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0);  // 1.788
  EXPECT_NEAR(s.ci95_low, 5.0 - half, 1e-3);
  EXPECT_NEAR(s.ci95_high, 5.0 + half, 1e-3);
  EXPECT_NEAR(s.ci95_half_width(), half, 1e-3);
}

TEST(Summary, OneValueHasNoSpreadAndBadInputIsRefused) {
  const Summary s = summarize({3.5});
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_TRUE(std::isnan(s.sd) && std::isnan(s.se) && std::isnan(s.ci95_low));
  EXPECT_THROW(summarize({}), InputError);
  EXPECT_THROW(summarize({1.0, NAN}), InputError);
  EXPECT_THROW(summarize({1.0, INFINITY}), InputError);
}

TEST(Summary, OrderingBeyondTheIntervals) {
  const Summary a = summarize({1.0, 1.1, 0.9});   // 1 +- 4.303 * 0.0577 = [0.75, 1.25]
  const Summary b = summarize({2.0, 2.1, 1.9});   // [1.75, 2.25]
  const Summary c = summarize({1.2, 1.5, 1.35});  // overlaps a
  EXPECT_TRUE(below_beyond_intervals(a, b));
  EXPECT_FALSE(below_beyond_intervals(b, a));
  EXPECT_FALSE(below_beyond_intervals(a, c));                 // means ordered, intervals overlap
  EXPECT_FALSE(below_beyond_intervals(summarize({0.0}), b));  // one seed: never resolved
}

TEST(TheilSen, MedianOfPairwiseSlopes) {
  // t = 1..5, y = 1 3 2 4 5: slopes 2, 0.5, 1, 1, -1, 0.5, 2/3, 2, 1.5, 1; sorted
  // -1 0.5 0.5 0.667 1 | 1 1 1.5 2 2: median 1.
  EXPECT_DOUBLE_EQ(theil_sen_slope({1, 2, 3, 4, 5}, {1, 3, 2, 4, 5}), 1.0);
  // Robust to one outlier: y = 2t except y(3) = 100.
  EXPECT_DOUBLE_EQ(theil_sen_slope({1, 2, 3, 4, 5}, {2, 4, 100, 8, 10}), 2.0);
  EXPECT_THROW(theil_sen_slope({1, 2}, {1}), InputError);
  EXPECT_THROW(theil_sen_slope({1}, {1}), InputError);
  EXPECT_THROW(theil_sen_slope({1, 1}, {1, 2}), InputError);
}

TEST(MannKendall, HandCountedSeriesAgainstKendallsTable) {
  // y = 1 3 2 4 5: of the 10 pairs only (3, 2) decreases, S = 9 - 1 = 8;
  // Var S = 5 * 4 * 15 / 18 = 16.667; z = 7 / 4.0825 = 1.7146.
  const MannKendall r = mann_kendall({1, 2, 3, 4, 5}, {1, 3, 2, 4, 5});
  EXPECT_EQ(r.n, 5);
  EXPECT_DOUBLE_EQ(r.s, 8.0);
  EXPECT_NEAR(r.variance, 50.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.z, 7.0 / std::sqrt(50.0 / 3.0), 1e-12);
  // Normal table: 1 - Phi(1.71) = 0.0436, 1 - Phi(1.72) = 0.0427 -> two-sided 0.0864.
  EXPECT_NEAR(r.p_normal, 0.0864, 2e-4);
  // Kendall's table, n = 5, S = 8: P(S' >= 8) = 0.042 (one-sided).
  ASSERT_TRUE(r.p_exact.has_value());
  EXPECT_NEAR(*r.p_exact / 2, 0.042, 1e-3);
  EXPECT_DOUBLE_EQ(r.p_two_sided(), *r.p_exact);
  EXPECT_DOUBLE_EQ(r.slope, 1.0);
}

TEST(MannKendall, ExactPAgainstKendallsTableForFiveAndSix) {
  // Series with a chosen number of inversions k: S = n(n-1)/2 - 2k.
  struct Row {
    std::vector<double> y;
    double s, one_sided;  // Kendall's table P(S' >= S)
  };
  const std::vector<Row> rows = {
      {{1, 2, 3, 4, 5}, 10, 0.0083},     // n = 5, k = 0
      {{2, 1, 4, 3, 5}, 6, 0.117},       // k = 2
      {{2, 1, 3, 5, 4}, 6, 0.117},       // k = 2 (other order)
      {{3, 1, 2, 5, 4}, 4, 0.242},       // k = 3
      {{2, 1, 4, 3, 6, 5}, 9, 0.068},    // n = 6, k = 3
      {{2, 1, 3, 4, 5, 6}, 13, 0.0083},  // n = 6, k = 1
  };
  for (const auto& row : rows) {
    std::vector<double> t(row.y.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = double(k);
    const MannKendall r = mann_kendall(t, row.y);
    EXPECT_DOUBLE_EQ(r.s, row.s);
    ASSERT_TRUE(r.p_exact.has_value());
    EXPECT_NEAR(*r.p_exact / 2, row.one_sided, row.one_sided < 0.01 ? 1e-4 : 1e-3) << row.s;
  }
  // A decreasing series: the same two-sided p, S negative, slope negative.
  const MannKendall down = mann_kendall({0, 1, 2, 3, 4}, {5, 4, 3, 2, 1});
  EXPECT_DOUBLE_EQ(down.s, -10.0);
  EXPECT_NEAR(*down.p_exact, 2.0 / 120.0, 1e-15);
  EXPECT_DOUBLE_EQ(down.slope, -1.0);
}

TEST(MannKendall, SmallSeriesUseTheExactP) {
  // n = 3 increasing: S = 3 and only 1 of the 3! orders reaches |S| = 3 each way:
  // exact two-sided p = 2/6. The normal approximation (Var S = 11/3, z = 2/1.915)
  // gives 0.296: too small, which is why the exact p is the one used.
  const MannKendall r = mann_kendall({0, 1, 2}, {1, 2, 3});
  EXPECT_NEAR(*r.p_exact, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(r.p_normal, 0.2963, 1e-4);
  EXPECT_DOUBLE_EQ(r.p_two_sided(), 1.0 / 3.0);
  // n = 2: S = +-1 either order: p = 1.
  EXPECT_DOUBLE_EQ(mann_kendall({0, 1}, {1, 2}).p_two_sided(), 1.0);
  // Larger than the exact limit: the normal approximation only.
  std::vector<double> t(10), y(10);
  for (int k = 0; k < 10; ++k) t[k] = y[k] = k;
  const MannKendall big = mann_kendall(t, y);
  EXPECT_FALSE(big.p_exact.has_value());
  EXPECT_DOUBLE_EQ(big.s, 45.0);
  EXPECT_NEAR(big.variance, 10.0 * 9.0 * 25.0 / 18.0, 1e-12);  // 125
  EXPECT_NEAR(big.z, 44.0 / std::sqrt(125.0), 1e-12);          // 3.9355
  // normal table: 1 - Phi(3.93) = 4.25e-5, 1 - Phi(3.94) = 4.07e-5
  EXPECT_NEAR(big.p_normal, 8.30e-5, 0.1e-5);
  EXPECT_DOUBLE_EQ(big.p_two_sided(), big.p_normal);
}

TEST(MannKendall, TiesReduceTheVarianceAndEnterTheExactP) {
  // y = 1 2 2 3: pairs + + + 0 + +, S = 5; Var S = (4*3*13 - 2*1*9) / 18 = 138/18.
  // Of the 24 orders of (1, 2, 2, 3), |S| = 5 only for ascending and descending order
  // with the two 2s either way round: 4 of 24.
  const MannKendall r = mann_kendall({0, 1, 2, 3}, {1, 2, 2, 3});
  EXPECT_DOUBLE_EQ(r.s, 5.0);
  EXPECT_NEAR(r.variance, 138.0 / 18.0, 1e-12);
  EXPECT_NEAR(*r.p_exact, 4.0 / 24.0, 1e-15);
  // All equal: S = 0, Var S = 0, no trend.
  const MannKendall flat = mann_kendall({0, 1, 2}, {7, 7, 7});
  EXPECT_DOUBLE_EQ(flat.variance, 0.0);
  EXPECT_DOUBLE_EQ(flat.p_two_sided(), 1.0);
  EXPECT_DOUBLE_EQ(flat.p_normal, 1.0);
}

TEST(MannKendall, RefusesBadSeries) {
  EXPECT_THROW(mann_kendall({0}, {1}), InputError);
  EXPECT_THROW(mann_kendall({0, 1, 2}, {1, 2}), InputError);
  EXPECT_THROW(mann_kendall({0, 2, 1}, {1, 2, 3}), InputError);  // times not increasing
  EXPECT_THROW(mann_kendall({0, 1, 2}, {1, NAN, 3}), InputError);
}

TEST(EnsembleTrend, PerSeedAndOnTheMeanSeries) {
  // Three seeds of y = 2 t + offset + noise; the mean series is 2 t + 0.5 + mean noise.
  const std::vector<double> t = {0, 1, 2, 3, 4};
  const std::vector<std::vector<double>> y = {
      {0.0, 2.0, 4.0, 6.0, 8.0}, {1.0, 3.5, 5.0, 7.0, 9.0}, {0.5, 2.5, 3.5, 6.5, 8.5}};
  const EnsembleTrend e = ensemble_trend(t, y);
  ASSERT_EQ(e.per_seed.size(), 3u);
  EXPECT_DOUBLE_EQ(e.per_seed[0].slope, 2.0);
  // Mean series 0.5 2.6667 4.1667 6.5 8.5: increasing, S = 10, exact p = 2/120.
  EXPECT_DOUBLE_EQ(e.of_mean.s, 10.0);
  EXPECT_NEAR(*e.of_mean.p_exact, 2.0 / 120.0, 1e-15);
  EXPECT_EQ(e.seed_slopes.n, 3);
  EXPECT_NEAR(e.seed_slopes.mean,
              (e.per_seed[0].slope + e.per_seed[1].slope + e.per_seed[2].slope) / 3, 1e-14);
  EXPECT_THROW(ensemble_trend(t, {}), InputError);
  EXPECT_THROW(ensemble_trend(t, {{1, 2, 3}}), InputError);
}

TEST(Welch, WikipediaExampleOne) {
  const std::vector<double> a1 = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1,
                                  21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
  const std::vector<double> a2 = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0,
                                  24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
  const Welch w = welch_t_test(a1, a2);
  EXPECT_NEAR(w.difference, 20.82 - 22.986667, 1e-6);
  EXPECT_NEAR(w.t, -2.46, 5e-3);
  EXPECT_NEAR(w.dof, 24.99, 5e-3);
  EXPECT_NEAR(w.p_two_sided, 0.021, 5e-4);
  // Symmetric in the order of the samples, up to the sign.
  const Welch r = welch_t_test(a2, a1);
  EXPECT_DOUBLE_EQ(r.t, -w.t);
  EXPECT_DOUBLE_EQ(r.p_two_sided, w.p_two_sided);
}

TEST(Welch, TableCriticalValueGivesFivePercent) {
  // x = 1..5 and y = x - 2.306: equal variances 2.5 and n = 5, so se = 1 and the
  // Welch-Satterthwaite dof = (0.5 + 0.5)^2 / (2 * 0.25 / 4) = 8 exactly; t = 2.306 =
  // t_{0.975,8} of the table, so p = 0.05.
  const std::vector<double> x = {1, 2, 3, 4, 5};
  std::vector<double> y = x;
  for (double& v : y) v -= 2.306;
  const Welch w = welch_t_test(x, y);
  EXPECT_NEAR(w.se, 1.0, 1e-14);
  EXPECT_NEAR(w.dof, 8.0, 1e-12);
  EXPECT_NEAR(w.t, 2.306, 1e-12);
  EXPECT_NEAR(w.p_two_sided, 0.05, 2e-4);
}

TEST(Welch, ConstantSamplesAreAnExactComparison) {
  const Welch same = welch_t_test({2, 2, 2}, {2, 2});
  EXPECT_DOUBLE_EQ(same.p_two_sided, 1.0);
  EXPECT_DOUBLE_EQ(same.t, 0.0);
  EXPECT_TRUE(std::isnan(same.dof));
  const Welch apart = welch_t_test({2, 2, 2}, {3, 3});
  EXPECT_DOUBLE_EQ(apart.p_two_sided, 0.0);
  EXPECT_EQ(apart.t, -INFINITY);
  // One constant side: dof = n - 1 of the other.
  EXPECT_NEAR(welch_t_test({2, 2, 2}, {1, 2, 3, 4}).dof, 3.0, 1e-12);
  EXPECT_THROW(welch_t_test({1}, {1, 2}), InputError);
  EXPECT_THROW(welch_t_test({1.7e308, -1.7e308}, {1, 2}), InputError);  // variance overflows
  EXPECT_THROW(welch_t_test({1.7e308, 1.7e308}, {-1.7e308, -1.7e308}), InputError);
  EXPECT_THROW(tost_equivalence({1.7e308, -1.7e308}, {1, 2}, 1.0), InputError);
  EXPECT_THROW(cohens_d({1.7e308, -1.7e308}, {1, 2}), InputError);
  EXPECT_THROW(welch_t_test({1, 2}, {1, INFINITY}), InputError);
}

TEST(Tost, TableCriticalValueGivesFivePercent) {
  // x = 1..5, y = x + 0.5: difference -0.5, se = 1, dof = 8. With delta = 0.5 + 1.860
  // the lower statistic (d + delta) / se = 1.860 = t_{0.95,8}: p_lower = 0.05; the upper
  // statistic (d - delta) / se = -2.86 is further out, so p = p_lower.
  const std::vector<double> x = {1, 2, 3, 4, 5};
  std::vector<double> y = x;
  for (double& v : y) v += 0.5;
  const Tost r = tost_equivalence(x, y, 2.360);
  EXPECT_NEAR(r.difference, -0.5, 1e-14);
  EXPECT_NEAR(r.dof, 8.0, 1e-12);
  EXPECT_NEAR(r.t_lower, 1.860, 1e-12);
  EXPECT_NEAR(r.t_upper, -2.86, 1e-12);
  EXPECT_NEAR(r.p_lower, 0.05, 2e-4);
  EXPECT_LT(r.p_upper, 0.02);
  EXPECT_DOUBLE_EQ(r.p, r.p_lower);
  // A wider margin is equivalent, a narrower one is not.
  EXPECT_TRUE(tost_equivalence(x, y, 2.5).equivalent());
  EXPECT_FALSE(tost_equivalence(x, y, 2.2).equivalent());
}

TEST(Tost, EquivalentExactlyWhenTheNinetyPercentIntervalIsInsideTheMargin) {
  const std::vector<double> x = {10.1, 9.7, 10.4, 9.9, 10.2, 9.8};
  const std::vector<double> y = {10.3, 10.0, 10.6, 9.9, 10.5};
  const Welch w = welch_t_test(x, y);
  const double half90 = t_critical(w.dof, 0.10) * w.se;
  const double bound = std::max(std::abs(w.difference - half90), std::abs(w.difference + half90));
  EXPECT_TRUE(tost_equivalence(x, y, bound * 1.001).equivalent());
  EXPECT_FALSE(tost_equivalence(x, y, bound * 0.999).equivalent());
  EXPECT_NEAR(tost_equivalence(x, y, bound).p, 0.05, 1e-9);
}

TEST(Tost, ConstantSamplesAndBadMargins) {
  EXPECT_DOUBLE_EQ(tost_equivalence({2, 2}, {2, 2, 2}, 0.1).p, 0.0);
  EXPECT_DOUBLE_EQ(tost_equivalence({2, 2}, {2.2, 2.2}, 0.1).p, 1.0);
  EXPECT_THROW(tost_equivalence({1, 2}, {1, 2}, 0.0), InputError);
  EXPECT_THROW(tost_equivalence({1, 2}, {1, 2}, -1.0), InputError);
  EXPECT_THROW(tost_equivalence({1, 2}, {1, 2}, INFINITY), InputError);
  EXPECT_THROW(tost_equivalence({1}, {1, 2}, 1.0), InputError);
}

TEST(CohensD, ShiftOverPooledSd) {
  // Both samples have variance 2.5: d = -0.5 / sqrt(2.5) = -0.3162.
  EXPECT_NEAR(cohens_d({1, 2, 3, 4, 5}, {1.5, 2.5, 3.5, 4.5, 5.5}), -0.5 / std::sqrt(2.5), 1e-14);
  // Unequal sizes: pooled variance (4 * 2.5 + 2 * 1) / 6 = 2.
  EXPECT_NEAR(cohens_d({1, 2, 3, 4, 5}, {4, 5, 6}), -2.0 / std::sqrt(2.0), 1e-14);
  EXPECT_DOUBLE_EQ(cohens_d({1, 1}, {1, 1}), 0.0);
  EXPECT_EQ(cohens_d({2, 2}, {1, 1}), INFINITY);
}

TEST(Calibration, WelchAndTostRejectAtAlphaUnderTheirNullHypotheses) {
  std::mt19937_64 rng(20261220);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int trials = 20000;
  int welch_rejects = 0, tost_at_edge = 0, tost_unequal_sd = 0;
  std::vector<double> x(5), y(5), z(8);
  for (int k = 0; k < trials; ++k) {
    for (double& v : x) v = normal(rng);
    for (double& v : y) v = normal(rng);
    for (double& v : z) v = 3.0 * normal(rng);
    welch_rejects += welch_t_test(x, y).p_two_sided < 0.05;
    // True difference exactly at the margin (x shifted by delta = 2): H0 of TOST holds;
    // the far bound never rejects, so the rate is that of the near one-sided test.
    std::vector<double> shifted = x;
    for (double& v : shifted) v += 2.0;
    tost_at_edge += tost_equivalence(shifted, y, 2.0).equivalent();
    // Unequal spreads and sizes (sd 3 with 8 values against sd 1 with 5: the Welch
    // degrees of freedom at work), at the edge of a margin wide enough (5 = 4.3 se) that
    // the far bound always rejects (TOST is conservative when the margin is within a
    // few se).
    std::vector<double> wide = z;
    for (double& v : wide) v += 5.0;
    tost_unequal_sd += tost_equivalence(wide, y, 5.0).equivalent();
  }
  EXPECT_NEAR(welch_rejects / double(trials), 0.05, 0.006);
  EXPECT_NEAR(tost_at_edge / double(trials), 0.05, 0.006);
  EXPECT_NEAR(tost_unequal_sd / double(trials), 0.05, 0.006);
}

}  // namespace
}  // namespace fbvv::stats
