// Validation uncertainty after ASME V&V 20-2009 (Standard for Verification and Validation
// in Computational Fluid Dynamics and Heat Transfer, Sec. 1-5 and 7): the comparison
// error E = S - D of a simulated value S against the experiment D, and the validation
// standard uncertainty u_val = sqrt(u_num^2 + u_input^2 + u_D^2) from the numerical
// uncertainty (a grid or time-step study), the input uncertainty (here the seed spread
// of S) and the experiment's own. The model error delta_model lies in E +- u_val (about
// 68 % for normal errors); |E| <= u_val says the comparison cannot tell the model error
// from the uncertainties, |E| >> u_val that the model error is about E. A contribution
// that was not estimated is NaN: it is left out of u_val and reported as such.
#pragma once
#include <cmath>

namespace fbvv::validation {

struct Vv20 {
  double comparison_error = NAN;                          ///< E = S - D
  double u_num = NAN, u_input = NAN, u_experiment = NAN;  ///< NaN: not estimated
  double u_val = NAN;     ///< of the finite contributions; NaN if none is finite
  int contributions = 0;  ///< how many of the three entered u_val
  /// |E| <= u_val (false when u_val is NaN: nothing bounds the model error).
  bool within() const { return std::isfinite(u_val) && std::abs(comparison_error) <= u_val; }
};

inline Vv20 vv20(double simulated, double experiment, double u_num, double u_input,
                 double u_experiment) {
  Vv20 v;
  v.comparison_error = simulated - experiment;
  v.u_num = u_num;
  v.u_input = u_input;
  v.u_experiment = u_experiment;
  double sq = 0;
  for (double u : {u_num, u_input, u_experiment})
    if (std::isfinite(u)) {
      sq += u * u;
      ++v.contributions;
    }
  if (v.contributions > 0) v.u_val = std::sqrt(sq);
  return v;
}

}  // namespace fbvv::validation
