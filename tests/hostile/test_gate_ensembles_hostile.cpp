// The gate on seed ensembles fails closed against hostile samples: a baseline or a
// candidate claiming samples that overflow a double, that are too few, too many, not
// numbers, or that are missing on one side never end in ACCEPTED under a test rule, and
// what the readers refuse is bad input (exit 2) naming the file, the key and the metric.
#include <filesystem>
#include <string>

#include "reports/baseline.hpp"
#include "tests/hostile/results_folder_fixture.hpp"

namespace fbvv::hostile {
namespace {

namespace fs = std::filesystem;

class GateEnsemblesHostile : public ::testing::Test {
 protected:
  void SetUp() override {
    write_candidate({1.0, 1.0 + 1e-9, 1.0 - 1e-9});
    report::write_baseline(report::baseline_from({with_samples({1.0, 1.0 + 1e-9, 1.0 - 1e-9})}),
                           baseline());
    write_file(tmp.path() / "acc.toml",
               "[[rule]]\npattern = \"hostile/*\"\ntol_rel = 0.1\ntest = \"equivalence\"\n");
  }
  static results::CaseResult with_samples(const std::vector<double>& samples) {
    results::CaseResult r = probe_case();
    r.metrics[0].samples = samples;
    return r;
  }
  void write_candidate(const std::vector<double>& samples) {
    results::write_case_result(with_samples(samples), tmp.path() / "res" / "probe");
  }
  fs::path baseline() const { return tmp.path() / "baseline.json"; }
  CliRun gate() {
    return run_cli_timed(
        {FBVV_EXE, "gate", "--baseline", "baseline.json", "-i", "res", "--acceptance", "acc.toml"},
        tmp.path());
  }
  void edit_baseline(const std::string& from, const std::string& to) {
    std::string text = read_file(baseline());
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << text;
    write_file(baseline(), text.replace(at, from.size(), to));
  }
  ScratchDir tmp;
};

TEST_F(GateEnsemblesHostile, EquivalentEnsembleIsAccepted) {
  const auto run = gate();
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(contains(run.out, "equivalent within")) << run.out;
}

TEST_F(GateEnsemblesHostile, OverflowingSamplesAreInconclusiveNotACrash) {
  write_candidate({1e308, -1e308, 1e308});
  const auto run = gate();
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_TRUE(contains(run.out, "overflows a double")) << run.out;
  EXPECT_FALSE(contains(run.out, "ACCEPTED")) << run.out;
}

TEST_F(GateEnsemblesHostile, SamplesOnOneSideOnlyAreNeverAccepted) {
  auto single = probe_case();
  results::write_case_result(single, tmp.path() / "res" / "probe");
  const auto run = gate();
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_TRUE(contains(run.out, "the candidate carries no samples")) << run.out;
}

TEST_F(GateEnsemblesHostile, MalformedBaselineSamplesAreBadInput) {
  for (const std::string& bad :
       {std::string("[1]"), std::string("[1, \"nan\", 2]"), std::string("[1, null]"),
        std::string("\"1 2 3\""), std::string("[1, 1e400]")}) {
    SetUp();
    std::string text = read_file(baseline());
    const auto at = text.find("\"samples\": [");
    ASSERT_NE(at, std::string::npos) << text;
    const auto end = text.find(']', at);
    write_file(baseline(), text.replace(at, end + 1 - at, "\"samples\": " + bad));
    const auto run = gate();
    EXPECT_EQ(run.exit_code, 2) << bad << "\n" << run.out << run.err;
    EXPECT_TRUE(contains(run.err, "baseline.json")) << run.err;
    EXPECT_TRUE(contains(run.err, "metrics.hostile/probe/value.samples")) << run.err;
    EXPECT_FALSE(contains(run.out, "ACCEPTED")) << run.out;
  }
}

}  // namespace
}  // namespace fbvv::hostile
