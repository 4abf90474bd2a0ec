// The acceptance file of the gate (docs/gating.md): default tolerances against the
// baseline, and rules matched by glob pattern on "<suite>/<case>/<metric>" that set
// other tolerances or ignore a metric. TOML, read with toml11; unknown keys, wrong
// types and negative tolerances are errors naming the key.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fbvv::report {

struct AcceptanceRule {
  std::string pattern;  ///< glob: '*' any run of characters ('/' included), '?', [set]
  std::optional<double> tol_abs;
  std::optional<double> tol_rel;
  bool ignore = false;
  std::string note;
  /// The metric fails its own check against the paper in the committed model (an
  /// acknowledged disagreement, `note` says which): the gate reports such a failure as
  /// "known" and still bounds the drift from the baseline. Needs a note.
  bool known_disagreement = false;
};

/// The tolerance that applies to one metric.
struct ResolvedTolerance {
  double tol_abs = 0.0;
  double tol_rel = 0.0;
  bool ignore = false;
  bool known_disagreement = false;
  std::string source;  ///< "defaults" or "rule N (pattern)"
  std::string note;
  /// max(tol_abs, tol_rel * |baseline|)
  double allowed(double baseline) const;
};

struct Acceptance {
  double tol_abs = 0.0;   ///< [defaults]
  double tol_rel = 1e-6;  ///< [defaults]
  std::vector<AcceptanceRule> rules;

  /// The first rule (in file order) whose pattern matches key decides; what it does
  /// not set comes from [defaults].
  ResolvedTolerance resolve(const std::string& key) const;
};

/// Parses acceptance TOML text; `name` is used in error messages.
Acceptance parse_acceptance(const std::string& text, const std::string& name);

/// Reads and parses an acceptance file. Throws InputError.
Acceptance read_acceptance(const std::filesystem::path& file);

/// True if the glob pattern matches the whole key.
bool glob_match(const std::string& pattern, const std::string& key);

}  // namespace fbvv::report
