// The HTML page of the report (see html_page.hpp).
#include "reports/html_page.hpp"

#include <fmt/format.h>

#include "reports/escape.hpp"

namespace fbvv::report {
namespace {

std::string h(std::string_view s) {
  return html_escape(s);
}

/// A path relative to the page as a URL: sanitized stems and '/', so only escaping.
std::string href(const std::filesystem::path& p) {
  return h(p.generic_string());
}

std::string verdict_badge(results::Verdict v) {
  const std::string name = results::to_string(v);
  return fmt::format("<span class=\"verdict {0}\">{0}</span>", name);
}

constexpr const char* style = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; margin: 2em auto;
       max-width: 78em; padding: 0 1em; color: #1f2328; line-height: 1.45; }
h1 { border-bottom: 2px solid #d0d7de; padding-bottom: .3em; }
h2 { border-bottom: 1px solid #d0d7de; padding-bottom: .2em; margin-top: 2em; }
h3 { margin-top: 1.5em; }
table { border-collapse: collapse; margin: .8em 0; font-size: .92em; }
th, td { border: 1px solid #d0d7de; padding: .3em .6em; text-align: left; vertical-align: top; }
th { background: #f6f8fa; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.total td { font-weight: 600; background: #f6f8fa; }
.verdict { display: inline-block; padding: .05em .55em; border-radius: 1em; font-weight: 600;
           font-size: .9em; }
.verdict.pass { background: #dafbe1; color: #116329; border: 1px solid #4ac26b; }
.verdict.fail { background: #ffebe9; color: #a40e26; border: 1px solid #ff8182; }
.verdict.info { background: #eaeef2; color: #424a53; border: 1px solid #afb8c1; }
tr.fail td { background: #fff5f5; }
.meta, .note { color: #59636e; font-size: .92em; }
.note.error { color: #a40e26; }
figure { display: inline-block; margin: .8em 1.2em .8em 0; max-width: 100%; }
figure img { max-width: 100%; width: 720px; border: 1px solid #d0d7de; background: white; }
figcaption { font-size: .9em; color: #59636e; }
caption { caption-side: top; text-align: left; font-weight: 600; padding: .3em 0; }
code { background: #f6f8fa; padding: .1em .3em; border-radius: .3em; word-break: break-all; }
.description { white-space: pre-wrap; }
)";

void summary_tables(const ReportModel& m, std::string& s) {
  s += "<h2 id=\"summary\">Summary</h2>\n<table>\n"
       "<tr><th>suite</th><th>cases</th><th>pass</th><th>fail</th></tr>\n";
  const auto counts = count_by_suite(m);
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const auto& c = counts[i];
    const bool total = i + 1 == counts.size();
    s += fmt::format(
        "<tr{}><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
        "<td class=\"num\">{}</td></tr>\n",
        total ? " class=\"total\"" : "", total ? "all suites" : h(c.suite), c.cases, c.passed,
        c.failed);
  }
  s += "</table>\n<table>\n<tr><th>suite</th><th>case</th><th>title</th><th>verdict</th>"
       "<th>metrics pass / fail / info</th><th>wall time [s]</th></tr>\n";
  for (const auto& c : m.cases) {
    const auto& r = c.result;
    const auto n = count_metrics(r);
    s += fmt::format(
        "<tr class=\"{}\"><td>{}</td><td><a href=\"#{}\">{}</a></td><td>{}</td><td>{}</td>"
        "<td class=\"num\">{} / {} / {}</td><td class=\"num\">{}</td></tr>\n",
        results::to_string(r.verdict()), h(r.suite), h(c.anchor), h(r.case_id), h(r.title),
        verdict_badge(r.verdict()), n.passed, n.failed, n.info, show_tolerance(r.wall_time_s));
  }
  s += "</table>\n";
  std::string failing;
  for (const auto& c : m.cases)
    for (const auto& mt : c.result.metrics) {
      if (mt.verdict() != results::Verdict::fail) continue;
      failing += fmt::format(
          "<tr class=\"fail\"><td><a href=\"#{}\">{} / {}</a></td><td><code>{}</code></td>"
          "<td class=\"num\">{}</td><td>{}</td><td class=\"num\">{}</td><td>{} &plusmn;{}"
          "</td></tr>\n",
          h(c.anchor), h(c.result.suite), h(c.result.case_id), h(mt.name), show_metric_value(mt),
          h(mt.unit), mt.reference ? show_value(*mt.reference) : "&mdash;",
          results::to_string(mt.comparison), show_tolerance(mt.allowed()));
    }
  if (!failing.empty())
    s += "<h3>Failing metrics</h3>\n<table>\n<tr><th>case</th><th>metric</th><th>value</th>"
         "<th>unit</th><th>reference</th><th>allowed</th></tr>\n" +
         failing + "</table>\n";
}

void metric_table(const results::CaseResult& r, std::string& s) {
  if (r.metrics.empty()) {
    s += "<p class=\"note error\">This case reported no metric, so it fails.</p>\n";
    return;
  }
  s += "<table>\n<tr><th>metric</th><th>value</th><th>unit</th><th>reference</th>"
       "<th>tol abs</th><th>tol rel</th><th>comparison</th><th>verdict</th>"
       "<th>description</th></tr>\n";
  for (const auto& mt : r.metrics) {
    const auto v = mt.verdict();
    s += fmt::format(
        "<tr class=\"{}\"><td><code>{}</code></td><td class=\"num\">{}</td><td>{}</td>"
        "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
        "<td>{}</td><td>{}</td><td>{}</td></tr>\n",
        results::to_string(v), h(mt.name), show_metric_value(mt), h(mt.unit),
        mt.reference ? show_value(*mt.reference) : "&mdash;", show_tolerance(mt.tol_abs),
        show_tolerance(mt.tol_rel), results::to_string(mt.comparison), verdict_badge(v),
        h(mt.description));
  }
  s += "</table>\n";
}

/// The case's own tables (e.g. a paper's table beside the simulated one), before its metrics.
void case_tables(const results::CaseResult& r, std::string& s) {
  for (const auto& t : r.tables) {
    s += "<table class=\"case-table\">\n<caption>" + h(t.title) + "</caption>\n<tr>";
    for (const auto& c : t.columns) s += "<th>" + h(c) + "</th>";
    s += "</tr>\n";
    for (const auto& row : t.rows) {
      s += "<tr>";
      for (const auto& c : row) s += "<td>" + h(c) + "</td>";
      s += "</tr>\n";
    }
    s += "</table>\n";
    if (!t.note.empty()) s += "<p class=\"note\">" + h(t.note) + "</p>\n";
  }
}

void figures(const ReportModel& m, const CaseReport& c, std::string& s) {
  if (c.figures.empty()) return;
  s += "<h3>Figures</h3>\n";
  if (!m.figures_note.empty())
    s += "<p class=\"note error\">Figures not rendered: " + h(m.figures_note) + "</p>\n";
  for (const auto& f : c.figures) {
    if (!f.rendered) {
      s += fmt::format("<p class=\"note error\">Figure <code>{}</code> not rendered: {}</p>\n",
                       h(f.plot_name), h(f.error));
      continue;
    }
    s += fmt::format(
        "<figure><a href=\"{0}\"><img src=\"{1}\" alt=\"{2}\"></a>"
        "<figcaption>{2} &middot; <a href=\"{0}\">SVG</a> &middot; <a href=\"{1}\">PNG</a>"
        "</figcaption></figure>\n",
        href(f.svg), href(f.png), h(f.title));
  }
}

void provenance(const CaseReport& c, std::string& s) {
  const auto& p = c.result.provenance;
  s += "<details><summary>Provenance</summary>\n<table>\n";
  auto row = [&](const char* k, const std::string& v) {
    s += fmt::format("<tr><th>{}</th><td><code>{}</code></td></tr>\n", k, h(v));
  };
  row("git commit", p.git_commit);
  row("fbvv version", p.fbvv_version);
  row("compiler", p.compiler);
  row("build type", p.build_type);
  row("C++ flags", p.cxx_flags);
  row("date (UTC)", p.date_utc);
  row("host", p.host);
  row("threads", std::to_string(p.threads));
  row("case SHA-256", p.case_sha256);
  row("wall time [s]", show_value(c.result.wall_time_s));
  row("results folder", c.source_dir.string());
  s += "</table>\n</details>\n";
}

}  // namespace

std::string html_page(const ReportModel& m) {
  std::string s;
  s += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  s += "<title>" + h(m.title) + "</title>\n<style>" + style + "</style>\n</head>\n<body>\n";
  s += "<h1>" + h(m.title) + "</h1>\n";
  s += fmt::format("<p class=\"meta\">Generated {} from <code>{}</code>: {} cases.</p>\n",
                   h(m.generated_utc), h(m.results_dir.string()), m.cases.size());
  summary_tables(m, s);
  for (const auto& c : m.cases) {
    const auto& r = c.result;
    s += fmt::format("<section id=\"{}\">\n<h2>{} / {} &mdash; {} {}</h2>\n", h(c.anchor),
                     h(r.suite), h(r.case_id), h(r.title), verdict_badge(r.verdict()));
    if (!r.description.empty()) s += "<p class=\"description\">" + h(r.description) + "</p>\n";
    case_tables(r, s);
    metric_table(r, s);
    figures(m, c, s);
    provenance(c, s);
    s += "</section>\n";
  }
  s += "</body>\n</html>\n";
  return s;
}

}  // namespace fbvv::report
