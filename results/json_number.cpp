// Numbers in result files (see json_number.hpp).
#include "results/json_number.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace fbvv::results {

Json encode_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

std::optional<double> decode_number(const Json& j) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const auto& s = j.get_ref<const std::string&>();
    if (s == "nan") return std::nan("");
    if (s == "inf") return HUGE_VAL;
    if (s == "-inf") return -HUGE_VAL;
  }
  return std::nullopt;
}

std::string format_number_exact(double x) {
  if (std::isnan(x)) return "nan";  // also normalizes "-nan"
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::optional<double> parse_number_exact(std::string_view field) {
  if (field.empty() || field.size() > 64) return std::nullopt;
  // strtod skips leading blanks; a field is a number only if it is nothing else.
  const unsigned char c0 = static_cast<unsigned char>(field.front());
  if (!(std::isdigit(c0) || c0 == '-' || c0 == '+' || c0 == '.' || c0 == 'n' || c0 == 'i' ||
        c0 == 'N' || c0 == 'I'))
    return std::nullopt;
  const std::string s(field);
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  // ERANGE on underflow still yields the correctly rounded subnormal or zero, and on
  // overflow +-HUGE_VAL: both are the value the text denotes.
  return x;
}

}  // namespace fbvv::results
