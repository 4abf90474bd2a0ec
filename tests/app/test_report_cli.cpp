// `fbvv report` end to end on the built binary: exit codes, the printed index path,
// and a hostile results folder that must not make anything run.
#include <gtest/gtest.h>

#include "tests/reports/report_fixtures.hpp"
#include "tests/reports/run_cli.hpp"

namespace fbvv::report {
namespace {

using testing::run_cli;
using testing::ScratchDir;
namespace fs = std::filesystem;

TEST(ReportCli, HostileFolderRendersWithoutRunningAnything) {
  ScratchDir tmp;
  const auto markers = testing::write_hostile_results(tmp.path() / "results", tmp.path());
  const auto run = run_cli(
      {FBVV_EXE, "report", "-i", "results", "-o", "out", "--title", "CLI `touch pwned-title` <b>"},
      tmp.path());
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(testing::existing_markers(markers, tmp.path()), "");
  EXPECT_FALSE(fs::exists(tmp.path() / "pwned-title"));
  // The last line printed is the path of index.html.
  std::string out = run.out;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  EXPECT_EQ(out.substr(out.rfind('\n') + 1), "out/index.html") << run.out;
  const std::string html = testing::slurp(tmp.path() / "out" / "index.html");
  EXPECT_NE(html.find("<title>CLI `touch pwned-title` &lt;b&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_TRUE(fs::exists(tmp.path() / "out" / "summary.md"));
  std::size_t figures = 0;
  for (const auto& e : fs::recursive_directory_iterator(tmp.path() / "out" / "figures"))
    figures += e.path().extension() == ".png" || e.path().extension() == ".svg";
  EXPECT_EQ(figures, 4u);  // two plots, PNG and SVG each
  EXPECT_NE(run.out.find("2 cases: 1 pass, 1 fail; 2 of 2 figures rendered"), std::string::npos)
      << run.out;
}

TEST(ReportCli, BadInputExitsWithTwo) {
  ScratchDir tmp;
  auto run = run_cli({FBVV_EXE, "report", "-i", "missing", "-o", "out"}, tmp.path());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("missing"), std::string::npos) << run.err;
  fs::create_directories(tmp.path() / "empty");
  run = run_cli({FBVV_EXE, "report", "-i", "empty", "-o", "out"}, tmp.path());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("no case results"), std::string::npos) << run.err;
  fs::create_directories(tmp.path() / "bad" / "c");
  testing::spit(tmp.path() / "bad" / "c" / "metrics.json", "{]");
  run = run_cli({FBVV_EXE, "report", "-i", "bad", "-o", "out"}, tmp.path());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("not valid JSON"), std::string::npos) << run.err;
  run = run_cli({FBVV_EXE, "report", "--no-such-option"}, tmp.path());
  EXPECT_EQ(run.exit_code, 2);
}

TEST(ReportCli, FailingCasesStillExitZero) {
  ScratchDir tmp;
  results::write_case_result(
      testing::simple_case("verification", "f", {testing::metric("m", 2.0, 1.0, 1e-3)}),
      tmp.path() / "results" / "f");
  const auto run = run_cli({FBVV_EXE, "report", "-i", "results", "-o", "out"}, tmp.path());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("1 cases: 0 pass, 1 fail"), std::string::npos) << run.out;
}

TEST(ReportCli, HelpDescribesTheCommand) {
  ScratchDir tmp;
  const auto run = run_cli({FBVV_EXE, "report", "--help"}, tmp.path());
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("--input"), std::string::npos);
  EXPECT_NE(run.out.find("--output"), std::string::npos);
  EXPECT_NE(run.out.find("--title"), std::string::npos);
}

}  // namespace
}  // namespace fbvv::report
