// "Did you mean" suggestions for misspelt keys and option values: the nearest
// candidate by optimal-string-alignment distance (Levenshtein plus adjacent
// transpositions, so "nromal" is one edit from "normal").
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fbvv::io {

/// Edits (insert, delete, substitute, swap two adjacent characters) turning a into b.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Largest distance still offered as a suggestion for a word of this length:
/// 1 up to 4 characters, 2 up to 8, 3 beyond (a quarter to a third of the word).
std::size_t suggestion_threshold(std::size_t length);

/// The candidate nearest to `word` if it is within suggestion_threshold(word.size());
/// ties go to the earlier candidate. Case-insensitive for the comparison.
std::optional<std::string> nearest_candidate(std::string_view word,
                                             const std::vector<std::string>& candidates);

}  // namespace fbvv::io
