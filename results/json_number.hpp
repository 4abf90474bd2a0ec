// Numbers in result files. JSON has no NaN or infinity, so a non-finite double is
// written as the string "nan", "inf" or "-inf" and read back as that value (so a
// NaN metric is seen, and fails, instead of turning into null or a parse error).
// Series CSVs use %.17g, which round-trips every double exactly.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace fbvv::results {

using Json = nlohmann::ordered_json;

/// A JSON number, or "nan" / "inf" / "-inf" for non-finite values.
Json encode_number(double x);

/// The value of a JSON number or of "nan" / "inf" / "-inf"; nullopt for anything else.
std::optional<double> decode_number(const Json& j);

/// %.17g with non-finite values spelled "nan", "inf", "-inf".
std::string format_number_exact(double x);

/// Parses a whole field written by format_number_exact (or any decimal / exponent
/// form strtod accepts, "nan" and "inf" included); nullopt unless the whole field is
/// a number.
std::optional<double> parse_number_exact(std::string_view field);

}  // namespace fbvv::results
