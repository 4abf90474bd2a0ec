// Unit tests: Theil-Sen slope and Mann-Kendall test (solver/analysis/trend_tests.hpp)
// on hand-computed series, on synthetic series with known trends, and on white and red
// (AR(1)) noise without trend, where the test's false-positive rate must be near its
// nominal 5 % (red noise only with the Hamed & Rao correction).
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "common/error.hpp"
#include "solver/analysis/trend_tests.hpp"

namespace fbvv::analysis {
namespace {

std::vector<double> times(int n) {
  std::vector<double> t(n);
  for (int k = 0; k < n; ++k) t[k] = 0.01 * k;
  return t;
}

struct Rng {
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> r{gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free};
  explicit Rng(unsigned long seed) { gsl_rng_set(r.get(), seed); }
  double gaussian() { return gsl_ran_gaussian(r.get(), 1.0); }
};

/// AR(1) noise x_k = phi x_{k-1} + sqrt(1 - phi^2) e_k (unit variance), from stationarity.
std::vector<double> red_noise(Rng& rng, int n, double phi) {
  std::vector<double> x(n);
  x[0] = rng.gaussian();
  for (int k = 1; k < n; ++k) x[k] = phi * x[k - 1] + std::sqrt(1 - phi * phi) * rng.gaussian();
  return x;
}

TEST(TheilSen, ExactOnALineAndRobustToOutliers) {
  const auto t = times(50);
  std::vector<double> y(50);
  for (int k = 0; k < 50; ++k) y[k] = 3.0 - 2.0 * t[k];
  EXPECT_NEAR(theil_sen_slope(t, y), -2.0, 1e-12);
  // Five gross outliers (10 %) leave the median of the pairwise slopes close to -2.
  for (int k : {3, 11, 25, 37, 44}) y[k] += 100.0;
  EXPECT_NEAR(theil_sen_slope(t, y), -2.0, 0.25);
}

TEST(TheilSen, RejectsBadInput) {
  EXPECT_THROW(theil_sen_slope({0.0}, {1.0}), InputError);
  EXPECT_THROW(theil_sen_slope({0.0, 1.0}, {1.0}), InputError);
  EXPECT_THROW(theil_sen_slope({1.0, 1.0}, {1.0, 2.0}), InputError);
  EXPECT_THROW(theil_sen_slope({0.0, 1.0}, {1.0, NAN}), InputError);
}

TEST(MannKendall, HandComputedStatistics) {
  // 1..5: S = 10, Var = n(n-1)(2n+5)/18 = 5*4*15/18, z = (S-1)/sqrt(Var).
  const auto r = mann_kendall({0, 1, 2, 3, 4}, {1, 2, 3, 4, 5}, AutocorrelationCorrection::none);
  EXPECT_EQ(r.s, 10.0);
  EXPECT_NEAR(r.variance, 300.0 / 18.0, 1e-12);
  EXPECT_NEAR(r.z, 9.0 / std::sqrt(300.0 / 18.0), 1e-12);
  EXPECT_NEAR(r.p_increasing, 0.5 * std::erfc(r.z / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(r.p_decreasing, 1 - r.p_increasing, 1e-12);
  // Ties: 1, 1, 2, 2: S = 4; two tied pairs: Var = (4*3*13 - 2*(2*1*9)) / 18.
  const auto tie = mann_kendall({0, 1, 2, 3}, {1, 1, 2, 2}, AutocorrelationCorrection::none);
  EXPECT_EQ(tie.s, 4.0);
  EXPECT_NEAR(tie.variance, (156.0 - 36.0) / 18.0, 1e-12);
  EXPECT_THROW(mann_kendall({0, 1, 2}, {1, 2, 3}), InputError);
}

TEST(MannKendall, DetectsAKnownDecreasingTrend) {
  // y = -1.0 t + unit white noise over t in [0, 2): the trend over the record (2 noise
  // standard deviations) is found in every realization, and Theil-Sen is within 4
  // standard errors (SE ~ sqrt(12 / (n T^2)) = 0.17 for n = 200, T = 2).
  const int n = 200;
  const auto t = times(n);
  int found = 0;
  for (unsigned long seed = 1; seed <= 50; ++seed) {
    Rng rng(seed);
    std::vector<double> y(n);
    for (int k = 0; k < n; ++k) y[k] = -1.0 * t[k] + rng.gaussian();
    const auto r = mann_kendall(t, y);
    found += r.p_decreasing < 0.05;
    EXPECT_NEAR(r.theil_sen_slope, -1.0, 4 * 0.17) << "seed " << seed;
  }
  EXPECT_EQ(found, 50);
}

/// Fraction of `trials` trend-free series rejected at 5 % (two-sided).
double false_positive_rate(double phi, AutocorrelationCorrection correction, int trials) {
  const int n = 200;
  const auto t = times(n);
  int rejected = 0;
  for (int s = 0; s < trials; ++s) {
    Rng rng(1000 + s);
    const auto y = red_noise(rng, n, phi);
    rejected += mann_kendall(t, y, correction).p_two_sided < 0.05;
  }
  return static_cast<double>(rejected) / trials;
}

TEST(MannKendall, WhiteNoiseFalsePositivesNearNominal) {
  // 400 trials: binomial standard deviation sqrt(0.05 * 0.95 / 400) = 0.011; the band
  // is 0.05 +- 3.3 sigma.
  using C = AutocorrelationCorrection;
  EXPECT_NEAR(false_positive_rate(0.0, C::ar1_effective_sample_size, 400), 0.05, 0.036);
  EXPECT_NEAR(false_positive_rate(0.0, C::none, 400), 0.05, 0.036);
}

TEST(MannKendall, RedNoiseNeedsTheAutocorrelationCorrection) {
  // AR(1), phi = 0.5: the variance of S is inflated by ~(1 + phi)/(1 - phi) = 3, so the
  // uncorrected test rejects far above 5 %; the AR(1) effective sample size brings it
  // back to the nominal level within 3.6 binomial sigma (0.0126 for 300 trials).
  // Hamed & Rao's significant-lag sum misses the tail of the autocorrelation (lags >= 3
  // fall below 1.96 / sqrt(n) = 0.14 while summing to 0.25): it lies between the two.
  using C = AutocorrelationCorrection;
  const double raw = false_positive_rate(0.5, C::none, 300);
  const double ar1 = false_positive_rate(0.5, C::ar1_effective_sample_size, 300);
  const double hamed_rao = false_positive_rate(0.5, C::hamed_rao, 300);
  EXPECT_GT(raw, 0.15);
  EXPECT_LT(ar1, 0.05 + 0.045);
  EXPECT_LT(hamed_rao, raw);
  EXPECT_GT(hamed_rao, ar1 - 0.045);
  std::printf(
      "false positives at 5 %%, AR(1) phi = 0.5, n = 200: none %.3f, AR(1) n* %.3f, "
      "Hamed-Rao %.3f\n",
      raw, ar1, hamed_rao);
}

}  // namespace
}  // namespace fbvv::analysis
