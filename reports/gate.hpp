// `fbvv gate`: a candidate set of results against the committed baseline, under the
// acceptance file's tolerances (docs/gating.md). A metric fails when its own verdict
// fails, when it is missing from the candidate, when its value is NaN/inf, when its
// unit changed, when |candidate - baseline| > max(tol_abs, tol_rel * |baseline|), or
// when it is not in the baseline (unless new metrics are allowed). A baseline without
// any metric accepts nothing. A metric whose rule asks for an ensemble test and that
// carries samples is judged by that test instead (ensemble_gate.hpp): pass, fail, or
// inconclusive ("run more seeds"), which rejects unless inconclusive rows are allowed.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "reports/acceptance.hpp"
#include "reports/baseline.hpp"
#include "reports/ensemble_gate.hpp"
#include "results/results.hpp"

namespace fbvv::report {

enum class GateStatus { pass, fail, added, ignored, known, inconclusive };

struct GateRow {
  std::string key;  ///< "<suite>/<case>/<metric>"
  std::optional<double> baseline;
  std::optional<double> candidate;
  std::string unit;
  std::optional<double> allowed;  ///< absent when there is nothing to compare
  GateStatus status = GateStatus::fail;
  std::string reason;  ///< why it failed, was ignored, or is new
  /// The ensemble test's numbers, when one was run (allowed is then its margin).
  std::optional<EnsembleJudgement> ensemble;
};

struct GateResult {
  std::vector<GateRow> rows;  ///< sorted by key
  int failed = 0;
  int inconclusive = 0;               ///< rows the ensembles could not decide
  bool inconclusive_allowed = false;  ///< GateOptions::allow_inconclusive
  bool accepted() const { return failed == 0 && (inconclusive == 0 || inconclusive_allowed); }
};

struct GateOptions {
  /// Metrics of the candidate that the baseline lacks are accepted (listed as "new")
  /// instead of failing.
  bool allow_new = false;
  /// Inconclusive ensemble rows do not reject (they are still listed).
  bool allow_inconclusive = false;
};

GateResult run_gate(const Baseline& baseline, const std::vector<results::CaseResult>& candidate,
                    const Acceptance& acceptance, const GateOptions& options = {});

/// The table (metric, baseline, candidate, change abs and %, tolerance, verdict, note)
/// and a final line "ACCEPTED (n metrics)" or "REJECTED: k of n metrics failed" (with
/// the inconclusive rows counted when there are any).
std::string format_gate_report(const GateResult& g);

/// Candidate metrics that forbid recording it as the baseline (own verdict fail that
/// the acceptance does not list as a known disagreement, NaN/inf, or a case without
/// metrics), one line each; empty if none.
std::vector<std::string> baseline_blockers(const std::vector<results::CaseResult>& candidate,
                                           const Acceptance& acceptance = {});

/// What replacing `before` by `after` changes: added, removed and changed metrics
/// with old -> new, and a final count line.
std::string format_baseline_diff(const Baseline& before, const Baseline& after);

std::string to_string(GateStatus s);

}  // namespace fbvv::report
