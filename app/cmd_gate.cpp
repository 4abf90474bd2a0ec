// `fbvv gate`: accept or reject a results folder against the committed baseline, or
// record it as the new baseline (docs/gating.md).
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <optional>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "reports/acceptance.hpp"
#include "reports/baseline.hpp"
#include "reports/escape.hpp"
#include "reports/gate.hpp"

namespace fbvv::app {
namespace {

struct GateOptions {
  std::filesystem::path baseline;
  std::filesystem::path results_dir = "out/results";
  std::filesystem::path acceptance;
  bool update_baseline = false;
  bool force = false;
  bool allow_new = false;
  bool allow_inconclusive = false;
};

int update_baseline(const GateOptions& o, const std::vector<results::CaseResult>& candidate,
                    const report::Acceptance& acceptance) {
  const auto blockers = report::baseline_blockers(candidate, acceptance);
  if (!blockers.empty()) {
    fmt::print("{} metric(s) of the candidate fail:\n", blockers.size());
    for (const auto& b : blockers) fmt::print("  {}\n", b);
    if (!o.force) {
      fmt::print("baseline NOT updated (use --force to record failing results)\n");
      return exit_failed;
    }
    fmt::print("--force: recording them anyway\n");
  }
  const report::Baseline after = report::baseline_from(candidate);
  if (after.metrics.empty()) {
    // Even with --force: a baseline without metrics would gate nothing.
    fmt::print("baseline NOT updated: the candidate has no metric to record\n");
    return exit_failed;
  }
  report::Baseline before;
  std::error_code ec;
  const bool existed = std::filesystem::exists(std::filesystem::symlink_status(o.baseline, ec));
  if (existed) before = report::read_baseline(o.baseline);
  fmt::print("{} {}:\n", existed ? "updating baseline" : "creating baseline",
             report::terminal_safe(o.baseline.string()));
  fmt::print("{}", report::format_baseline_diff(before, after));
  report::write_baseline(after, o.baseline);
  fmt::print("baseline written: {} metrics\n", after.metrics.size());
  return exit_ok;
}

}  // namespace

CommandBody register_gate(CLI::App& app) {
  auto o = std::make_shared<GateOptions>();
  CLI::App* sub = app.add_subcommand(
      "gate",
      "Accept or reject a results folder against a baseline: every metric must pass its "
      "own check, be present, be finite and stay within the acceptance tolerance of its "
      "baseline value; a metric the baseline lacks fails unless --allow-new is given, and a "
      "baseline without any metric is bad input. A metric with per-seed samples whose rule "
      "sets test = \"equivalence\" or \"difference\" is judged by TOST or Welch's t test at "
      "alpha = 0.05: pass, FAIL, or inconclusive (run more seeds), which rejects unless "
      "--allow-inconclusive is given. --update-baseline records the results as the new "
      "baseline and prints what changed.\n"
      "Exit codes: 0 accepted (or baseline written), 1 rejected, including by inconclusive "
      "ensembles (or refused to record failing results), 2 bad input.");
  sub->add_option("--baseline", o->baseline,
                  "baseline file (JSON, fbvv-baseline/1; a regular file with at least one metric)")
      ->required();
  sub->add_option("-i,--input", o->results_dir, "results folder of the candidate")
      ->capture_default_str();
  sub->add_option("--acceptance", o->acceptance,
                  "acceptance file (TOML, a regular file): tolerances, ignore and "
                  "known-disagreement rules per metric pattern; "
                  "default tol_rel = 1e-6, tol_abs = 0");
  sub->add_flag("--update-baseline", o->update_baseline,
                "write the candidate as the new baseline (atomically) and print the diff");
  sub->add_flag("--allow-new", o->allow_new,
                "accept metrics of the candidate that the baseline does not have (listed as "
                "new); without it they fail");
  sub->add_flag("--allow-inconclusive", o->allow_inconclusive,
                "ensemble metrics the seeds cannot decide (inconclusive) do not reject; they "
                "are still listed. Without it they reject: run more seeds");
  sub->add_flag("--force", o->force,
                "with --update-baseline: record the candidate even if some metric fails");
  return [o]() {
    if (o->force && !o->update_baseline)
      throw InputError("--force is only meaningful with --update-baseline");
    if (o->allow_new && o->update_baseline)
      throw InputError("--allow-new is for gating, not with --update-baseline");
    if (o->allow_inconclusive && o->update_baseline)
      throw InputError("--allow-inconclusive is for gating, not with --update-baseline");
    const report::Acceptance acceptance =
        o->acceptance.empty() ? report::Acceptance{} : report::read_acceptance(o->acceptance);
    const auto candidate = report::load_candidate(o->results_dir);
    if (o->update_baseline) return update_baseline(*o, candidate, acceptance);
    const report::Baseline baseline = report::read_baseline(o->baseline);
    if (baseline.metrics.empty())
      throw InputError("the baseline '" + o->baseline.string() +
                       "' records no metric, so it cannot gate anything (record one with "
                       "fbvv gate --update-baseline)");
    fmt::print("gate: {} against baseline {} (created {})\n",
               report::terminal_safe(o->results_dir.string()),
               report::terminal_safe(o->baseline.string()),
               report::terminal_safe(baseline.created_utc));
    const report::GateResult g =
        report::run_gate(baseline, candidate, acceptance,
                         {.allow_new = o->allow_new, .allow_inconclusive = o->allow_inconclusive});
    fmt::print("{}", report::format_gate_report(g));
    return g.accepted() ? exit_ok : exit_failed;
  };
}

}  // namespace fbvv::app
