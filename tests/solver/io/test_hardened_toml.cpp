// The hardened TOML loader (toml_input/): the nesting bound and its lexical scan
// (strings, comments, headers, dotted keys), the number-range check, the bound on
// quoted lines and the regular-file rule.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "toml_input/hardened_toml.hpp"

namespace fbvv::toml_input {
namespace {

using ::testing::HasSubstr;
using Doc = toml::basic_value<toml::discard_comments, std::map, std::vector>;

std::string error_of(const std::string& text) {
  try {
    (void)parse_toml_text<Doc>(text, "f.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string arrays(int depth) {
  return "x = " + std::string(depth, '[') + std::string(depth, ']') + "\n";
}

TEST(HardenedToml, NestingUpToTheLimitIsAcceptedOneMoreIsRejected) {
  EXPECT_EQ(error_of(arrays(max_nesting)), "");
  EXPECT_THAT(error_of(arrays(max_nesting + 1)),
              HasSubstr("f.toml:1: arrays, inline tables and dotted keys nest more than 64"));
}

TEST(HardenedToml, InlineTablesCount) {
  auto inline_tables = [](int depth) {
    std::string s = "x = ";
    for (int i = 0; i < depth; ++i) s += "{a = ";
    return s + "1" + std::string(depth, '}') + "\n";
  };
  EXPECT_EQ(error_of(inline_tables(max_nesting)), "");
  EXPECT_THAT(error_of(inline_tables(max_nesting + 1)), HasSubstr("nest more than 64"));
  EXPECT_THAT(error_of("a = 1\n\n" + inline_tables(4000)), HasSubstr("f.toml:3:"));
}

TEST(HardenedToml, DottedKeysAndHeadersCount) {
  std::string key = "k";  // 64 components: 63 tables below the top level, then the value
  for (int i = 1; i < max_nesting; ++i) key += ".k";
  EXPECT_EQ(error_of(key + ".k = 1\n"), "");
  EXPECT_THAT(error_of(key + ".k.k = 1\n"), HasSubstr("nest more than 64"));
  EXPECT_EQ(error_of("[" + key + "]\nx = 1\n"), "");
  EXPECT_THAT(error_of("[" + key + "]\nx.y = 1\n"), HasSubstr("f.toml:2:"));
  EXPECT_THAT(error_of("[[" + key + ".\"q\"]]\n"), HasSubstr("nest more than 64"));
  // Keys inside inline tables add to the table's own level.
  EXPECT_THAT(error_of("x = {" + key + " = [1]}\n"), HasSubstr("nest more than 64"));
}

TEST(HardenedToml, BracketsInStringsAndCommentsDoNotCount) {
  const std::string many(5000, '[');
  EXPECT_EQ(error_of("a = \"" + many + "\"\nb = '" + many + "'\n# " + many + "\n"), "");
  EXPECT_EQ(error_of("a = \"\"\"\n" + many + "\n\"\"\"\nb = '''" + many + "'''\n"), "");
  EXPECT_EQ(error_of("a = \"\\\"" + many + "\"\n"), "");  // an escaped quote
  EXPECT_EQ(error_of("\"" + many + "\" = 1\n"), "");      // a quoted key
}

TEST(HardenedToml, MultiLineStringEndingInQuotesDoesNotHideWhatFollows) {
  // """x"""" is the string x" (a delimiter may follow up to two quotes of content).
  EXPECT_THAT(error_of("a = [\"\"\"x\"\"\"\", " + std::string(6000, '[') + "\n"),
              HasSubstr("nest more than 64"));
  EXPECT_THAT(error_of("a = ['''x''''', " + std::string(6000, '[') + "\n"),
              HasSubstr("nest more than 64"));
}

TEST(HardenedToml, NumbersOutOfRangeAreRejectedNamingLineAndKey) {
  EXPECT_THAT(error_of("[t]\nx = 1e400\n"), HasSubstr("f.toml:2: t.x: 1e400 is out of range"));
  EXPECT_THAT(error_of("x = -1e400\n"), HasSubstr("x: -1e400 is out of range"));
  EXPECT_THAT(error_of("x = 1e-400\n"), HasSubstr("x: 1e-400 is out of range"));
  EXPECT_THAT(error_of("a = [1,\n  [2, 1_0e999]]\n"), HasSubstr("f.toml:2: a[1][1]: 1_0e999"));
  EXPECT_THAT(error_of("s = 99999999999999999999\n"), HasSubstr("s: 99999999999999999999 is out"));
  EXPECT_THAT(error_of("s = -9223372036854775809\n"), HasSubstr("is out of range"));
  EXPECT_THAT(error_of("s = 0x7fffffffffffffffff\n"), HasSubstr("is out of range"));
  EXPECT_THAT(error_of("t = {u = 9_223_372_036_854_775_808}\n"), HasSubstr("t.u: 9_223"));
}

TEST(HardenedToml, NumbersAtTheEdgesOfTheRangeAreAccepted) {
  const Doc d = parse_toml_text<Doc>(
      "a = 9223372036854775807\nb = -9223372036854775808\nc = 1.7976931348623157e308\n"
      "d = 0.0\ne = -0.0\nf = 5e-324\ng = inf\nh = 0x7fffffffffffffff\ni = 0\n",
      "f.toml");
  EXPECT_EQ(d.at("a").as_integer(), INT64_MAX);
  EXPECT_EQ(d.at("b").as_integer(), INT64_MIN);
  EXPECT_EQ(d.at("c").as_floating(), 1.7976931348623157e308);
  EXPECT_EQ(d.at("h").as_integer(), INT64_MAX);
}

TEST(HardenedToml, SyntaxErrorsNameFileAndLine) {
  EXPECT_THAT(error_of("a = 1\nb = \n"),
              HasSubstr("f.toml:2: TOML syntax error (not a valid TOML document)"));
}

TEST(HardenedToml, SyntaxErrorQuotesABoundedPartOfAHugeLine) {
  const std::string msg = error_of("bad = " + std::string(1 << 20, 'x') + "\n");
  EXPECT_THAT(msg, HasSubstr("TOML syntax error"));
  EXPECT_LT(msg.size(), 2000u);
}

TEST(HardenedToml, BoundedLinesCutsEachLongLineOnACharacterBoundary) {
  EXPECT_EQ(bounded_lines("short\nlines", 5), "short\nlines");
  EXPECT_EQ(bounded_lines("abcdefgh\nxy", 3), "abc...\nxy");
  EXPECT_EQ(bounded_lines("ab\xc3\xa9z", 3), "ab...");  // never half of the é
}

TEST(HardenedToml, InvalidUtf8IsRejectedNamingLineAndColumn) {
  // Found by fuzzing: toml11 read out of bounds reporting these in literal strings.
  EXPECT_THAT(error_of("a = 1\nb = '''x\xff'''\n"),
              HasSubstr("f.toml:2: not valid UTF-8 (byte 0xFF in column 9)"));
  EXPECT_THAT(error_of("'k\xc3' = 1\n"), HasSubstr("f.toml:1: not valid UTF-8 (byte 0xC3"));
  EXPECT_THAT(error_of("a = \"\xed\xa0\x80\"\n"), HasSubstr("not valid UTF-8"));  // surrogate
  EXPECT_THAT(error_of("a = \"\xc0\xaf\"\n"), HasSubstr("not valid UTF-8"));      // overlong
  EXPECT_THAT(error_of("a = \"\xf4\x90\x80\x80\"\n"), HasSubstr("not valid UTF-8"));
  EXPECT_EQ(error_of("a = \"\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"\n"), "");
}

TEST(HardenedToml, TextLargerThanTheLimitIsRejected) {
  EXPECT_THAT(error_of(std::string(max_file_bytes + 1, ' ')), HasSubstr("the limit is 16 MiB"));
}

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (std::filesystem::path(::testing::TempDir()) / "fbvv-toml-XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir = tmpl;
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string error_reading(const std::filesystem::path& p) {
    try {
      (void)read_input_file(p, "case file");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir;
};

TEST_F(InputFile, ReadsARegularFileAlsoBehindASymlink) {
  std::ofstream(dir / "a.toml") << "x = 1\n";
  std::filesystem::create_symlink(dir / "a.toml", dir / "link.toml");
  EXPECT_EQ(read_input_file(dir / "link.toml", "case file"), "x = 1\n");
}

TEST_F(InputFile, RejectsWhatIsNotARegularFile) {
  EXPECT_THAT(error_reading(dir / "none.toml"), HasSubstr("cannot open case file: no such file"));
  EXPECT_THAT(error_reading(dir), HasSubstr("cannot open case file: it is a directory"));
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_THAT(error_reading(dir / "fifo"), HasSubstr("it is not a regular file"));
  std::filesystem::create_symlink("/dev/zero", dir / "zero.toml");
  EXPECT_THAT(error_reading(dir / "zero.toml"), HasSubstr("it is not a regular file"));
}

TEST_F(InputFile, RejectsAFileLargerThanTheLimit) {
  std::ofstream(dir / "big.toml") << "x = 1\n";
  std::filesystem::resize_file(dir / "big.toml", max_file_bytes + 1);
  EXPECT_THAT(error_reading(dir / "big.toml"), HasSubstr("the limit is 16 MiB"));
}

}  // namespace
}  // namespace fbvv::toml_input
