// Monotonic-trend statistics of a time series (kuwagi2000 campaign: is the bed pressure
// drop, or its fluctuation amplitude, decreasing after sintering starts? Kuwagi 2000
// Fig. 4a): the Theil-Sen slope (median of pairwise slopes; Sen 1968) and the
// Mann-Kendall test (Kendall 1975) with the tie correction and, for serially correlated
// data, a variance correction of S computed on the Theil-Sen-detrended series:
//  - ar1_effective_sample_size (default): n / n* = 1 + 2 sum_k (1 - k/n) r1^k, with r1
//    the lag-1 autocorrelation (Bayley & Hammersley 1946; Yue & Wang 2004), exact for
//    AR(1) noise;
//  - hamed_rao: Hamed & Rao (1998), from the autocorrelation of the ranks at the lags
//    significant at 5 %; it under-corrects AR(1) noise whose autocorrelation decays
//    below the significance level while still summing to much (measured in the tests).
// Normal quantiles from GSL.
#pragma once
#include <vector>

namespace fbvv::analysis {

/// Theil-Sen slope of y(t) [unit of y per unit of t]. Throws fbvv::InputError on
/// mismatched sizes, fewer than 2 points, non-finite values or equal times only.
double theil_sen_slope(const std::vector<double>& t, const std::vector<double>& y);

enum class AutocorrelationCorrection { none, ar1_effective_sample_size, hamed_rao };

struct MannKendallResult {
  double s = 0;                ///< Kendall's S = sum_{i<j} sign(y_j - y_i)
  double variance = 0;         ///< Var(S) with ties (and the correction when asked)
  double variance_ratio = 1;   ///< n / n* of the correction (1 without)
  double z = 0;                ///< continuity-corrected normal score
  double p_decreasing = 1;     ///< one-sided p-value of a decreasing trend, Phi(z)
  double p_increasing = 1;     ///< one-sided p-value of an increasing trend, 1 - Phi(z)
  double p_two_sided = 1;      ///< 2 min(p_decreasing, p_increasing)
  double theil_sen_slope = 0;  ///< of the same series
  int n = 0;
};

/// Mann-Kendall test of y in time order (t for the Theil-Sen detrending). Throws
/// InputError on fewer than 4 points or non-finite values.
MannKendallResult mann_kendall(
    const std::vector<double>& t, const std::vector<double>& y,
    AutocorrelationCorrection correction = AutocorrelationCorrection::ar1_effective_sample_size);

}  // namespace fbvv::analysis
