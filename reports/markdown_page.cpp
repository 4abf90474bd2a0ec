// The Markdown page of the report (see markdown_page.hpp).
#include "reports/markdown_page.hpp"

#include <fmt/format.h>

#include "reports/escape.hpp"

namespace fbvv::report {
namespace {

std::string md(std::string_view s) {
  return markdown_escape(s);
}

std::string verdict_word(results::Verdict v) {
  switch (v) {
    case results::Verdict::pass:
      return "pass";
    case results::Verdict::fail:
      return "**FAIL**";
    case results::Verdict::info:
      return "info";
  }
  return "**FAIL**";
}

}  // namespace

std::string markdown_page(const ReportModel& m) {
  std::string s;
  s += "# " + md(m.title) + "\n\n";
  s += fmt::format("Generated {} from {}: {} cases.\n\n", md(m.generated_utc),
                   md(m.results_dir.string()), m.cases.size());
  s += "## Summary\n\n| suite | cases | pass | fail |\n|---|---:|---:|---:|\n";
  const auto counts = count_by_suite(m);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const auto& c = counts[i];
    const bool total = i + 1 == counts.size();
    s += fmt::format("| {} | {} | {} | {} |\n", total ? "**all suites**" : md(c.suite), c.cases,
                     c.passed, c.failed);
  }
  s += "\n| suite | case | title | verdict | metrics pass / fail / info | wall time [s] |\n"
       "|---|---|---|---|---:|---:|\n";
  for (const auto& c : m.cases) {
    const auto& r = c.result;
    const auto n = count_metrics(r);
    s += fmt::format("| {} | {} | {} | {} | {} / {} / {} | {} |\n", md(r.suite), md(r.case_id),
                     md(r.title), verdict_word(r.verdict()), n.passed, n.failed, n.info,
                     show_tolerance(r.wall_time_s));
  }
  std::string failing;
  for (const auto& c : m.cases)
    for (const auto& mt : c.result.metrics)
      if (mt.verdict() == results::Verdict::fail)
        failing += fmt::format("| {} / {} | {} | {} | {} | {} | {} ±{} |\n", md(c.result.suite),
                               md(c.result.case_id), md(mt.name), show_metric_value(mt),
                               md(mt.unit), mt.reference ? show_value(*mt.reference) : "—",
                               results::to_string(mt.comparison), show_tolerance(mt.allowed()));
  if (!failing.empty())
    s += "\n### Failing metrics\n\n| case | metric | value | unit | reference | allowed |\n"
         "|---|---|---:|---|---:|---|\n" +
         failing;
  if (!m.figures_note.empty()) s += "\nFigures not rendered: " + md(m.figures_note) + "\n";

  for (const auto& c : m.cases) {
    const auto& r = c.result;
    s += fmt::format("\n## {} / {} — {} ({})\n\n", md(r.suite), md(r.case_id), md(r.title),
                     verdict_word(r.verdict()));
    if (!r.description.empty()) s += markdown_escape(r.description, true) + "\n\n";
    for (const auto& t : r.tables) {
      s += "**" + md(t.title) + "**\n\n|";
      for (const auto& col : t.columns) s += " " + md(col) + " |";
      s += "\n|";
      for (std::size_t i = 0; i < t.columns.size(); ++i) s += "---|";
      s += "\n";
      for (const auto& row : t.rows) {
        s += "|";
        for (const auto& cell : row) s += " " + md(cell) + " |";
        s += "\n";
      }
      s += t.note.empty() ? "\n" : "\n" + md(t.note) + "\n\n";
    }
    if (r.metrics.empty()) {
      s += "This case reported no metric, so it fails.\n";
    } else {
      s += "| metric | value | unit | reference | tol abs | tol rel | comparison | verdict | "
           "description |\n|---|---:|---|---:|---:|---:|---|---|---|\n";
      for (const auto& mt : r.metrics)
        s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", md(mt.name),
                         show_metric_value(mt), md(mt.unit),
                         mt.reference ? show_value(*mt.reference) : "—", show_tolerance(mt.tol_abs),
                         show_tolerance(mt.tol_rel), results::to_string(mt.comparison),
                         verdict_word(mt.verdict()), md(mt.description));
    }
    for (const auto& f : c.figures) {
      if (f.rendered)
        s += fmt::format("\n![{}]({})\n\n[SVG]({})\n", md(f.title), f.png.generic_string(),
                         f.svg.generic_string());
      else
        s += fmt::format("\nFigure {} not rendered: {}\n", md(f.plot_name), md(f.error));
    }
    const auto& p = r.provenance;
    s += fmt::format(
        "\nProvenance: commit {}, fbvv {}, {} ({}), flags {}, {} on {}, {} threads, case "
        "SHA-256 {}.\n",
        md(p.git_commit), md(p.fbvv_version), md(p.compiler), md(p.build_type), md(p.cxx_flags),
        md(p.date_utc), md(p.host), p.threads, md(p.case_sha256));
  }
  return s;
}

}  // namespace fbvv::report
