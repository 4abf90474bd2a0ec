// Counts and number formats of the report (see report_model.hpp).
#include "reports/report_model.hpp"

#include <cmath>
#include <cstdio>

#include "stats/ensemble_stats.hpp"

namespace fbvv::report {

std::vector<SuiteCount> count_by_suite(const ReportModel& m) {
  std::vector<SuiteCount> out;
  SuiteCount all{"all", 0, 0, 0};
  for (const auto& c : m.cases) {
    SuiteCount* s = nullptr;
    for (auto& e : out)
      if (e.suite == c.result.suite) s = &e;
    if (!s) {
      out.push_back({c.result.suite, 0, 0, 0});
      s = &out.back();
    }
    const bool pass = c.result.verdict() == results::Verdict::pass;
    for (SuiteCount* t : {s, &all}) {
      ++t->cases;
      ++(pass ? t->passed : t->failed);
    }
  }
  out.push_back(all);
  return out;
}

MetricCount count_metrics(const results::CaseResult& r) {
  MetricCount c;
  for (const auto& m : r.metrics) {
    switch (m.verdict()) {
      case results::Verdict::pass:
        ++c.passed;
        break;
      case results::Verdict::fail:
        ++c.failed;
        break;
      case results::Verdict::info:
        ++c.info;
        break;
    }
  }
  return c;
}

namespace {
std::string show(double x, const char* format) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}
}  // namespace

std::string show_value(double x) {
  return show(x, "%.8g");
}
std::string show_tolerance(double x) {
  return show(x, "%.3g");
}

std::string show_metric_value(const results::Metric& m) {
  if (m.samples.size() < 2) return show_value(m.value);
  const stats::Summary s = stats::summarize(m.samples);
  return show_value(m.value) + " ± " + show_tolerance(s.ci95_half_width()) + " (95 % CI, " +
         std::to_string(s.n) + " seeds)";
}

}  // namespace fbvv::report
