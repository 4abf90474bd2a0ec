// Reading the paper's numbers (reference_values.hpp).
#include "validation/reference_values.hpp"

#include <fmt/core.h>

#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "solver/io/toml_reader.hpp"

namespace fbvv::validation {

double ReferenceValues::value(const std::string& id, std::size_t index) const {
  const auto& q = quantity(id);
  if (index >= q.values.size())
    throw InputError(fmt::format("reference quantity {} has {} value(s), not {}", id,
                                 q.values.size(), index + 1));
  return q.values[index];
}

const ReferenceQuantity& ReferenceValues::quantity(const std::string& id) const {
  const auto it = q_.find(id);
  if (it == q_.end()) throw InputError("reference data: no quantity '" + id + "'");
  return it->second;
}

ReferenceValues load_reference_values(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open reference data", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  const io::TomlValue doc = io::parse_toml(text.str(), file.string());
  io::SourceMap sources(file.string());
  io::TableReader root(doc, "", sources);
  std::map<std::string, ReferenceQuantity> out;
  for (auto& t : root.table_array("quantity")) {
    ReferenceQuantity q;
    q.id = t.required_string("id", "the quantity id");
    q.source = t.required_string("source", "table / figure and section");
    q.page = t.required_string("page", "page, or \"not marked\"");
    q.unit = t.required_string("unit", "SI unit or \"1\"");
    q.notes = t.string("notes").value_or("");
    if (auto v = t.number_array("values")) {
      q.values = *v;
      t.forbid("value", "give either values (per case) or value");
    } else {
      q.values = {t.required_number("value", "the number (or values = [...] per case)")};
    }
    t.finish();
    if (!out.emplace(q.id, q).second) t.fail("id", "is given twice");
  }
  root.finish();
  return ReferenceValues(std::move(out));
}

}  // namespace fbvv::validation
