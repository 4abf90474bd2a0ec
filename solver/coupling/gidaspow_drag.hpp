// Gidaspow drag with shape factor and drag scale factor (S2 Table 2 Eq. 4–8; physics
// notes §3.2):
//
//   f_d,i = V_p,i beta / (1 - eps) (u - v_i),    S_P = -(1/V_cell) sum xi f_d,i
//   eps <  0.8: beta = 150 eps_p^2 mu / (eps (phi d)^2) + 1.75 eps_p rho |u - v| / (phi d)
//   eps >= 0.8: beta = 3/4 C_D eps_p eps rho |u - v| / d * eps^-2.65
//   C_D = 24/(eps Re) (1 + 0.15 (eps Re)^0.687) for eps Re < 1000, else 0.44
//   Re = rho |u - v| phi d / mu,   eps_p = 1 - eps
//
// S2 prints the dilute branch with rho_p and without the factor eps; the standard
// Gidaspow (1994) form above, with eps rho_g, is used (the printed one is not even
// dimensionally a gas drag). The branch switch is discontinuous at eps = 0.8 (the
// drag-limits verification case measures the jump). Optional, not the default:
// the smooth blend of Lu & Gidaspow (2003),
//   beta = (1 - w) beta_dilute + w beta_dense,  w = 1/2 + atan(262.5 (eps_p - 0.2)) / pi.
// The drag scale factor xi (S2: 0.3 at Bo_g = 5, 0.2 at Bo_g = 50) multiplies the
// force on the particle and its reaction on the gas.
#pragma once
#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/coupling/drag_coefficient.hpp"

namespace fbvv::coupling {

struct GidaspowParams {
  double viscosity = 0;         ///< mu [Pa s] > 0
  double density = 0;           ///< rho_g [kg/m^3] > 0
  double shape_factor = 1.0;    ///< phi in (0, 1] (S2: 0.82)
  double drag_scale = 1.0;      ///< xi > 0 (S2: 0.2–0.3)
  double switch_voidage = 0.8;  ///< in (0, 1]
  bool smooth_blend = false;    ///< Lu & Gidaspow 2003 blend instead of the switch
};

/// Throws fbvv::InputError naming the bad parameter.
void validate(const GidaspowParams& p);

/// Dense (Ergun) branch of beta / eps_p [kg/(m^3 s)].
inline double gidaspow_dense_beta_over_solids(double eps, double d, double slip,
                                              const GidaspowParams& p) {
  const double pd = p.shape_factor * d;
  return 150.0 * (1.0 - eps) * p.viscosity / (eps * pd * pd) + 1.75 * p.density * slip / pd;
}

/// Dilute (Wen–Yu) branch of beta / eps_p: 3/4 C_D eps rho |u - v| / d eps^-2.65, with
/// C_D |u - v| = (C_D eps Re) mu / (eps rho phi d).
inline double gidaspow_dilute_beta_over_solids(double eps, double d, double slip,
                                               const GidaspowParams& p) {
  const double eps_re = eps * p.density * slip * p.shape_factor * d / p.viscosity;
  const double cd_slip = drag_coefficient_times_reynolds(eps_re) * p.viscosity /
                         (eps * p.density * p.shape_factor * d);
  return 0.75 * cd_slip * eps * p.density / d * std::pow(eps, -2.65);
}

/// Weight of the dense branch in the smooth blend.
inline double gidaspow_blend_weight(double eps) {
  return 0.5 + std::atan(262.5 * ((1.0 - eps) - 0.2)) / constants::pi;
}

/// beta / eps_p, finite at eps = 1 (the single-particle limit).
inline double gidaspow_beta_over_solids(double eps, double d, double slip,
                                        const GidaspowParams& p) {
  if (p.smooth_blend) {
    const double w = gidaspow_blend_weight(eps);
    return (1.0 - w) * gidaspow_dilute_beta_over_solids(eps, d, slip, p) +
           w * gidaspow_dense_beta_over_solids(eps, d, slip, p);
  }
  return eps < p.switch_voidage ? gidaspow_dense_beta_over_solids(eps, d, slip, p)
                                : gidaspow_dilute_beta_over_solids(eps, d, slip, p);
}

/// beta [kg/(m^3 s)] of Eq. 6 (without xi).
inline double gidaspow_beta(double eps, double d, double slip, const GidaspowParams& p) {
  return (1.0 - eps) * gidaspow_beta_over_solids(eps, d, slip, p);
}

/// Coefficient c [kg/s] of the force on one particle of volume V_p, xi f_d = c (u - v):
/// c = xi V_p beta / (1 - eps).
inline double gidaspow_particle_coefficient(double eps, double d, double particle_volume,
                                            double slip, const GidaspowParams& p) {
  return p.drag_scale * particle_volume * gidaspow_beta_over_solids(eps, d, slip, p);
}

}  // namespace fbvv::coupling
