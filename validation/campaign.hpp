// Validation campaigns (docs/validation.md): a campaign is a folder
// validation/<name>/ with a campaign.toml that names a base case file, the cases (each
// a set of overrides of the base case's keys) and the tiers (smoke, standard, full:
// overrides that reduce the cost, plus the analysis parameters of the tier). Running a
// campaign runs every case of a tier through run_case (skipping cases whose results
// are complete for the same case text, so an interrupted campaign resumes), then the
// campaign's analysis, registered in C++ with FBVV_VALIDATION_CAMPAIGN, turns the runs
// into metrics against the paper with verdicts. Several processes (the ranks of `mpirun
// fbvv validate`) can share a tier's runs through a RunQueue (run_queue.hpp). A
// campaign's variants ([[variant]]: one of the paper's open choices made differently)
// run a tier with their overrides applied after the tier's and the case's, into a folder
// of their own (<tier>-variant-<id>), never the committed campaign's
// (variant_comparison.hpp sets them side by side).
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "results/results.hpp"
#include "solver/io/toml_reader.hpp"
#include "validation/run_queue.hpp"

namespace fbvv::validation {

struct CampaignCase {
  std::string id, title;
  io::TomlValue overrides;  ///< table of "dotted.key" = value
};

struct CampaignTier {
  std::string id, description;
  io::TomlValue overrides;
  std::map<std::string, double> params;  ///< analysis parameters of the tier
  /// The cases this tier runs (campaign.toml `cases`; empty: every case).
  std::vector<std::string> cases;
  /// Seeds (campaign.toml `seeds`): each case runs once per seed, as run
  /// "<case>-s<seed>" with simulation.seed set; empty: one run per case, id = case id.
  std::vector<std::int64_t> seeds;
};

/// A campaign variant (docs/validation.md "Variants"): one of the paper's open choices
/// made differently, run with `fbvv validate --variant ID` into a folder of its own
/// (variant_folder) and never the committed campaign. Its overrides apply after the
/// tier's and the case's, before the seed: first `unset` (keys removed), then `set`,
/// then `tier_set` of the tier being run (the same choice on a tier's own geometry).
struct CampaignVariant {
  std::string id, title;
  std::string description;         ///< the paper's choice it changes, and why that is open
  io::TomlValue overrides;         ///< [variant.set]: "dotted.key" = value
  std::vector<std::string> unset;  ///< dotted keys removed
  std::map<std::string, io::TomlValue> tier_overrides;  ///< [variant.tier_set.<tier>]
};

/// One run of a tier: a case, with a seed or without.
struct CampaignRun {
  const CampaignCase* c = nullptr;
  std::string id;  ///< "<case>" or "<case>-s<seed>": its results folder
  std::optional<std::int64_t> seed;
};

struct CampaignDefinition {
  std::string name, title;
  std::filesystem::path folder;
  std::filesystem::path base_case;
  std::vector<CampaignCase> cases;
  std::vector<CampaignTier> tiers;
  std::vector<CampaignVariant> variants;
  const CampaignTier& tier(const std::string& id) const;  ///< InputError if unknown
  /// InputError listing the campaign's variants if unknown.
  const CampaignVariant& variant(const std::string& id) const;
  /// The runs of a tier: its cases (in campaign order) times its seeds.
  std::vector<CampaignRun> runs(const CampaignTier& tier) const;
  CampaignTier& tier(const std::string& id) {
    return const_cast<CampaignTier&>(std::as_const(*this).tier(id));
  }
};

/// InputError naming the allowed ids unless every id of `only_cases` is a case or a run
/// of the tier (`--case`).
void check_case_selection(const CampaignDefinition& d, const CampaignTier& tier,
                          const std::vector<std::string>& only_cases);

/// True if `run` is selected by `only_cases` (a case id or its run id; empty: every run).
bool is_selected(const CampaignRun& run, const std::vector<std::string>& only_cases);

/// Reads <folder>/campaign.toml (InputError naming the key and line).
CampaignDefinition load_campaign(const std::filesystem::path& folder);

/// The case file of one case of one tier: the base case with the tier's, then the
/// case's overrides applied, then the variant's (if any; InputError if a key it unsets
/// is absent); "name" is set to <campaign>-<tier>-<case>, or with a variant to
/// <campaign>-<tier>-variant-<variant>-<case>. With a seed, simulation.seed is set to
/// it last.
std::string case_text(const CampaignDefinition& d, const CampaignTier& tier, const CampaignCase& c,
                      std::optional<std::int64_t> seed = std::nullopt,
                      const CampaignVariant* variant = nullptr);

/// The folder of a tier's runs and analysis below <output>/<campaign>/: the tier id, or
/// "<tier>-variant-<variant>" for a variant, so a variant never mixes with the committed
/// campaign's runs; also the campaign result's case_id.
std::string variant_folder(const CampaignTier& tier, const CampaignVariant* variant = nullptr);

/// The folder (and case_id) of the side-by-side comparison of a tier's variants
/// (`fbvv validate --compare-variants`, validation/variant_comparison.hpp): "<tier>-variants".
std::string variants_comparison_folder(const CampaignTier& tier);

/// Removes `dotted_key` from a TOML document; InputError naming `origin` if it is absent.
void unset_dotted(io::TomlValue& doc, const std::string& dotted_key, const std::string& origin);

/// Sets `dotted_key` (e.g. "particles.random.count") in a TOML document, creating
/// tables on the way; InputError if a non-table value lies on the path.
void set_dotted(io::TomlValue& doc, const std::string& dotted_key, const io::TomlValue& value,
                const std::string& origin);

/// `fbvv validate --seeds N`: the tier runs N seeds of each case. Its own seeds are
/// kept in order (the first N of them) and extended by consecutive integers after the
/// largest; a tier without seeds gets 1 .. N. N in [1, max_seed_count], else InputError.
inline constexpr int max_seed_count = 1000;
void set_seed_count(CampaignTier& tier, int n);

struct AnalysisInput {
  const CampaignDefinition* campaign = nullptr;
  const CampaignTier* tier = nullptr;
  const CampaignVariant* variant = nullptr;         ///< null: the committed campaign
  std::map<std::string, results::CaseResult> runs;  ///< by run id (= case id without seeds)
  std::map<std::string, std::filesystem::path> run_dirs;
  /// Case id -> its run ids (one per seed of the tier; the case id alone without seeds).
  std::map<std::string, std::vector<std::string>> case_runs;
  double param(const std::string& key) const;  ///< tier parameter; InputError if absent
};

/// Fills title, description, metrics, series and plots; the runner stamps the rest.
using AnalysisFunction = std::function<results::CaseResult(const AnalysisInput&)>;

struct CampaignRunOptions {
  /// results root: <output>/<tier>/<case>/, .../campaign/ (with a variant:
  /// <output>/<tier>-variant-<variant>/..., variant_folder)
  std::filesystem::path output;
  /// Run the tier with this variant of the campaign (null: the committed campaign).
  const CampaignVariant* variant = nullptr;
  bool progress = true;
  bool rerun = false;  ///< run every case again even if complete
  /// Run only these case ids (every seed of each) or run ids (empty: all). The analysis runs only
  /// once every case of the tier is complete, so several processes can share a tier's cases.
  std::vector<std::string> only_cases;
  /// Reuse a complete result of the same case text whatever build made it (its
  /// provenance still names that build); default: results of other builds run again.
  bool any_build = false;
  /// Run the selected runs only, never the analysis (`--no-analysis`: the Slurm array
  /// tasks, whose analysis is a job of its own).
  bool analyse = true;
  /// Shares the selected runs with other processes (the MPI ranks of `mpirun fbvv
  /// validate`); null: this process runs every selected run, in order.
  RunQueue* queue = nullptr;
};

struct CampaignOutcome {
  results::CaseResult result;
  int cases_run = 0, cases_skipped = 0;
  std::vector<std::pair<std::string, double>> case_wall_times;  ///< of the cases run now
  std::vector<std::string> pending;  ///< cases neither complete nor run now: no analysis
  /// The analysis was not this process's to decide: another rank's, or --no-analysis.
  bool analysis_left = false;
  bool analysed() const { return !analysis_left && pending.empty(); }
};

/// Runs the tier's (selected) cases that are not complete, then, if every case is
/// complete, the analysis (else `pending` names the missing cases). With a queue, the
/// selected runs are taken from it one at a time, and only the process its
/// wait_for_all() names decides on the analysis, after every process has finished.
CampaignOutcome run_campaign(const CampaignDefinition& d, const std::string& tier,
                             const CampaignRunOptions& options);

/// Registered analyses by campaign name.
const std::map<std::string, AnalysisFunction>& analyses();

struct AnalysisRegistrar {
  AnalysisRegistrar(const std::string& name, AnalysisFunction f);
};

}  // namespace fbvv::validation

#define FBVV_VALIDATION_CAT2(a, b) a##b
#define FBVV_VALIDATION_CAT(a, b) FBVV_VALIDATION_CAT2(a, b)
/// FBVV_VALIDATION_CAMPAIGN("kuwagi2000", analyse_fn);
#define FBVV_VALIDATION_CAMPAIGN(name, fn)                                               \
  static const ::fbvv::validation::AnalysisRegistrar FBVV_VALIDATION_CAT(fbvv_campaign_, \
                                                                         __LINE__)(name, fn)
