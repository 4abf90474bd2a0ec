// Unit tests: the [output] keys of the agglomerate analysis (solver/io/case_file.cpp,
// docs/case-format.md): `agglomerates` and `agglomerate_rebound`, their defaults and a
// bad value reported with its key and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/solver/io/case_text.hpp"

namespace fbvv::io::testing {
namespace {

using ::testing::HasSubstr;

TEST(AgglomerateOutputKeys, DefaultsAreOffAndPaper) {
  const Case c = load_case_string(kMinimalCase, "case.toml");
  EXPECT_FALSE(c.output.agglomerates);
  EXPECT_EQ(c.output.agglomerate_rebound, ReboundMode::paper);
}

TEST(AgglomerateOutputKeys, KeysParse) {
  const Case c = load_case_string(
      kMinimalCase + "\n[output]\nagglomerates = true\nagglomerate_rebound = \"exact\"\n",
      "case.toml");
  EXPECT_TRUE(c.output.agglomerates);
  EXPECT_EQ(c.output.agglomerate_rebound, ReboundMode::exact);
}

TEST(AgglomerateOutputKeys, UnknownReboundModeNamesKeyAndLine) {
  const std::string text = kMinimalCase + "\n[output]\nagglomerate_rebound = \"approx\"\n";
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr("agglomerate_rebound"));
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "agglomerate_rebound = \"approx\""))));
  EXPECT_THAT(msg, HasSubstr("exact"));
}

}  // namespace
}  // namespace fbvv::io::testing
