// The data file of one plotted line (see plot_data.hpp).
#include "reports/plot_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/error.hpp"
#include "reports/text_file.hpp"

namespace fbvv::report {

std::size_t column_index(const results::Series& s, const std::string& column) {
  for (std::size_t c = 0; c < s.columns.size(); ++c)
    if (s.columns[c] == column) return c;
  throw InputError("series '" + s.name + "' has no column '" + column + "'");
}

LineData write_line_data(const results::Series& s, const results::PlotLine& line, bool logx,
                         bool logy, const std::filesystem::path& file, std::size_t max_points) {
  const std::size_t ix = column_index(s, line.x);
  const std::size_t iy = column_index(s, line.y);
  const bool circles = line.style == "circles";
  const std::size_t ir = circles ? column_index(s, line.radius) : 0;
  const std::size_t ic = circles ? column_index(s, line.color) : 0;
  const bool map = line.style == "map";  // a third column: the cell's value
  const std::size_t iv = map ? column_index(s, line.value) : 0;
  const bool bars = line.style == "errorbars";  // a third column: the bar's half-length
  const std::size_t ie = bars ? column_index(s, line.error) : 0;
  max_points = std::max<std::size_t>(max_points, 2);

  LineData d;
  d.rows = s.rows.size();
  auto drawable = [&](const std::vector<double>& row) {
    const double x = row[ix], y = row[iy];
    return std::isfinite(x) && std::isfinite(y) && (!logx || x > 0) && (!logy || y > 0) &&
           (!map || std::isfinite(row[iv])) && (!bars || std::isfinite(row[ie]));
  };
  for (const auto& row : s.rows) d.drawable += drawable(row);

  std::string text;
  text.reserve(std::min(d.rows, max_points) * 48);
  char buf[32];
  auto append = [&](double v) {
    if (std::isfinite(v)) {
      std::snprintf(buf, sizeof buf, "%.17g", v);
      text += buf;
    } else {
      text += "NaN";
    }
  };
  auto emit = [&](const std::vector<double>& row) {
    append(row[ix]);
    text += ' ';
    append(row[iy]);
    if (circles) {
      text += ' ';
      append(row[ir]);
      text += ' ';
      append(row[ic]);
    }
    if (map) {
      text += ' ';
      append(row[iv]);
    }
    if (bars) {
      text += ' ';
      append(row[ie]);
    }
    text += '\n';
    ++d.written;
  };

  const bool connected = line.style == "lines" || line.style == "linespoints";
  if (d.rows <= max_points) {
    for (const auto& row : s.rows) emit(row);
  } else if (connected) {
    // Buckets of consecutive rows; each gives its lowest and highest drawable point in
    // row order, or a gap (NaN) when it has none.
    d.envelope = true;
    const std::size_t buckets = max_points / 2;
    d.bucket = (d.rows + buckets - 1) / buckets;
    for (std::size_t start = 0; start < d.rows; start += d.bucket) {
      const std::size_t end = std::min(d.rows, start + d.bucket);
      std::size_t lo = end, hi = end;
      for (std::size_t i = start; i < end; ++i) {
        if (!drawable(s.rows[i])) continue;
        if (lo == end || s.rows[i][iy] < s.rows[lo][iy]) lo = i;
        if (hi == end || s.rows[i][iy] > s.rows[hi][iy]) hi = i;
      }
      if (lo == end) {
        text += "NaN NaN\n";
        ++d.written;
        continue;
      }
      emit(s.rows[std::min(lo, hi)]);
      if (lo != hi) emit(s.rows[std::max(lo, hi)]);
    }
  } else {
    d.bucket = (d.rows + max_points - 1) / max_points;
    for (std::size_t i = 0; i < d.rows; i += d.bucket) emit(s.rows[i]);
  }
  write_text_file(file, text);
  return d;
}

double grid_spacing(const results::Series& s, const std::string& column) {
  std::vector<double> v;
  v.reserve(s.rows.size());
  const std::size_t ic = column_index(s, column);
  for (const auto& row : s.rows)
    if (std::isfinite(row[ic])) v.push_back(row[ic]);
  std::sort(v.begin(), v.end());
  if (v.size() < 2) return 0;
  // Values closer than 1e-9 of the range are one grid line (centres written in decimal).
  const double same = 1e-9 * (v.back() - v.front());
  double gap = 0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double d = v[k] - v[k - 1];
    if (d > same && (gap == 0 || d < gap)) gap = d;
  }
  return std::isfinite(gap) ? gap : 0;
}

std::string decimation_note(const LineData& d) {
  if (d.bucket <= 1) return {};
  if (d.envelope)
    return fmt::format("min and max of every {} rows, {} of {} rows plotted", d.bucket, d.written,
                       d.rows);
  return fmt::format("one row of every {}, {} of {} rows plotted", d.bucket, d.written, d.rows);
}

}  // namespace fbvv::report
