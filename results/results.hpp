// The results schema (docs/metrics.md): what every verification case, validation
// campaign and simulation run writes, and what the report and the gate read.
// Nothing here depends on the solver: results may come from another code.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>
#include "common/sha256.hpp"

namespace fbvv::results {

inline constexpr const char* schema_version = "fbvv-results/1";

/// How a metric is judged against its reference.
///  within: |value - reference| <= allowed   (two-sided)
///  upper:  value <= reference + allowed      (e.g. an error bound, reference 0)
///  lower:  value >= reference - allowed
///  info:   reported, never judged (verdict "info")
/// allowed = max(tol_abs, tol_rel * |reference|).
enum class Comparison { within, upper, lower, info };

enum class Verdict { pass, fail, info };

struct Metric {
  std::string name;                 ///< unique within its case, e.g. "restitution_rel_error"
  double value = 0.0;               ///< NaN/inf is always a failure (unless info)
  std::string unit;                 ///< SI unit, "1" for dimensionless
  std::optional<double> reference;  ///< absent only for Comparison::info
  double tol_abs = 0.0;
  double tol_rel = 0.0;
  Comparison comparison = Comparison::within;
  std::string description;  ///< one line: what is measured and against what
  /// A seed ensemble's per-seed values (docs/metrics.md, "Samples"): empty for a
  /// deterministic metric, else 2..max_metric_samples finite values that `value`
  /// summarises (their mean, as validation/ensemble_metrics.hpp writes it). The own
  /// check judges `value`; the gate compares the samples when a rule asks for a test.
  std::vector<double> samples = {};

  /// The verdict from value, reference, tolerances and comparison.
  Verdict verdict() const;
  /// max(tol_abs, tol_rel*|reference|), 0 without a reference.
  double allowed() const;
};

/// A numeric table written as CSV (header line of column names, then rows).
struct Series {
  std::string name;                  ///< file stem: series/<name>.csv
  std::vector<std::string> columns;  ///< column names, with units in brackets, e.g. "t [s]"
  std::vector<std::vector<double>> rows;
};

/// A table of text cells for the report (e.g. a paper's table beside the simulated one):
/// pre-formatted by its producer, shown as written. Not read by the gate.
struct Table {
  std::string name;                            ///< unique within its case, an identifier
  std::string title;                           ///< caption
  std::vector<std::string> columns;            ///< header cells
  std::vector<std::vector<std::string>> rows;  ///< each as wide as columns
  std::string note;                            ///< one paragraph under the table (may be empty)
};

/// One curve of a plot: columns of a series.
struct PlotLine {
  std::string series;  ///< Series::name
  std::string x;       ///< column name
  std::string y;       ///< column name
  std::string title;   ///< legend entry
  /// "lines" | "points" | "linespoints" | "circles" | "map" | "errorbars"
  std::string style = "lines";
  /// "circles" only (particle snapshots): the radius column (axis units) and an integer
  /// colour column (a group label, < 0 = none, drawn grey).
  std::string radius = {};
  std::string color = {};
  /// "map" only (a field on a regular grid, e.g. an r-z solid-fraction map): the value
  /// column, drawn as a heat map of one cell per row (x, y the cell centre) with a colour
  /// bar over [0, max value]; rows with a non-finite x, y or value are left out.
  std::string value = {};
  /// "errorbars" only (a seed ensemble's mean with its spread): the column of the
  /// half-length of each vertical bar, y +- error (e.g. the 95 % interval's half-width);
  /// drawn as points joined by lines; rows with a non-finite error are left out.
  std::string error = {};
};

/// A figure the report renders with gnuplot (PNG and SVG).
struct Plot {
  std::string name;  ///< file stem of the figure
  std::string title;
  std::string xlabel;
  std::string ylabel;
  bool logx = false;
  bool logy = false;
  std::vector<PlotLine> lines;
};

struct Provenance {
  std::string git_commit;
  std::string compiler;
  std::string cxx_flags;
  std::string build_type;
  std::string fbvv_version;
  std::string date_utc;  ///< ISO 8601
  std::string host;
  std::string case_sha256;  ///< hash of the case file or of the case's parameters
  int threads = 1;
};

/// Everything one case (verification case, campaign case, or run) produced.
struct CaseResult {
  std::string suite;    ///< "verification", "validation/kuwagi2000", "run", ...
  std::string case_id;  ///< e.g. "contact-hooke"
  std::string title;
  std::string description;
  Provenance provenance;
  double wall_time_s = 0.0;
  std::vector<Metric> metrics;
  std::vector<Series> series;
  std::vector<Plot> plots;
  std::vector<Table> tables;  ///< optional in metrics.json ("tables")

  /// fail if any metric fails or if there is no metric; pass otherwise.
  Verdict verdict() const;
};

/// Provenance of this build and machine, with the current UTC date.
Provenance current_provenance(const std::string& case_sha256, int threads);

/// SHA-256 of a byte string, lower-case hex (common/sha256.hpp).
using fbvv::sha256_hex;

/// Writes <dir>/metrics.json and <dir>/series/*.csv atomically: everything goes to
/// a temporary sibling folder that is renamed over <dir> only when complete, so a
/// killed run never leaves a folder that looks complete.
void write_case_result(const CaseResult& result, const std::filesystem::path& dir);

/// Reads <dir>/metrics.json and its series. Throws fbvv::InputError naming the file
/// and the key on any schema violation (a missing field, a wrong type, an unknown
/// comparison) — a malformed result is never silently accepted.
CaseResult read_case_result(const std::filesystem::path& dir);

/// Every case folder (holding metrics.json) below root, sorted by path.
std::vector<std::filesystem::path> find_case_dirs(const std::filesystem::path& root);

std::string to_string(Verdict v);
std::string to_string(Comparison c);
Comparison comparison_from_string(const std::string& s);  ///< throws InputError

}  // namespace fbvv::results
