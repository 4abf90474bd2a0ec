// GSL Brent root finding as an independent reference for the verification cases:
// the root of a continuous f on a bracket [lo, hi] with f(lo) f(hi) <= 0.
#pragma once
#include <functional>

namespace fbvv::verification {

/// Root of f in [lo, hi] to |hi - lo| <= abs_tol + rel_tol |root| (GSL Brent).
/// Throws fbvv::NumericalError if the root is not bracketed or does not converge.
double brent_root(const std::function<double(double)>& f, double lo, double hi,
                  double rel_tol = 1e-15, double abs_tol = 0.0);

}  // namespace fbvv::verification
