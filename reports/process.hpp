// Running an external program (gnuplot) without a shell: posix_spawnp with an
// argument vector, stdin from /dev/null, stdout and stderr into a log file.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace fbvv::report {

struct ProcessResult {
  bool started = false;  ///< false if the program could not be run at all
  int exit_code = -1;    ///< exit status, or 128 + signal number
  std::string error;     ///< why it could not start
};

/// Runs argv[0] (looked up in PATH) with argv, waits for it, and returns its status.
ProcessResult run_program(const std::vector<std::string>& argv,
                          const std::filesystem::path& log_file);

}  // namespace fbvv::report
