// The data of one plotted line: the x and y columns of a series, as the two-column
// whitespace-separated file gnuplot reads (non-finite values as NaN, which gnuplot
// treats as undefined and skips; circles add the radius and colour columns, maps the
// value column, error bars the error column). A line of more rows than the plot limit is
// decimated so that every figure stays bounded: lines keep the minimum and the maximum
// of each bucket of consecutive rows (peaks stay visible), points and circles every
// k-th row; the figure states it (decimation_note).
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>

#include "results/results.hpp"

namespace fbvv::report {

/// Points written per plotted line at most, and lines per figure at most.
inline constexpr std::size_t max_plot_points_per_line = 20'000;
inline constexpr std::size_t max_plot_lines = 200;

/// Index of `column` in the series' columns (validated to exist when the result was read).
std::size_t column_index(const results::Series& s, const std::string& column);

struct LineData {
  std::size_t drawable = 0;  ///< rows gnuplot can draw on the axes (finite; > 0 on log axes)
  std::size_t rows = 0;      ///< rows of the series
  std::size_t written = 0;   ///< points in the data file
  std::size_t bucket = 1;    ///< rows per bucket (min/max) or stride (every k-th); 1: all
  bool envelope = false;     ///< decimated by the minimum and maximum of each bucket
};

/// Writes the line's points (at most max_points) to file.
LineData write_line_data(const results::Series& s, const results::PlotLine& line, bool logx,
                         bool logy, const std::filesystem::path& file,
                         std::size_t max_points = max_plot_points_per_line);

/// A map's cell width along `column`: the smallest gap between distinct finite values
/// of the column (cell centres of a regular grid), 0 with fewer than two distinct values.
double grid_spacing(const results::Series& s, const std::string& column);

/// "" for a line written whole; else e.g. "min and max of every 100 rows, 20000 of
/// 1000000 rows plotted" or "one row of every 50, 20000 of 1000000 rows plotted".
std::string decimation_note(const LineData& d);

}  // namespace fbvv::report
