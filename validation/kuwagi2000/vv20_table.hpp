// The kuwagi2000 campaign's ASME V&V 20 comparison (validation/vv20.hpp) of every
// quantity that has a number in reference_data/kuwagi2000/quantities.toml (Kuwagi 2000
// Tables 2-3, Fig. 8a at 1.21 s): S = the seed mean of the campaign's value, D = the
// paper's, E = S - D, and u_val = sqrt(u_num^2 + u_input^2 + u_D^2) with
//  - u_num not estimated: the campaign has no grid or time-step study;
//  - u_input = the seed standard deviation / sqrt(seeds), the standard error of S;
//  - u_D not stated: the paper's numbers are one run of its own simulation, and it
//    gives no spread for them.
// So u_val is u_input alone, defined only with at least 2 seeds; |E| <= u_val says the
// seeds cannot tell the model error from the noise of S. As metrics (with >= 2 seeds)
// and as the report table of docs/validation-kuwagi2000.md "V&V 20".
#pragma once
#include <string>
#include <vector>

#include "results/results.hpp"

namespace fbvv::validation::kuwagi2000 {

struct PaperQuantity {
  std::string id;             ///< the metric stem, e.g. "contact_points_total"
  std::string label;          ///< what it is, e.g. "Table 2: total contact points"
  std::string unit;           ///< SI unit ("1" for counts and fractions)
  std::string case_id;        ///< "case1" ...
  std::vector<double> seeds;  ///< the campaign's value per seed (non-finite: left out)
  double paper = 0;           ///< D, the paper's value
};

/// One row per quantity: quantity, case, S, D, E, E/D, u_num, u_input, u_D, u_val,
/// |E| <= u_val. For each quantity with >= 2 finite seeds, appends the metrics (info)
/// vv20_comparison_error_<id>_<case> [unit], vv20_u_val_<id>_<case> [unit] and
/// vv20_within_u_val_<id>_<case> [1] (1: |E| <= u_val); with fewer, the row says u_val
/// is not defined and no metric is added.
results::Table vv20_table(const std::vector<PaperQuantity>& quantities,
                          std::vector<results::Metric>& metrics);

}  // namespace fbvv::validation::kuwagi2000
