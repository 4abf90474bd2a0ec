// Runs one case file end to end: build, integrate to end_time with a progress
// line, record the energy/momentum series and particle snapshots (VTK), and write
// the result folder atomically.
#pragma once
#include <filesystem>

#include "results/results.hpp"
#include "solver/io/case.hpp"

namespace fbvv::sim {

struct RunOptions {
  bool progress = true;
  bool write_snapshots = false;  ///< overrides case output.snapshots when true
  std::string suite = "run";     ///< suite of the result (campaigns: validation/<name>/<tier>)
  std::string case_id;           ///< case id of the result; empty = the case name
};

/// Runs the case and writes <out_dir>/metrics.json, series/, snapshots/.
results::CaseResult run_case(const io::Case& c, const std::filesystem::path& out_dir,
                             const RunOptions& options);

}  // namespace fbvv::sim
