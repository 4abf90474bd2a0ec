// The key-tracking TOML reader and its "did you mean" suggestions.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "solver/io/did_you_mean.hpp"
#include "solver/io/toml_reader.hpp"

namespace fbvv::io {
namespace {

using ::testing::HasSubstr;

TEST(EditDistance, KnownValues) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // classic Levenshtein example
  EXPECT_EQ(edit_distance("nromal", "normal"), 1u);   // one adjacent transposition
  EXPECT_EQ(edit_distance("frcition", "friction"), 1u);
  EXPECT_EQ(edit_distance("restitutoin", "restitution"), 1u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);  // optimal string alignment (not Damerau): 3
}

TEST(NearestCandidate, SuggestsOnlyCloseKeys) {
  const std::vector<std::string> keys = {"friction", "wall_friction", "restitution", "model"};
  EXPECT_EQ(nearest_candidate("frcition", keys), "friction");
  EXPECT_EQ(nearest_candidate("Friction", keys), "friction");  // case-insensitive
  EXPECT_EQ(nearest_candidate("wallfriction", keys), "wall_friction");
  EXPECT_EQ(nearest_candidate("modle", keys), "model");
  EXPECT_FALSE(nearest_candidate("banana", keys).has_value());
  EXPECT_FALSE(nearest_candidate("mu", keys).has_value());
}

TEST(TomlReader, TracksKnownKeysAndReportsTheFirstUnknownByLine) {
  const TomlValue doc = parse_toml("zeta = 1\nalpha = 2\nbeta = 3\n", "t.toml");
  SourceMap sources("t.toml");
  TableReader t(doc, "", sources);
  EXPECT_EQ(t.integer("beta"), 3);
  try {
    t.finish();
    FAIL() << "expected an unknown-key error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_THAT(msg, HasSubstr("t.toml:1: zeta: unknown key"));  // line order, not name order
    EXPECT_THAT(msg, HasSubstr("also unknown here: \"alpha\" (line 2)"));
  }
}

TEST(TomlReader, NumbersAcceptIntegersAndRejectNanAndUnwantedInfinity) {
  const TomlValue doc = parse_toml("a = 3\nb = inf\nc = nan\nd = -inf\n", "t.toml");
  SourceMap sources("t.toml");
  TableReader t(doc, "tbl", sources);
  EXPECT_EQ(t.number("a"), 3.0);
  EXPECT_TRUE(std::isinf(*t.number("b", Infinity::allowed)));
  EXPECT_THROW(t.number("b"), InputError);
  EXPECT_THROW(t.number("c", Infinity::allowed), InputError);
  try {
    t.number("d");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.toml:4: tbl.d: found -inf; expected a finite number"));
  }
}

TEST(TomlReader, SourceMapLocatesKeysAndAncestors) {
  const TomlValue doc = parse_toml("[a]\nx = 1\n\n[a.b]\ny = 2\n", "t.toml");
  SourceMap sources("t.toml");
  TableReader root(doc, "", sources);
  auto a = root.table("a");
  ASSERT_TRUE(a.has_value());
  a->number("x");
  auto b = a->table("b");
  b->number("y");
  const auto y = sources.locate("a.b.y");
  ASSERT_NE(y.entry, nullptr);
  EXPECT_TRUE(y.exact);
  EXPECT_EQ(y.entry->node->location().line(), 5u);
  const auto z = sources.locate("a.b.z");  // absent: its table
  ASSERT_NE(z.entry, nullptr);
  EXPECT_FALSE(z.exact);
  EXPECT_EQ(z.entry->node->location().line(), 4u);
}

}  // namespace
}  // namespace fbvv::io
