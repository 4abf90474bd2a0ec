// Fuzz target: the results reader (read_case_result) over <case>/metrics.json. Bad
// input must end in fbvv::InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "common/error.hpp"
#include "fuzz/scratch_dir.hpp"
#include "results/results.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path case_dir = [] {
    const auto dir = fbvv::fuzz::scratch_dir() / "case";
    std::filesystem::create_directories(dir);
    return dir;
  }();
  fbvv::fuzz::write_input(case_dir / "metrics.json", data, size);
  try {
    (void)fbvv::results::read_case_result(case_dir);
  } catch (const fbvv::InputError&) {
  }
  return 0;
}
