// The schema's consistency rules (docs/metrics.md) beyond JSON types: names that are
// unique and usable as keys or file stems, plots that point at existing series and
// columns, rows as wide as their header. Used before writing and after reading.
#pragma once
#include <string>

#include "results/results.hpp"

namespace fbvv::results {

/// True for a safe file stem: [A-Za-z0-9._-]+, not "." or "..".
bool is_safe_file_stem(const std::string& s);

/// Throws InputError "<where>: key '<key>': <problem>" on the first violation.
void validate_case_result(const CaseResult& r, const std::string& where);

}  // namespace fbvv::results
