// The gate's verdict on one seed-ensemble metric (docs/gating.md, "Ensembles"): the
// baseline's and the candidate's per-seed values compared with the acceptance rule's
// test at alpha = 0.05, within the margin delta = max(tol_abs, tol_rel |baseline mean|):
//
//   equivalence: pass         if TOST shows |mean_c - mean_b| < delta (p_TOST < alpha);
//                fail         else if Welch shows a difference (p_Welch < alpha) and
//                             |mean_c - mean_b| > delta;
//                inconclusive otherwise ("run more seeds").
//   difference:  fail         if Welch shows a difference (p_Welch < alpha), however small;
//                pass         else if TOST shows equivalence within delta (the seeds could
//                             have seen a change of delta);
//                inconclusive otherwise.
//   either:      inconclusive with fewer than min_ensemble_seeds seeds on a side.
//
// Three seeds at least: with two, the standard deviation has one degree of freedom (its
// 95 % interval spans 0.45 to 31.9 times the estimate) and the Welch degrees of freedom
// can fall to 1, where t_{0.95} = 6.3, so two seeds neither show equivalence nor a
// difference reliably. Effect size: Cohen's d (difference over the pooled sd).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "reports/acceptance.hpp"
#include "stats/ensemble_stats.hpp"

namespace fbvv::report {

inline constexpr int min_ensemble_seeds = 3;

enum class EnsembleOutcome { pass, fail, inconclusive };

struct EnsembleJudgement {
  EnsembleOutcome outcome = EnsembleOutcome::inconclusive;
  EnsembleTest test = EnsembleTest::equivalence;
  double delta = 0.0;
  stats::Summary baseline, candidate;
  std::optional<stats::Welch> welch;  ///< absent with too few seeds
  std::optional<stats::Tost> tost;    ///< absent with too few seeds or delta = 0
  double cohens_d = 0.0;
  std::string reason;  ///< one line: outcome, p-values, effect size, seeds
};

/// test must be equivalence or difference; delta >= 0 (0: equivalence cannot be shown).
/// Samples must be finite (the readers guarantee it).
EnsembleJudgement judge_ensemble(EnsembleTest test, const std::vector<double>& baseline,
                                 const std::vector<double>& candidate, double delta,
                                 double alpha = stats::default_alpha);

}  // namespace fbvv::report
