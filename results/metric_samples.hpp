// The optional per-seed values of a metric (docs/metrics.md, "Samples"): a metric of a
// seed ensemble carries the N values its `value` summarises, in metrics.json and in the
// gate's baseline, so the gate can compare ensembles (docs/gating.md, "Ensembles").
// Present means: at least 2 finite numbers, at most max_metric_samples. One rule for
// the writer's check, the metrics.json reader and the baseline reader.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "results/json_number.hpp"

namespace fbvv::results {

/// At most this many samples per metric (a seed ensemble is tens of runs; the bound
/// keeps files and the gate's tests small whatever a result claims).
inline constexpr std::size_t max_metric_samples = 10'000;

/// Empty (no samples) or 2..max_metric_samples finite values; otherwise InputError
/// "<where>: key '<key>' (metric '<metric>'): <problem>".
void check_metric_samples(const std::vector<double>& samples, const std::string& where,
                          const std::string& key, const std::string& metric);

/// The samples of a JSON array of numbers (strictly: no strings, no "nan"), checked as
/// above; errors name the file (`where`), the key and the metric.
std::vector<double> read_metric_samples(const Json& j, const std::string& where,
                                        const std::string& key, const std::string& metric);

/// The JSON array written for samples (all finite, so plain numbers).
Json metric_samples_json(const std::vector<double>& samples);

}  // namespace fbvv::results
