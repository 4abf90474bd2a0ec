// JKR adhesive contact for DEM runs (Johnson, Kendall & Roberts 1971; S2 Table 4 as
// restated in physics.md §1.3): the JKR elastic–adhesive normal force of jkr.hpp with
// the Hertz–Mindlin (EDEM) dashpots and the incremental, Coulomb-capped tangential
// spring, their stiffnesses taken at the JKR contact radius a instead of Hertz's
// sqrt(R* delta). With E*, G* the effective moduli, R* the reduced radius, m* the
// reduced mass and w the work of adhesion (w = 2 Gamma for the surface energy Gamma):
//   F_n = F_JKR(a) + eta_n v_n,   F_JKR(a) = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3)
//   delta(a) = a^2 / R* - sqrt(2 pi w a / E*)            (a on the stable branch a >= a_c)
//   S_n = 2 E* a,  S_t = 8 G* a,  eta_{n,t} = -2 sqrt(5/6) beta sqrt(S_{n,t} m*),
//   beta = ln e / sqrt(ln^2 e + pi^2)                     (damping.hpp)
//   F_t = -S_t delta_t - eta_t v_t (incremental),  |F_t| <= mu |F_n| (spring truncated)
// Hysteresis (JkrState): a contact forms when the overlap becomes positive and persists
// into negative overlap down to delta_c = -3 a_c^2 / R*, a_c = (pi w R*^2 / (8 E*))^(1/3);
// below delta_c it breaks (JKR state and tangential spring cleared). The pull-off force
// (load control) is 1.5 pi w R*. With w = 0 the law is Hertz–Mindlin exactly
// (a = sqrt(R* delta), delta_c = 0): the non-cohesive wall law.
// Stored energy of a contact (elastic + surface, 0 for separated surfaces; Maugis 2000):
//   U(a) = 8 E* a^5 / (15 R*^2) - (P_1^2 - F_JKR^2) / (4 E* a) - pi w a^2,
//   P_1 = 4 E* a^3 / (3 R*),  with dU/d delta = F_JKR along the stable branch,
// plus S_t |delta_t|^2 / 2 in the tangential spring. SI units throughout; the choices
// (damping at a, Coulomb cap on |F_n|, rigid non-cohesive walls) are in
// docs/decisions.md, "Cohesion (van der Waals, JKR)".
#pragma once
#include <cmath>

#include "solver/contact/contact_geometry.hpp"
#include "solver/contact/coulomb_limit.hpp"
#include "solver/contact/damping.hpp"
#include "solver/contact/jkr.hpp"
#include "solver/contact/parameter_check.hpp"

namespace fbvv::contact {

struct JkrDemParams {
  JkrParams jkr;                       ///< E* [Pa], energy [J/m^2] (0: Hertz), its convention
  double effective_shear_modulus = 0;  ///< G* [Pa] > 0
  double restitution = 1;              ///< e in (0, 1] of the dashpots (EDEM beta)
  double friction = INFINITY;          ///< mu >= 0 (inf: never slides)
};

inline void validate(const JkrDemParams& p) {
  validate(p.jkr);
  require_positive("jkr.effective_shear_modulus", p.effective_shear_modulus);
  require_parameter(p.restitution > 0.0 && p.restitution <= 1.0, "jkr.restitution", p.restitution,
                    "in (0, 1]");
  require_parameter(!std::isnan(p.friction) && p.friction >= 0.0, "jkr.friction", p.friction,
                    ">= 0 (inf: never slides)");
}

class JkrDem {
 public:
  explicit JkrDem(const JkrDemParams& p)
      : p_((validate(p), p)),
        jkr_(p.jkr),
        damping_factor_(-2.0 * std::sqrt(5.0 / 6.0) * hertz_beta_from_restitution(p.restitution)) {}

  const JkrDemParams& params() const { return p_; }
  const Jkr& jkr() const { return jkr_; }

  /// Largest surface gap at which a pair not yet in contact feels a force [m]: 0, a
  /// contact forms on touching (formed contacts are kept by acts() and JkrState).
  double range() const { return 0.0; }

  /// True when the pair must be evaluated: touching, or a formed contact not yet
  /// stretched below delta_c (negative overlap).
  bool acts(double overlap, double r_star, const JkrState& s) const {
    return overlap > 0.0 || (s.in_contact && overlap >= jkr_.separation_overlap(r_star));
  }

  /// Force on i; updates the hysteresis state and advances the tangential spring by dt.
  /// Set g.first_step = !s.in_contact before the call (the onset of the spring).
  ContactForce evaluate(const ContactGeometry& g, Vec3& tangential_spring, JkrState& s,
                        double dt) const {
    ContactForce out;
    if (!acts(g.overlap, g.reduced_radius, s)) {  // apart, or stretched past delta_c
      s.in_contact = false;
      tangential_spring.setZero();
      return out;
    }
    s.in_contact = true;
    const Vec3& n = g.normal;
    const double a = jkr_.contact_radius(g.overlap, g.reduced_radius);
    const double s_n = 2.0 * p_.jkr.effective_youngs_modulus * a;
    const double s_t = 8.0 * p_.effective_shear_modulus * a;
    const double vn = g.relative_velocity.dot(n);  // > 0 approaching
    const double eta_n = damping_factor_ * std::sqrt(s_n * g.reduced_mass);
    const double eta_t = damping_factor_ * std::sqrt(s_t * g.reduced_mass);
    out.normal_force = jkr_.force_from_contact_radius(a, g.reduced_radius) + eta_n * vn;

    const Vec3 vt = g.relative_velocity - vn * n;
    advance_tangential_spring(tangential_spring, g, dt);
    Vec3 ft = -s_t * tangential_spring - eta_t * vt;
    out.sliding =
        apply_coulomb_limit(ft, tangential_spring, s_t, p_.friction * std::abs(out.normal_force));
    out.tangential_force = ft;
    out.force = -out.normal_force * n + ft;
    return out;
  }

  /// Stored energy (elastic + surface) of a formed contact at overlap delta [J]; 0 when
  /// the contact radius is 0 (w = 0 and delta <= 0).
  double potential(double overlap, double r_star) const {
    const double a = jkr_.contact_radius(overlap, r_star);
    if (!(a > 0.0)) return 0.0;
    const double e = p_.jkr.effective_youngs_modulus;
    const double p1 = 4.0 * e * a * a * a / (3.0 * r_star);
    const double f = jkr_.force_from_contact_radius(a, r_star);
    return 8.0 * e * std::pow(a, 5) / (15.0 * r_star * r_star) - (p1 * p1 - f * f) / (4.0 * e * a) -
           constants::pi * jkr_.work_of_adhesion() * a * a;
  }

  /// Tangential stiffness S_t = 8 G* a at overlap delta [N/m].
  double tangential_stiffness(double overlap, double r_star) const {
    return 8.0 * p_.effective_shear_modulus * jkr_.contact_radius(overlap, r_star);
  }

 private:
  JkrDemParams p_;
  Jkr jkr_;
  double damping_factor_;  ///< -2 sqrt(5/6) beta
};

}  // namespace fbvv::contact
