// Unit tests: the Slurm job array of a campaign tier (validation/slurm_scripts.hpp).
// Slurm is not on the test machines, so the scripts are checked by content (array size =
// number of runs, each task's run id, the afterok dependency on the array job) and run
// with stand-ins: array.sbatch under bash with SLURM_ARRAY_TASK_ID set and a fake fbvv
// that prints its arguments, submit.sh with a fake sbatch that records its calls.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "tests/solver/io/case_text.hpp"
#include "validation/campaign.hpp"
#include "validation/slurm_scripts.hpp"

namespace fbvv::validation {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

results::CaseResult no_metrics(const AnalysisInput&) {
  return {};
}
FBVV_VALIDATION_CAMPAIGN("slurm-test-campaign", no_metrics);

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Runs `command` in a shell; returns its standard output.
std::string shell(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buf[4096];
  while (const std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = ::pclose(pipe);
  EXPECT_EQ(status, 0) << command << "\n" << out;
  return out;
}

struct SlurmFixture : ::testing::Test {
  fs::path dir;  // a folder of its own per test: CTest runs the tests of the fixture at once
  CampaignDefinition d;
  SlurmOptions o;
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "fbvv-test-slurm-XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir = tmpl;
    fs::create_directories(dir / "def");
    std::ofstream(dir / "def" / "base.toml") << io::testing::k2DCase;
    std::ofstream(dir / "def" / "campaign.toml") << R"(name = "slurm-test-campaign"
title = "three cases, two seeds"
base_case = "base.toml"
[[case]]
id = "a"
title = "A"
[[case]]
id = "it's"
title = "a case id a shell must not split"
[[case]]
id = "c"
title = "C"
[[tier]]
id = "t"
description = "two seeds"
seeds = [5, 6]
)";
    d = load_campaign(dir / "def");
    // A stand-in fbvv: prints each argument on its own line.
    o.fbvv_exe = dir / "fake fbvv";
    std::ofstream(o.fbvv_exe) << "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done\n";
    fs::permissions(o.fbvv_exe, fs::perms::owner_all);
    o.campaigns = dir / "def";
    o.output = dir / "out";
    o.dir = dir / "slurm";
  }
  void TearDown() override {
    if (!dir.empty()) fs::remove_all(dir);
  }
};

TEST_F(SlurmFixture, TheArrayHasOneTaskPerRunAndTheAnalysisDependsOnIt) {
  const auto runs = slurm_array_runs(d, d.tier("t"), {});
  EXPECT_EQ(runs, (std::vector<std::string>{"a-s5", "a-s6", "it's-s5", "it's-s6", "c-s5", "c-s6"}));
  const auto s = slurm_scripts(d, d.tier("t"), o);
  ASSERT_EQ(s.size(), 3u);
  const std::string& array = s.at("array.sbatch");
  EXPECT_THAT(array, HasSubstr("\n#SBATCH --array=0-5\n"));  // 6 runs
  EXPECT_THAT(array, HasSubstr("runs=('a-s5' 'a-s6' 'it'\\''s-s5' 'it'\\''s-s6' 'c-s5' 'c-s6')"));
  EXPECT_THAT(array, HasSubstr("--no-analysis --case \"$run\""));
  EXPECT_THAT(array, HasSubstr("#SBATCH --output=" + (o.dir / "logs").string() + "/%x-%A_%a.log"));
  const std::string& analysis = s.at("analysis.sbatch");
  EXPECT_THAT(analysis, ::testing::Not(HasSubstr("--array")));
  EXPECT_THAT(analysis, ::testing::Not(HasSubstr("--case")));
  EXPECT_THAT(analysis, ::testing::Not(HasSubstr("--no-analysis")));
  EXPECT_THAT(analysis, HasSubstr("validate 'slurm-test-campaign' --tier 't'"));
  const std::string& submit = s.at("submit.sh");
  EXPECT_THAT(submit, HasSubstr("array=$(sbatch --parsable \"$here/array.sbatch\")"));
  EXPECT_THAT(submit, HasSubstr("sbatch --parsable --dependency=afterok:\"$array\" "
                                "\"$here/analysis.sbatch\""));
  for (const auto& [name, text] : s) {
    SCOPED_TRACE(name);
    EXPECT_THAT(text, HasSubstr(slurm_marker));
  }
}

TEST_F(SlurmFixture, EachArrayTaskRunsItsRunId) {
  write_slurm_scripts(slurm_scripts(d, d.tier("t"), o), o.dir);
  EXPECT_TRUE(fs::is_directory(o.dir / "logs"));
  const auto runs = slurm_array_runs(d, d.tier("t"), {});
  for (std::size_t k = 0; k < runs.size(); ++k) {
    SCOPED_TRACE(k);
    const std::string args = shell("SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " bash " +
                                   shell_quote((o.dir / "array.sbatch").string()));
    EXPECT_EQ(args, "validate\nslurm-test-campaign\n--tier\nt\n--campaigns\n" +
                        o.campaigns.string() + "\n-o\n" + o.output.string() +
                        "\n--no-analysis\n--case\n" + runs[k] + "\n");
  }
  // Outside an array task the script refuses to guess a run.
  EXPECT_NE(std::system(("env -u SLURM_ARRAY_TASK_ID bash " +
                         shell_quote((o.dir / "array.sbatch").string()) + " 2>/dev/null")
                            .c_str()),
            0);
}

TEST_F(SlurmFixture, SubmitMakesTheAnalysisJobWaitForTheArrayJob) {
  write_slurm_scripts(slurm_scripts(d, d.tier("t"), o), o.dir);
  // A stand-in sbatch: records its arguments, answers job 4242 (with a cluster name, as
  // --parsable does on a multi-cluster site), then 4243.
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch")
      << "#!/bin/sh\necho \"$*\" >> " << shell_quote((dir / "calls").string()) << "\nn=$(wc -l < "
      << shell_quote((dir / "calls").string())
      << ")\nif [ \"$n\" = 1 ]; then echo '4242;alpha'; else echo 4243; fi\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  const std::string said = shell("PATH=" + shell_quote(bin.string()) + ":\"$PATH\" sh " +
                                 shell_quote((o.dir / "submit.sh").string()));
  EXPECT_THAT(said, HasSubstr("array job 4242 (6 tasks), analysis job 4243 after it"));
  EXPECT_EQ(read(dir / "calls"), "--parsable " + (o.dir / "array.sbatch").string() +
                                     "\n--parsable --dependency=afterok:4242 " +
                                     (o.dir / "analysis.sbatch").string() + "\n");
}

TEST_F(SlurmFixture, ACaseSelectionNarrowsTheArrayAndTheAnalysis) {
  o.only_cases = {"c", "a-s6"};
  o.rerun = true;
  o.cpus_per_task = 4;
  const auto s = slurm_scripts(d, d.tier("t"), o);
  EXPECT_THAT(s.at("array.sbatch"), HasSubstr("\n#SBATCH --array=0-2\n"));
  EXPECT_THAT(s.at("array.sbatch"), HasSubstr("runs=('a-s6' 'c-s5' 'c-s6')"));
  EXPECT_THAT(s.at("array.sbatch"), HasSubstr("--rerun --no-analysis"));
  EXPECT_THAT(s.at("array.sbatch"), HasSubstr("#SBATCH --cpus-per-task=4\n"));
  // The analysis job is given the same selection and never --rerun (it would run all).
  EXPECT_THAT(s.at("analysis.sbatch"), HasSubstr(" --case 'c' --case 'a-s6'\n"));
  EXPECT_THAT(s.at("analysis.sbatch"), ::testing::Not(HasSubstr("--rerun")));
  o.only_cases = {"zz"};
  EXPECT_THROW(slurm_scripts(d, d.tier("t"), o), InputError);
  o.only_cases.clear();
  o.cpus_per_task = 0;
  EXPECT_THROW(slurm_scripts(d, d.tier("t"), o), InputError);
}

TEST_F(SlurmFixture, AFolderHoldingAnythingElseIsRefusedAndNothingIsWritten) {
  const auto s = slurm_scripts(d, d.tier("t"), o);
  write_slurm_scripts(s, o.dir);
  std::ofstream(o.dir / "logs" / "fbvv-x-1_0.log") << "Slurm's log\n";
  write_slurm_scripts(s, o.dir);  // its own files (and logs/) are replaced or kept
  EXPECT_EQ(read(o.dir / "logs" / "fbvv-x-1_0.log"), "Slurm's log\n");
  std::ofstream(o.dir / "notes.txt") << "mine\n";
  try {
    write_slurm_scripts(s, o.dir);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'notes.txt', which this command did not write"));
  }
  fs::remove(o.dir / "notes.txt");
  std::ofstream(o.dir / "submit.sh") << "#!/bin/sh\necho a user's own submit script\n";
  EXPECT_THROW(write_slurm_scripts(s, o.dir), InputError);
  EXPECT_EQ(read(o.dir / "submit.sh"), "#!/bin/sh\necho a user's own submit script\n");
  // A file in place of the folder.
  const fs::path file = dir / "a-file";
  std::ofstream(file) << "x";
  EXPECT_THROW(write_slurm_scripts(s, file), InputError);
  // A fresh folder gets exactly the three scripts and logs/.
  const fs::path fresh = dir / "fresh";
  write_slurm_scripts(s, fresh);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fresh)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"analysis.sbatch", "array.sbatch", "logs", "submit.sh"}));
}

TEST(ShellQuote, QuotesWhatAShellWouldSplitOrExpand) {
  EXPECT_EQ(shell_quote("a b"), "'a b'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quote("$HOME"), "'$HOME'");
}

}  // namespace
}  // namespace fbvv::validation
