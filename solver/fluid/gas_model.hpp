// What the gas equations contain (physics notes §2; Kuwagi 2000 Eq. 1–2, S2 Table 2
// Eq. 1–2, 9), with the terms Kuwagi drops and S2 keeps as switches:
//
//   d(eps rho u)/dt + div(eps rho u u) = -eps grad p - f + eps rho g + div(eps tau)
//   tau = mu (grad u + grad u^T - 2/3 (div u) I)
//
// S2 prints the stress term as "- div(eps tau)" with tau = mu(...): that is the
// momentum-flux sign convention (tau = -mu(...)); the physical stress enters with +.
// The gas density is constant (low Mach number; the Kuwagi gas at 1273 K and air at
// 300 K are both used at fixed pressure), so continuity is d(eps)/dt + div(eps u) = 0.
#pragma once

namespace fbvv::fluid {

struct GasProperties {
  double density = 0;    ///< rho_g [kg/m^3] > 0
  double viscosity = 0;  ///< mu [Pa s] > 0
};

/// Convective interpolation of the momentum equations: first-order upwind
/// (Patankar's upwind, formal order 1) or central differencing applied as a deferred
/// correction on the upwind operator (formal order 2; the converged solution is the
/// central one).
enum class ConvectionScheme { upwind, central };

struct GasPhysics {
  bool convection = true;      ///< div(eps rho u u) (off: creeping flow)
  bool viscous_stress = true;  ///< div(eps tau) (Kuwagi: off, S2: on)
  bool gravity = true;         ///< eps rho g (Kuwagi: off, S2: on)
  double gravity_x = 0;        ///< g [m/s^2] (along r must be 0 when axisymmetric)
  double gravity_y = -9.81;
  ConvectionScheme scheme = ConvectionScheme::central;
  /// Sloped cut-cell walls: no-slip (shear from cut_wall_shear.hpp) or free-slip.
  bool cut_walls_no_slip = true;
};

/// Throws fbvv::InputError naming the bad parameter.
void validate_gas(const GasProperties& gas);
void validate_physics(const GasPhysics& physics, bool axisymmetric);

}  // namespace fbvv::fluid
