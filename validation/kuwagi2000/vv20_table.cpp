// ASME V&V 20 table and metrics of the kuwagi2000 campaign (vv20_table.hpp).
#include "validation/kuwagi2000/vv20_table.hpp"

#include <fmt/core.h>

#include <cmath>

#include "results/metric_builders.hpp"
#include "stats/ensemble_stats.hpp"
#include "validation/ensemble_metrics.hpp"
#include "validation/vv20.hpp"

namespace fbvv::validation::kuwagi2000 {

results::Table vv20_table(const std::vector<PaperQuantity>& quantities,
                          std::vector<results::Metric>& metrics) {
  results::Table t{
      "vv20",
      "Validation uncertainty at the analysis time (ASME V&V 20): E = S - D against u_val",
      {"quantity", "case", "S (seed mean)", "D (paper)", "E = S - D", "E / D", "u_num", "u_input",
       "u_D", "u_val", "|E| <= u_val"},
      {},
      "S: the campaign's seed mean; D: Kuwagi 2000 (reference_data/kuwagi2000/quantities.toml). "
      "u_num not estimated: the campaign has no grid or time-step study. u_input = seed sd / "
      "sqrt(seeds), the standard error of S. u_D not stated: the paper's numbers are one run of "
      "its own simulation, with no spread given. So u_val = u_input, defined with 2 seeds or "
      "more; |E| <= u_val: the seeds cannot tell the model error from the noise of S; |E| > "
      "u_val: the model error is about E. The paper gives no Delta P level, so Delta P has no "
      "row."};
  auto num = [](double x) { return fmt::format("{:.4g}", x); };
  for (const auto& q : quantities) {
    const FiniteSeeds f = finite_seeds(q.seeds);
    const std::string tag = q.id + "_" + q.case_id;
    if (f.values.empty()) {
      t.rows.push_back({q.label, q.case_id, "no seed", num(q.paper), "—", "—", "not estimated", "—",
                        "not stated", "not defined", "—"});
      continue;
    }
    const stats::Summary s = stats::summarize(f.values);
    const double u_input = s.n >= 2 ? s.se : NAN;
    const Vv20 v = vv20(s.mean, q.paper, NAN, u_input, NAN);
    const bool defined = std::isfinite(v.u_val);
    t.rows.push_back(
        {q.label, q.case_id,
         s.n >= 2 ? fmt::format("{} ({} seeds)", num(s.mean), s.n) : num(s.mean) + " (one seed)",
         num(q.paper), fmt::format("{:+.4g}", v.comparison_error),
         fmt::format("{:+.1f} %", 100 * v.comparison_error / q.paper), "not estimated",
         defined ? num(u_input) : "—", "not stated", defined ? num(v.u_val) : "not defined",
         defined ? (v.within() ? "yes" : "no") : "—"});
    if (!defined) continue;  // one seed: no u_val, and no metric (never a NaN metric)
    metrics.push_back(results::info("vv20_comparison_error_" + tag, v.comparison_error, q.unit,
                                    fmt::format("ASME V&V 20: E = S - D, {} (seed mean) against "
                                                "the paper's {:g}",
                                                q.label, q.paper)));
    metrics.push_back(results::info(
        "vv20_u_val_" + tag, v.u_val, q.unit,
        fmt::format("ASME V&V 20: u_val of 1 contribution, u_input = seed sd / sqrt({}) (u_num "
                    "not estimated, u_D not stated)",
                    s.n)));
    metrics.push_back(results::info("vv20_within_u_val_" + tag, v.within() ? 1 : 0, "1",
                                    "1: |E| <= u_val, the model error is not resolved by the "
                                    "seeds; 0: the model error is about E"));
  }
  return t;
}

}  // namespace fbvv::validation::kuwagi2000
