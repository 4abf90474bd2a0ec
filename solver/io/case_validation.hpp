// The physical and stability checks of a Case (docs/case-format.md, "Validation"),
// shared by the file loader and by cases built in code (validate_case in
// case_file.hpp). When the case came from a file, a SourceMap turns each offending
// field into its file line.
#pragma once
#include "solver/io/case.hpp"
#include "solver/io/toml_reader.hpp"

namespace fbvv::io {

/// Random sequential insertion of equal spheres saturates at these solid fractions
/// (jamming limits: 0.3841 for spheres in 3D, 0.5472 for discs in 2D); a request
/// above them cannot be placed however many attempts are allowed.
inline constexpr double kRandomInsertionLimit3D = 0.3841;
inline constexpr double kRandomInsertionLimit2D = 0.5472;

/// Throws InputError for the first invalid field; `sources` (may be null) locates
/// fields in the file the case was read from.
void validate_case_fields(const Case& c, const SourceMap* sources);

}  // namespace fbvv::io
