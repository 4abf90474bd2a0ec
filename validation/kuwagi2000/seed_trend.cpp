// Trend of a window series over a seed ensemble (seed_trend.hpp).
#include "validation/kuwagi2000/seed_trend.hpp"

#include <fmt/core.h>

#include "common/error.hpp"

namespace fbvv::validation::kuwagi2000 {

SeedTrend seed_trend(const std::vector<double>& t,
                     const std::vector<std::vector<double>>& y_per_seed, double alpha) {
  if (y_per_seed.empty()) throw InputError("kuwagi2000 seed trend: no seed");
  for (std::size_t k = 0; k < y_per_seed.size(); ++k)
    if (y_per_seed[k].size() != t.size())
      throw InputError(fmt::format("kuwagi2000 seed trend: seed {} has {} values for {} times", k,
                                   y_per_seed[k].size(), t.size()));
  SeedTrend out;
  const auto decreases = [alpha](const analysis::MannKendallResult& m) {
    return m.theil_sen_slope < 0 && m.p_decreasing < alpha;
  };
  out.no_seed_decreases = true;
  for (const auto& y : y_per_seed) {
    out.per_seed.push_back(analysis::mann_kendall(t, y));
    out.no_seed_decreases = out.no_seed_decreases && !decreases(out.per_seed.back());
  }
  // The seed mean at each time (one seed: its own values, bit for bit).
  out.seed_mean_series.assign(t.size(), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    double sum = 0;
    for (const auto& y : y_per_seed) sum += y[i];
    out.seed_mean_series[i] = sum / static_cast<double>(y_per_seed.size());
  }
  out.of_seed_mean = y_per_seed.size() == 1 ? out.per_seed.front()
                                            : analysis::mann_kendall(t, out.seed_mean_series);
  const double slope = out.of_seed_mean.theil_sen_slope;
  out.sign = slope > 0 ? 1 : slope < 0 ? -1 : 0;
  out.seeds_agree = out.sign != 0;
  for (const auto& m : out.per_seed) {
    const double s = m.theil_sen_slope;
    out.seeds_agree = out.seeds_agree && (s > 0 ? 1 : s < 0 ? -1 : 0) == out.sign;
  }
  out.sign_resolved =
      y_per_seed.size() >= 2 && out.seeds_agree && out.of_seed_mean.p_two_sided < alpha;
  out.decreases_on_means = decreases(out.of_seed_mean);
  out.no_seed_decreases = out.no_seed_decreases && !out.decreases_on_means;
  return out;
}

}  // namespace fbvv::validation::kuwagi2000
