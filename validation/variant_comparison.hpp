// The variants of a campaign tier side by side with the committed campaign
// (`fbvv validate CAMPAIGN --tier T --compare-variants`, docs/validation.md "Variants"):
// per metric that has a paper value (a reference), the committed campaign's value and
// verdict beside each variant's, and whether the variant moves it toward the paper or
// away from it. The rules, in order:
//  - a judged metric whose verdict changes: fail -> pass is toward, pass -> fail away;
//  - otherwise the error against the paper, |value - reference| (a non-finite value
//    counts as an infinite error): smaller is toward, larger away, equal unchanged.
//    A paper statement is a 0/1 metric with reference 1, so a statement that comes to
//    hold (or stops holding) in a tier that does not judge it moves the same way.
// With per-seed samples on both sides (seed ensembles), the move is also tested: Welch's
// t test of the per-seed errors, resolved when p < 0.05, else "within the seed spread".
// Metrics without a paper value (slopes, p-values, counts of our own) are not compared.
// Nothing here runs a case or reads a folder of runs: it reads the campaign results.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "results/results.hpp"
#include "validation/campaign.hpp"

namespace fbvv::validation {

enum class VariantMove { toward, away, unchanged, missing };

std::string to_string(VariantMove m);

/// One metric of the committed campaign beside the same metric of a variant.
struct MetricMove {
  std::string metric;
  double reference = 0.0;  ///< the paper's value
  results::Metric committed;
  std::optional<results::Metric> variant;  ///< absent: the variant has no such metric
  VariantMove move = VariantMove::missing;
  bool verdict_changed = false;  ///< a judged metric's verdict differs
  /// With samples on both sides: the errors' difference is resolved (Welch p < 0.05).
  std::optional<bool> resolved;
  std::optional<double> welch_p;
  bool known_disagreement = false;  ///< of the committed campaign (its acceptance file)
};

/// Is the committed metric of this name a known disagreement (acceptance file)?
using KnownDisagreement = std::function<bool(const std::string& metric)>;

/// The metrics with a reference of `committed`, in its order, each beside `variant`'s.
std::vector<MetricMove> compare_with_committed(const results::CaseResult& committed,
                                               const results::CaseResult& variant,
                                               const KnownDisagreement& known = {});

struct MoveCounts {
  int toward = 0, away = 0, unchanged = 0, missing = 0;
  int gained = 0, lost = 0;  ///< judged verdicts fail -> pass, pass -> fail
  int toward_resolved = 0, away_resolved = 0;
};
MoveCounts count_moves(const std::vector<MetricMove>& moves);

/// A variant of the tier and its campaign result, if it has been run.
struct VariantResult {
  const CampaignVariant* variant = nullptr;
  std::optional<results::CaseResult> result;
};

/// The side-by-side result: suite validation/<campaign>, case id "<tier>-variants",
/// a summary table (one row per variant), one table per variant that was run (its
/// metrics beside the committed ones) and info metrics <variant>_toward / _away /
/// _unchanged (never judged: a variant is information, not a candidate).
results::CaseResult variants_side_by_side(const CampaignDefinition& d, const CampaignTier& tier,
                                          const results::CaseResult& committed,
                                          const std::vector<VariantResult>& variants,
                                          const KnownDisagreement& known = {});

/// Reads the committed campaign result <campaign_root>/<tier>/campaign and each
/// variant's <campaign_root>/<tier>-variant-<id>/campaign (absent: not run) and returns
/// variants_side_by_side. InputError if the committed result is absent or malformed, or
/// if no variant has been run.
results::CaseResult compare_variants(const CampaignDefinition& d, const CampaignTier& tier,
                                     const std::filesystem::path& campaign_root,
                                     const KnownDisagreement& known = {});

}  // namespace fbvv::validation
