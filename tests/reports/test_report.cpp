// generate_report: pages and figures from a results folder; hostile strings run no
// command, stay inside the report folder and show escaped; bad input is an InputError.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "common/error.hpp"
#include "report_fixtures.hpp"
#include "reports/report.hpp"

namespace fbvv::report {
namespace {

using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

/// Runs the report with the working directory inside the scratch folder, so markers
/// that a relative `touch` would create land there.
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

TEST(Report, HostileResultsRunNothingAndShowEscaped) {
  ScratchDir tmp;
  const auto markers = testing::write_hostile_results(tmp.path() / "results", tmp.path());
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  o.title = "Report <b>&'\"";
  std::ostringstream warnings;
  const ReportSummary s = report_in(tmp.path(), o, warnings);

  EXPECT_EQ(testing::existing_markers(markers, tmp.path()), "");
  EXPECT_EQ(s.cases, 2);
  EXPECT_EQ(s.cases_failed, 1);  // the hostile case has a failing metric
  EXPECT_EQ(s.cases_passed, 1);
  EXPECT_EQ(s.figures, 2);
  EXPECT_EQ(s.figures_rendered, 2) << warnings.str();
  EXPECT_EQ(s.index_html, o.out_dir / "index.html");

  // Nothing outside out/ and results/ (plus the markers' absence checked above).
  for (const auto& e : fs::directory_iterator(tmp.path())) {
    const auto name = e.path().filename().string();
    EXPECT_TRUE(name == "results" || name == "out") << name;
  }
  // Every generated file lies below out/ once symlinks and ".." are resolved.
  const std::string out_prefix = fs::canonical(o.out_dir).string() + "/";
  std::size_t pngs = 0, svgs = 0;
  for (const auto& e : fs::recursive_directory_iterator(o.out_dir)) {
    EXPECT_EQ(fs::canonical(e.path()).string().rfind(out_prefix, 0), 0u) << e.path();
    if (e.path().extension() == ".png" && fs::file_size(e.path()) > 1000) ++pngs;
    if (e.path().extension() == ".svg" && fs::file_size(e.path()) > 1000) ++svgs;
  }
  EXPECT_EQ(pngs, 2u);
  EXPECT_EQ(svgs, 2u);

  const std::string html = slurp(o.out_dir / "index.html");
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_EQ(html.find("<b>desc"), std::string::npos);
  EXPECT_EQ(html.find("<i>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(&#39;t&#39;)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos);
  EXPECT_NE(html.find("c&#39;; system(&quot;touch pwned-case&quot;) #`touch pwned-case` "
                      "&lt;b&gt;&amp;amp;"),
            std::string::npos);
  EXPECT_NE(html.find("<title>Report &lt;b&gt;&amp;&#39;&quot;</title>"), std::string::npos);
  EXPECT_NE(html.find("class=\"verdict fail\""), std::string::npos);
  EXPECT_NE(html.find("class=\"verdict pass\""), std::string::npos);
  EXPECT_NE(html.find("<h3>Failing metrics</h3>"), std::string::npos);
  EXPECT_NE(html.find("<code>failing|metric</code>"), std::string::npos);
  // Figures are linked with sanitized, relative paths.
  EXPECT_NE(html.find("figures/verification/_../_../a_touch_"), std::string::npos);
  EXPECT_NE(html.find("/_..plot__touch_pwned-plot___q_.png"), std::string::npos);

  const std::string md = slurp(o.out_dir / "summary.md");
  EXPECT_EQ(md.find("<script>"), std::string::npos);
  EXPECT_EQ(md.find('`'), std::string::npos);
  EXPECT_NE(md.find("&lt;script&gt;"), std::string::npos);
  EXPECT_NE(md.find("m&#96;touch pwned-metric&#96;'\"&lt;i&gt;&#124;"), std::string::npos) << md;
  // Every table row has exactly as many cell separators as its header.
  std::istringstream lines(md);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| metric |", 0) == 0) {
      EXPECT_EQ(std::count(line.begin(), line.end(), '|'), 10);
      std::getline(lines, line);  // the |---| line
      while (std::getline(lines, line) && !line.empty())
        EXPECT_EQ(std::count(line.begin(), line.end(), '|'), 10) << line;
    }
  }
}

/// The script with the contents of '...' and "..." removed (gnuplot's own lexing of
/// strings without escapes, which is all the generator emits).
std::string without_quoted_strings(const std::string& gp) {
  std::string code;
  char quote = 0;
  for (char c : gp) {
    if (quote) {
      if (c == quote) quote = 0;
      if (c == '\n') code += c;  // a string never spans lines; keep the line structure
    } else if (c == '\'' || c == '"') {
      quote = c;
      code += "<str>";
    } else {
      code += c;
    }
  }
  return code;
}

TEST(Report, FigureScriptsQuoteEverything) {
  ScratchDir tmp;
  testing::write_hostile_results(tmp.path() / "results", tmp.path());
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  report_in(tmp.path(), o, warnings);
  std::size_t scripts = 0;
  for (const auto& e : fs::recursive_directory_iterator(o.out_dir)) {
    if (e.path().extension() != ".gp") continue;
    ++scripts;
    const std::string gp = slurp(e.path());
    EXPECT_EQ(gp.find('`'), std::string::npos) << e.path();
    // What gnuplot sees as commands, i.e. the script without its quoted strings, holds
    // none of the injected text, and no line is a shell escape ('!').
    const std::string code = without_quoted_strings(gp);
    EXPECT_EQ(code.find("system"), std::string::npos) << code;
    EXPECT_EQ(code.find("touch"), std::string::npos) << code;
    EXPECT_EQ(code.find("\n!"), std::string::npos) << code;
    EXPECT_NE(code.find("set terminal svg"), std::string::npos);
    EXPECT_NE(code.find("set grid"), std::string::npos);
    EXPECT_NE(code.find("set key"), std::string::npos);
  }
  EXPECT_EQ(scripts, 2u);
}

TEST(Report, LogAxesAndLabelsFollowThePlot) {
  ScratchDir tmp;
  results::CaseResult r =
      testing::simple_case("verification", "conv", {testing::metric("a", 1, 1, 0)});
  results::Series s;
  s.name = "convergence";
  s.columns = {"dt [s]", "error [1]"};
  for (double dt : {1e-3, 5e-4, 2.5e-4}) s.rows.push_back({dt, dt * dt});
  r.series.push_back(s);
  results::Plot p;
  p.name = "order";
  p.title = "Observed order";
  p.logx = p.logy = true;
  p.lines.push_back({"convergence", "dt [s]", "error [1]", "DEM", "linespoints"});
  r.plots.push_back(p);
  results::write_case_result(r, tmp.path() / "results" / "conv");
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  const auto summary = report_in(tmp.path(), o, warnings);
  EXPECT_EQ(summary.figures_rendered, 1) << warnings.str();
  const std::string gp = slurp(o.out_dir / "figures" / "verification" / "conv" / "order.gp");
  EXPECT_NE(gp.find("set logscale x 10"), std::string::npos);
  EXPECT_NE(gp.find("set logscale y 10"), std::string::npos);
  EXPECT_NE(gp.find("set title 'Observed order'"), std::string::npos);
  EXPECT_NE(gp.find("set xlabel 'dt [s]'"), std::string::npos);     // from the column
  EXPECT_NE(gp.find("set ylabel 'error [1]'"), std::string::npos);  // single y column
  EXPECT_NE(gp.find("with linespoints"), std::string::npos);
  EXPECT_NE(gp.find("title 'DEM'"), std::string::npos);
  const std::string data =
      slurp(o.out_dir / "figures" / "verification" / "conv" / "data" / "order-1.dat");
  std::string expected;
  for (const auto& row : s.rows) {
    char line[80];
    std::snprintf(line, sizeof line, "%.17g %.17g\n", row[0], row[1]);
    expected += line;
  }
  EXPECT_EQ(data, expected);  // exact: the figure shows the stored doubles
}

TEST(Report, UndrawablePlotIsNotedNotFatal) {
  ScratchDir tmp;
  results::CaseResult r =
      testing::simple_case("verification", "nanplot", {testing::metric("a", 1, 1, 0)});
  results::Series s;
  s.name = "bad";
  s.columns = {"x", "y"};
  s.rows = {{1.0, std::nan("")}, {2.0, -1.0}};
  r.series.push_back(s);
  results::Plot p;
  p.name = "empty";
  p.logy = true;
  p.lines.push_back({"bad", "x", "y", "", "lines"});
  r.plots.push_back(p);
  results::write_case_result(r, tmp.path() / "results" / "c");
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  const auto summary = report_in(tmp.path(), o, warnings);
  EXPECT_EQ(summary.figures, 1);
  EXPECT_EQ(summary.figures_rendered, 0);
  EXPECT_NE(warnings.str().find("not rendered: no point to draw"), std::string::npos);
  EXPECT_NE(slurp(o.out_dir / "index.html").find("Figure <code>empty</code> not rendered"),
            std::string::npos);
}

TEST(Report, WithoutGnuplotThePagesAreStillWritten) {
  ScratchDir tmp;
  testing::write_hostile_results(tmp.path() / "results", tmp.path());
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path ? old_path : "";
  fs::create_directories(tmp.path() / "empty-bin");
  ::setenv("PATH", (tmp.path() / "empty-bin").c_str(), 1);
  std::ostringstream warnings;
  ReportSummary s;
  try {
    s = report_in(tmp.path(), o, warnings);
  } catch (...) {
    ::setenv("PATH", saved.c_str(), 1);
    throw;
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(s.gnuplot_available);
  EXPECT_EQ(s.figures, 2);
  EXPECT_EQ(s.figures_rendered, 0);
  EXPECT_NE(warnings.str().find("no figures"), std::string::npos) << warnings.str();
  EXPECT_NE(slurp(o.out_dir / "index.html").find("Figures not rendered"), std::string::npos);
  EXPECT_TRUE(fs::exists(o.out_dir / "summary.md"));
}

TEST(Report, CaseTablesShowEscapedBeforeTheMetrics) {
  ScratchDir tmp;
  auto r = testing::simple_case("validation/demo", "tables", {testing::metric("m", 1, 1, 0.1)});
  r.tables.push_back({"table7",
                      "Table 7 <b>simulated</b>",
                      {"h0 [cm]", "u_ms | error"},
                      {{"1.2", "0.43 <script>x</script>"}, {"4.8", "a|b"}},
                      "note & more"});
  results::write_case_result(r, tmp.path() / "results" / "tables");
  ReportOptions o;
  o.results_dir = tmp.path() / "results";
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  report_in(tmp.path(), o, warnings);
  const std::string html = slurp(o.out_dir / "index.html");
  EXPECT_EQ(html.find("<script>x"), std::string::npos);
  EXPECT_NE(html.find("<caption>Table 7 &lt;b&gt;simulated&lt;/b&gt;</caption>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>0.43 &lt;script&gt;x&lt;/script&gt;</td>"), std::string::npos);
  EXPECT_NE(html.find("note &amp; more"), std::string::npos);
  EXPECT_LT(html.find("case-table"), html.find("<th>metric</th><th>value</th>"));
  // Markdown: every row of the table has as many separators as its header (3).
  const std::string md = slurp(o.out_dir / "summary.md");
  const auto at = md.find("| h0 \\[cm\\] |");
  ASSERT_NE(at, std::string::npos) << md;
  std::istringstream lines(md.substr(at));
  std::string line;
  for (int i = 0; i < 4 && std::getline(lines, line); ++i)
    EXPECT_EQ(std::count(line.begin(), line.end(), '|'), 3) << line;
}

TEST(Report, BadInputIsAnInputError) {
  ScratchDir tmp;
  ReportOptions o;
  o.out_dir = tmp.path() / "out";
  std::ostringstream warnings;
  o.results_dir = tmp.path() / "missing";
  EXPECT_THROW(generate_report(o, warnings), InputError);
  o.results_dir = tmp.path();
  EXPECT_THROW(generate_report(o, warnings), InputError);  // no metrics.json anywhere
  fs::create_directories(tmp.path() / "r" / "c");
  testing::spit(tmp.path() / "r" / "c" / "metrics.json", "{\"schema\": 1}");
  o.results_dir = tmp.path() / "r";
  try {
    generate_report(o, warnings);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.json: key 'schema'"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(o.out_dir / "index.html"));
}

}  // namespace
}  // namespace fbvv::report
