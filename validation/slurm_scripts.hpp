// A campaign tier as a Slurm job array (`fbvv validate CAMPAIGN --tier T --write-slurm
// DIR`, docs/validation.md "Across cores and machines"): array.sbatch runs one run of
// the tier per array task (`--case <run id>` picked by SLURM_ARRAY_TASK_ID, with
// --no-analysis), analysis.sbatch runs the analysis once every task has succeeded, and
// submit.sh submits both, the second with --dependency=afterok:<array job>. The files
// carry a first-comment marker: a later --write-slurm replaces only files it wrote, and
// refuses a folder holding anything else.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "validation/campaign.hpp"

namespace fbvv::validation {

struct SlurmOptions {
  std::filesystem::path fbvv_exe;       ///< absolute path of the fbvv executable
  std::filesystem::path campaigns;      ///< absolute --campaigns folder
  std::filesystem::path output;         ///< absolute -o results root (a parent)
  std::filesystem::path dir;            ///< absolute folder of the scripts
  std::vector<std::string> only_cases;  ///< --case selection (empty: every run)
  bool rerun = false, any_build = false, quiet = false;
  int cpus_per_task = 1;  ///< each task's OpenMP threads
  std::string variant;    ///< --variant ID passed through (empty: the committed campaign)
};

/// The marker line every written file starts its comments with.
inline constexpr const char* slurm_marker = "# Written by fbvv validate --write-slurm";

/// The run ids the array runs, in task order (task k runs ids[k]): the tier's runs,
/// narrowed to `only_cases` (case ids or run ids; InputError for an unknown one).
std::vector<std::string> slurm_array_runs(const CampaignDefinition& d, const CampaignTier& tier,
                                          const std::vector<std::string>& only_cases);

/// File name -> content: array.sbatch, analysis.sbatch, submit.sh.
std::map<std::string, std::string> slurm_scripts(const CampaignDefinition& d,
                                                 const CampaignTier& tier, const SlurmOptions& o);

/// Writes the scripts (and the empty logs/ folder Slurm writes the task logs into) into
/// o.dir, created if absent. InputError, before anything is written, if o.dir is not a
/// folder or holds a file or folder this command did not write.
void write_slurm_scripts(const std::map<std::string, std::string>& scripts,
                         const std::filesystem::path& dir);

/// `text` quoted for a POSIX shell ('...', with ' written as '\'').
std::string shell_quote(const std::string& text);

}  // namespace fbvv::validation
