// GSL Brent root finding (see gsl_brent.hpp).
#include "verification/reference/gsl_brent.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <string>

#include "common/error.hpp"

namespace fbvv::verification {

double brent_root(const std::function<double(double)>& f, double lo, double hi, double rel_tol,
                  double abs_tol) {
  const double f_lo = f(lo), f_hi = f(hi);
  if (f_lo == 0.0) return lo;
  if (f_hi == 0.0) return hi;
  if ((f_lo < 0) == (f_hi < 0))
    throw NumericalError("GSL Brent: root not bracketed in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
  gsl_set_error_handler_off();
  gsl_function fn;
  fn.function = [](double x, void* p) {
    return (*static_cast<const std::function<double(double)>*>(p))(x);
  };
  fn.params = const_cast<std::function<double(double)>*>(&f);
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (gsl_root_fsolver_set(s, &fn, lo, hi) != GSL_SUCCESS) {
    gsl_root_fsolver_free(s);
    throw NumericalError("GSL Brent: set-up failed");
  }
  int status = GSL_CONTINUE;
  for (int i = 0; i < 1000 && status == GSL_CONTINUE; ++i) {
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s),
                                    abs_tol, rel_tol);
  }
  const double r = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  if (status != GSL_SUCCESS) throw NumericalError("GSL Brent: did not converge");
  return r;
}

}  // namespace fbvv::verification
