// The Slurm job array of a campaign tier (slurm_scripts.hpp): the three scripts' text
// and their guarded writing.
#include "validation/slurm_scripts.hpp"

#include <fmt/core.h>

#include <fstream>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "results/atomic_dir.hpp"

namespace fbvv::validation {
namespace fs = std::filesystem;
namespace {

const char* const script_names[] = {"array.sbatch", "analysis.sbatch", "submit.sh"};
constexpr const char* logs_folder = "logs";

/// The `fbvv validate` command line both jobs share (without --case and the flags that
/// differ between them).
std::string validate_command(const CampaignDefinition& d, const CampaignTier& tier,
                             const SlurmOptions& o) {
  std::string cmd =
      fmt::format("{} validate {} --tier {} --campaigns {} -o {}", shell_quote(o.fbvv_exe.string()),
                  shell_quote(d.name), shell_quote(tier.id), shell_quote(o.campaigns.string()),
                  shell_quote(o.output.string()));
  if (!o.variant.empty()) cmd += " --variant " + shell_quote(o.variant);
  if (o.any_build) cmd += " --any-build";
  if (o.quiet) cmd += " -q";
  return cmd;
}

std::string header(const CampaignDefinition& d, const CampaignTier& tier, const SlurmOptions& o,
                   const std::string& what, bool sbatch) {
  return fmt::format(
      "{}: {}\n# campaign {}, tier {}{} ({}).\n# Submit both jobs with submit.sh beside this file "
      "(docs/validation.md \"Across cores and\n# machines\").{}\n",
      slurm_marker, what, d.name, tier.id,
      o.variant.empty() ? std::string() : ", variant " + o.variant,
      (d.folder / "campaign.toml").string(),
      sbatch ? " Add your cluster's own #SBATCH lines (--partition, --account, --time)\n# "
               "below, before the first command."
             : "");
}

/// True if `file` is a regular file whose first lines carry the marker.
bool written_by_us(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(file, ec))) return false;
  std::ifstream in(file);
  std::string line;
  for (int k = 0; k < 3 && std::getline(in, line); ++k)
    if (line.rfind(slurm_marker, 0) == 0) return true;
  return false;
}

}  // namespace

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (const char ch : text) {
    if (ch == '\'')
      out += "'\\''";
    else
      out += ch;
  }
  return out + "'";
}

std::vector<std::string> slurm_array_runs(const CampaignDefinition& d, const CampaignTier& tier,
                                          const std::vector<std::string>& only_cases) {
  check_case_selection(d, tier, only_cases);
  std::vector<std::string> ids;
  for (const auto& r : d.runs(tier))
    if (is_selected(r, only_cases)) ids.push_back(r.id);
  return ids;
}

std::map<std::string, std::string> slurm_scripts(const CampaignDefinition& d,
                                                 const CampaignTier& tier, const SlurmOptions& o) {
  if (o.cpus_per_task < 1)
    throw InputError(fmt::format("--slurm-cpus: {} (allowed: an integer >= 1)", o.cpus_per_task));
  const std::vector<std::string> runs = slurm_array_runs(d, tier, o.only_cases);
  const std::string logs = (o.dir / logs_folder).string();
  const std::string job =
      "fbvv-" + d.name + "-" + tier.id + (o.variant.empty() ? "" : "-variant-" + o.variant);
  std::string selection;
  for (const auto& id : o.only_cases) selection += " --case " + shell_quote(id);
  std::map<std::string, std::string> out;

  std::ostringstream array;
  array << "#!/bin/bash\n"
        << header(d, tier, o,
                  fmt::format("the {} run(s) of the tier as a job array, one run per task "
                              "(task k runs runs[k]).",
                              runs.size()),
                  true)
        << "#SBATCH --job-name=" << job << "\n"
        << "#SBATCH --array=0-" << runs.size() - 1 << "\n"
        << "#SBATCH --ntasks=1\n"
        << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
        << "#SBATCH --output=" << logs << "/%x-%A_%a.log\n"
        << "set -euo pipefail\n"
        << "runs=(";
  for (std::size_t k = 0; k < runs.size(); ++k) array << (k ? " " : "") << shell_quote(runs[k]);
  array << ")\n"
        << "run=${runs[${SLURM_ARRAY_TASK_ID:?this script is a Slurm array task}]}\n"
        << "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-" << o.cpus_per_task << "}\n"
        << "# The analysis is analysis.sbatch's, once every task has succeeded.\n"
        << "exec " << validate_command(d, tier, o) << (o.rerun ? " --rerun" : "")
        << " --no-analysis --case \"$run\"\n";
  out["array.sbatch"] = array.str();

  std::ostringstream analysis;
  analysis << "#!/bin/bash\n"
           << header(d, tier, o,
                     "the analysis, after every array task succeeded "
                     "(--dependency=afterok); runs a run still incomplete first.",
                     true)
           << "#SBATCH --job-name=" << job << "-analysis\n"
           << "#SBATCH --ntasks=1\n"
           << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
           << "#SBATCH --output=" << logs << "/%x-%j.log\n"
           << "set -euo pipefail\n"
           << "export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-" << o.cpus_per_task << "}\n"
           << "exec " << validate_command(d, tier, o) << selection << "\n";
  out["analysis.sbatch"] = analysis.str();

  std::ostringstream submit;
  submit << "#!/bin/sh\n"
         << header(d, tier, o, "submits array.sbatch, then analysis.sbatch to run after it.", false)
         << "set -eu\n"
         << "here=$(CDPATH= cd -- \"$(dirname -- \"$0\")\" && pwd)\n"
         << "array=$(sbatch --parsable \"$here/array.sbatch\")\n"
         << "array=${array%%;*}  # --parsable prints <job id>[;<cluster>]\n"
         << "analysis=$(sbatch --parsable --dependency=afterok:\"$array\" "
            "\"$here/analysis.sbatch\")\n"
         << "echo \"" << job << ": array job $array (" << runs.size()
         << " tasks), analysis job ${analysis%%;*} after it\"\n";
  out["submit.sh"] = submit.str();
  return out;
}

void write_slurm_scripts(const std::map<std::string, std::string>& scripts, const fs::path& dir) {
  std::error_code ec;
  const auto st = fs::symlink_status(dir, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st))
      throw InputError(
          fmt::format("--write-slurm '{}': not a folder (give a new or an empty folder, or one "
                      "a previous --write-slurm wrote)",
                      dir.string()));
    const std::set<std::string> ours(std::begin(script_names), std::end(script_names));
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      // (A staging folder is this command's own write in progress, or a killed one's.)
      const bool mine = name == logs_folder ? fs::is_directory(e.symlink_status())
                        : results::is_reserved_staging_name(name)
                            ? results::is_incomplete_write_dir(e.path())
                            : ours.count(name) && written_by_us(e.path());
      if (!mine)
        throw InputError(fmt::format(
            "--write-slurm '{}': holds '{}', which this command did not write; nothing is "
            "replaced (give a new or an empty folder, or one a previous --write-slurm wrote)",
            dir.string(), name));
    }
  }
  fs::create_directories(dir / logs_folder, ec);
  if (ec)
    throw InputError(fmt::format("--write-slurm: cannot create '{}': {}",
                                 (dir / logs_folder).string(), ec.message()));
  for (const auto& [name, text] : scripts) {
    const fs::path file = dir / name;
    results::write_file_atomically(file, text);
    fs::permissions(file,
                    fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                        fs::perms::others_read | fs::perms::others_exec,
                    fs::perm_options::replace);
  }
}

}  // namespace fbvv::validation
