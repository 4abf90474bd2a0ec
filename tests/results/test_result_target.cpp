// Result targets: a result folder is replaced as a whole, so write_case_result (every
// writer: run, verify, validate, bench) replaces only an absent or empty folder or a
// previous result of the same suite and case; anything else is refused and kept.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "results/atomic_dir.hpp"
#include "results/result_target.hpp"
#include "results/results.hpp"
#include "sample_result.hpp"

namespace fbvv::results {
namespace {

using testing::sample_result;
using testing::ScratchDir;
namespace fs = std::filesystem;

/// Entries of a folder (names), to check that nothing was staged and left beside it.
std::size_t entry_count(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(ResultTarget, AFolderOfOtherFilesIsNeverReplaced) {
  ScratchDir tmp;
  const fs::path dir = tmp.path() / "mine";
  fs::create_directories(dir / "other-suite" / "case");
  testing::spit(dir / "other-suite" / "case" / "metrics.json", "{}");
  testing::spit(dir / "notes.txt", "keep");
  EXPECT_THROW(write_case_result(sample_result(), dir), InputError);
  EXPECT_EQ(testing::slurp(dir / "notes.txt"), "keep");
  EXPECT_TRUE(fs::exists(dir / "other-suite" / "case" / "metrics.json"));
  EXPECT_EQ(entry_count(tmp.path()), 1u);  // no staging folder left beside it
}

TEST(ResultTarget, AResultOfAnotherCaseOrSuiteIsNeverReplaced) {
  ScratchDir tmp;
  const fs::path dir = tmp.path() / "case";
  write_case_result(sample_result(), dir);
  CaseResult other = sample_result();
  other.case_id = "another-case";
  EXPECT_THROW(write_case_result(other, dir), InputError);
  other = sample_result();
  other.suite = "run";
  EXPECT_THROW(write_case_result(other, dir), InputError);
  EXPECT_EQ(read_case_result(dir).case_id, "sample-case");
  EXPECT_EQ(read_case_result(dir).suite, "verification");
}

TEST(ResultTarget, ARegularFileOrASymbolicLinkIsNeverReplaced) {
  ScratchDir tmp;
  testing::spit(tmp.path() / "file", "keep");
  EXPECT_THROW(write_case_result(sample_result(), tmp.path() / "file"), InputError);
  EXPECT_EQ(testing::slurp(tmp.path() / "file"), "keep");
  fs::create_directory(tmp.path() / "real");
  fs::create_directory_symlink(tmp.path() / "real", tmp.path() / "link");
  EXPECT_TRUE(why_not_replaceable(tmp.path() / "link", "verification", "sample-case"));
}

TEST(ResultTarget, AbsentEmptyOrTheSameCaseMayBeReplaced) {
  ScratchDir tmp;
  EXPECT_FALSE(why_not_replaceable(tmp.path() / "absent", "s", "c"));
  fs::create_directory(tmp.path() / "empty");
  EXPECT_FALSE(why_not_replaceable(tmp.path() / "empty", "s", "c"));
  write_case_result(sample_result(), tmp.path() / "empty");
  EXPECT_FALSE(why_not_replaceable(tmp.path() / "empty", "verification", "sample-case"));
  EXPECT_NO_THROW(write_case_result(sample_result(), tmp.path() / "empty"));
}

TEST(ResultTarget, ReservedStagingNamesAreRefused) {
  ScratchDir tmp;
  EXPECT_TRUE(is_reserved_staging_name(".fbvv-staging-123"));
  EXPECT_FALSE(is_reserved_staging_name("mycase.tmp-1"));
  EXPECT_FALSE(is_reserved_staging_name(".fbvv-staging-12x"));
  EXPECT_THROW(write_case_result(sample_result(), tmp.path() / ".fbvv-staging-7"), InputError);
  EXPECT_FALSE(fs::exists(tmp.path() / ".fbvv-staging-7"));
}

}  // namespace
}  // namespace fbvv::results
