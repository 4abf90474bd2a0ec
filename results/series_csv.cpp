// Series CSV files (see series_csv.hpp).
#include "results/series_csv.hpp"

#include <string_view>

#include "common/error.hpp"
#include "results/json_number.hpp"

namespace fbvv::results {

std::string format_series_csv(const Series& s) {
  std::string out;
  for (std::size_t c = 0; c < s.columns.size(); ++c) {
    if (c) out += ',';
    out += s.columns[c];
  }
  out += '\n';
  for (const auto& row : s.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      out += format_number_exact(row[c]);
    }
    out += '\n';
  }
  return out;
}

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return fields;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

}  // namespace

std::vector<std::vector<double>> parse_series_csv(const std::string& text,
                                                  const std::vector<std::string>& columns,
                                                  const std::string& file, std::size_t max_rows) {
  std::vector<std::vector<double>> rows;
  std::string_view rest(text);
  std::size_t line_no = 0;
  bool header_seen = false;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string where = file + " line " + std::to_string(line_no);
    if (line.empty()) {
      if (rest.empty()) break;  // a final empty line only
      throw InputError(where + ": empty line inside the table");
    }
    const auto fields = split_fields(line);
    if (!header_seen) {
      header_seen = true;
      bool same = fields.size() == columns.size();
      for (std::size_t c = 0; same && c < fields.size(); ++c) same = fields[c] == columns[c];
      if (!same)
        throw InputError(where +
                         ": the header does not match the series' columns in "
                         "metrics.json");
      continue;
    }
    if (rows.size() == max_rows)
      throw InputError(file + ": more than " + std::to_string(max_rows) +
                       " rows, the limit of a series (line " + std::to_string(line_no) + ")");
    if (fields.size() != columns.size())
      throw InputError(where + ": " + std::to_string(fields.size()) + " fields, expected " +
                       std::to_string(columns.size()));
    std::vector<double> row;
    row.reserve(fields.size());
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const auto x = parse_number_exact(fields[c]);
      if (!x)
        throw InputError(where + " column '" + columns[c] + "': not a number: '" +
                         std::string(fields[c].substr(0, 40)) + "'");
      row.push_back(*x);
    }
    rows.push_back(std::move(row));
  }
  if (!header_seen) throw InputError(file + ": empty file (expected a header line)");
  return rows;
}

}  // namespace fbvv::results
