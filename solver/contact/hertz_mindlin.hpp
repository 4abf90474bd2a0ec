// Hertz–Mindlin no-slip contact with viscous damping (S2 Table 4; EDEM form).
//   F_n = (4/3) E* sqrt(R* delta) delta + eta_n v_n,   eta_n = -2 sqrt(5/6) beta sqrt(S_n m*)
//   S_n = 2 E* sqrt(R* delta),  S_t = 8 G* sqrt(R* delta)
//   F_t = -S_t delta_t - eta_t v_t (incremental),       eta_t = -2 sqrt(5/6) beta sqrt(S_t m*)
//   Coulomb cap |F_t| <= mu |F_n|, spring truncated to the cap.
// Effective moduli of a pair: 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j,
//   1/G* = 2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j; a rigid wall contributes 0.
#pragma once
#include <cmath>

#include "solver/contact/contact_geometry.hpp"
#include "solver/contact/coulomb_limit.hpp"
#include "solver/contact/damping.hpp"

namespace fbvv::contact {

/// E* for two bodies of moduli E, nu (pass E = inf for a rigid wall).
inline double effective_youngs_modulus(double e_i, double nu_i, double e_j, double nu_j) {
  const double inv = (1 - nu_i * nu_i) / e_i + (std::isinf(e_j) ? 0.0 : (1 - nu_j * nu_j) / e_j);
  return 1.0 / inv;
}
/// G* for two bodies (E = inf for a rigid wall).
inline double effective_shear_modulus(double e_i, double nu_i, double e_j, double nu_j) {
  const double inv = 2 * (2 - nu_i) * (1 + nu_i) / e_i +
                     (std::isinf(e_j) ? 0.0 : 2 * (2 - nu_j) * (1 + nu_j) / e_j);
  return 1.0 / inv;
}

struct HertzMindlinParams {
  double effective_youngs_modulus = 0;  ///< E* [Pa]
  double effective_shear_modulus = 0;   ///< G* [Pa]
  double restitution = 1;               ///< e in (0, 1]
  double friction = INFINITY;           ///< mu
};

class HertzMindlin {
 public:
  explicit HertzMindlin(const HertzMindlinParams& p)
      : p_(p),
        damping_factor_(-2.0 * std::sqrt(5.0 / 6.0) * hertz_beta_from_restitution(p.restitution)) {}

  const HertzMindlinParams& params() const { return p_; }

  ContactForce evaluate(const ContactGeometry& g, Vec3& tangential_spring, double dt) const {
    ContactForce out;
    const Vec3& n = g.normal;
    const double sqrt_rd = std::sqrt(g.reduced_radius * g.overlap);
    const double s_n = 2.0 * p_.effective_youngs_modulus * sqrt_rd;
    const double s_t = 8.0 * p_.effective_shear_modulus * sqrt_rd;
    const double vn = g.relative_velocity.dot(n);
    const double eta_n = damping_factor_ * std::sqrt(s_n * g.reduced_mass);
    const double eta_t = damping_factor_ * std::sqrt(s_t * g.reduced_mass);
    out.normal_force = (2.0 / 3.0) * s_n * g.overlap + eta_n * vn;  // (4/3) E* sqrt(R*) d^1.5

    const Vec3 vt = g.relative_velocity - vn * n;
    advance_tangential_spring(tangential_spring, g, dt);
    Vec3 ft = -s_t * tangential_spring - eta_t * vt;
    out.sliding =
        apply_coulomb_limit(ft, tangential_spring, s_t, p_.friction * std::abs(out.normal_force));
    out.tangential_force = ft;
    out.force = -out.normal_force * n + ft;
    return out;
  }

 private:
  HertzMindlinParams p_;
  double damping_factor_;
};

/// Hertz stiffness constant K = (4/3) E* sqrt(R*) [N/m^1.5].
inline double hertz_constant(double e_star, double r_star) {
  return 4.0 / 3.0 * e_star * std::sqrt(r_star);
}

/// 2 I (5/4)^{2/5} = 3.218065...: t_H / (m*^2/(K^2 v))^{1/5} (see hertz_contact_duration).
inline double hertz_duration_coefficient() {
  return 2.0 * std::tgamma(1.4) * std::sqrt(constants::pi) / std::tgamma(0.9) * std::pow(1.25, 0.4);
}

/// Duration of an undamped head-on Hertz collision at approach speed v [s]:
///   t_H = 2 I delta_max / v,  I = int_0^1 (1 - u^{5/2})^{-1/2} du = Gamma(7/5) sqrt(pi) /
///   Gamma(9/10), i.e. t_H = 2.943275 delta_max / v = 3.218065 (m*^2 / (K^2 v))^{1/5}.
/// (Written with the particle mass m of one of two equal spheres, m* = m/2, the
/// coefficient is 2.4388: Kuwagi's K11 value 2.44. The 2.9432 of physics.md §1.2 is
/// the delta_max/v coefficient; see docs/decisions.md.)
inline double hertz_contact_duration(double reduced_mass, double k_hertz, double v) {
  return hertz_duration_coefficient() *
         std::pow(reduced_mass * reduced_mass / (k_hertz * k_hertz * v), 0.2);
}

/// Maximum overlap of an undamped head-on Hertz collision [m]:
/// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5) = (5 m* v^2 / (4 K))^(2/5).
inline double hertz_max_overlap(double reduced_mass, double k_hertz, double v) {
  return std::pow(5.0 * reduced_mass * v * v / (4.0 * k_hertz), 0.4);
}

}  // namespace fbvv::contact
