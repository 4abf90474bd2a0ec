// What a report shows: every case read from a results folder with its rendered
// figures, and the counts of the summary table. Built by report.cpp, written out by
// html_page.cpp and markdown_page.cpp.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "reports/gnuplot.hpp"
#include "results/results.hpp"

namespace fbvv::report {

struct CaseReport {
  results::CaseResult result;
  std::filesystem::path source_dir;  ///< where metrics.json was read
  std::filesystem::path figure_dir;  ///< relative to the report: figures/<suite>/<case>
  std::string anchor;                ///< HTML id of the case's section
  std::vector<FigureFiles> figures;
};

struct ReportModel {
  std::string title;
  std::string generated_utc;
  std::filesystem::path results_dir;
  std::string figures_note;  ///< set when no figure could be rendered at all (e.g. no gnuplot)
  std::vector<CaseReport> cases;
};

struct SuiteCount {
  std::string suite;
  int cases = 0;
  int passed = 0;
  int failed = 0;
};

struct MetricCount {
  int passed = 0;
  int failed = 0;
  int info = 0;
};

/// Per suite, in order of first appearance; the last entry is the total ("all").
std::vector<SuiteCount> count_by_suite(const ReportModel& m);

MetricCount count_metrics(const results::CaseResult& r);

/// Numbers as shown in the report: values %.8g, tolerances %.3g, "nan"/"inf" spelled out.
std::string show_value(double x);
std::string show_tolerance(double x);

/// A metric's value as the tables show it: show_value, and for a seed ensemble (samples,
/// docs/metrics.md) the half-width of its 95 % Student-t interval and the seed count,
/// "0.1927 ± 0.00526 (95 % CI, 3 seeds)".
std::string show_metric_value(const results::Metric& m);

}  // namespace fbvv::report
