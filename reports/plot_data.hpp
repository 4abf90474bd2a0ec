// The data of one plotted line: the x and y columns of a series, as the two-column
// whitespace-separated file gnuplot reads (non-finite values as NaN, which gnuplot
// treats as undefined and skips).
#pragma once
#include <cstddef>
#include <filesystem>

#include "results/results.hpp"

namespace fbvv::report {

/// Index of `column` in the series' columns (validated to exist when the result was read).
std::size_t column_index(const results::Series& s, const std::string& column);

/// Writes the line's (x, y) pairs to file; returns how many pairs gnuplot can draw on
/// the plot's axes (both finite, and positive on a log axis).
std::size_t write_line_data(const results::Series& s, const results::PlotLine& line, bool logx,
                            bool logy, const std::filesystem::path& file);

}  // namespace fbvv::report
