// The paper's numbers of a campaign, read from reference_data/<campaign>/quantities.toml
// (reference_data/README.md): [[quantity]] entries with an id, a source, a unit and
// either `values` (one per case) or `value`.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fbvv::validation {

struct ReferenceQuantity {
  std::string id, source, page, unit, notes;
  std::vector<double> values;
};

class ReferenceValues {
 public:
  explicit ReferenceValues(std::map<std::string, ReferenceQuantity> q) : q_(std::move(q)) {}
  /// values[index] of quantity `id`; InputError if absent or out of range.
  double value(const std::string& id, std::size_t index = 0) const;
  const ReferenceQuantity& quantity(const std::string& id) const;

 private:
  std::map<std::string, ReferenceQuantity> q_;
};

/// Throws InputError naming the file, key and line.
ReferenceValues load_reference_values(const std::filesystem::path& file);

}  // namespace fbvv::validation
