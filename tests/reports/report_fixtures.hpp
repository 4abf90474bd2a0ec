// Test fixtures for the report and the gate: scratch folders, a results folder whose
// every string is hostile (shell, gnuplot, HTML and Markdown injection attempts),
// and small helpers. Shared by tests/reports and tests/app.
#pragma once
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "results/results.hpp"

namespace fbvv::report::testing {

namespace fs = std::filesystem;

class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (fs::path(::testing::TempDir()) / "fbvv-report-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = fs::canonical(tmpl);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A metric with a two-sided relative tolerance.
inline results::Metric metric(std::string name, double value, double reference, double tol_rel,
                              std::string unit = "1") {
  results::Metric m;
  m.name = std::move(name);
  m.value = value;
  m.reference = reference;
  m.tol_rel = tol_rel;
  m.unit = std::move(unit);
  m.description = "test metric";
  return m;
}

/// A minimal passing case with the given metrics.
inline results::CaseResult simple_case(std::string suite, std::string id,
                                       std::vector<results::Metric> metrics) {
  results::CaseResult r;
  r.suite = std::move(suite);
  r.case_id = std::move(id);
  r.title = "case " + r.case_id;
  r.provenance = results::current_provenance("0", 1);
  r.metrics = std::move(metrics);
  return r;
}

/// Marker files an injection would create: absolute ones inside `root`, and relative
/// ones (in the working directory of gnuplot) for fields that cannot hold '/'.
struct Markers {
  std::vector<fs::path> absolute;
  std::vector<std::string> relative;
};

/// Shell commands an injected string tries to run, each creating one marker.
inline std::vector<std::string> attacks(const std::string& marker) {
  return {
      "a`touch " + marker + "-bq`b",                                     // backquote substitution
      "'; system(\"touch " + marker + "-sq\"); '",                       // break out of '...'
      "\"; system(\"touch " + marker + "-dq\"); \"",                     // break out of "..."
      "'''' ''; system('touch " + marker + "-dd') #",                    // doubled quotes
      "x\n!touch " + marker + "-nl\n",                                   // new command line
      "x\\\n!touch " + marker + "-bs",                                   // line continuation
      "$(touch " + marker + "-ds) @x ${HOME} | touch " + marker + "-p",  // shell syntax, macros
  };
}

/// A results folder with one case whose every string field is hostile, plus a passing
/// case; returns the markers that must never appear.
inline Markers write_hostile_results(const fs::path& results_dir, const fs::path& marker_dir) {
  Markers markers;
  const std::string abs = (marker_dir / "pwned").string();
  const auto a = attacks(abs);
  for (const char* suffix : {"-bq", "-sq", "-dq", "-dd", "-nl", "-bs", "-ds", "-p"})
    markers.absolute.push_back(abs + suffix);
  markers.relative = {"pwned-case", "pwned-metric", "pwned-plot", "pwned-col"};

  results::CaseResult r;
  r.suite = "verification/../../" + a[0];  // '/' allowed in suites: path components
  r.case_id = "c'; system(\"touch pwned-case\") #`touch pwned-case` <b>&amp;";
  r.title = a[1] + " <script>alert('t')</script>";
  r.description = a[2] + "\n| table | break |\n`code` **bold** [link](javascript:x)";
  r.provenance = results::current_provenance("0", 1);
  r.provenance.host = "<img src=x onerror=alert(1)>";
  results::Metric m = metric("m`touch pwned-metric`'\"<i>|", 1.0, 1.0, 1e-9, a[3]);
  m.description = a[4] + " <b>desc</b>";
  r.metrics.push_back(m);
  results::Metric f = metric("failing|metric", 2.0, 1.0, 1e-9, "m");
  r.metrics.push_back(f);

  results::Series s;
  s.name = "data";  // series names are file stems; the schema itself forbids others
  // Column names cannot hold ',', '"' or control characters (CSV header).
  s.columns = {"x `touch pwned-col` [m]",
               "y $(touch " + abs + "-ds) 'q' `touch " + abs + "-bq` \\ [s]", "y3"};
  for (int i = 1; i <= 20; ++i) s.rows.push_back({double(i), 0.5 * i * i, 1.0 / i});
  r.series.push_back(s);
  results::Plot p;
  p.name = "..plot `touch pwned-plot` 'q'";
  p.title = a[6];
  p.xlabel = a[1];
  p.ylabel = a[0];
  p.logy = true;
  p.lines.push_back({"data", s.columns[0], s.columns[1], a[2], "linespoints"});
  p.lines.push_back({"data", s.columns[0], s.columns[2], "", "points"});
  r.plots.push_back(p);
  results::Plot p2 = p;
  p2.name = "second";
  p2.title = "";
  p2.xlabel = "";
  p2.ylabel = "";
  p2.logy = false;
  p2.logx = true;
  r.plots.push_back(p2);
  results::write_case_result(r, results_dir / "hostile");

  results::write_case_result(simple_case("verification", "plain", {metric("ok", 1.0, 1.0, 1e-6)}),
                             results_dir / "plain");
  return markers;
}

/// Every marker that exists (an injection happened), as a readable list.
inline std::string existing_markers(const Markers& m, const fs::path& relative_base) {
  std::string found;
  for (const auto& p : m.absolute)
    if (fs::exists(p)) found += p.string() + " ";
  for (const auto& r : m.relative)
    if (fs::exists(relative_base / r)) found += (relative_base / r).string() + " ";
  return found;
}

}  // namespace fbvv::report::testing
