// Seed-ensemble statistics (ensemble_stats.hpp): summaries, Theil-Sen and Mann-Kendall,
// Welch's t test, TOST and Cohen's d. Distributions from GSL.
#include "stats/ensemble_stats.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include "common/error.hpp"

namespace fbvv::stats {
namespace {

void check_finite(const std::vector<double>& x, const char* who, const char* what) {
  for (std::size_t k = 0; k < x.size(); ++k)
    if (!std::isfinite(x[k]))
      throw InputError(std::string(who) + ": " + what + " value " + std::to_string(k) +
                       " is not finite");
}

void check_series(const std::vector<double>& t, const std::vector<double>& y, const char* who) {
  if (t.size() != y.size())
    throw InputError(std::string(who) + ": the time and value series differ in length (" +
                     std::to_string(t.size()) + " and " + std::to_string(y.size()) + ")");
  if (y.size() < 2) throw InputError(std::string(who) + ": needs at least 2 points");
  check_finite(t, who, "time");
  check_finite(y, who, "series");
}

void check_two_samples(const std::vector<double>& x, const std::vector<double>& y,
                       const char* who) {
  if (x.size() < 2 || y.size() < 2)
    throw InputError(std::string(who) + ": needs at least 2 values in each sample (got " +
                     std::to_string(x.size()) + " and " + std::to_string(y.size()) + ")");
  check_finite(x, who, "first sample");
  check_finite(y, who, "second sample");
}

double variance(const std::vector<double>& x) {
  return gsl_stats_variance(x.data(), 1, x.size());  // divisor n - 1
}

double mean(const std::vector<double>& x) {
  return gsl_stats_mean(x.data(), 1, x.size());
}

int sign(double x) {
  return (x > 0) - (x < 0);
}

long long kendall_s(const std::vector<double>& y) {
  long long s = 0;
  for (std::size_t i = 0; i < y.size(); ++i)
    for (std::size_t j = i + 1; j < y.size(); ++j) s += sign(y[j] - y[i]);
  return s;
}

/// P(|S'| >= |S|) over all n! orders of the values (each equally likely under no trend).
double exact_mann_kendall_p(const std::vector<double>& y, long long s) {
  std::vector<std::size_t> order(y.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> permuted(y.size());
  long long at_least = 0, total = 0;
  do {
    for (std::size_t k = 0; k < order.size(); ++k) permuted[k] = y[order[k]];
    at_least += std::llabs(kendall_s(permuted)) >= std::llabs(s);
    ++total;
  } while (std::next_permutation(order.begin(), order.end()));
  return static_cast<double>(at_least) / static_cast<double>(total);
}

/// Two-sided p of t with dof degrees of freedom; dof = NaN (no spread at all) means
/// an exact comparison, handled by the callers.
double t_two_sided(double t, double dof) {
  return std::min(1.0, 2.0 * gsl_cdf_tdist_Q(std::abs(t), dof));
}

struct WelchParts {
  double difference, se, dof;
};

WelchParts welch_parts(const std::vector<double>& x, const std::vector<double>& y,
                       const char* who) {
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double vx = variance(x) / nx, vy = variance(y) / ny;
  if (!std::isfinite(vx) || !std::isfinite(vy) || !std::isfinite(mean(x) - mean(y)))
    throw InputError(std::string(who) +
                     ": the samples are too large: their variance or difference overflows a "
                     "double");
  WelchParts w;
  w.difference = mean(x) - mean(y);
  w.se = std::sqrt(vx + vy);
  const double denom = vx * vx / (nx - 1.0) + vy * vy / (ny - 1.0);
  w.dof = denom > 0 ? (vx + vy) * (vx + vy) / denom : NAN;
  return w;
}

}  // namespace

Summary summarize(const std::vector<double>& x) {
  if (x.empty()) throw InputError("summarize: the sample is empty");
  check_finite(x, "summarize", "sample");
  Summary s;
  s.n = static_cast<int>(x.size());
  s.mean = mean(x);
  if (s.n < 2) {
    s.sd = s.se = s.ci95_low = s.ci95_high = NAN;
    return s;
  }
  s.sd = std::sqrt(variance(x));
  s.se = s.sd / std::sqrt(static_cast<double>(s.n));
  const double half = t_critical(s.n - 1) * s.se;
  s.ci95_low = s.mean - half;
  s.ci95_high = s.mean + half;
  return s;
}

double t_critical(double dof, double alpha) {
  if (!(dof > 0) || !(alpha > 0 && alpha < 1))
    throw InputError("t_critical: needs dof > 0 and 0 < alpha < 1");
  return gsl_cdf_tdist_Pinv(1.0 - 0.5 * alpha, dof);
}

bool below_beyond_intervals(const Summary& a, const Summary& b) {
  return a.n >= 2 && b.n >= 2 && a.ci95_high < b.ci95_low;
}

double theil_sen_slope(const std::vector<double>& t, const std::vector<double>& y) {
  check_series(t, y, "Theil-Sen slope");
  std::vector<double> slopes;
  slopes.reserve(y.size() * (y.size() - 1) / 2);
  for (std::size_t i = 0; i < y.size(); ++i)
    for (std::size_t j = i + 1; j < y.size(); ++j)
      if (t[j] != t[i]) slopes.push_back((y[j] - y[i]) / (t[j] - t[i]));
  if (slopes.empty()) throw InputError("Theil-Sen slope: all times are equal");
  gsl_sort(slopes.data(), 1, slopes.size());
  return gsl_stats_median_from_sorted_data(slopes.data(), 1, slopes.size());
}

KendallS kendall_s_with_variance(const std::vector<double>& y) {
  KendallS r;
  const double n = static_cast<double>(y.size());
  r.s = static_cast<double>(kendall_s(y));
  std::map<double, int> groups;
  for (double v : y) ++groups[v];
  double ties = 0.0;
  for (const auto& [value, count] : groups) {
    const double c = count;
    ties += c * (c - 1.0) * (2.0 * c + 5.0);
  }
  r.variance = (n * (n - 1.0) * (2.0 * n + 5.0) - ties) / 18.0;
  return r;
}

MannKendall mann_kendall(const std::vector<double>& t, const std::vector<double>& y) {
  check_series(t, y, "Mann-Kendall test");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw InputError("Mann-Kendall test: the times must increase strictly (point " +
                       std::to_string(k) + ")");
  MannKendall r;
  r.n = static_cast<int>(y.size());
  const long long s = kendall_s(y);
  const KendallS ks = kendall_s_with_variance(y);
  r.s = ks.s;
  r.variance = ks.variance;
  r.z = r.variance > 0 ? (r.s - sign(r.s)) / std::sqrt(r.variance) : 0.0;
  r.p_normal = std::min(1.0, 2.0 * gsl_cdf_ugaussian_Q(std::abs(r.z)));
  if (r.n <= mann_kendall_exact_max_n) r.p_exact = exact_mann_kendall_p(y, s);
  r.slope = theil_sen_slope(t, y);
  return r;
}

EnsembleTrend ensemble_trend(const std::vector<double>& t,
                             const std::vector<std::vector<double>>& y_per_seed) {
  if (y_per_seed.empty()) throw InputError("ensemble trend: no seed");
  EnsembleTrend e;
  std::vector<double> mean_series(t.size(), 0.0), slopes;
  for (std::size_t k = 0; k < y_per_seed.size(); ++k) {
    if (y_per_seed[k].size() != t.size())
      throw InputError("ensemble trend: seed " + std::to_string(k) + " has " +
                       std::to_string(y_per_seed[k].size()) + " points, the times " +
                       std::to_string(t.size()));
    e.per_seed.push_back(mann_kendall(t, y_per_seed[k]));
    slopes.push_back(e.per_seed.back().slope);
    for (std::size_t i = 0; i < t.size(); ++i) mean_series[i] += y_per_seed[k][i];
  }
  for (double& v : mean_series) v /= static_cast<double>(y_per_seed.size());
  e.of_mean = mann_kendall(t, mean_series);
  e.seed_slopes = summarize(slopes);
  return e;
}

Welch welch_t_test(const std::vector<double>& x, const std::vector<double>& y) {
  check_two_samples(x, y, "Welch's t test");
  const WelchParts w = welch_parts(x, y, "Welch's t test");
  Welch r;
  r.difference = w.difference;
  r.se = w.se;
  r.dof = w.dof;
  if (w.se > 0) {
    r.t = w.difference / w.se;
    r.p_two_sided = t_two_sided(r.t, w.dof);
  } else {
    r.t = w.difference == 0 ? 0.0 : std::copysign(INFINITY, w.difference);
    r.p_two_sided = w.difference == 0 ? 1.0 : 0.0;
  }
  return r;
}

Tost tost_equivalence(const std::vector<double>& x, const std::vector<double>& y, double delta) {
  check_two_samples(x, y, "TOST equivalence test");
  if (!(delta > 0) || !std::isfinite(delta))
    throw InputError("TOST equivalence test: the margin delta must be finite and > 0");
  const WelchParts w = welch_parts(x, y, "TOST equivalence test");
  Tost r;
  r.difference = w.difference;
  r.delta = delta;
  r.se = w.se;
  r.dof = w.dof;
  if (w.se > 0) {
    r.t_lower = (w.difference + delta) / w.se;
    r.t_upper = (w.difference - delta) / w.se;
    r.p_lower = gsl_cdf_tdist_Q(r.t_lower, w.dof);
    r.p_upper = gsl_cdf_tdist_P(r.t_upper, w.dof);
  } else {
    r.t_lower = w.difference + delta > 0 ? INFINITY : -INFINITY;
    r.t_upper = w.difference - delta < 0 ? -INFINITY : INFINITY;
    r.p_lower = w.difference > -delta ? 0.0 : 1.0;
    r.p_upper = w.difference < delta ? 0.0 : 1.0;
  }
  r.p = std::max(r.p_lower, r.p_upper);
  return r;
}

double cohens_d(const std::vector<double>& x, const std::vector<double>& y) {
  check_two_samples(x, y, "Cohen's d");
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double pooled =
      std::sqrt(((nx - 1.0) * variance(x) + (ny - 1.0) * variance(y)) / (nx + ny - 2.0));
  const double d = mean(x) - mean(y);
  if (!std::isfinite(pooled) || !std::isfinite(d))
    throw InputError("Cohen's d: the samples are too large: their spread overflows a double");
  if (pooled > 0) return d / pooled;
  return d == 0 ? 0.0 : std::copysign(INFINITY, d);
}

}  // namespace fbvv::stats
