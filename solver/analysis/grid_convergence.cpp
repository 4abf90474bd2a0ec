// Grid convergence index (see the header): Celik et al. 2008, Eqs. 1-4.
#include "solver/analysis/grid_convergence.hpp"

#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace fbvv::analysis {

GridConvergence grid_convergence(double h1, double h2, double h3, double f1, double f2, double f3) {
  for (double x : {h1, h2, h3, f1, f2, f3})
    if (!std::isfinite(x))
      throw InputError("grid convergence: a cell size or solution is not finite");
  if (!(h1 > 0) || !(h2 > h1) || !(h3 > h2))
    throw InputError(
        "grid convergence: cell sizes must be positive and grow fine to coarse (h1 < h2 < h3)");
  GridConvergence g;
  g.ratio_21 = h2 / h1;
  g.ratio_32 = h3 / h2;
  const double e32 = f3 - f2, e21 = f2 - f1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (e21 == 0 || e32 == 0) {  // the two finest (or coarsest) agree to the last digit
    g.order = nan;
    g.extrapolated = f1;
    g.approximate_error = f1 != 0 ? std::abs(e21 / f1) : nan;
    g.extrapolated_error = 0;
    g.gci_fine = nan;
    return g;
  }
  const double s = e32 / e21 > 0 ? 1.0 : -1.0;
  g.oscillatory = s < 0;
  const double r21 = g.ratio_21, r32 = g.ratio_32;
  const double a = std::log(std::abs(e32 / e21));
  double p = std::abs(a) / std::log(r21);  // q = 0: the constant-ratio order
  bool settled = false;
  for (g.iterations = 1; g.iterations <= 200; ++g.iterations) {
    const double num = std::pow(r21, p) - s, den = std::pow(r32, p) - s;
    if (!(num > 0) || !(den > 0)) break;  // q undefined: keep the last p
    const double next = std::abs(a + std::log(num / den)) / std::log(r21);
    if (std::abs(next - p) <= 1e-12 * std::max(1.0, std::abs(next))) {
      p = next;
      settled = true;
      break;
    }
    p = next;
  }
  if (!settled)
    throw InputError(
        "grid convergence: the apparent order did not settle (the three solutions "
        "are not in the asymptotic range)");
  g.order = p;
  const double rp = std::pow(r21, p);
  g.extrapolated = (rp * f1 - f2) / (rp - 1);
  g.approximate_error = std::abs(e21 / f1);
  g.extrapolated_error = std::abs((g.extrapolated - f1) / g.extrapolated);
  g.gci_fine = 1.25 * g.approximate_error / (rp - 1);
  return g;
}

}  // namespace fbvv::analysis
