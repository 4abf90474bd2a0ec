// The report shows a seed-ensemble metric's spread: its value with the half-width of the
// 95 % Student-t interval and the seed count, in the HTML and Markdown metric tables.
// Reference by hand: seeds {0.19, 0.20, 0.21}: sd 0.01, se 0.01/sqrt(3) = 0.005774,
// t_{0.975,2} = 4.303 (t table) -> half-width 0.02484 ("0.0248" at 3 digits).
#include <gtest/gtest.h>

#include <sstream>

#include "report_fixtures.hpp"
#include "reports/report.hpp"
#include "reports/report_model.hpp"

namespace fbvv::report {
namespace {

using testing::metric;
using testing::ScratchDir;
using testing::simple_case;
using testing::slurp;

TEST(ReportEnsembles, ValueCellShowsTheIntervalAndSeedCount) {
  results::Metric m = metric("u_ms", 0.2, 0.21, 0.1, "m/s");
  EXPECT_EQ(show_metric_value(m), "0.2");  // deterministic: unchanged
  m.samples = {0.19, 0.20, 0.21};
  EXPECT_EQ(show_metric_value(m), "0.2 ± 0.0248 (95 % CI, 3 seeds)");

  ScratchDir tmp;
  results::write_case_result(simple_case("validation/conical_ums", "standard", {m}),
                             tmp.path() / "results" / "standard");
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  generate_report(o, warnings);
  EXPECT_NE(slurp(o.out_dir / "index.html").find("0.2 ± 0.0248 (95 % CI, 3 seeds)"),
            std::string::npos);
  EXPECT_NE(slurp(o.out_dir / "summary.md").find("| u\\_ms | 0.2 ± 0.0248 (95 % CI, 3 seeds) |"),
            std::string::npos)
      << slurp(o.out_dir / "summary.md");
}

}  // namespace
}  // namespace fbvv::report
