// Theil-Sen slope and Mann-Kendall trend test (trend_tests.hpp).
#include "solver/analysis/trend_tests.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "common/error.hpp"
#include "stats/ensemble_stats.hpp"

namespace fbvv::analysis {
namespace {

void check_series(const std::vector<double>& t, const std::vector<double>& y, std::size_t min_n,
                  const char* who) {
  if (t.size() != y.size())
    throw InputError(std::string(who) + ": time and value series differ in length");
  if (y.size() < min_n)
    throw InputError(std::string(who) + ": needs at least " + std::to_string(min_n) + " points");
  for (std::size_t k = 0; k < y.size(); ++k)
    if (!std::isfinite(t[k]) || !std::isfinite(y[k]))
      throw InputError(std::string(who) + ": non-finite value at point " + std::to_string(k));
}

/// Mid-ranks (1-based, ties averaged).
std::vector<double> ranks(const std::vector<double>& y) {
  const std::size_t n = y.size();
  std::vector<std::size_t> order(n);
  gsl_sort_index(order.data(), y.data(), 1, n);
  std::vector<double> r(n);
  for (std::size_t a = 0; a < n;) {
    std::size_t b = a;
    while (b + 1 < n && y[order[b + 1]] == y[order[a]]) ++b;
    const double mid = 0.5 * static_cast<double>(a + b) + 1.0;
    for (std::size_t k = a; k <= b; ++k) r[order[k]] = mid;
    a = b + 1;
  }
  return r;
}

}  // namespace

double theil_sen_slope(const std::vector<double>& t, const std::vector<double>& y) {
  check_series(t, y, 2, "Theil-Sen slope");
  return stats::theil_sen_slope(t, y);
}

MannKendallResult mann_kendall(const std::vector<double>& t, const std::vector<double>& y,
                               AutocorrelationCorrection correction) {
  check_series(t, y, 4, "Mann-Kendall test");
  const std::size_t n = y.size();
  const double nd = static_cast<double>(n);
  MannKendallResult r;
  r.n = static_cast<int>(n);
  // S and Var(S) with the tie correction (stats/ensemble_stats.hpp).
  const stats::KendallS ks = stats::kendall_s_with_variance(y);
  r.s = ks.s;
  r.variance = ks.variance;
  r.theil_sen_slope = theil_sen_slope(t, y);
  std::vector<double> detrended(n);
  for (std::size_t k = 0; k < n; ++k) detrended[k] = y[k] - r.theil_sen_slope * t[k];
  if (correction == AutocorrelationCorrection::ar1_effective_sample_size) {
    const double r1 = gsl_stats_lag1_autocorrelation(detrended.data(), 1, n);
    double sum = 0, rk = 1;
    for (std::size_t lag = 1; lag < n && std::abs(rk) > 1e-15; ++lag) {
      rk *= r1;
      sum += (1 - static_cast<double>(lag) / nd) * rk;
    }
    r.variance_ratio = 1.0 + 2.0 * sum;
  } else if (correction == AutocorrelationCorrection::hamed_rao) {
    // Ranks of the detrended series, their autocorrelation at each lag; only lags
    // significant at 5 % (|rho| > 1.96 / sqrt(n)) enter.
    const std::vector<double> rk = ranks(detrended);
    const double mean = gsl_stats_mean(rk.data(), 1, n);
    double denom = 0;
    for (double v : rk) denom += (v - mean) * (v - mean);
    double sum = 0;
    if (denom > 0)
      for (std::size_t lag = 1; lag + 2 < n; ++lag) {
        double num = 0;
        for (std::size_t k = 0; k + lag < n; ++k) num += (rk[k] - mean) * (rk[k + lag] - mean);
        const double rho = num / denom;
        if (std::abs(rho) <= 1.96 / std::sqrt(nd)) continue;
        const double m = nd - static_cast<double>(lag);
        sum += m * (m - 1) * (m - 2) * rho;
      }
    r.variance_ratio = 1.0 + 2.0 / (nd * (nd - 1) * (nd - 2)) * sum;
  }
  // Negative autocorrelation can make the ratio non-positive; keep the uncorrected test
  // then rather than an undefined one.
  if (!(r.variance_ratio > 0)) r.variance_ratio = 1.0;
  r.variance *= r.variance_ratio;
  const double sd = std::sqrt(r.variance);
  r.z = sd > 0 ? (r.s > 0 ? (r.s - 1) / sd : r.s < 0 ? (r.s + 1) / sd : 0.0) : 0.0;
  r.p_decreasing = gsl_cdf_ugaussian_P(r.z);
  r.p_increasing = gsl_cdf_ugaussian_Q(r.z);
  r.p_two_sided = std::min(1.0, 2 * std::min(r.p_decreasing, r.p_increasing));
  return r;
}

}  // namespace fbvv::analysis
