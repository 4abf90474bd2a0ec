// The Delta P statistics of one kuwagi2000 run (docs/validation-kuwagi2000.md, "Metrics
// and their definitions"; Kuwagi 2000 Fig. 4a): non-overlapping windows of the bed
// pressure drop with their mean and standard deviation (the fluctuation amplitude), the
// mean Delta P after sintering starts, the bubbling bed's mean window standard deviation
// (windows from `bubbling_from` to the sintering start t_s), and the defluidization time
// t_defl: the start of the first window after t_s from which every later window's
// standard deviation stays below half the bubbling bed's (the end time if none).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "results/results.hpp"

namespace fbvv::validation::kuwagi2000 {

struct Window {
  double t_mid, mean, std;  ///< [s], [Pa], [Pa]
};

/// Non-overlapping windows of width w [s] over [t0, t1] of the rows (t, ..., y at column
/// ty) of `s`; a window with fewer than 2 samples is left out.
std::vector<Window> windows(const results::Series& s, std::size_t ty, double t0, double t1,
                            double w);

/// The Delta P statistics of one run.
struct DpRun {
  std::vector<Window> after;  ///< the windows from t_s to the end
  std::vector<Window> all;    ///< the windows from bubbling_from to the end
  double mean_after = NAN;    ///< mean of the window means after t_s [Pa]
  double ref_std = NAN;       ///< mean window standard deviation before t_s [Pa]
  double t_defl = NAN;        ///< defluidization time, or the end time [s]
  bool defluidized = false;
};

/// From the pressure-drop series `dp` (time in column 0, Delta P [Pa] in column c).
/// Throws fbvv::InputError naming `run_id` when fewer than 4 windows follow t_s (the
/// trend tests need 4).
DpRun dp_run(const results::Series& dp, std::size_t c, const std::string& run_id, double t_bubbling,
             double ts, double w);

}  // namespace fbvv::validation::kuwagi2000
