// Fuzz target: the gate's acceptance-file reader (parse_acceptance). Bad input must
// end in fbvv::InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "reports/acceptance.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto acceptance = fbvv::report::parse_acceptance(text, "fuzz-acceptance.toml");
    (void)acceptance.resolve("verification/case/metric");
  } catch (const fbvv::InputError&) {
  }
  return 0;
}
