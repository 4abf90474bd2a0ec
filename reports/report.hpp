// `fbvv report`: reads every case result below a folder (results/results.hpp) and
// writes a report folder: index.html, summary.md and figures/<suite>/<case>/<plot>.
// {png,svg} rendered by gnuplot. It knows nothing of particular cases.
#pragma once
#include <filesystem>
#include <iosfwd>
#include <string>

namespace fbvv::report {

struct ReportOptions {
  std::filesystem::path results_dir = "out/results";
  std::filesystem::path out_dir = "out/report";
  std::string title = "fbvv verification and validation report";
};

struct ReportSummary {
  std::filesystem::path index_html;
  std::filesystem::path summary_md;
  int cases = 0;
  int cases_passed = 0;
  int cases_failed = 0;
  int figures = 0;           ///< plots in the results
  int figures_rendered = 0;  ///< of which gnuplot produced PNG and SVG
  bool gnuplot_available = true;
};

/// Writes the report. Throws InputError for a missing or empty results folder or a
/// malformed result. A figure that cannot be rendered is noted in the pages and in
/// `warnings`, not thrown.
ReportSummary generate_report(const ReportOptions& options, std::ostream& warnings);

}  // namespace fbvv::report
