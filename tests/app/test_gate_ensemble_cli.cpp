// `fbvv gate` on seed ensembles end to end: a baseline recorded with samples, an
// acceptance rule with test = "equivalence", and the exit codes of the documented
// outcomes: an ensemble equal in distribution is accepted (0), a shift of 2 sd over 8
// seeds is rejected as different (1), 2 seeds are inconclusive and reject (1) unless
// --allow-inconclusive (0), which is refused with --update-baseline (2).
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

/// n values with mean `mean` and sample sd `sd`.
std::vector<double> ensemble(double mean, double sd, int n) {
  std::vector<double> z(n);
  double ss = 0;
  for (int k = 0; k < n; ++k) {
    z[k] = k - 0.5 * (n - 1);
    ss += z[k] * z[k];
  }
  const double s = std::sqrt(ss / (n - 1));
  for (double& v : z) v = mean + sd * v / s;
  return z;
}

class GateEnsembleCli : public ::testing::Test {
 protected:
  void write_run(const std::string& dir, const std::vector<double>& u_ms) {
    results::Metric m = metric("u_ms", 0.0, 0.2, 0.2, "m/s");
    double sum = 0;
    for (double v : u_ms) sum += v;
    m.value = sum / u_ms.size();
    m.samples = u_ms;
    results::Metric steps = metric("steps", 1000, 1000, 0.0);
    fs::remove_all(tmp.path() / dir);
    results::write_case_result(simple_case("validation/conical_ums", "standard", {m, steps}),
                               tmp.path() / dir / "standard");
  }
  testing::CliRun gate(std::vector<std::string> extra) {
    std::vector<std::string> args = {FBVV_EXE, "gate", "--baseline", "baseline.json"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_cli(args, tmp.path());
  }
  void SetUp() override {
    write_run("base", ensemble(0.2, 0.004, 8));
    ASSERT_EQ(gate({"-i", "base", "--update-baseline"}).exit_code, 0);
    testing::spit(tmp.path() / "acc.toml",
                  "[[rule]]\npattern = \"validation/conical_ums/*/u_ms\"\ntol_rel = 0.02\n"
                  "test = \"equivalence\"\n");
  }
  ScratchDir tmp;
};

TEST_F(GateEnsembleCli, EquivalentDifferentAndInconclusive) {
  // Other seeds, the same mean and spread: equivalent within +-0.004 (2 %).
  write_run("same", ensemble(0.2, 0.004, 8));
  auto run = gate({"-i", "same", "--acceptance", "acc.toml"});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("equivalent within ±0.004"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("ACCEPTED (2 metrics)"), std::string::npos) << run.out;

  write_run("shifted", ensemble(0.208, 0.004, 8));  // +2 sd
  run = gate({"-i", "shifted", "--acceptance", "acc.toml"});
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("different: the change exceeds ±0.004"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("Cohen's d = +2"), std::string::npos) << run.out;

  write_run("two", ensemble(0.2, 0.004, 2));
  run = gate({"-i", "two", "--acceptance", "acc.toml"});
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("inconclusive: run more seeds (at least 3 on each side)"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("REJECTED: 1 of 2 metrics inconclusive"), std::string::npos) << run.out;
  run = gate({"-i", "two", "--acceptance", "acc.toml", "--allow-inconclusive"});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("1 inconclusive, allowed by --allow-inconclusive"), std::string::npos)
      << run.out;

  run = gate({"-i", "two", "--update-baseline", "--allow-inconclusive"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--allow-inconclusive is for gating"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace fbvv::report
