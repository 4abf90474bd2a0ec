// `fbvv report` (see report.hpp): load, render figures, write the pages.
#include "reports/report.hpp"

#include <algorithm>
#include <ctime>
#include <optional>
#include <ostream>
#include <set>
#include <tuple>

#include "common/error.hpp"
#include "reports/escape.hpp"
#include "reports/html_page.hpp"
#include "reports/markdown_page.hpp"
#include "reports/report_model.hpp"
#include "reports/text_file.hpp"
#include "results/atomic_dir.hpp"

namespace fbvv::report {
namespace fs = std::filesystem;

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

/// `wanted`, or wanted-2, wanted-3, ... : the first not yet in `taken`.
std::string unique_name(const std::string& wanted, std::set<std::string>& taken) {
  std::string name = wanted;
  for (int k = 2; !taken.insert(name).second; ++k) name = wanted + "-" + std::to_string(k);
  return name;
}

/// figures/<suite parts>/<case>, each part a sanitized stem (results are untrusted).
fs::path figure_dir_for(const results::CaseResult& r, std::set<std::string>& taken) {
  fs::path suite;
  std::string part;
  for (char ch : r.suite + "/") {
    if (ch == '/') {
      if (!part.empty()) suite /= safe_file_stem(part);
      part.clear();
    } else {
      part += ch;
    }
  }
  const std::string dir = (fs::path("figures") / suite / safe_file_stem(r.case_id)).string();
  return unique_name(dir, taken);
}

}  // namespace

ReportSummary generate_report(const ReportOptions& options, std::ostream& warnings) {
  ReportModel model;
  model.title = options.title;
  model.generated_utc = utc_now();
  model.results_dir = options.results_dir;

  // Staging folders of killed fbvv processes (name and marker, results/atomic_dir.hpp)
  // are removed; find_case_dirs skips any staging folder.
  std::error_code stale_ec;
  if (std::filesystem::is_directory(options.results_dir, stale_ec))
    for (const auto& stale : results::remove_stale_staging(options.results_dir, true))
      warnings << "fbvv report: removed the staging folder of a killed fbvv process: "
               << terminal_safe(stale.string()) << "\n";
  const auto dirs = results::find_case_dirs(options.results_dir);
  if (dirs.empty())
    throw InputError("no case results (metrics.json) below '" + options.results_dir.string() + "'");
  for (const auto& dir : dirs) {
    CaseReport c;
    c.result = results::read_case_result(dir);
    c.source_dir = dir;
    model.cases.push_back(std::move(c));
  }
  // Suites together, cases by id; folder order only breaks ties.
  std::stable_sort(model.cases.begin(), model.cases.end(),
                   [](const CaseReport& a, const CaseReport& b) {
                     return std::tie(a.result.suite, a.result.case_id) <
                            std::tie(b.result.suite, b.result.case_id);
                   });
  std::set<std::string> taken_dirs;
  for (std::size_t i = 0; i < model.cases.size(); ++i) {
    model.cases[i].figure_dir = figure_dir_for(model.cases[i].result, taken_dirs);
    model.cases[i].anchor = "case-" + std::to_string(i + 1);
  }

  const fs::path out = options.out_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
    throw InputError("cannot create the report folder '" + out.string() + "'");

  ReportSummary summary;
  std::optional<std::string> png_terminal;
  bool probed = false;
  for (auto& c : model.cases) {
    std::set<std::string> taken_stems;
    for (const auto& plot : c.result.plots) {
      ++summary.figures;
      if (!probed) {
        probed = true;
        std::string why;
        png_terminal = detect_png_terminal(out, why);
        if (!png_terminal) {
          model.figures_note = why;
          summary.gnuplot_available = false;
          warnings << "fbvv report: warning: no figures: " << terminal_safe(why) << "\n";
        }
      }
      const std::string stem = unique_name(safe_file_stem(plot.name), taken_stems);
      if (!png_terminal) {
        FigureFiles f;
        f.plot_name = plot.name;
        f.title = plot.title.empty() ? plot.name : plot.title;
        f.error = "gnuplot is not available";
        c.figures.push_back(std::move(f));
        continue;
      }
      FigureFiles f = render_plot(c.result, plot, out, c.figure_dir, stem, *png_terminal);
      if (f.rendered)
        ++summary.figures_rendered;
      else
        warnings << "fbvv report: warning: " << terminal_safe(c.result.suite) << "/"
                 << terminal_safe(c.result.case_id) << " plot '" << terminal_safe(plot.name)
                 << "' not rendered: " << terminal_safe(f.error) << "\n";
      c.figures.push_back(std::move(f));
    }
  }

  summary.index_html = out / "index.html";
  summary.summary_md = out / "summary.md";
  write_text_file(summary.index_html, html_page(model));
  write_text_file(summary.summary_md, markdown_page(model));
  for (const auto& c : model.cases) {
    ++summary.cases;
    ++(c.result.verdict() == results::Verdict::pass ? summary.cases_passed : summary.cases_failed);
  }
  return summary;
}

}  // namespace fbvv::report
