// Wen & Yu (1966) drag on one particle in a dilute cell, as Kuwagi 2000 Eq. 31–33
// write it:
//
//   F_l = (pi/8) C_D' rho eps^2 |u - v_l| (u - v_l) d^2,   C_D' = eps^-4.65 C_D(Re),
//   Re = rho eps d |u - v_l| / mu
//
// returned as the coefficient c of F_l = c (u - v_l):
//   c = (pi/8) eps^-2.65 rho d^2 |u - v_l| C_D = 3 pi mu d eps^-3.65 (C_D Re / 24),
// which is Stokes' 3 pi mu d at eps = 1, Re -> 0.
#pragma once
#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/coupling/drag_coefficient.hpp"

namespace fbvv::coupling {

/// Particle Reynolds number of Eq. 33 (includes eps).
inline double wen_yu_reynolds(double eps, double d, double slip, double mu, double rho) {
  return rho * eps * d * slip / mu;
}

/// c [kg/s] of F_l = c (u - v_l) for eps in (0, 1], d [m], slip |u - v_l| [m/s].
inline double wen_yu_particle_coefficient(double eps, double d, double slip, double mu,
                                          double rho) {
  const double re = wen_yu_reynolds(eps, d, slip, mu, rho);
  return 3.0 * constants::pi * mu * d * std::pow(eps, -3.65) * drag_coefficient_times_reynolds(re) /
         24.0;
}

}  // namespace fbvv::coupling
