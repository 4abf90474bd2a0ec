// The gate's committed baseline (docs/gating.md): JSON
//   {schema: "fbvv-baseline/1", created_utc, provenance: {"<suite>/<case>": {...}},
//    metrics: {"<suite>/<case>/<metric>": {value, unit[, samples]}}}
// (samples: the per-seed values of an ensemble metric, results/metric_samples.hpp).
// Values use the results' number encoding ("nan"/"inf"/"-inf" for non-finite ones).
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "results/json_number.hpp"
#include "results/results.hpp"

namespace fbvv::report {

struct BaselineValue {
  double value = 0.0;
  std::string unit;
  std::vector<double> samples = {};  ///< per-seed values; empty for a deterministic metric
};

struct Baseline {
  std::string created_utc;
  results::Json provenance = results::Json::object();  ///< per case, as in metrics.json
  std::map<std::string, BaselineValue> metrics;        ///< sorted by key
};

inline constexpr const char* baseline_schema = "fbvv-baseline/1";

/// "<suite>/<case>/<metric>"
std::string metric_key(const results::CaseResult& r, const results::Metric& m);

/// Every case result below dir (at least one); throws InputError for none, a
/// malformed one, or two results of the same suite and case.
std::vector<results::CaseResult> load_candidate(const std::filesystem::path& dir);

/// The baseline that records the candidate's metrics (now as creation date).
Baseline baseline_from(const std::vector<results::CaseResult>& candidate);

/// Strict reading: InputError naming the file and key on any violation.
Baseline read_baseline(const std::filesystem::path& file);

std::string baseline_json(const Baseline& b);

/// Atomic: a sibling temporary file renamed over file.
void write_baseline(const Baseline& b, const std::filesystem::path& file);

}  // namespace fbvv::report
