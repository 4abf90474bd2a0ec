// The report draws a seed ensemble's mean with its interval (PlotLine style
// "errorbars"): gnuplot's yerrorlines over a data file of x, y and the error column
// exactly; rows with a non-finite error (a point with one seed) are not drawn with a
// bar, and NaN rows do not break the figure.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "report_fixtures.hpp"
#include "reports/report.hpp"

namespace fbvv::report {
namespace {

using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

TEST(ErrorbarsPlot, RendersMeansWithTheirIntervals) {
  ScratchDir tmp;
  results::CaseResult r = testing::simple_case("run", "ens", {testing::metric("a", 1, 1, 0)});
  results::Series s{"dp", {"t [s]", "dP mean [Pa]", "dP ci95 [Pa]"}, {}};
  s.rows = {{0.5, 100.0, 4.0}, {1.0, 97.5, 3.5}, {1.5, 95.0, NAN}, {2.0, NAN, 1.0}};
  r.series.push_back(s);
  results::PlotLine line{"dp", "t [s]", "dP mean [Pa]", "seed mean", "errorbars", "", "", ""};
  line.error = "dP ci95 [Pa]";
  r.plots.push_back({"dp", "Delta P with its 95 % interval", "", "", false, false, {line}});
  results::write_case_result(r, tmp.path() / "results" / "ens");
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  const fs::path old = fs::current_path();
  fs::current_path(tmp.path());
  const auto summary = generate_report(o, warnings);
  fs::current_path(old);
  EXPECT_EQ(summary.figures, 1);
  const fs::path dir = o.out_dir / "figures" / "run" / "ens";
  const std::string gp = slurp(dir / "dp.gp");
  EXPECT_NE(gp.find("using 1:2:3 with yerrorlines linestyle 1 title 'seed mean'"),
            std::string::npos)
      << gp;
  // %.17g of each value, NaN for non-finite ones (plot_data.cpp).
  const std::string expected = "0.5 100 4\n1 97.5 3.5\n1.5 95 NaN\n2 NaN 1\n";
  EXPECT_EQ(slurp(dir / "data" / "dp-1.dat"), expected);
  if (summary.gnuplot_available) {
    EXPECT_EQ(summary.figures_rendered, 1) << warnings.str();
    EXPECT_GT(fs::file_size(dir / "dp.svg"), 1000u);
  }
}

}  // namespace
}  // namespace fbvv::report
