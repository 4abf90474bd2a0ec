// A monotonic trend of the kuwagi2000 Delta P window series (Kuwagi 2000 Fig. 4a: the
// mean and the fluctuation of Delta P after sintering starts) judged on a seed ensemble
// (issue 14): the Theil-Sen slope and the AR(1)-corrected Mann-Kendall test
// (solver/analysis/trend_tests.hpp) of each seed's series and of the seed-mean series
// (the mean over the seeds of each window). The sign of the slope counts as resolved
// only when every seed's slope has the sign of the seed-mean series' slope and the
// seed-mean series' two-sided Mann-Kendall p is below alpha (two-sided: the direction is
// read from the data); otherwise the noise of the seeds could flip it.
//
// stats::ensemble_trend (stats/ensemble_stats.hpp) does the same with the plain
// Mann-Kendall test; the window series are serially correlated (a bubble spans several
// windows), so this campaign keeps the AR(1) effective-sample-size correction it uses
// for one run, and one seed gives exactly the single-run test.
#pragma once
#include <vector>

#include "solver/analysis/trend_tests.hpp"
#include "stats/ensemble_stats.hpp"

namespace fbvv::validation::kuwagi2000 {

struct SeedTrend {
  std::vector<analysis::MannKendallResult> per_seed;  ///< one test per seed
  std::vector<double> seed_mean_series;               ///< mean over the seeds at each time
  analysis::MannKendallResult of_seed_mean;           ///< the test of seed_mean_series
  /// -1, 0 or +1: the sign of the seed-mean series' Theil-Sen slope.
  int sign = 0;
  /// Every seed's Theil-Sen slope has `sign` (and sign != 0).
  bool seeds_agree = false;
  /// At least 2 seeds, seeds_agree, and of_seed_mean.p_two_sided < alpha.
  bool sign_resolved = false;
  /// On the seed means: slope < 0 and the one-sided p of a decrease < alpha (with one
  /// seed: the single-run statement of docs/validation-kuwagi2000.md).
  bool decreases_on_means = false;
  /// The decrease is resolved: sign_resolved with sign -1.
  bool decrease_resolved() const { return sign_resolved && sign < 0; }
  /// No seed and not the seed-mean series shows a decrease (slope < 0, p < alpha).
  bool no_seed_decreases = false;
};

/// t: the window mid-times [s] (>= 4, as analysis::mann_kendall needs); y_per_seed[k]:
/// seed k's window values, as long as t. Throws fbvv::InputError for no seed, a seed of
/// another length, or what analysis::mann_kendall refuses (non-finite values).
SeedTrend seed_trend(const std::vector<double>& t,
                     const std::vector<std::vector<double>>& y_per_seed,
                     double alpha = stats::default_alpha);

}  // namespace fbvv::validation::kuwagi2000
