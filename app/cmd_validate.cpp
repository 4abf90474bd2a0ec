// `fbvv validate CAMPAIGN --tier T`: runs a validation campaign (validation/<name>/,
// docs/validation.md), skipping cases whose results are complete for the same case
// text and build, and writes the campaign metrics against the paper. Under mpirun the
// ranks share the tier's runs (app/mpi_run_queue.hpp); --write-slurm writes the tier as
// a Slurm job array instead of running it (validation/slurm_scripts.hpp). --variant ID
// runs the tier with one of the campaign's variants (its own folder <tier>-variant-<ID>),
// --compare-variants sets the variants' campaign results beside the committed one
// (validation/variant_comparison.hpp).
#include <fmt/core.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/mpi_run_queue.hpp"
#include "common/error.hpp"
#include "reports/acceptance.hpp"
#include "results/result_target.hpp"
#include "results/results.hpp"
#include "validation/campaign.hpp"
#include "validation/slurm_scripts.hpp"
#include "validation/variant_comparison.hpp"

namespace fbvv::app {
namespace {

struct ValidateOptions {
  std::string campaign;
  std::string tier = "smoke";
  std::string output = "out/results/validation";
  std::string campaigns_dir = std::string(FBVV_SOURCE_DIR) + "/validation";
  bool quiet = false;
  bool rerun = false;
  bool list = false;
  bool any_build = false;
  bool no_analysis = false;
  std::string write_slurm;
  int slurm_cpus = 1;
  std::optional<int> seeds;  ///< --seeds N (absent: the tier's own)
  std::vector<std::string> cases;
  std::string variant;  ///< --variant ID (empty: the committed campaign)
  bool compare_variants = false;
};

int write_slurm(const ValidateOptions& o, const validation::CampaignDefinition& d,
                const validation::CampaignVariant* variant) {
  namespace fs = std::filesystem;
  const auto& tier = d.tier(o.tier);
  validation::SlurmOptions so;
  so.fbvv_exe = fs::read_symlink("/proc/self/exe");
  so.campaigns = fs::absolute(o.campaigns_dir).lexically_normal();
  so.output = fs::absolute(o.output).lexically_normal();
  so.dir = fs::absolute(o.write_slurm).lexically_normal();
  so.only_cases = o.cases;
  so.rerun = o.rerun;
  so.any_build = o.any_build;
  so.quiet = o.quiet;
  so.cpus_per_task = o.slurm_cpus;
  so.variant = variant ? variant->id : std::string();
  const auto scripts = validation::slurm_scripts(d, tier, so);
  validation::write_slurm_scripts(scripts, so.dir);
  const auto runs = validation::slurm_array_runs(d, tier, o.cases);
  fmt::print(
      "{} tier {}: {} array task(s), one per run; wrote {}/array.sbatch, analysis.sbatch and "
      "submit.sh (submit with: sh {}/submit.sh)\n",
      d.name, validation::variant_folder(tier, variant), runs.size(), so.dir.string(),
      so.dir.string());
  return exit_ok;
}

/// --compare-variants: the variants' campaign results of the tier beside the committed
/// campaign's, written as a result of its own (<output>/<campaign>/<tier>-variants/).
int compare_variants(const ValidateOptions& o, const validation::CampaignDefinition& d) {
  namespace fs = std::filesystem;
  const auto& tier = d.tier(o.tier);
  const fs::path root = fs::path(o.output) / d.name;
  const fs::path dir = root / validation::variants_comparison_folder(tier);
  const std::string suite = "validation/" + d.name;
  results::check_result_target(dir, suite, validation::variants_comparison_folder(tier),
                               "validate --compare-variants");
  // The committed campaign's known disagreements (its acceptance file), marked per row.
  std::optional<report::Acceptance> acceptance;
  if (fs::exists(d.folder / "acceptance.toml"))
    acceptance = report::read_acceptance(d.folder / "acceptance.toml");
  const std::string prefix = suite + "/" + tier.id + "/";
  const auto known = [&](const std::string& metric) {
    return acceptance && acceptance->resolve(prefix + metric).known_disagreement;
  };
  const results::CaseResult r = validation::compare_variants(d, tier, root, known);
  results::write_case_result(r, dir);
  for (const auto& t : r.tables) {
    if (t.name != "variants_summary") continue;
    fmt::print("{}\n", t.title);
    for (const auto& row : t.rows) {
      fmt::print(" ");
      for (std::size_t k = 0; k < row.size(); ++k)
        if (!row[k].empty()) fmt::print(" {}: {};", t.columns[k], row[k]);
      fmt::print("\n");
    }
  }
  fmt::print("{} tier {}: variants side by side in {} (fbvv report shows its tables)\n", d.name,
             tier.id, dir.string());
  return exit_ok;
}

int run_validate(const ValidateOptions& o) {
  namespace fs = std::filesystem;
  if (o.list) {
    for (const auto& e : fs::directory_iterator(o.campaigns_dir))
      if (fs::exists(e.path() / "campaign.toml")) {
        const auto d = validation::load_campaign(e.path());
        fmt::print("{}: {}\n", d.name, d.title);
        for (const auto& t : d.tiers) fmt::print("  tier {}: {}\n", t.id, t.description);
        for (const auto& v : d.variants) fmt::print("  variant {}: {}\n", v.id, v.title);
      }
    return exit_ok;
  }
  if (o.campaign.empty()) throw InputError("validate: name a campaign (see --list)");
  const fs::path folder = fs::path(o.campaigns_dir) / o.campaign;
  if (!fs::exists(folder / "campaign.toml"))
    throw InputError(fmt::format("validate: no campaign '{}' ({} has no campaign.toml; see --list)",
                                 o.campaign, folder.string()));
  auto d = validation::load_campaign(folder);
  // Checked before anything is created: an unknown tier or variant names the allowed ones.
  d.tier(o.tier);
  const validation::CampaignVariant* variant = o.variant.empty() ? nullptr : &d.variant(o.variant);
  if (o.compare_variants) return compare_variants(o, d);
  if (o.seeds) validation::set_seed_count(d.tier(o.tier), *o.seeds);
  if (!o.write_slurm.empty()) return write_slurm(o, d, variant);
  validation::CampaignRunOptions ro;
  ro.output = fs::path(o.output) / d.name;
  ro.variant = variant;
  ro.progress = !o.quiet;
  ro.rerun = o.rerun;
  ro.only_cases = o.cases;
  ro.any_build = o.any_build;
  ro.analyse = !o.no_analysis;
  // Under mpirun (and only then) MPI starts here; it ends when `queue` goes.
  const auto queue = make_mpi_run_queue_if_launched();
  ro.queue = queue.get();
  const std::string prefix = queue ? queue->log_prefix() : std::string();
  const auto outcome = validation::run_campaign(d, o.tier, ro);
  const std::string tier_name = validation::variant_folder(d.tier(o.tier), variant);
  for (const auto& [id, secs] : outcome.case_wall_times)
    fmt::print("{}   case {} ran in {:.1f} s\n", prefix, id, secs);
  if (outcome.analysis_left) {
    fmt::print("{}{} tier {}: {} case(s) run, {} skipped as complete; {}\n", prefix, d.name,
               tier_name, outcome.cases_run, outcome.cases_skipped,
               o.no_analysis ? "no analysis (--no-analysis)" : "rank 0 runs the analysis");
    return exit_ok;
  }
  if (!outcome.analysed()) {
    std::string pending;
    for (const auto& id : outcome.pending) pending += (pending.empty() ? "" : ", ") + id;
    fmt::print(
        "{}{} tier {}: {} case(s) run, {} skipped as complete; not analysed: case(s) {} not yet "
        "complete (run them, e.g. `--case ID` in another process, then this again)\n",
        prefix, d.name, tier_name, outcome.cases_run, outcome.cases_skipped, pending);
    return exit_ok;
  }
  const auto& r = outcome.result;
  print_case_result(r);
  int failed = 0;
  for (const auto& m : r.metrics) failed += m.verdict() == results::Verdict::fail;
  fmt::print(
      "{}{} tier {}: {} case(s) run, {} skipped as complete; {} check(s) failed; results in {}\n",
      prefix, d.name, tier_name, outcome.cases_run, outcome.cases_skipped, failed,
      (ro.output / tier_name).string());
  return failed ? exit_failed : exit_ok;
}

}  // namespace

CommandBody register_validate(CLI::App& app) {
  auto opts = std::make_shared<ValidateOptions>();
  auto* sub = app.add_subcommand(
      "validate",
      "Run a validation campaign tier (its cases, then its metrics against the paper). Cases "
      "already complete for the same case text and build are skipped, so an interrupted "
      "campaign resumes. Exit 1 if a check against the paper fails. Under `mpirun -np N` "
      "the ranks share the tier's runs, one run per rank at a time, and rank 0 runs the "
      "analysis once all are complete (as root or with more ranks than cores: mpirun "
      "--allow-run-as-root --oversubscribe); --write-slurm writes the tier as a Slurm job "
      "array instead (docs/validation.md \"Across cores and machines\").");
  sub->add_option("campaign", opts->campaign, "campaign name (e.g. kuwagi2000)");
  sub->add_option("--tier", opts->tier,
                  "the tier: smoke, standard, full, or a campaign's own (--list shows each "
                  "campaign's tiers)")
      ->capture_default_str();
  sub->add_option("-o,--output", opts->output,
                  "results root, a parent: the campaign writes <root>/<name>/<tier>/<case>/ "
                  "and .../campaign/ (nothing is created for invalid arguments)")
      ->capture_default_str();
  sub->add_option("--campaigns", opts->campaigns_dir, "folder holding the campaign folders")
      ->capture_default_str();
  sub->add_flag("-q,--quiet", opts->quiet, "no progress lines");
  sub->add_flag("--rerun", opts->rerun, "run every case again, even if complete");
  sub->add_flag("--list", opts->list, "list the campaigns, their tiers and variants and exit");
  auto* variant =
      sub->add_option("--variant", opts->variant,
                      "run the tier with this variant of the campaign (campaign.toml [[variant]], "
                      "one of the paper's open choices made differently; --list shows them): "
                      "its runs and analysis go to <root>/<name>/<tier>-variant-<ID>/, never "
                      "mixed with the committed campaign's, which stays the baseline")
          ->type_name("ID");
  auto* compare =
      sub->add_flag("--compare-variants", opts->compare_variants,
                    "run nothing: set the campaign results of the tier's variants beside the "
                    "committed campaign's (per metric with a paper value: toward or away from the "
                    "paper) and write them as <root>/<name>/<tier>-variants/ (tables in fbvv "
                    "report); needs the committed tier's result and at least one variant's")
          ->excludes(variant);
  auto* case_option =
      sub->add_option("--case", opts->cases,
                      "run only this case (repeatable); the analysis waits until every case of "
                      "the tier is complete, so processes can share a tier");
  sub->add_flag("--any-build", opts->any_build,
                "count a case as complete whatever build made it (same case text): "
                "re-analyse existing runs with new analysis code");
  sub->add_flag("--no-analysis", opts->no_analysis,
                "run the selected cases only, never the analysis (a later `fbvv validate` "
                "of the tier runs it; the Slurm array tasks use this)");
  auto* slurm =
      sub->add_option("--write-slurm", opts->write_slurm,
                      "write DIR/array.sbatch (the tier's runs as a Slurm job array, one task per "
                      "run, honouring --case), DIR/analysis.sbatch (the analysis, run after every "
                      "task succeeded) and DIR/submit.sh (submits both), and run nothing; DIR must "
                      "be new, empty or written by a previous --write-slurm")
          ->type_name("DIR");
  sub->add_option("--seeds", opts->seeds,
                  "run N seeds of each case (a seed ensemble): the tier's own seeds first, then "
                  "consecutive ones after its largest (1 .. N for a tier without seeds); runs "
                  "are <case>-s<seed>, so complete ones are reused")
      ->type_name("N");
  sub->add_option("--slurm-cpus", opts->slurm_cpus,
                  "with --write-slurm: cores (OpenMP threads) per array task")
      ->capture_default_str();
  compare->excludes(case_option)->excludes(slurm);
  return [opts] { return run_validate(*opts); };
}

}  // namespace fbvv::app
