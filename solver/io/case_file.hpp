// Loading and validating case files (TOML, docs/case-format.md).
#pragma once
#include <filesystem>
#include <string>

#include "solver/io/case.hpp"

namespace fbvv::io {

/// Parses and validates a case file. Throws fbvv::InputError with a message that
/// names the file, the key (and the line where the parser gives one) and what is
/// allowed, for: a missing or unreadable file, TOML syntax errors, unknown keys,
/// wrong types, missing required values, unphysical values (negative stiffness,
/// e outside (0, 1], ...) and unstable ones (time step above the stated fraction of
/// the contact duration).
Case load_case_file(const std::filesystem::path& path);

/// Same, from TOML text; `origin` names it in messages.
Case load_case_string(const std::string& toml_text, const std::string& origin);

/// The physical and stability checks alone, for cases built in code. Throws
/// InputError naming the offending field with its TOML key (e.g. "contact.restitution").
void validate_case(const Case& c);

}  // namespace fbvv::io
