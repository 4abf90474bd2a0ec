// Consistency rules of the results schema (see validate.hpp).
#include "results/validate.hpp"

#include <set>

#include "common/error.hpp"
#include "results/metric_samples.hpp"

namespace fbvv::results {
namespace {

bool has_control_char(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7f) return true;
  return false;
}

[[noreturn]] void violation(const std::string& where, const std::string& key,
                            const std::string& problem) {
  throw InputError(where + ": key '" + key + "': " + problem);
}

/// Identifiers end up in gate keys "<suite>/<case>/<metric>", so case and metric
/// names cannot contain '/', and no name may hold control characters.
void check_identifier(const std::string& s, const std::string& where, const std::string& key,
                      bool slash_allowed) {
  if (s.empty()) violation(where, key, "must not be empty");
  if (has_control_char(s)) violation(where, key, "must not contain control characters");
  if (!slash_allowed && s.find('/') != std::string::npos)
    violation(where, key, "must not contain '/' (got '" + s + "')");
  if (slash_allowed) {
    if (s.front() == '/' || s.back() == '/' || s.find("//") != std::string::npos)
      violation(where, key, "must be '/'-separated non-empty parts (got '" + s + "')");
  }
}

}  // namespace

bool is_safe_file_stem(const std::string& s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (unsigned char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

void validate_case_result(const CaseResult& r, const std::string& where) {
  check_identifier(r.suite, where, "suite", true);
  check_identifier(r.case_id, where, "case", false);
  if (r.provenance.threads < 1) violation(where, "provenance.threads", "must be >= 1");

  std::set<std::string> metric_names;
  for (std::size_t i = 0; i < r.metrics.size(); ++i) {
    const auto& m = r.metrics[i];
    const std::string key = "metrics[" + std::to_string(i) + "]";
    check_identifier(m.name, where, key + ".name", false);
    if (!metric_names.insert(m.name).second)
      violation(where, key + ".name", "duplicate metric name '" + m.name + "'");
    if (has_control_char(m.unit)) violation(where, key + ".unit", "control characters");
    check_metric_samples(m.samples, where, key + ".samples", m.name);
  }

  std::set<std::string> series_names;
  for (std::size_t i = 0; i < r.series.size(); ++i) {
    const auto& s = r.series[i];
    const std::string key = "series[" + std::to_string(i) + "]";
    if (!is_safe_file_stem(s.name))
      violation(where, key + ".name",
                "'" + s.name + "' is not a file stem (allowed: letters, digits, '.', '_', '-')");
    if (!series_names.insert(s.name).second)
      violation(where, key + ".name", "duplicate series name '" + s.name + "'");
    if (s.columns.empty()) violation(where, key + ".columns", "a series needs columns");
    std::set<std::string> cols;
    for (std::size_t c = 0; c < s.columns.size(); ++c) {
      const auto& col = s.columns[c];
      const std::string ckey = key + ".columns[" + std::to_string(c) + "]";
      if (col.empty()) violation(where, ckey, "must not be empty");
      if (has_control_char(col) || col.find_first_of(",\"") != std::string::npos)
        violation(where, ckey, "must not contain ',', '\"' or control characters");
      if (!cols.insert(col).second) violation(where, ckey, "duplicate column '" + col + "'");
    }
    for (std::size_t row = 0; row < s.rows.size(); ++row)
      if (s.rows[row].size() != s.columns.size())
        violation(where, key + ".rows[" + std::to_string(row) + "]",
                  std::to_string(s.rows[row].size()) + " values for " +
                      std::to_string(s.columns.size()) + " columns");
  }

  std::set<std::string> table_names;
  for (std::size_t i = 0; i < r.tables.size(); ++i) {
    const auto& t = r.tables[i];
    const std::string key = "tables[" + std::to_string(i) + "]";
    check_identifier(t.name, where, key + ".name", false);
    if (!table_names.insert(t.name).second)
      violation(where, key + ".name", "duplicate table name '" + t.name + "'");
    if (t.columns.empty()) violation(where, key + ".columns", "a table needs columns");
    if (t.columns.size() > max_table_columns)
      violation(where, key + ".columns",
                std::to_string(t.columns.size()) + " columns (at most " +
                    std::to_string(max_table_columns) + ")");
    if (t.rows.size() > max_table_rows)
      violation(
          where, key + ".rows",
          std::to_string(t.rows.size()) + " rows (at most " + std::to_string(max_table_rows) + ")");
    for (std::size_t row = 0; row < t.rows.size(); ++row)
      if (t.rows[row].size() != t.columns.size())
        violation(where, key + ".rows[" + std::to_string(row) + "]",
                  std::to_string(t.rows[row].size()) + " cells for " +
                      std::to_string(t.columns.size()) + " columns");
  }

  std::set<std::string> plot_names;
  for (std::size_t i = 0; i < r.plots.size(); ++i) {
    const auto& p = r.plots[i];
    const std::string key = "plots[" + std::to_string(i) + "]";
    check_identifier(p.name, where, key + ".name", false);
    if (!plot_names.insert(p.name).second)
      violation(where, key + ".name", "duplicate plot name '" + p.name + "'");
    if (p.lines.empty()) violation(where, key + ".lines", "a plot needs at least one line");
    for (std::size_t l = 0; l < p.lines.size(); ++l) {
      const auto& line = p.lines[l];
      const std::string lkey = key + ".lines[" + std::to_string(l) + "]";
      const Series* series = nullptr;
      for (const auto& s : r.series)
        if (s.name == line.series) series = &s;
      if (!series) violation(where, lkey + ".series", "unknown series '" + line.series + "'");
      auto has_column = [&](const std::string& c) {
        for (const auto& col : series->columns)
          if (col == c) return true;
        return false;
      };
      if (!has_column(line.x))
        violation(where, lkey + ".x",
                  "series '" + line.series + "' has no column '" + line.x + "'");
      if (!has_column(line.y))
        violation(where, lkey + ".y",
                  "series '" + line.series + "' has no column '" + line.y + "'");
      if (line.style != "lines" && line.style != "points" && line.style != "linespoints" &&
          line.style != "circles" && line.style != "map" && line.style != "errorbars")
        violation(where, lkey + ".style",
                  "unknown style '" + line.style +
                      "' (allowed: lines, points, linespoints, circles, map, errorbars)");
      if (line.style == "circles") {
        if (!has_column(line.radius))
          violation(where, lkey + ".radius",
                    "circles need a radius column of series '" + line.series + "'");
        if (!has_column(line.color))
          violation(where, lkey + ".color",
                    "circles need a colour column of series '" + line.series + "'");
      } else if (!line.radius.empty() || !line.color.empty()) {
        violation(where, lkey + ".radius", "radius and color are for style 'circles' only");
      }
      if (line.style == "map") {
        if (!has_column(line.value))
          violation(where, lkey + ".value",
                    "a map needs a value column of series '" + line.series + "' (got '" +
                        line.value + "')");
      } else if (!line.value.empty()) {
        violation(where, lkey + ".value", "value is for style 'map' only");
      }
      if (line.style == "errorbars") {
        if (!has_column(line.error))
          violation(where, lkey + ".error",
                    "error bars need an error column of series '" + line.series + "' (got '" +
                        line.error + "')");
      } else if (!line.error.empty()) {
        violation(where, lkey + ".error", "error is for style 'errorbars' only");
      }
    }
  }
}

}  // namespace fbvv::results
