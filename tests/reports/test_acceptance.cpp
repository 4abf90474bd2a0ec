// The acceptance file: defaults, first-matching rule, glob semantics, and errors
// that name the offending key.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "report_fixtures.hpp"
#include "reports/acceptance.hpp"

namespace fbvv::report {
namespace {

std::string error_of(const std::string& toml) {
  try {
    parse_acceptance(toml, "acceptance.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Acceptance, DefaultsWithoutAFile) {
  const Acceptance a;
  const auto t = a.resolve("verification/x/y");
  EXPECT_EQ(t.tol_rel, 1e-6);
  EXPECT_EQ(t.tol_abs, 0.0);
  EXPECT_FALSE(t.ignore);
  EXPECT_EQ(t.source, "defaults");
  EXPECT_DOUBLE_EQ(t.allowed(-2.0), 2e-6);
}

TEST(Acceptance, FirstMatchingRuleDecidesAndInheritsDefaults) {
  const Acceptance a = parse_acceptance(R"(
[defaults]
tol_rel = 1e-6
tol_abs = 0          # integers are accepted

[[rule]]
pattern = "verification/contact-hooke/*"
tol_rel = 1e-3

[[rule]]
pattern = "*/wall_time*"
ignore = true
note = "timings vary"

[[rule]]
pattern = "verification/*"
tol_abs = 1e-12
)",
                                        "acceptance.toml");
  ASSERT_EQ(a.rules.size(), 3u);
  auto t = a.resolve("verification/contact-hooke/restitution");
  EXPECT_EQ(t.tol_rel, 1e-3);
  EXPECT_EQ(t.tol_abs, 0.0);  // from [defaults]
  EXPECT_EQ(t.source, "rule 1 (verification/contact-hooke/*)");
  // Rule 1 matches first, so its wall time is not ignored: order matters.
  EXPECT_FALSE(a.resolve("verification/contact-hooke/wall_time_s").ignore);
  t = a.resolve("validation/kuwagi2000/case1/wall_time_s");  // '*' spans '/'
  EXPECT_TRUE(t.ignore);
  EXPECT_EQ(t.note, "timings vary");
  t = a.resolve("verification/jkr-vdw/pull_off");
  EXPECT_EQ(t.tol_abs, 1e-12);
  EXPECT_EQ(t.tol_rel, 1e-6);
  EXPECT_EQ(a.resolve("validation/x/y").source, "defaults");
}

TEST(Acceptance, GlobMatchesWholeKeys) {
  EXPECT_TRUE(glob_match("verification/*", "verification/a/b"));
  EXPECT_FALSE(glob_match("verification/*", "validation/a/b"));
  EXPECT_FALSE(glob_match("verification/a", "verification/a/b"));  // anchored
  EXPECT_TRUE(glob_match("*/a/b?", "x/y/a/b1"));
  EXPECT_TRUE(glob_match("v/[ab]/m", "v/b/m"));
  EXPECT_FALSE(glob_match("v/[!ab]/m", "v/b/m"));
}

TEST(Acceptance, ErrorsNameTheKey) {
  EXPECT_NE(error_of("[defaults]\ntol_rell = 1e-6\n").find("unknown key 'tol_rell' in [defaults]"),
            std::string::npos);
  EXPECT_NE(error_of("tolerance = 1\n").find("unknown key 'tolerance'"), std::string::npos);
  EXPECT_NE(error_of("[[rule]]\npattern = \"a/*\"\ntol_rel = 1\nignored = true\n")
                .find("unknown key 'ignored' in [[rule]] number 1"),
            std::string::npos);
  EXPECT_NE(error_of("[[rule]]\ntol_rel = 1\n").find("needs a key 'pattern'"), std::string::npos);
  EXPECT_NE(error_of("[[rule]]\npattern = \"\"\ntol_rel = 1\n").find("key 'pattern'"),
            std::string::npos);
  EXPECT_NE(error_of("[[rule]]\npattern = \"a\"\n").find("sets nothing"), std::string::npos);
  EXPECT_NE(error_of("[defaults]\ntol_rel = \"1e-6\"\n")
                .find("key 'tol_rel' in [defaults] must "
                      "be a number"),
            std::string::npos);
  EXPECT_NE(error_of("[defaults]\ntol_abs = -1.0\n")
                .find("key 'tol_abs' in [defaults] must be "
                      "a finite number >= 0"),
            std::string::npos);
  EXPECT_NE(error_of("[defaults]\ntol_abs = nan\n").find("finite"), std::string::npos);
  EXPECT_NE(error_of("[[rule]]\npattern = \"a\"\nignore = 1\n").find("key 'ignore'"),
            std::string::npos);
  EXPECT_NE(error_of("defaults = 3\n").find("'defaults' must be a table"), std::string::npos);
  EXPECT_NE(
      error_of("[[rule]]\npattern = \"a\"\nknown_disagreement = true\n").find("needs a 'note'"),
      std::string::npos);
  EXPECT_NE(error_of("[[rule]]\npattern = \"a\"\nknown_disagreement = 1\nnote = \"x\"\n")
                .find("key 'known_disagreement'"),
            std::string::npos);
  // Syntax errors come with toml11's location.
  const std::string syntax = error_of("[defaults\ntol_rel = 1\n");
  EXPECT_NE(syntax.find("acceptance.toml"), std::string::npos) << syntax;
  // Error messages carry the location (file and line) of the bad key.
  const std::string located = error_of("\n\n[defaults]\nwrong = 1\n");
  EXPECT_NE(located.find("--> acceptance.toml"), std::string::npos) << located;
  EXPECT_NE(located.find(" 4 | wrong = 1"), std::string::npos) << located;
}

TEST(Acceptance, MissingFileIsAnInputError) {
  EXPECT_THROW(read_acceptance("/nonexistent/acceptance.toml"), InputError);
}

TEST(Acceptance, TheVerificationAcceptanceFileParses) {
  const Acceptance a =
      read_acceptance(std::string(FBVV_SOURCE_DIR) + "/validation/verification_acceptance.toml");
  EXPECT_GT(a.tol_rel, 0.0);
}

}  // namespace
}  // namespace fbvv::report
