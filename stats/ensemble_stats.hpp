// Statistics of seed ensembles: the same case run with N random seeds (insertion,
// perturbations) gives N values of a metric, and a verdict on such a metric must say
// how sure it is (issue 14; docs/gating.md "Ensembles").
//  - summary of one sample: mean, standard deviation (n - 1), standard error and the
//    95 % Student-t interval mean +- t_{0.975, n-1} s / sqrt(n);
//  - trend of a series: the Theil-Sen slope (median of the pairwise slopes; Sen 1968)
//    and the Mann-Kendall test (Kendall 1975): S = sum_{i<j} sign(y_j - y_i), Var(S) =
//    [n(n-1)(2n+5) - sum_ties t(t-1)(2t+5)] / 18, z = (S - sign S) / sqrt(Var S) (the
//    continuity correction), two-sided p = 2 (1 - Phi(|z|)); for n <= 8 also the exact
//    permutation p (all n! orders equally likely, ties included), which is the p used
//    there (the normal approximation is poor for small n: n = 3 gives p = 0.30 where
//    the exact p is 1/3);
//  - two samples: Welch's t test (t = (mean_x - mean_y) / sqrt(s_x^2/n_x + s_y^2/n_y),
//    Welch-Satterthwaite degrees of freedom, two-sided p) and the TOST equivalence test
//    within +-delta (Schuirmann 1987: two one-sided Welch tests, p = the larger of the
//    two), and Cohen's d (difference over the pooled standard deviation).
// Student-t and normal distributions come from GSL (gsl_cdf_tdist_*, gsl_cdf_ugaussian_*).
// Inputs must be finite (and the two-sample tests' variances and difference must not
// overflow a double); violations are fbvv::InputError naming the function.
#pragma once
#include <optional>
#include <vector>

namespace fbvv::stats {

/// The significance level of every test the project states (5 %).
inline constexpr double default_alpha = 0.05;

/// Mean, spread and 95 % interval of one sample. With n = 1, sd, se and the interval
/// are NaN (one value has no spread).
struct Summary {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;  ///< sample standard deviation, divisor n - 1
  double se = 0.0;  ///< standard error of the mean, sd / sqrt(n)
  double ci95_low = 0.0;
  double ci95_high = 0.0;
  double ci95_half_width() const { return 0.5 * (ci95_high - ci95_low); }
};

/// Throws InputError for an empty sample or a non-finite value.
Summary summarize(const std::vector<double>& x);

/// The two-sided (1 - alpha) Student-t critical value t_{1 - alpha/2, dof} (GSL).
double t_critical(double dof, double alpha = default_alpha);

/// a < b beyond their intervals: the upper end of a's 95 % interval is below the
/// lower end of b's (false when either has fewer than 2 values).
bool below_beyond_intervals(const Summary& a, const Summary& b);

/// Theil-Sen slope of y(t) [unit of y per unit of t]. Throws InputError on mismatched
/// sizes, fewer than 2 points, non-finite values or times that are all equal.
double theil_sen_slope(const std::vector<double>& t, const std::vector<double>& y);

/// Kendall's S of y in its order, and Var(S) under no trend with the tie correction
/// (Kendall 1975): the core that mann_kendall and the autocorrelation-corrected test of
/// solver/analysis/trend_tests share.
struct KendallS {
  double s = 0.0;
  double variance = 0.0;
};
KendallS kendall_s_with_variance(const std::vector<double>& y);

/// Largest series for which the exact permutation p of Mann-Kendall is computed (8! =
/// 40320 orders).
inline constexpr int mann_kendall_exact_max_n = 8;

struct MannKendall {
  int n = 0;
  double s = 0.0;                 ///< Kendall's S
  double variance = 0.0;          ///< Var(S) under no trend, with the tie correction
  double z = 0.0;                 ///< (S - sign S) / sqrt(Var S); 0 when Var S = 0
  double p_normal = 1.0;          ///< two-sided p of the normal approximation, 2 (1 - Phi(|z|))
  std::optional<double> p_exact;  ///< two-sided exact permutation p, P(|S'| >= |S|), n <= 8
  double slope = 0.0;             ///< Theil-Sen slope of the same series
  /// The p to use: exact where it was computed (n <= 8), the normal approximation
  /// otherwise.
  double p_two_sided() const { return p_exact ? *p_exact : p_normal; }
};

/// Mann-Kendall test of y in the order of t, which must increase strictly. Throws
/// InputError on fewer than 2 points, mismatched sizes, non-finite values or times that
/// do not increase.
MannKendall mann_kendall(const std::vector<double>& t, const std::vector<double>& y);

/// A trend judged per seed and on the ensemble mean series: y_per_seed[k] is seed k's
/// series over t (every seed the same length).
struct EnsembleTrend {
  std::vector<MannKendall> per_seed;
  MannKendall of_mean;  ///< the test of the mean series over the seeds
  Summary seed_slopes;  ///< mean, sd and 95 % interval of the per-seed Theil-Sen slopes
};

/// Throws InputError for no seed, seeds of different lengths, or what mann_kendall
/// refuses.
EnsembleTrend ensemble_trend(const std::vector<double>& t,
                             const std::vector<std::vector<double>>& y_per_seed);

/// Welch's two-sample t test of mean_x - mean_y = 0.
struct Welch {
  double difference = 0.0;  ///< mean_x - mean_y
  double se = 0.0;          ///< sqrt(s_x^2 / n_x + s_y^2 / n_y)
  double dof = 0.0;         ///< Welch-Satterthwaite; NaN when both samples have no spread
  double t = 0.0;           ///< difference / se
  double p_two_sided = 1.0;
};

/// Needs at least 2 values on each side. With se = 0 (both samples constant) the test
/// is exact: p = 1 for equal values, 0 otherwise (t = 0 or +-inf).
Welch welch_t_test(const std::vector<double>& x, const std::vector<double>& y);

/// Two one-sided Welch tests of H0: |mean_x - mean_y| >= delta.
struct Tost {
  double difference = 0.0;  ///< mean_x - mean_y
  double delta = 0.0;       ///< the equivalence margin (> 0)
  double se = 0.0;
  double dof = 0.0;
  double t_lower = 0.0;  ///< (difference + delta) / se, tests difference > -delta
  double t_upper = 0.0;  ///< (difference - delta) / se, tests difference < +delta
  double p_lower = 1.0;  ///< P(T >= t_lower)
  double p_upper = 1.0;  ///< P(T <= t_upper)
  double p = 1.0;        ///< max(p_lower, p_upper)
  bool equivalent(double alpha = default_alpha) const { return p < alpha; }
};

/// Needs at least 2 values on each side and delta > 0 (finite). With se = 0 the test is
/// exact: each one-sided p is 0 when its bound holds strictly, 1 otherwise.
Tost tost_equivalence(const std::vector<double>& x, const std::vector<double>& y, double delta);

/// Cohen's d: (mean_x - mean_y) / s_pooled, s_pooled^2 = ((n_x-1) s_x^2 + (n_y-1) s_y^2)
/// / (n_x + n_y - 2). 0 when both the difference and s_pooled are 0, +-inf when only
/// s_pooled is. Needs at least 2 values on each side.
double cohens_d(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace fbvv::stats
