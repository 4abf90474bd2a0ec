// The acceptance gate (see gate.hpp).
#include "reports/gate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "reports/escape.hpp"
#include "reports/report_model.hpp"
#include "stats/ensemble_stats.hpp"

namespace fbvv::report {
namespace {

struct CandidateMetric {
  const results::CaseResult* result;
  const results::Metric* metric;
};

std::string num(std::optional<double> x) {
  if (!x) return "-";
  if (std::isnan(*x)) return "nan";
  if (std::isinf(*x)) return *x > 0 ? "inf" : "-inf";
  return fmt::format("{:.10g}", *x);
}

std::string change_abs(const GateRow& r) {
  if (!r.baseline || !r.candidate) return "-";
  return fmt::format("{:+.3g}", *r.candidate - *r.baseline);
}

std::string change_pct(const GateRow& r) {
  if (!r.baseline || !r.candidate || *r.baseline == 0.0 || !std::isfinite(*r.baseline)) return "-";
  return fmt::format("{:+.3g}%", 100.0 * (*r.candidate - *r.baseline) / std::abs(*r.baseline));
}

}  // namespace

std::string to_string(GateStatus s) {
  switch (s) {
    case GateStatus::pass:
      return "pass";
    case GateStatus::fail:
      return "FAIL";
    case GateStatus::added:
      return "new";
    case GateStatus::ignored:
      return "ignored";
    case GateStatus::known:
      return "known";
    case GateStatus::inconclusive:
      return "inconclusive";
  }
  return "FAIL";
}

GateResult run_gate(const Baseline& baseline, const std::vector<results::CaseResult>& candidate,
                    const Acceptance& acceptance, const GateOptions& options) {
  GateResult g;
  if (baseline.metrics.empty()) {
    GateRow row;
    row.key = "*";
    row.status = GateStatus::fail;
    row.reason = "the baseline records no metric: there is nothing to compare against";
    g.rows.push_back(std::move(row));
  }
  std::map<std::string, CandidateMetric> cand;
  for (const auto& r : candidate) {
    if (r.metrics.empty()) {
      GateRow row;
      row.key = r.suite + "/" + r.case_id + "/*";
      row.status = GateStatus::fail;
      row.reason = "the case reported no metric";
      g.rows.push_back(std::move(row));
    }
    for (const auto& m : r.metrics) cand[metric_key(r, m)] = {&r, &m};
  }
  std::vector<std::string> keys;
  for (const auto& [k, v] : baseline.metrics) keys.push_back(k);
  for (const auto& [k, v] : cand)
    if (!baseline.metrics.count(k)) keys.push_back(k);

  for (const auto& key : keys) {
    GateRow row;
    row.key = key;
    const auto b = baseline.metrics.find(key);
    const auto c = cand.find(key);
    const bool in_base = b != baseline.metrics.end();
    const bool in_cand = c != cand.end();
    if (in_base) row.baseline = b->second.value;
    if (in_cand) row.candidate = c->second.metric->value;
    row.unit = in_cand ? c->second.metric->unit : b->second.unit;
    const ResolvedTolerance tol = acceptance.resolve(key);
    if (in_base && std::isfinite(b->second.value)) row.allowed = tol.allowed(b->second.value);

    auto fail = [&](std::string why) {
      row.status = GateStatus::fail;
      row.reason = std::move(why);
    };
    // The ensemble test, when the rule asks for one and a side carries samples (a
    // metric without samples on either side keeps the exact comparison).
    const std::vector<double> no_samples;
    const auto& base_samples = in_base ? b->second.samples : no_samples;
    const auto& cand_samples = in_cand ? c->second.metric->samples : no_samples;
    const bool ensemble_test = tol.test != EnsembleTest::exact && in_base && in_cand &&
                               (!base_samples.empty() || !cand_samples.empty());
    if (ensemble_test) {
      const double centre =
          base_samples.empty() ? b->second.value : stats::summarize(base_samples).mean;
      const double delta = std::isfinite(centre) ? tol.allowed(centre) : 0.0;
      row.allowed = delta;
      if (base_samples.empty() || cand_samples.empty()) {
        EnsembleJudgement j;
        j.test = tol.test;
        j.delta = delta;
        j.reason = std::string("inconclusive: the ") +
                   (base_samples.empty() ? "baseline" : "candidate") +
                   " carries no samples, so the ensembles cannot be compared (" +
                   (base_samples.empty() ? "record the baseline from a seed ensemble"
                                         : "run the candidate with seeds") +
                   ")";
        row.ensemble = std::move(j);
      } else {
        row.ensemble = judge_ensemble(tol.test, base_samples, cand_samples, delta);
      }
    }
    const bool fails_check = in_cand && c->second.metric->verdict() == results::Verdict::fail;
    std::string check_failure;
    if (fails_check) {
      const auto& m = *c->second.metric;
      check_failure =
          m.reference ? fmt::format("fails its own check: {} vs reference {} ({}, allowed {})",
                                    show_value(m.value), show_value(*m.reference),
                                    results::to_string(m.comparison), show_tolerance(m.allowed()))
                      : "fails its own check (no reference)";
    }
    auto ensemble_verdict = [&](const std::string& prefix) {
      row.reason =
          prefix + row.ensemble->reason + " (" + to_string(tol.test) + ", " + tol.source + ")";
      row.status = row.ensemble->outcome == EnsembleOutcome::pass   ? GateStatus::pass
                   : row.ensemble->outcome == EnsembleOutcome::fail ? GateStatus::fail
                                                                    : GateStatus::inconclusive;
    };
    if (fails_check && !tol.known_disagreement) {
      // Ignore rules relax the baseline comparison only: a failing check always fails.
      fail(check_failure);
    } else if (fails_check && row.ensemble) {
      // A known disagreement judged on its ensembles: the test bounds its drift.
      const std::string known =
          "known disagreement (" + tol.source + "): " + tol.note + "; " + check_failure + "; ";
      if (row.ensemble->outcome == EnsembleOutcome::pass) {
        row.status = GateStatus::known;
        row.reason = known + row.ensemble->reason;
      } else {
        ensemble_verdict(known + (row.ensemble->outcome == EnsembleOutcome::fail
                                      ? "but moved: "
                                      : "drift undecided: "));
      }
    } else if (fails_check && in_base && std::isfinite(b->second.value) &&
               std::isfinite(*row.candidate) &&
               std::abs(*row.candidate - *row.baseline) > *row.allowed) {
      fail(check_failure + "; a known disagreement, but moved beyond the tolerance (" + tol.source +
           ")");
    } else if (fails_check) {
      row.status = GateStatus::known;
      row.reason = "known disagreement (" + tol.source + "): " + tol.note + "; " + check_failure;
    } else if (tol.ignore) {
      row.status = GateStatus::ignored;
      row.reason = "ignored by " + tol.source + (tol.note.empty() ? "" : ": " + tol.note);
    } else if (!in_cand) {
      fail("missing from the candidate");
    } else if (!std::isfinite(*row.candidate)) {
      fail("candidate value is not finite");
    } else if (!in_base && options.allow_new) {
      row.status = GateStatus::added;
      row.reason = "not in the baseline (allowed by --allow-new)";
    } else if (!in_base) {
      fail(
          "not in the baseline (record it with --update-baseline, or accept new metrics with "
          "--allow-new)");
    } else if (!std::isfinite(*row.baseline)) {
      fail("baseline value is not finite");
    } else if (b->second.unit != c->second.metric->unit) {
      fail("unit changed: '" + b->second.unit + "' -> '" + c->second.metric->unit + "'");
    } else if (row.ensemble) {
      ensemble_verdict("");
    } else if (std::abs(*row.candidate - *row.baseline) > *row.allowed) {
      fail("change exceeds the tolerance (" + tol.source + ")");
    } else {
      row.status = GateStatus::pass;
    }
    g.rows.push_back(std::move(row));
  }
  std::stable_sort(g.rows.begin(), g.rows.end(),
                   [](const GateRow& a, const GateRow& b) { return a.key < b.key; });
  for (const auto& r : g.rows) {
    if (r.status == GateStatus::fail) ++g.failed;
    if (r.status == GateStatus::inconclusive) ++g.inconclusive;
  }
  g.inconclusive_allowed = options.allow_inconclusive;
  return g;
}

std::string format_gate_report(const GateResult& g) {
  const std::vector<std::string> head = {"metric",   "unit",      "baseline", "candidate", "change",
                                         "change %", "tolerance", "verdict",  "note"};
  std::vector<std::vector<std::string>> cells;
  for (const auto& r : g.rows) {
    cells.push_back({terminal_safe(r.key), terminal_safe(r.unit), num(r.baseline), num(r.candidate),
                     change_abs(r), change_pct(r),
                     r.allowed ? fmt::format("±{:.3g}", *r.allowed) : "-", to_string(r.status),
                     terminal_safe(r.reason)});
  }
  std::vector<std::size_t> width(head.size());
  auto display_width = [](const std::string& s) {
    std::size_t n = 0;  // UTF-8 code points (the ± sign, units like µm)
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  for (std::size_t i = 0; i < head.size(); ++i) {
    width[i] = display_width(head[i]);
    for (const auto& row : cells) width[i] = std::max(width[i], display_width(row[i]));
  }
  auto line = [&](const std::vector<std::string>& row) {
    std::string s;
    for (std::size_t i = 0; i < row.size(); ++i) {
      const bool right = i >= 2 && i <= 6;  // the numbers
      const std::string pad(width[i] - display_width(row[i]), ' ');
      if (i) s += "  ";
      if (i + 1 == row.size()) {
        s += row[i];
      } else {
        s += right ? pad + row[i] : row[i] + pad;
      }
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s + "\n";
  };
  std::string out = line(head);
  std::size_t total = 0;
  for (auto w : width) total += w + 2;
  out += std::string(total > 2 ? total - 2 : 0, '-') + "\n";
  for (const auto& row : cells) out += line(row);
  const auto n = g.rows.size();
  int added = 0, ignored = 0, known = 0;
  for (const auto& r : g.rows) {
    added += r.status == GateStatus::added;
    ignored += r.status == GateStatus::ignored;
    known += r.status == GateStatus::known;
  }
  const std::size_t pass = n - g.failed - g.inconclusive - added - ignored - known;
  out += fmt::format("\n{} metrics: {} pass, {} failed, {} new, {} ignored, {} known disagreements",
                     n, pass, g.failed, added, ignored, known);
  out += g.inconclusive ? fmt::format(", {} inconclusive\n", g.inconclusive) : "\n";
  const std::string more_seeds = "run more seeds, or accept them with --allow-inconclusive";
  if (g.accepted() && g.inconclusive)
    out += fmt::format("ACCEPTED ({} metrics; {} inconclusive, allowed by --allow-inconclusive)\n",
                       n, g.inconclusive);
  else if (g.accepted())
    out += fmt::format("ACCEPTED ({} metrics)\n", n);
  else if (g.failed && g.inconclusive)
    out += fmt::format("REJECTED: {} of {} metrics failed, {} inconclusive ({})\n", g.failed, n,
                       g.inconclusive, more_seeds);
  else if (g.failed)
    out += fmt::format("REJECTED: {} of {} metrics failed\n", g.failed, n);
  else
    out += fmt::format("REJECTED: {} of {} metrics inconclusive ({})\n", g.inconclusive, n,
                       more_seeds);
  return out;
}

std::vector<std::string> baseline_blockers(const std::vector<results::CaseResult>& candidate,
                                           const Acceptance& acceptance) {
  std::vector<std::string> out;
  for (const auto& r : candidate) {
    if (r.metrics.empty())
      out.push_back(terminal_safe(r.suite + "/" + r.case_id) + ": the case reported no metric");
    for (const auto& m : r.metrics) {
      if (m.verdict() == results::Verdict::fail &&
          !acceptance.resolve(metric_key(r, m)).known_disagreement)
        out.push_back(terminal_safe(metric_key(r, m)) + ": fails its own check (value " +
                      show_value(m.value) + ")");
      else if (!std::isfinite(m.value))
        out.push_back(terminal_safe(metric_key(r, m)) + ": value is " + show_value(m.value));
    }
  }
  return out;
}

std::string format_baseline_diff(const Baseline& before, const Baseline& after) {
  std::string out;
  int added = 0, removed = 0, changed = 0, same = 0;
  auto value_text = [](const BaselineValue& v) {
    return num(v.value) + (v.unit.empty() || v.unit == "1" ? "" : " " + terminal_safe(v.unit)) +
           (v.samples.empty() ? "" : fmt::format(" ({} seeds)", v.samples.size()));
  };
  for (const auto& [key, v] : after.metrics) {
    const auto old = before.metrics.find(key);
    if (old == before.metrics.end()) {
      out += "  added    " + terminal_safe(key) + " = " + value_text(v) + "\n";
      ++added;
      continue;
    }
    const bool same_value =
        old->second.value == v.value || (std::isnan(old->second.value) && std::isnan(v.value));
    if (same_value && old->second.unit == v.unit && old->second.samples == v.samples) {
      ++same;
      continue;
    }
    GateRow r;
    r.baseline = old->second.value;
    r.candidate = v.value;
    out += "  changed  " + terminal_safe(key) + ": " + value_text(old->second) + " -> " +
           value_text(v) + " (" + change_abs(r) + ", " + change_pct(r) + ")\n";
    ++changed;
  }
  for (const auto& [key, v] : before.metrics)
    if (!after.metrics.count(key)) {
      out += "  removed  " + terminal_safe(key) + " (was " + value_text(v) + ")\n";
      ++removed;
    }
  out += fmt::format("{} added, {} removed, {} changed, {} unchanged\n", added, removed, changed,
                     same);
  return out;
}

}  // namespace fbvv::report
