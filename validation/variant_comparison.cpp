// The variants of a campaign tier beside the committed campaign (variant_comparison.hpp).
#include "validation/variant_comparison.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "stats/ensemble_stats.hpp"

namespace fbvv::validation {
namespace fs = std::filesystem;
namespace {

constexpr double kAlpha = stats::default_alpha;

/// |value - reference|, infinite for a non-finite value.
double paper_error(double value, double reference) {
  return std::isfinite(value) ? std::abs(value - reference)
                              : std::numeric_limits<double>::infinity();
}

/// Per-seed errors against the paper, or empty if a sample is not finite.
std::vector<double> sample_errors(const results::Metric& m, double reference) {
  std::vector<double> e;
  for (const double x : m.samples) {
    if (!std::isfinite(x)) return {};
    e.push_back(std::abs(x - reference));
  }
  return e;
}

/// Numbers as the tables show them (4 significant digits; nan/inf spelled out).
std::string show(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:.4g}", x);
}

std::string show_metric(const results::Metric& m) {
  std::string s = show(m.value);
  if (m.samples.size() >= 2) s += fmt::format(" ({} seeds)", m.samples.size());
  if (m.comparison != results::Comparison::info) {
    s += ' ';
    s += results::to_string(m.verdict());
  }
  return s;
}

std::string move_text(const MetricMove& mv) {
  std::string s = to_string(mv.move);
  if (mv.verdict_changed) s += mv.move == VariantMove::toward ? " (now passes)" : " (now fails)";
  if (mv.resolved) s += *mv.resolved ? ", resolved" : ", within the seed spread";
  return s;
}

}  // namespace

std::string to_string(VariantMove m) {
  switch (m) {
    case VariantMove::toward:
      return "toward";
    case VariantMove::away:
      return "away";
    case VariantMove::unchanged:
      return "unchanged";
    case VariantMove::missing:
      return "missing";
  }
  return "?";
}

std::vector<MetricMove> compare_with_committed(const results::CaseResult& committed,
                                               const results::CaseResult& variant,
                                               const KnownDisagreement& known) {
  std::vector<MetricMove> out;
  for (const auto& c : committed.metrics) {
    if (!c.reference) continue;  // no paper value: nothing to move toward
    MetricMove mv;
    mv.metric = c.name;
    mv.reference = *c.reference;
    mv.committed = c;
    mv.known_disagreement = known && known(c.name);
    for (const auto& v : variant.metrics)
      if (v.name == c.name) mv.variant = v;
    if (!mv.variant) {
      out.push_back(std::move(mv));
      continue;
    }
    const results::Metric& v = *mv.variant;
    const bool judged =
        c.comparison != results::Comparison::info && v.comparison != results::Comparison::info;
    const auto vc = c.verdict(), vv = v.verdict();
    if (judged && vc != vv) {
      mv.verdict_changed = true;
      mv.move = vv == results::Verdict::pass ? VariantMove::toward : VariantMove::away;
    } else {
      const double ec = paper_error(c.value, mv.reference);
      const double ev = paper_error(v.value, mv.reference);
      // Equal within rounding of the printed results (a relative 1e-12).
      const double scale = std::max(std::isfinite(ec) ? ec : 0.0, std::isfinite(ev) ? ev : 0.0);
      if (ec == ev || std::abs(ev - ec) <= 1e-12 * scale)
        mv.move = VariantMove::unchanged;
      else
        mv.move = ev < ec ? VariantMove::toward : VariantMove::away;
    }
    if (mv.move != VariantMove::unchanged && c.samples.size() >= 2 && v.samples.size() >= 2) {
      const auto xc = sample_errors(c, mv.reference), xv = sample_errors(v, mv.reference);
      if (!xc.empty() && !xv.empty()) {
        const stats::Welch w = stats::welch_t_test(xv, xc);
        mv.welch_p = w.p_two_sided;
        mv.resolved = w.p_two_sided < kAlpha;
      }
    }
    out.push_back(std::move(mv));
  }
  return out;
}

MoveCounts count_moves(const std::vector<MetricMove>& moves) {
  MoveCounts n;
  for (const auto& m : moves) {
    switch (m.move) {
      case VariantMove::toward:
        ++n.toward;
        n.gained += m.verdict_changed;
        n.toward_resolved += m.resolved.value_or(false);
        break;
      case VariantMove::away:
        ++n.away;
        n.lost += m.verdict_changed;
        n.away_resolved += m.resolved.value_or(false);
        break;
      case VariantMove::unchanged:
        ++n.unchanged;
        break;
      case VariantMove::missing:
        ++n.missing;
        break;
    }
  }
  return n;
}

results::CaseResult variants_side_by_side(const CampaignDefinition& d, const CampaignTier& tier,
                                          const results::CaseResult& committed,
                                          const std::vector<VariantResult>& variants,
                                          const KnownDisagreement& known) {
  results::CaseResult r;
  r.suite = "validation/" + d.name;
  r.case_id = variants_comparison_folder(tier);
  r.title =
      fmt::format("{}: the variants of tier {} beside the committed campaign", d.title, tier.id);
  r.description = fmt::format(
      "Each variant of campaign {} (campaign.toml [[variant]]: one of the paper's open choices "
      "made differently) against the committed campaign's tier {}, per metric with a paper "
      "value: toward = a judged verdict fail -> pass, or a smaller |value - paper|; away = "
      "the reverse; with seed ensembles on both sides 'resolved' when Welch's t test of the "
      "per-seed errors gives p < 0.05. Information only: a variant is never the committed "
      "campaign nor its baseline (docs/validation.md \"Variants\").",
      d.name, tier.id);
  results::Table summary;
  summary.name = "variants_summary";
  summary.title = fmt::format("Variants of tier {}: metrics with a paper value moved", tier.id);
  summary.columns = {"variant",   "changes",         "toward",        "away",
                     "unchanged", "verdicts gained", "verdicts lost", "resolved toward / away"};
  std::vector<results::Table> details;
  std::string not_run;
  for (const auto& vr : variants) {
    const CampaignVariant& v = *vr.variant;
    if (!vr.result) {
      not_run += (not_run.empty() ? "" : ", ") + v.id;
      summary.rows.push_back({v.id, v.title, "not run", "", "", "", "", ""});
      continue;
    }
    const auto moves = compare_with_committed(committed, *vr.result, known);
    const MoveCounts n = count_moves(moves);
    const bool any_samples =
        std::any_of(moves.begin(), moves.end(), [](const MetricMove& m) { return m.resolved; });
    summary.rows.push_back({v.id, v.title, std::to_string(n.toward), std::to_string(n.away),
                            std::to_string(n.unchanged), std::to_string(n.gained),
                            std::to_string(n.lost),
                            any_samples ? fmt::format("{} / {}", n.toward_resolved, n.away_resolved)
                                        : "(no seed ensembles)"});
    const std::string stem = v.id;
    r.metrics.push_back(results::info(stem + "_toward", static_cast<double>(n.toward), "1",
                                      "metrics with a paper value the variant moves toward it"));
    r.metrics.push_back(results::info(stem + "_away", static_cast<double>(n.away), "1",
                                      "metrics with a paper value the variant moves away from it"));
    r.metrics.push_back(results::info(stem + "_unchanged", static_cast<double>(n.unchanged), "1",
                                      "metrics with a paper value the variant leaves unchanged"));
    results::Table t;
    t.name = "variant_" + v.id;
    t.title = fmt::format("Variant {}: {}", v.id, v.title);
    t.columns = {"metric", "paper", "committed", "variant", "move", "note"};
    for (const auto& m : moves) {
      std::string note;
      if (m.known_disagreement) note = "known disagreement of the committed campaign";
      if (m.welch_p)
        note += fmt::format("{}Welch p = {:.3g}", note.empty() ? "" : "; ", *m.welch_p);
      t.rows.push_back({m.metric, show(m.reference), show_metric(m.committed),
                        m.variant ? show_metric(*m.variant) : "—", move_text(m), note});
    }
    t.note = v.description;
    details.push_back(std::move(t));
  }
  if (details.empty())
    throw InputError(fmt::format(
        "campaign {} tier {}: no variant has a campaign result yet (run one with `fbvv validate "
        "{} --tier {} --variant ID`; variants: {})",
        d.name, tier.id, d.name, tier.id, not_run));
  summary.note =
      "Counts over the metrics with a paper value (statements count as 0/1 against 1, known "
      "disagreements included). A variant is information, never the committed campaign." +
      (not_run.empty() ? std::string() : " Not run yet: " + not_run + ".");
  r.tables.push_back(std::move(summary));
  for (auto& t : details) r.tables.push_back(std::move(t));
  std::string hashes = committed.provenance.case_sha256;
  for (const auto& vr : variants)
    if (vr.result) hashes += vr.result->provenance.case_sha256;
  r.provenance = results::current_provenance(results::sha256_hex(hashes), 1);
  return r;
}

results::CaseResult compare_variants(const CampaignDefinition& d, const CampaignTier& tier,
                                     const fs::path& campaign_root,
                                     const KnownDisagreement& known) {
  if (d.variants.empty())
    throw InputError(fmt::format("campaign {}: defines no [[variant]] to compare", d.name));
  const fs::path committed_dir = campaign_root / variant_folder(tier) / "campaign";
  std::error_code ec;
  if (!fs::exists(committed_dir / "metrics.json", ec))
    throw InputError(fmt::format(
        "campaign {} tier {}: no committed campaign result in '{}' to compare the variants with "
        "(run `fbvv validate {} --tier {}` with the same -o and --seeds first)",
        d.name, tier.id, committed_dir.string(), d.name, tier.id));
  const results::CaseResult committed = results::read_case_result(committed_dir);
  std::vector<VariantResult> variants;
  for (const auto& v : d.variants) {
    VariantResult vr{&v, std::nullopt};
    const fs::path dir = campaign_root / variant_folder(tier, &v) / "campaign";
    if (fs::exists(dir / "metrics.json", ec)) vr.result = results::read_case_result(dir);
    variants.push_back(std::move(vr));
  }
  return variants_side_by_side(d, tier, committed, variants, known);
}

}  // namespace fbvv::validation
