// The acceptance file of the gate (docs/gating.md): default tolerances against the
// baseline, and rules matched by glob pattern on "<suite>/<case>/<metric>" that set
// other tolerances or ignore a metric, and may ask for a statistical test of seed
// ensembles (test = "equivalence" or "difference", docs/gating.md "Ensembles"). TOML,
// read with toml11; unknown keys, wrong types and negative tolerances are errors naming
// the key.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fbvv::report {

/// How a metric that carries samples on both sides is compared with its baseline:
///  exact:       |candidate - baseline| <= allowed, on the values (the default, and the
///               only comparison for metrics without samples);
///  equivalence: TOST within +-allowed (pass when equivalent at alpha = 0.05);
///  difference:  Welch's t test of no change (fail on any difference shown), passing
///               only when TOST also shows equivalence within +-allowed.
enum class EnsembleTest { exact, equivalence, difference };

std::string to_string(EnsembleTest t);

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
  /// A statistical test of the ensembles (needs tol_abs or tol_rel in the rule: the
  /// equivalence margin).
  EnsembleTest test = EnsembleTest::exact;
};

/// The tolerance that applies to one metric.
struct ResolvedTolerance {
  double tol_abs = 0.0;
  double tol_rel = 0.0;
  bool ignore = false;
  bool known_disagreement = false;
  EnsembleTest test = EnsembleTest::exact;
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
