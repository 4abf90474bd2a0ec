// Fuzz target: the case-file reader, parse and validation (load_case_string). Bad
// input must end in fbvv::InputError; anything else (another exception, a crash, a
// sanitizer report, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "solver/io/case_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)fbvv::io::load_case_string(text, "fuzz.toml");
  } catch (const fbvv::InputError&) {
  }
  return 0;
}
