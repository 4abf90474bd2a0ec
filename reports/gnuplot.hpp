// Figures with gnuplot: a script per plot (PNG and SVG of the same figure), run as
// `gnuplot -d <script>` without a shell. Every text from a result enters the script
// only as a quoted string expression (escape.hpp: gnuplot_string), every path is
// absolute and built from sanitized stems, so no result can make gnuplot run a
// command, read a pipe or write outside the report folder.
#pragma once
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "results/results.hpp"

namespace fbvv::report {

/// What the script needs: the plot (labels resolved), one data file per line, outputs.
struct PlotScript {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  bool logx = false;
  bool logy = false;
  struct Line {
    std::filesystem::path data_file;  ///< absolute; two columns x y
    std::string title;
    std::string style;  ///< lines | points | linespoints | circles | map | errorbars
    /// map: half the cell size along x and y (axis units), each box centred on its row
    double half_cell_x = 0, half_cell_y = 0;
  };
  std::vector<Line> lines;
  /// With map lines: the top of the occupied cells (value >= 2 % of the largest) [axis
  /// units]; the figure's y range ends at twice it (at least four cells above), so a
  /// shallow bed in a tall vessel is not a strip at the bottom. NaN: autoscale.
  double map_occupied_top = std::numeric_limits<double>::quiet_NaN();
  /// With map lines: the colour bar's label (the value column) and its range [0, max]
  /// (max <= 0 or non-finite: [0, 1]).
  std::string colorbar_label;
  double colorbar_max = 0;
  std::filesystem::path png;              ///< absolute
  std::filesystem::path svg;              ///< absolute
  std::string png_terminal = "pngcairo";  ///< "pngcairo" or "png"
};

/// The gnuplot commands drawing `p` into p.png and p.svg.
std::string gnuplot_script(const PlotScript& p);

/// Axis labels and legend titles for a plot: the plot's own, or else the column
/// names (which carry the units, e.g. "t [s]").
PlotScript resolve_labels(const results::Plot& plot);

/// The PNG terminal gnuplot offers ("pngcairo", else "png"), or nullopt with `why`
/// when gnuplot cannot be run. `scratch` is a folder for the probe's log.
std::optional<std::string> detect_png_terminal(const std::filesystem::path& scratch,
                                               std::string& why);

struct FigureFiles {
  std::string plot_name;
  std::string title;
  std::filesystem::path png;  ///< relative to the report folder
  std::filesystem::path svg;  ///< relative to the report folder
  bool rendered = false;
  std::string error;  ///< why it was not rendered
};

/// Renders one plot of a case into out_dir/figure_dir/<stem>.{png,svg} (with its
/// script <stem>.gp, log <stem>.log and data in data/). figure_dir is relative.
FigureFiles render_plot(const results::CaseResult& result, const results::Plot& plot,
                        const std::filesystem::path& out_dir,
                        const std::filesystem::path& figure_dir, const std::string& stem,
                        const std::string& png_terminal);

}  // namespace fbvv::report
