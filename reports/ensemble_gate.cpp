// The gate's verdict on one seed-ensemble metric (see ensemble_gate.hpp).
#include "reports/ensemble_gate.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/error.hpp"

namespace fbvv::report {
namespace {

std::string p_text(double p) {
  return p < 1e-4 ? fmt::format("{:.1e}", p) : fmt::format("{:.3g}", p);
}

std::string seeds_text(const EnsembleJudgement& j) {
  auto sd = [](const stats::Summary& s) {
    return std::isfinite(s.sd) ? fmt::format("{:.3g}", s.sd) : std::string("-");
  };
  return fmt::format("seeds {}/{} (sd {}/{})", j.baseline.n, j.candidate.n, sd(j.baseline),
                     sd(j.candidate));
}

}  // namespace

EnsembleJudgement judge_ensemble(EnsembleTest test, const std::vector<double>& baseline,
                                 const std::vector<double>& candidate, double delta, double alpha) {
  if (test == EnsembleTest::exact)
    throw InputError("judge_ensemble: the exact comparison is not an ensemble test");
  if (!(delta >= 0) || !std::isfinite(delta))
    throw InputError("judge_ensemble: the margin must be finite and >= 0");
  EnsembleJudgement j;
  j.test = test;
  j.delta = delta;
  if (baseline.empty() || candidate.empty()) {
    j.reason = "inconclusive: run more seeds (samples missing)";
    return j;
  }
  j.baseline = stats::summarize(baseline);
  j.candidate = stats::summarize(candidate);
  if (j.baseline.n < min_ensemble_seeds || j.candidate.n < min_ensemble_seeds) {
    j.reason = fmt::format("inconclusive: run more seeds (at least {} on each side); {}",
                           min_ensemble_seeds, seeds_text(j));
    return j;
  }
  // Candidate minus baseline, so a positive difference is an increase.
  try {
    j.welch = stats::welch_t_test(candidate, baseline);
    if (delta > 0) j.tost = stats::tost_equivalence(candidate, baseline, delta);
    j.cohens_d = stats::cohens_d(candidate, baseline);
  } catch (const InputError& e) {  // samples beyond what a double can hold in the tests
    j.welch.reset();
    j.tost.reset();
    j.reason = std::string("inconclusive: the samples cannot be compared (") + e.what() + ")";
    return j;
  }
  const double diff = j.welch->difference;
  const bool equivalent = j.tost && j.tost->equivalent(alpha);
  const bool different = j.welch->p_two_sided < alpha;
  const std::string tost_text =
      j.tost ? "TOST p = " + p_text(j.tost->p) : std::string("no TOST: the margin is 0");
  const std::string tail =
      fmt::format("Welch p = {}, {}, Cohen's d = {:+.3g}, {}", p_text(j.welch->p_two_sided),
                  tost_text, j.cohens_d, seeds_text(j));
  const std::string margin = fmt::format("±{:.3g}", delta);
  if (test == EnsembleTest::equivalence) {
    if (equivalent) {
      j.outcome = EnsembleOutcome::pass;
      j.reason = "equivalent within " + margin + ": " + tail;
    } else if (different && std::abs(diff) > delta) {
      j.outcome = EnsembleOutcome::fail;
      j.reason = "different: the change exceeds " + margin + " and is significant: " + tail;
    } else {
      j.reason = "inconclusive: run more seeds (neither equivalent within " + margin +
                 " nor different): " + tail;
    }
  } else {
    if (different) {
      j.outcome = EnsembleOutcome::fail;
      j.reason = "different: a change is shown (test \"difference\"): " + tail;
    } else if (equivalent) {
      j.outcome = EnsembleOutcome::pass;
      j.reason = "no change shown, equivalent within " + margin + ": " + tail;
    } else {
      j.reason = "inconclusive: run more seeds (no change shown, but not equivalent within " +
                 margin + "): " + tail;
    }
  }
  return j;
}

}  // namespace fbvv::report
