// Registry of verification cases (see registry.hpp).
#include "verification/registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace fbvv::verification {
namespace {
std::vector<CaseInfo>& mutable_cases() {
  static std::vector<CaseInfo> cases;
  return cases;
}
}  // namespace

const std::vector<CaseInfo>& all_cases() {
  auto& cases = mutable_cases();
  std::sort(cases.begin(), cases.end(),
            [](const CaseInfo& a, const CaseInfo& b) { return a.id < b.id; });
  return cases;
}

Registrar::Registrar(std::string id, std::string title, CaseFunction run) {
  auto& cases = mutable_cases();
  for (const auto& c : cases)
    if (c.id == id) throw std::logic_error("verification case registered twice: " + id);
  cases.push_back({std::move(id), std::move(title), std::move(run)});
}

}  // namespace fbvv::verification
