// Fuzz target: the gate's baseline reader (read_baseline). Bad input must end in
// fbvv::InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "common/error.hpp"
#include "fuzz/scratch_dir.hpp"
#include "reports/baseline.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fbvv::fuzz::scratch_dir() / "baseline.json";
  fbvv::fuzz::write_input(file, data, size);
  try {
    (void)fbvv::report::read_baseline(file);
  } catch (const fbvv::InputError&) {
  }
  return 0;
}
