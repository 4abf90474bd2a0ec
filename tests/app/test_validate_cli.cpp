// `fbvv validate` end to end on the built binary, the parts that run no case: the Slurm
// scripts (--write-slurm writes them for the committed conical_ums smoke tier, runs
// nothing, and refuses a folder holding a file it did not write), and MPI left alone
// outside a tier run: under an MPI launcher's environment with an Open MPI setting that
// makes any MPI_Init abort, --list, --write-slurm and the other commands still succeed;
// campaign variants: an unknown --variant is bad input (exit 2) naming the campaign's
// variants and creating nothing, --list shows them, --write-slurm passes --variant
// through, and --compare-variants without the committed tier's result is bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/reports/report_fixtures.hpp"
#include "tests/reports/run_cli.hpp"

namespace fbvv::report {
namespace {

using testing::run_cli;
using testing::ScratchDir;
using testing::slurp;
namespace fs = std::filesystem;

TEST(ValidateCli, WriteSlurmWritesTheTierAsAJobArrayAndRunsNothing) {
  ScratchDir tmp;
  auto run = run_cli({FBVV_EXE, "validate", "conical_ums", "--tier", "smoke", "-o", "out",
                      "--write-slurm", "slurm"},
                     tmp.path());
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("2 array task(s)"), std::string::npos) << run.out;
  const std::string array = slurp(tmp.path() / "slurm" / "array.sbatch");
  EXPECT_NE(array.find("#SBATCH --array=0-1\n"), std::string::npos) << array;
  EXPECT_NE(array.find("runs=('gauss-bo25-h12mm' 'gauss-bo25-h24mm')"), std::string::npos);
  EXPECT_NE(array.find("-o '" + (tmp.path() / "out").string() + "'"), std::string::npos)
      << "the results root is not absolute:\n"
      << array;
  EXPECT_NE(array.find(fs::canonical(FBVV_EXE).string()), std::string::npos) << array;
  EXPECT_TRUE(fs::exists(tmp.path() / "slurm" / "analysis.sbatch"));
  EXPECT_TRUE(fs::exists(tmp.path() / "slurm" / "submit.sh"));
  EXPECT_FALSE(fs::exists(tmp.path() / "out")) << "--write-slurm ran something";
  // Again into its own folder: replaced. With a foreign file: refused, exit 2.
  run = run_cli({FBVV_EXE, "validate", "conical_ums", "--tier", "smoke", "--write-slurm", "slurm",
                 "--case", "gauss-bo25-h24mm"},
                tmp.path());
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(slurp(tmp.path() / "slurm" / "array.sbatch").find("#SBATCH --array=0-0\n"),
            std::string::npos);
  std::ofstream(tmp.path() / "slurm" / "job.sh") << "a user's own script\n";
  run = run_cli({FBVV_EXE, "validate", "conical_ums", "--tier", "smoke", "--write-slurm", "slurm"},
                tmp.path());
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("'job.sh', which this command did not write"), std::string::npos)
      << run.err;
  run = run_cli({FBVV_EXE, "validate", "conical_ums", "--tier", "smoke", "--write-slurm", "s2",
                 "--case", "nope"},
                tmp.path());
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_FALSE(fs::exists(tmp.path() / "s2")) << "bad arguments created the folder";
}

TEST(ValidateCli, OnlyATierRunStartsMpiUnderALauncher) {
  ScratchDir tmp;
  // As mpirun sets it; and an MPI_Init under this setting fails ("pml ... not found").
  ::setenv("OMPI_COMM_WORLD_SIZE", "1", 1);
  ::setenv("OMPI_MCA_pml", "fbvv_no_such_component", 1);
  const auto list = run_cli({FBVV_EXE, "validate", "--list"}, tmp.path());
  const auto slurm = run_cli(
      {FBVV_EXE, "validate", "conical_ums", "--tier", "smoke", "--write-slurm", "s"}, tmp.path());
  const auto verify = run_cli({FBVV_EXE, "verify", "--list"}, tmp.path());
  ::unsetenv("OMPI_COMM_WORLD_SIZE");
  ::unsetenv("OMPI_MCA_pml");
  EXPECT_EQ(list.exit_code, 0) << list.err;
  EXPECT_NE(list.out.find("conical_ums"), std::string::npos);
  EXPECT_EQ(slurm.exit_code, 0) << slurm.err;
  EXPECT_EQ(verify.exit_code, 0) << verify.err;
}

TEST(ValidateCli, AnUnknownVariantIsBadInputAndCreatesNothing) {
  ScratchDir tmp;
  auto run = run_cli(
      {FBVV_EXE, "validate", "kuwagi2000", "--tier", "smoke", "--variant", "faster", "-o", "out"},
      tmp.path());
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("unknown variant 'faster'"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("nozzles-uniform"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("k15-catch-up"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(tmp.path() / "out")) << "an unknown variant created the results folder";
  // Also with --write-slurm: no scripts.
  run = run_cli({FBVV_EXE, "validate", "kuwagi2000", "--variant", "faster", "--write-slurm", "s"},
                tmp.path());
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_FALSE(fs::exists(tmp.path() / "s"));
  // --list shows the variants beside the tiers.
  run = run_cli({FBVV_EXE, "validate", "--list"}, tmp.path());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("  variant mapping-cic: "), std::string::npos) << run.out;
  // A known variant as a Slurm array: the tasks and the analysis run it.
  run = run_cli({FBVV_EXE, "validate", "kuwagi2000", "--tier", "smoke", "--variant", "mapping-cic",
                 "-o", "out", "--write-slurm", "s"},
                tmp.path());
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("smoke-variant-mapping-cic: 4 array task(s)"), std::string::npos)
      << run.out;
  for (const char* name : {"array.sbatch", "analysis.sbatch"})
    EXPECT_NE(slurp(tmp.path() / "s" / name).find("--variant 'mapping-cic'"), std::string::npos)
        << name;
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
  // Nothing to compare yet: bad input, nothing written.
  run = run_cli(
      {FBVV_EXE, "validate", "kuwagi2000", "--tier", "smoke", "--compare-variants", "-o", "out"},
      tmp.path());
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("no committed campaign result"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
  // --compare-variants runs nothing, so it takes no variant.
  run = run_cli(
      {FBVV_EXE, "validate", "kuwagi2000", "--compare-variants", "--variant", "mapping-cic"},
      tmp.path());
  EXPECT_NE(run.exit_code, 0);
}

}  // namespace
}  // namespace fbvv::report
