// `fbvv gate` end to end on the built binary: accept, reject (changed value, missing
// metric, NaN), bad input, and --update-baseline with its diff and refusal rules.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/reports/report_fixtures.hpp"
#include "tests/reports/run_cli.hpp"

namespace fbvv::report {
namespace {

using testing::metric;
using testing::run_cli;
using testing::ScratchDir;
using testing::simple_case;
namespace fs = std::filesystem;

class GateCli : public ::testing::Test {
 protected:
  void write_run(const std::string& dir, double restitution, bool with_duration = true) {
    std::vector<results::Metric> ms = {metric("restitution", restitution, 0.9, 1e-2)};
    if (with_duration) ms.push_back(metric("duration", 2e-4, 2e-4, 1e-2, "s"));
    fs::remove_all(tmp.path() / dir);
    results::write_case_result(simple_case("verification", "hooke", ms),
                               tmp.path() / dir / "hooke");
    results::write_case_result(
        simple_case("verification", "drag", {metric("stokes", 1.0, 1.0, 1e-10)}),
        tmp.path() / dir / "drag");
  }
  testing::CliRun gate(std::vector<std::string> extra) {
    std::vector<std::string> args = {FBVV_EXE, "gate", "--baseline", "baseline.json"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args, tmp.path());
  }
  ScratchDir tmp;
};

TEST_F(GateCli, CreateBaselineThenAcceptUnchangedRun) {
  write_run("r1", 0.9);
  auto run = gate({"-i", "r1", "--update-baseline"});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("creating baseline"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("added    verification/hooke/restitution = 0.9"), std::string::npos);
  EXPECT_NE(run.out.find("3 added, 0 removed, 0 changed, 0 unchanged"), std::string::npos);
  ASSERT_TRUE(fs::exists(tmp.path() / "baseline.json"));
  run = gate({"-i", "r1"});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("ACCEPTED (3 metrics)"), std::string::npos) << run.out;
}

TEST_F(GateCli, RejectsChangedMissingAndNan) {
  write_run("r1", 0.9);
  ASSERT_EQ(gate({"-i", "r1", "--update-baseline"}).exit_code, 0);

  write_run("changed", 0.905);  // passes its own 1 % check, drifts beyond 1e-6
  auto run = gate({"-i", "changed"});
  EXPECT_EQ(run.exit_code, 1) << run.out;
  EXPECT_NE(run.out.find("REJECTED: 1 of 3 metrics failed"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("+0.556%"), std::string::npos) << run.out;

  write_run("missing", 0.9, false);
  run = gate({"-i", "missing"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("missing from the candidate"), std::string::npos) << run.out;

  write_run("nan", std::nan(""));
  run = gate({"-i", "nan"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("fails its own check"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("REJECTED"), std::string::npos);
}

TEST_F(GateCli, AcceptanceFileLoosensOrIgnores) {
  write_run("r1", 0.9);
  ASSERT_EQ(gate({"-i", "r1", "--update-baseline"}).exit_code, 0);
  write_run("changed", 0.905);
  testing::spit(tmp.path() / "acc.toml",
                "[defaults]\ntol_rel = 1e-6\n[[rule]]\npattern = \"verification/hooke/*\"\n"
                "tol_rel = 1e-2\n");
  auto run = gate({"-i", "changed", "--acceptance", "acc.toml"});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  testing::spit(tmp.path() / "bad.toml", "[defaults]\ntol_rell = 1\n");
  run = gate({"-i", "changed", "--acceptance", "bad.toml"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("unknown key 'tol_rell'"), std::string::npos) << run.err;
}

TEST_F(GateCli, UpdateBaselinePrintsTheDiffAndRefusesFailingRuns) {
  write_run("r1", 0.9);
  ASSERT_EQ(gate({"-i", "r1", "--update-baseline"}).exit_code, 0);
  const std::string before = testing::slurp(tmp.path() / "baseline.json");

  write_run("r2", 0.905, false);
  auto run = gate({"-i", "r2", "--update-baseline"});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("updating baseline"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("changed  verification/hooke/restitution: 0.9 -> 0.905"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("removed  verification/hooke/duration (was 0.0002 s)"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("0 added, 1 removed, 1 changed, 1 unchanged"), std::string::npos);
  EXPECT_EQ(gate({"-i", "r2"}).exit_code, 0);

  write_run("failing", 0.5);  // outside its own 1 % check
  const std::string current = testing::slurp(tmp.path() / "baseline.json");
  run = gate({"-i", "failing", "--update-baseline"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("baseline NOT updated"), std::string::npos) << run.out;
  EXPECT_EQ(testing::slurp(tmp.path() / "baseline.json"), current);
  run = gate({"-i", "failing", "--update-baseline", "--force"});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(testing::slurp(tmp.path() / "baseline.json"), current);
  EXPECT_NE(before, current);
}

TEST_F(GateCli, BadInputExitsWithTwo) {
  write_run("r1", 0.9);
  auto run = gate({"-i", "r1"});  // no baseline yet
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--update-baseline"), std::string::npos) << run.err;
  testing::spit(tmp.path() / "baseline.json", "{\"schema\": \"fbvv-baseline/1\"}");
  run = gate({"-i", "r1"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("baseline.json: key"), std::string::npos) << run.err;
  run = gate({"-i", "nowhere"});
  EXPECT_EQ(run.exit_code, 2);
  run = run_cli({FBVV_EXE, "gate", "-i", "r1"}, tmp.path());  // --baseline is required
  EXPECT_EQ(run.exit_code, 2);
  run = gate({"-i", "r1", "--force"});
  EXPECT_EQ(run.exit_code, 2);
}

}  // namespace
}  // namespace fbvv::report
