// The report's heat maps (PlotLine style "map", reports/gnuplot.cpp): an r-z field
// renders as one filled box per cell with a colour bar labelled with the value column
// over [0, max], equal axes, an outline line drawn on top; the data file holds x y value
// exactly; hostile map series (NaN rows, an empty series, a single cell, infinite and
// negative values) do not crash the report.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>
#include <sstream>

#include "report_fixtures.hpp"
#include "reports/report.hpp"

namespace fbvv::report {
namespace {

using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

ReportSummary report_in(const fs::path& cwd, const ReportOptions& o, std::ostream& warnings) {
  const fs::path old = fs::current_path();
  fs::current_path(cwd);
  try {
    ReportSummary s = generate_report(o, warnings);
    fs::current_path(old);
    return s;
  } catch (...) {
    fs::current_path(old);
    throw;
  }
}

results::Plot map_plot(const std::string& name, const std::string& series) {
  return {name,
          "Solid fraction",
          "r [m]",
          "y [m]",
          false,
          false,
          {{series, "r [m]", "y [m]", "solid fraction", "map", "", "", "solid_fraction [1]"},
           {"outline", "r [m]", "y [m]", "vessel", "lines"}}};
}

results::Series map_series(const std::string& name) {
  return {name, {"r [m]", "y [m]", "solid_fraction [1]"}, {}};
}

TEST(MapPlot, RendersAHeatMapWithColourBarAndOutline) {
  ScratchDir tmp;
  results::CaseResult r = testing::simple_case("run", "cone", {testing::metric("a", 1, 1, 0)});
  results::Series m = map_series("solid_fraction_u0.3_up");
  // A 4 x 6 grid of 1.5 mm x 2 mm cells, a cone-shaped open region (rows outside omitted).
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 4; ++i) {
      const double r_c = (i + 0.5) * 1.5e-3, y_c = (j + 0.5) * 2e-3;
      if (r_c > 3e-3 + 0.5 * y_c) continue;
      m.rows.push_back({r_c, y_c, j < 2 ? 0.55 : 0.05 * i});
    }
  r.series.push_back(m);
  r.series.push_back({"outline",
                      {"r [m]", "y [m]"},
                      {{0, 12e-3}, {0, 0}, {3e-3, 0}, {6e-3, 6e-3}, {6e-3, 12e-3}}});
  r.plots.push_back(map_plot("solid_fraction_u0.3_up", m.name));
  results::write_case_result(r, tmp.path() / "results" / "cone");
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  const auto summary = report_in(tmp.path(), o, warnings);
  ASSERT_EQ(summary.figures_rendered, 1) << warnings.str();
  const fs::path dir = o.out_dir / "figures" / "run" / "cone";
  EXPECT_GT(fs::file_size(dir / "solid_fraction_u0.3_up.png"), 1000u);
  EXPECT_GT(fs::file_size(dir / "solid_fraction_u0.3_up.svg"), 1000u);
  const std::string gp = slurp(dir / "solid_fraction_u0.3_up.gp");
  EXPECT_NE(gp.find("set size ratio -1"), std::string::npos) << gp;  // equal axes
  EXPECT_NE(gp.find("set cbrange [0:0.55000000000000004]"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set cblabel 'solid_fraction [1]'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set colorbox"), std::string::npos) << gp;
  // The y range ends at twice the top of the occupied cells (value >= 2 % of the largest:
  // the top row's cells at i >= 1, top 12 mm): 24 mm.
  const std::regex yrange(R"(set yrange \[\*:([-+.0-9eE]+)\])");
  std::smatch top;
  ASSERT_TRUE(std::regex_search(gp, top, yrange)) << gp;
  EXPECT_NEAR(std::stod(top[1].str()), 24e-3, 1e-15);
  // One box per cell: half widths 0.75 mm and 1 mm (from differences of the centres:
  // to rounding); the outline after (on top).
  const std::regex boxes(R"(using 1:2:\(([-+.0-9eE]+)\):\(([-+.0-9eE]+)\):3 with boxxyerror)");
  std::smatch hit;
  ASSERT_TRUE(std::regex_search(gp, hit, boxes)) << gp;
  EXPECT_NEAR(std::stod(hit[1].str()), 0.75e-3, 1e-15);
  EXPECT_NEAR(std::stod(hit[2].str()), 1e-3, 1e-15);
  const auto box = static_cast<std::size_t>(hit.position(0));
  const auto outline = gp.find("with lines", box);
  EXPECT_NE(outline, std::string::npos) << gp;
  const std::string data = slurp(dir / "data" / "solid_fraction_u0.3_up-1.dat");
  std::string expected;
  for (const auto& row : m.rows) {
    char line[120];
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", row[0], row[1], row[2]);
    expected += line;
  }
  EXPECT_EQ(data, expected);
}

TEST(MapPlot, HostileMapSeriesDoNotCrashTheReport) {
  ScratchDir tmp;
  results::CaseResult r = testing::simple_case("run", "hostile", {testing::metric("a", 1, 1, 0)});
  r.series.push_back({"outline", {"r [m]", "y [m]"}, {{0, 0}, {1, 1}}});
  results::Series empty = map_series("empty");
  results::Series nans = map_series("nans");
  nans.rows = {{nan, 0, 0.5}, {0, nan, 0.5}, {1, 1, nan}};
  results::Series mixed = map_series("mixed");  // NaN, inf and negative values among cells
  mixed.rows = {
      {0.5, 0.5, 0.2}, {1.5, 0.5, nan}, {0.5, 1.5, HUGE_VAL}, {1.5, 1.5, -0.3}, {nan, nan, nan}};
  results::Series single = map_series("single");
  single.rows = {{0.5, 0.5, 0.0}};  // one cell, zero value: unit cells, range [0, 1]
  for (const auto* s : {&empty, &nans, &mixed, &single}) {
    r.series.push_back(*s);
    r.plots.push_back(map_plot("map_" + s->name, s->name));
  }
  results::write_case_result(r, tmp.path() / "results" / "hostile");
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  ReportSummary summary;
  ASSERT_NO_THROW(summary = report_in(tmp.path(), o, warnings));
  EXPECT_EQ(summary.figures, 4);
  // The outline keeps every figure drawable; each map renders or is noted, never fatal.
  EXPECT_EQ(summary.figures_rendered, 4) << warnings.str();
  const fs::path dir = o.out_dir / "figures" / "run" / "hostile";
  EXPECT_NE(slurp(dir / "map_single.gp").find("set cbrange [0:1]"), std::string::npos);
  EXPECT_NE(slurp(dir / "map_mixed.gp").find("set cbrange [0:0.20000000000000001]"),
            std::string::npos);
  EXPECT_NE(slurp(dir / "map_single.gp").find("(0.5):(0.5):3 with boxxyerror"), std::string::npos);
}

}  // namespace
}  // namespace fbvv::report
