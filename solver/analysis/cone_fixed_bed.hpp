// One-dimensional fixed-bed model of a conical spouted bed (S2 Fig. 1; physics notes §3.2,
// §4.2 "Order of magnitude"; docs/cone-fixed-bed.md): the semi-analytic pressure drop of
// a packed bed in a cone frustum and the minimum spouting velocity u_ms(h0) where it
// carries the bed's buoyant weight.
//
// The vessel is ConeGeometry (axis vertical, inlet radius R_i, half-angle theta; above the
// cone height H_c a cylinder of radius R_o). With z the height above the distributor:
//
//   superficial velocity   U(z) = U_in A_in / A(z)                          [m/s]
//   pressure gradient      G(z) = -dp/dz = xi beta(eps, d, U/eps) U / eps^2  [Pa/m]
//
// with beta the Gidaspow beta of S2 Table 2 Eq. 6 (solver/coupling/gidaspow_drag.hpp):
// the gas momentum -eps dp/dz = xi beta u at the interstitial velocity u = U/eps. On the
// dense branch (the default: Ergun at phi d, whatever the voidage) this is
//   G = xi [150 (1-eps)^2 mu U / (eps^3 (phi d)^2) + 1.75 (1-eps) rho_g U^2 / (eps^3 phi d)],
// which is xi times Ergun's pressure gradient with phi d (xi = phi = 1: Ergun). The option
// `switched` uses the law as the CFD-DEM does: the branch of gidaspow_beta_over_solids at
// each voidage (dilute Wen-Yu above the switch voidage, or the smooth blend).
// The dynamic pressure p(z) = ∫_z^h0 G (p(h0) = 0; the gas's hydrostatic head excluded,
// as a differential probe measures it) gives, for a bed of height h0:
//
//   Delta P    = ∫_0^h0 G dz                                   bed pressure drop [Pa]
//   F_drag     = ∫_0^h0 G A dz                                 fluid force on the bed [N]
//   F_wall,z   = ∫ p n_z dA_wall = -∫_0^h0 p(z) dA/dz dz        gas on the inclined wall [N]
//   W'         = (rho_p - rho_g) g ∫_0^h0 (1 - eps) A dz        buoyant weight [N]
//
// F_drag (drag plus the pressure-gradient force on the particles, which sum to G per unit
// bed volume) is what lifts the bed; integrating by parts, F_drag = Delta P A_in - F_wall,z
// with F_wall,z < 0 (the gas pushes the outward-leaning wall down), so F_drag > Delta P A_in.
// u_ms two ways: Delta P A_in = W' (the paper's normalised pressure drop = 1) and
// F_drag = W' (the force that carries the bed; the wall's share excluded).
//
// Numerics: composite Gauss-Legendre quadrature (20 nodes per panel). Panels break at the
// voidage table's nodes, at the cone height H_c, and (switched drag) where the profile
// crosses the switch voidage, so the integrand is smooth on every panel; within a stretch
// the panels are at most r(z_left)/tan(theta) long, so the poles of A_in/A at
// z = -R_i/tan(theta) stay three half-lengths from every panel's centre (Bernstein
// ellipse rho >= 5.8, error ~ rho^-40 < 1e-30: round-off limited). F_wall,z is computed
// from its definition, the pressure on the wall, with p at each outer node by its own
// Gauss-Legendre integral over [z, panel end] plus the panels above. u_ms: both criteria
// increase strictly with U_in and are negative at 0, so the root is bracketed by doubling
// an upper bound from 0.1 m/s and found by bisection to |hi - lo| <= 1e-14 hi (about 50
// halvings of one quadrature each; nothing faster is needed, and bisection cannot fail).
#pragma once
#include <vector>

#include "solver/core/cone_geometry.hpp"
#include "solver/core/constants.hpp"
#include "solver/coupling/gidaspow_drag.hpp"

namespace fbvv::analysis {

/// Voidage eps(z) of the packed bed: linear interpolation in a table, constant beyond its
/// ends (a profile measured at cell centres starts above the distributor). One point is a
/// uniform bed.
struct VoidageProfile {
  std::vector<double> height;   ///< z above the distributor [m], strictly increasing, >= 0
  std::vector<double> voidage;  ///< eps at those heights, in (0, 1)

  static VoidageProfile uniform(double eps) { return {{0.0}, {eps}}; }
  /// eps at z [m] (validated tables only).
  double at(double z) const;
};

enum class FixedBedDrag {
  dense,     ///< Gidaspow's dense (Ergun) branch at every voidage (S2's phi, xi)
  switched,  ///< gidaspow_beta_over_solids: the branch switch (or blend) of the CFD-DEM
};

struct ConeFixedBedInputs {
  ConeGeometry geometry;          ///< the vessel; included_angle_deg = 0 is a cylinder
  double particle_diameter = 0;   ///< d (S2: Sauter mean 58e-6) [m]
  double particle_density = 0;    ///< rho_p [kg/m^3], > rho_g
  coupling::GidaspowParams drag;  ///< mu, rho_g, phi, xi (and the switch, for `switched`)
  FixedBedDrag branch = FixedBedDrag::dense;
  VoidageProfile voidage;                        ///< eps(z)
  double gravity = constants::standard_gravity;  ///< g [m/s^2]
};

/// The four integrals of a bed of height h0 at one inlet velocity.
struct FixedBedForces {
  double pressure_drop = 0;        ///< Delta P [Pa]
  double drag_force = 0;           ///< F_drag, upward [N]
  double wall_pressure_force = 0;  ///< F_wall,z, the gas's vertical force on the wall [N] (<= 0)
  double buoyant_weight = 0;       ///< W' [N]
};

struct MinimumSpoutingVelocity {
  double by_pressure_drop = 0;  ///< U_in where Delta P A_in = W' [m/s]
  double by_drag_force = 0;     ///< U_in where F_drag = W' [m/s]
};

class ConeFixedBed {
 public:
  /// Throws fbvv::InputError naming the argument (geometry.*, particle_diameter,
  /// particle_density, drag.*, voidage.*, gravity) and what is allowed.
  explicit ConeFixedBed(ConeFixedBedInputs inputs);

  const ConeFixedBedInputs& inputs() const { return in_; }

  /// U(z) [m/s] for the inlet superficial velocity u_in [m/s].
  double superficial_velocity(double u_in, double z) const;
  /// G(z) = -dp/dz [Pa/m].
  double pressure_gradient(double u_in, double z) const;
  /// Delta P [Pa] of the bed of height h0 [m].
  double pressure_drop(double u_in, double h0) const;
  /// p(z) - p(h0) [Pa], 0 <= z <= h0.
  double pressure_above(double u_in, double z, double h0) const;
  /// F_drag [N].
  double drag_force(double u_in, double h0) const;
  /// W' [N].
  double buoyant_weight(double h0) const;
  /// All four integrals (the wall force from the pressure on the wall).
  FixedBedForces forces(double u_in, double h0) const;
  /// u_ms(h0) by both criteria.
  MinimumSpoutingVelocity minimum_spouting_velocity(double h0) const;

 private:
  ConeFixedBedInputs in_;
  /// Panel ends covering [0, h0] on which the integrand is smooth.
  std::vector<double> panels(double h0) const;
  template <class F>
  double integrate(double h0, F&& f) const;
};

}  // namespace fbvv::analysis
