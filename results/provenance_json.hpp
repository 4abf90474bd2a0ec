// Provenance as JSON and the UTC timestamp format shared by result and baseline files.
#pragma once
#include <string>

#include "results/json_number.hpp"
#include "results/results.hpp"

namespace fbvv::results {

/// The provenance object of metrics.json (docs/metrics.md).
Json provenance_to_json(const Provenance& p);

/// Current UTC time as ISO 8601, e.g. "2026-12-12T08:07:19Z".
std::string utc_now_iso8601();

}  // namespace fbvv::results
