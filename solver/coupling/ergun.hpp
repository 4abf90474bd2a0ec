// Ergun (1952) interphase force per unit bed volume, as Kuwagi 2000 Eq. 29 writes it
// for the dense cells (eps < 0.8):
//
//   f = beta (u - v),  beta = 150 (1-eps)^2 mu / (eps d^2) + 1.75 (1-eps) rho |u - v| / d
//
// With the gas momentum -eps grad p - f (S2 form) a fixed bed gives
// -dp/dx = f/eps = 150 (1-eps)^2 mu U / (eps^3 d^2) + 1.75 (1-eps) rho U^2 / (eps^3 d),
// U = eps |u| the superficial velocity: Ergun's pressure drop (bed_correlations.hpp).
#pragma once

namespace fbvv::coupling {

/// beta [kg/(m^3 s)] of Eq. 29 for voidage eps in (0, 1], diameter d [m],
/// slip speed |u - v| [m/s], gas viscosity mu [Pa s] and density rho [kg/m^3].
inline double ergun_beta(double eps, double d, double slip, double mu, double rho) {
  const double solid = 1.0 - eps;
  return 150.0 * solid * solid * mu / (eps * d * d) + 1.75 * solid * rho * slip / d;
}

}  // namespace fbvv::coupling
