// Delta P windows and defluidization time of one kuwagi2000 run (pressure_drop_windows.hpp).
#include "validation/kuwagi2000/pressure_drop_windows.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "common/error.hpp"

namespace fbvv::validation::kuwagi2000 {

std::vector<Window> windows(const results::Series& s, std::size_t ty, double t0, double t1,
                            double w) {
  std::vector<Window> out;
  for (double a = t0; a + w <= t1 + 1e-9; a += w) {
    double sum = 0, sq = 0;
    int n = 0;
    for (const auto& row : s.rows)
      if (row[0] >= a - 1e-12 && row[0] < a + w - 1e-12) {
        sum += row[ty];
        sq += row[ty] * row[ty];
        ++n;
      }
    if (n < 2) continue;
    const double mean = sum / n;
    out.push_back({a + 0.5 * w, mean, std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1)))});
  }
  return out;
}

DpRun dp_run(const results::Series& dp, std::size_t c, const std::string& run_id, double t_bubbling,
             double ts, double w) {
  const double t_end = dp.rows.empty() ? 0 : dp.rows.back()[0];
  const auto before = windows(dp, c, t_bubbling, ts, w);
  DpRun d;
  d.after = windows(dp, c, ts, t_end, w);
  d.all = windows(dp, c, t_bubbling, t_end, w);
  if (d.after.size() < 4)
    throw InputError(
        fmt::format("kuwagi2000: case {} has {} Delta P windows after {} s; the "
                    "trend tests need >= 4 (shorten params.window)",
                    run_id, d.after.size(), ts));
  double sum = 0;
  for (const auto& x : d.after) sum += x.mean;
  d.mean_after = sum / d.after.size();
  if (!before.empty()) {
    double s = 0;
    for (const auto& x : before) s += x.std;
    d.ref_std = s / before.size();
  }
  // t_defl: the start of the first window after t_s from which every later window's
  // Delta P standard deviation stays below half the bubbling bed's (before t_s).
  d.t_defl = t_end;
  for (std::size_t k = 0; k < d.after.size(); ++k) {
    bool quiet = std::isfinite(d.ref_std);
    for (std::size_t m = k; m < d.after.size() && quiet; ++m)
      quiet = d.after[m].std < 0.5 * d.ref_std;
    if (quiet) {
      d.t_defl = d.after[k].t_mid - 0.5 * w;
      d.defluidized = true;
      break;
    }
  }
  return d;
}

}  // namespace fbvv::validation::kuwagi2000
