// The data file of one plotted line (see plot_data.hpp).
#include "reports/plot_data.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "reports/text_file.hpp"
#include "solver/core/error.hpp"

namespace fbvv::report {

std::size_t column_index(const results::Series& s, const std::string& column) {
  for (std::size_t c = 0; c < s.columns.size(); ++c)
    if (s.columns[c] == column) return c;
  throw InputError("series '" + s.name + "' has no column '" + column + "'");
}

std::size_t write_line_data(const results::Series& s, const results::PlotLine& line, bool logx,
                            bool logy, const std::filesystem::path& file) {
  const std::size_t ix = column_index(s, line.x);
  const std::size_t iy = column_index(s, line.y);
  const bool circles = line.style == "circles";
  const std::size_t ir = circles ? column_index(s, line.radius) : 0;
  const std::size_t ic = circles ? column_index(s, line.color) : 0;
  std::string text;
  text.reserve(s.rows.size() * 48);
  std::size_t drawable = 0;
  char buf[32];
  auto append = [&](double v) {
    if (std::isfinite(v)) {
      std::snprintf(buf, sizeof buf, "%.17g", v);
      text += buf;
    } else {
      text += "NaN";
    }
  };
  for (const auto& row : s.rows) {
    const double x = row[ix];
    const double y = row[iy];
    append(x);
    text += ' ';
    append(y);
    if (circles) {
      text += ' ';
      append(row[ir]);
      text += ' ';
      append(row[ic]);
    }
    text += '\n';
    if (std::isfinite(x) && std::isfinite(y) && (!logx || x > 0) && (!logy || y > 0)) ++drawable;
  }
  write_text_file(file, text);
  return drawable;
}

}  // namespace fbvv::report
