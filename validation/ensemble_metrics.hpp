// Metric builders for seed ensembles, shared by the campaign analyses (issue 14): a
// quantity measured once per seed becomes one metric whose value is the seed mean and
// whose samples are the per-seed values (docs/metrics.md, "Samples"), so the report can
// show its spread and the gate can compare ensembles (docs/gating.md, "Ensembles"); and
// an ordering of conditions that holds only beyond the seeds' 95 % intervals; and a
// quantity over time or condition as a series drawn with its 95 % interval as error bars.
//
// The spread travels as the samples, not as companion metrics: standard deviation,
// standard error and the Student-t interval follow from them (stats::summarize), and
// companions `<name>_sd`, `<name>_ci95_*` would themselves be noisy metrics the gate
// compares. The description states them for a reader of metrics.json.
#pragma once
#include <fmt/core.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "results/metric_samples.hpp"
#include "stats/ensemble_stats.hpp"
#include "validation/statement_metrics.hpp"

namespace fbvv::validation {

/// "mean of 5 seeds, sd 0.0012, 95 % CI [0.191, 0.194]" (with "; 1 seed without a
/// value" when some are missing); for descriptions.
inline std::string ensemble_text(const stats::Summary& s, int missing) {
  std::string t = s.n >= 2   ? fmt::format("mean of {} seeds, sd {:.3g}, 95 % CI [{:.4g}, {:.4g}]",
                                           s.n, s.sd, s.ci95_low, s.ci95_high)
                  : s.n == 1 ? std::string("one seed")
                             : std::string("no seed");
  if (missing > 0)
    t += fmt::format("; {} seed{} without a value", missing, missing == 1 ? "" : "s");
  return t;
}

/// The seeds' finite values and how many were not finite (a seed whose run did not
/// produce the quantity, e.g. a ramp that never reached the bubbling threshold).
struct FiniteSeeds {
  std::vector<double> values;
  int missing = 0;
};

inline FiniteSeeds finite_seeds(const std::vector<double>& seeds) {
  FiniteSeeds f;
  for (double v : seeds) {
    if (std::isfinite(v))
      f.values.push_back(v);
    else
      ++f.missing;
  }
  return f;
}

/// One metric of a seed ensemble. `prototype` gives the name, unit, reference,
/// tolerances, comparison and description (any builder of results/metric_builders.hpp
/// or statement_metrics.hpp; its value is replaced). The value becomes the mean of the
/// finite seeds, the samples those seeds (with at least 2 of them; one seed gives a
/// plain metric of that value, none gives NaN, which fails unless the metric is info),
/// and the description ends with ensemble_text. The own check judges the mean.
inline results::Metric seed_ensemble(results::Metric prototype, const std::vector<double>& seeds) {
  const FiniteSeeds f = finite_seeds(seeds);
  results::Metric m = std::move(prototype);
  m.samples.clear();
  if (f.values.empty()) {
    m.value = NAN;
    m.description += " (" + ensemble_text(stats::Summary{}, f.missing) + ")";
    return m;
  }
  const stats::Summary s = stats::summarize(f.values);
  m.value = s.mean;
  if (f.values.size() >= 2 && f.values.size() <= results::max_metric_samples) m.samples = f.values;
  m.description += " (" + ensemble_text(s, f.missing) + ")";
  return m;
}

/// Convenience: an info metric of a seed ensemble.
inline results::Metric seed_ensemble_info(std::string name, const std::vector<double>& seeds,
                                          std::string unit, std::string description) {
  return seed_ensemble(results::info(std::move(name), 0.0, std::move(unit), std::move(description)),
                       seeds);
}

/// Whether each condition's ensemble lies below the next one's: `holds` on the means,
/// `resolved` only where every step is beyond the 95 % intervals (the upper end of one
/// below the lower end of the next; never with fewer than 2 seeds).
struct EnsembleOrdering {
  bool holds = true;
  bool resolved = true;
};

inline EnsembleOrdering increasing_beyond_intervals(const std::vector<stats::Summary>& chain) {
  EnsembleOrdering o;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    o.holds = o.holds && chain[k - 1].mean < chain[k].mean;
    o.resolved = o.resolved && stats::below_beyond_intervals(chain[k - 1], chain[k]);
  }
  if (chain.size() < 2) o.holds = o.resolved = false;
  return o;
}

/// A paper's ordering statement (Case 2 < 1 < 3) on seed ensembles: the statement
/// metric (statement_metrics.hpp) holds only when the ordering holds beyond the
/// intervals; a second, info metric `<name>_on_means` says whether it holds on the means
/// alone, so a reader sees an ordering the seeds cannot resolve.
inline std::vector<results::Metric> ordering_statement(bool judged, const std::string& name,
                                                       const std::vector<stats::Summary>& chain,
                                                       const std::string& description) {
  const EnsembleOrdering o = increasing_beyond_intervals(chain);
  return {
      paper_statement(judged, name, o.resolved, description + ", beyond the seeds' 95 % intervals"),
      results::info(name + "_on_means", o.holds ? 1.0 : 0.0, "1",
                    description + ", on the seed means alone (1 = holds)")};
}

/// A quantity of a seed ensemble over x, as a series and the plot line that draws its
/// mean with the 95 % interval as error bars (PlotLine style "errorbars").
struct EnsembleSeries {
  results::Series series;
  results::PlotLine line;
};

/// y_per_seed[k][i] is seed k's value at x[i] (every seed as long as x; a non-finite
/// value is left out at its point). Columns: x_column, "<quantity> mean [unit]",
/// "<quantity> ci95 [unit]" (the interval's half-width, NaN with fewer than 2 finite
/// seeds at the point, so the point is not drawn), "<quantity> sd [unit]" and
/// "<quantity> seeds [1]". Throws InputError for seeds of another length.
inline EnsembleSeries ensemble_series(std::string name, const std::string& x_column,
                                      const std::vector<double>& x, const std::string& quantity,
                                      const std::string& unit,
                                      const std::vector<std::vector<double>>& y_per_seed,
                                      std::string title) {
  EnsembleSeries e;
  const std::string mean = quantity + " mean [" + unit + "]";
  const std::string ci = quantity + " ci95 [" + unit + "]";
  e.series.name = name;
  e.series.columns = {x_column, mean, ci, quantity + " sd [" + unit + "]", quantity + " seeds [1]"};
  for (std::size_t k = 0; k < y_per_seed.size(); ++k)
    if (y_per_seed[k].size() != x.size())
      throw InputError(fmt::format("ensemble series '{}': seed {} has {} values for {} points",
                                   name, k, y_per_seed[k].size(), x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<double> at;
    for (const auto& seed : y_per_seed) at.push_back(seed[i]);
    const FiniteSeeds f = finite_seeds(at);
    const stats::Summary s =
        f.values.empty() ? stats::Summary{0, NAN, NAN, NAN, NAN, NAN} : stats::summarize(f.values);
    e.series.rows.push_back(
        {x[i], s.mean, s.n >= 2 ? s.ci95_half_width() : NAN, s.sd, static_cast<double>(s.n)});
  }
  e.line.series = std::move(name);
  e.line.x = x_column;
  e.line.y = mean;
  e.line.title = std::move(title);
  e.line.style = "errorbars";
  e.line.error = ci;
  return e;
}

}  // namespace fbvv::validation
