// The schema's consistency rules (docs/metrics.md) beyond JSON types: names that are
// unique and usable as keys or file stems, plots that point at existing series and
// columns, rows as wide as their header. Used before writing and after reading.
#pragma once
#include <cstddef>
#include <string>

#include "results/results.hpp"

namespace fbvv::results {

/// Size limits of a report table (Table): a table is read by people, not a data dump.
inline constexpr std::size_t max_table_columns = 64;
inline constexpr std::size_t max_table_rows = 10'000;

/// True for a safe file stem: [A-Za-z0-9._-]+, not "." or "..".
bool is_safe_file_stem(const std::string& s);

/// Throws InputError "<where>: key '<key>': <problem>" on the first violation.
void validate_case_result(const CaseResult& r, const std::string& where);

}  // namespace fbvv::results
