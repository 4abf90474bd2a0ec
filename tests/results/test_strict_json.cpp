// Strict JSON: out-of-range numbers, repeated keys and deep nesting are errors naming
// the key; ordinary numbers (subnormals, int64 bounds) read unchanged.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "common/error.hpp"
#include "results/strict_json.hpp"

namespace fbvv::results {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_json_strict(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StrictJson, OrdinaryNumbersAndBoundsReadUnchanged) {
  const Json j = parse_json_strict(
      R"({"a": [1, -9223372036854775808, 9223372036854775807, 4.9406564584124654e-324,
               1.7976931348623157e308, 0.0, 0e5, -0.0]})",
      "f.json");
  EXPECT_EQ(j["a"][1].get<std::int64_t>(), std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(j["a"][2].get<std::int64_t>(), std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(j["a"][3].get<double>(), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(j["a"][4].get<double>(), std::numeric_limits<double>::max());
}

TEST(StrictJson, OutOfRangeNumbersNameTheirKey) {
  EXPECT_EQ(error_of(R"({"m": [{"v": 1e400}]})"),
            "f.json: key 'm[0].v': the number 1e400 is beyond the range of a double (magnitude "
            "at most 1.7976931348623157e308)");
  EXPECT_NE(error_of(R"({"m": {"t": -1e400}})").find("key 'm.t'"), std::string::npos);
  EXPECT_NE(error_of(R"({"x": 1e-400})").find("key 'x': the number 1e-400 is too small"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"s": 99999999999999999999})").find("key 's': the integer"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"s": 9223372036854775808})").find("beyond the 64-bit signed range"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"s": -9223372036854775809})").find("beyond the 64-bit signed range"),
            std::string::npos);
}

TEST(StrictJson, RepeatedKeyIsAnError) {
  EXPECT_NE(error_of(R"({"a": {"b": 1, "b": 2}})").find("key 'a.b': given twice"),
            std::string::npos);
  // The same key in different objects is fine.
  EXPECT_EQ(error_of(R"({"a": {"b": 1}, "c": {"b": 2}})"), "(no error)");
}

TEST(StrictJson, NestingIsBounded) {
  const std::string ok(max_json_depth, '[');
  EXPECT_EQ(error_of(ok + std::string(max_json_depth, ']')), "(no error)");
  const std::string deep(100000, '[');
  EXPECT_NE(error_of(deep + std::string(100000, ']')).find("nested more than 64 levels"),
            std::string::npos);
}

TEST(StrictJson, SyntaxErrorsSayWhere) {
  const std::string e = error_of(R"({"a": [1, 2,]})");
  EXPECT_NE(e.find("f.json: not valid JSON (in 'a[2]')"), std::string::npos) << e;
}

}  // namespace
}  // namespace fbvv::results
