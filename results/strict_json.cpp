// Strict JSON parsing (see strict_json.hpp): a SAX pass that checks numbers, keys and
// depth, naming the key of the first violation, then the ordinary DOM parse.
#include "results/strict_json.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <vector>

#include "common/error.hpp"

namespace fbvv::results {
namespace {

/// The checks, as a SAX handler of nlohmann::json (sax_parse).
class StrictChecks {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  explicit StrictChecks(const std::string& file) : file_(file) {}

  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool string(string_t&) { return value(); }
  bool binary(binary_t&) { return value(); }
  bool number_integer(number_integer_t) { return value(); }
  bool number_unsigned(number_unsigned_t x) {
    if (x > static_cast<number_unsigned_t>(std::numeric_limits<std::int64_t>::max()))
      fail("the integer " + std::to_string(x) +
           " is beyond the 64-bit signed range (at most 9223372036854775807)");
    return value();
  }
  bool number_float(number_float_t x, const string_t& text) {
    const bool integer_syntax = text.find_first_of(".eE") == string_t::npos;
    if (integer_syntax)
      fail("the integer " + shorten(text) +
           " is beyond the 64-bit signed range (at most 9223372036854775807)");
    if (!std::isfinite(x)) fail("the number " + shorten(text) + out_of_double_range);
    if (x == 0.0 && has_nonzero_mantissa(text))
      fail("the number " + shorten(text) +
           " is too small for a double (it would become 0; the smallest is 4.9e-324)");
    return value();
  }

  bool start_object(std::size_t) { return open(true); }
  bool key(string_t& k) {
    Level& top = stack_.back();
    if (!top.keys.insert(k).second) {
      top.key = k;
      fail("given twice in the same object");
    }
    top.key = k;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(false); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& e) {
    if (e.id == 406)  // the lexer's "number overflow"
      fail("the number " + shorten(token) + out_of_double_range);
    throw InputError(file_ + ": not valid JSON (in '" + path() + "'): " + e.what());
  }

 private:
  static constexpr const char* out_of_double_range =
      " is beyond the range of a double (magnitude at most 1.7976931348623157e308)";

  struct Level {
    bool object = false;
    std::set<std::string> keys;
    std::string key;
    std::size_t index = 0;
  };

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(file_ + ": key '" + path() + "': " + problem);
  }

  static std::string shorten(const std::string& s) {
    return s.size() > 40 ? s.substr(0, 40) + "..." : s;
  }

  static bool has_nonzero_mantissa(const std::string& text) {
    for (char c : text) {
      if (c == 'e' || c == 'E') break;
      if (c >= '1' && c <= '9') return true;
    }
    return false;
  }

  /// "metrics[2].value": the place of the value being read.
  std::string path() const {
    std::string p;
    for (const auto& l : stack_) {
      if (l.object) {
        if (!p.empty()) p += '.';
        p += l.key;
      } else {
        p += "[" + std::to_string(l.index) + "]";
      }
    }
    return p.empty() ? "(top level)" : p;
  }

  bool value() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    return true;
  }

  bool open(bool object) {
    if (static_cast<int>(stack_.size()) >= max_json_depth)
      fail("nested more than " + std::to_string(max_json_depth) + " levels deep");
    stack_.push_back(Level{object, {}, {}, 0});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return value();
  }

  const std::string& file_;
  std::vector<Level> stack_;
};

}  // namespace

Json parse_json_strict(std::string_view text, const std::string& file) {
  StrictChecks checks(file);
  Json::sax_parse(text.begin(), text.end(), &checks);
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not valid JSON: " + e.what());
  }
}

}  // namespace fbvv::results
