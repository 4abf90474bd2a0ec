// Drag coefficient of an isolated sphere (Kuwagi 2000 Eq. 33; Schiller & Naumann
// 1933 with Newton's constant above Re = 1000):
//
//   C_D = 24/Re (1 + 0.15 Re^0.687)   Re < 1000
//   C_D = 0.44                        Re >= 1000
//
// The laws use the product C_D Re, finite at Re = 0 (= 24, the Stokes limit), so a
// zero slip velocity never divides by zero.
#pragma once
#include <cmath>

namespace fbvv::coupling {

inline constexpr double newton_drag_coefficient = 0.44;
inline constexpr double newton_reynolds = 1000.0;  ///< switch to C_D = 0.44

/// C_D * Re for Re >= 0.
inline double drag_coefficient_times_reynolds(double re) {
  return re < newton_reynolds ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687))
                              : newton_drag_coefficient * re;
}

/// C_D for Re > 0.
inline double standard_drag_coefficient(double re) {
  return drag_coefficient_times_reynolds(re) / re;
}

/// Stokes drag coefficient 24/Re (the Re -> 0 limit).
inline double stokes_drag_coefficient(double re) {
  return 24.0 / re;
}

}  // namespace fbvv::coupling
