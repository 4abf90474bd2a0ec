// Metric builders for verification cases (the same ones the rest of the project uses).
#pragma once
#include "results/metric_builders.hpp"

namespace fbvv::verification {

using results::at_most;
using results::info;
using results::rel_error;
using results::within_abs;
using results::within_rel;

}  // namespace fbvv::verification
