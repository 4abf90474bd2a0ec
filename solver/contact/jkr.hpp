// JKR adhesive elastic contact (Johnson, Kendall & Roberts 1971; S2 Table 4 as
// restated in physics.md §1.3). With contact radius a, reduced radius R*, effective
// modulus E* and work of adhesion w:
//   F(a)     = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3)      (> 0 repulsive)
//   delta(a) = a^2 / R* - sqrt(2 pi w a / E*)
// With surface energy Gamma (w = 2 Gamma, the default convention) these are the
// printed F = -4 sqrt(pi Gamma E*) a^{3/2} + 4 E* a^3/(3 R*), delta = a^2/R* -
// 2 sqrt(pi Gamma a / E*). Closed forms of the law:
//   pull-off force (load control, minimum of F(a)):   F_po = -1.5 pi w R*   at a_0/4^{1/3}
//   zero-load contact radius:                          a_0  = (9 pi w R*^2 / (2 E*))^{1/3}
//   separation (displacement control, min of delta):  a_c  = (pi w R*^2 / (8 E*))^{1/3}
//                                                      delta_c = -3 a_c^2/R* = -a_0^2/(2 6^{1/3}
//                                                      R*) F(a_c) = -(5/6) pi w R*
// Hysteresis (JkrState): the contact forms when delta reaches 0 on approach and
// persists into negative overlap until delta < delta_c, where it breaks.
// a(delta) on the stable branch a >= a_c: with u = sqrt(a) the overlap law is the
// quartic g(u) = u^4 - c R* u - R* delta = 0, c = sqrt(2 pi w / E*), convex and
// increasing for u > u_c; Newton from an upper bound converges monotonically, with a
// bisection fallback (safeguarded, no allocation, no library).
// The energy-convention ambiguity (the printed pull-off 1.5 pi Gamma R* holds only for
// Gamma = w) is documented in docs/decisions.md, "Cohesion (van der Waals, JKR)".
#pragma once
#include <cmath>

#include "solver/contact/contact_geometry.hpp"
#include "solver/contact/parameter_check.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::contact {

/// What the energy parameter means: Gamma per surface (w = 2 Gamma: the printed S2/EDEM
/// force law, default) or the work of adhesion itself (w = Gamma: the printed pull-off
/// force 1.5 pi Gamma R*).
enum class JkrEnergyConvention { surface_energy, work_of_adhesion };

struct JkrParams {
  double effective_youngs_modulus = 0;  ///< E* [Pa] > 0
  double surface_energy = 0;            ///< Gamma [J/m^2] >= 0
  JkrEnergyConvention convention = JkrEnergyConvention::surface_energy;
};

inline void validate(const JkrParams& p) {
  require_positive("jkr.effective_youngs_modulus", p.effective_youngs_modulus);
  require_non_negative("jkr.surface_energy", p.surface_energy);
}

/// Per-contact JKR history: whether the adhesive neck of the contact exists.
struct JkrState {
  bool in_contact = false;
};

class Jkr {
 public:
  explicit Jkr(const JkrParams& p) : p_(p) {
    validate(p_);
    w_ = p_.convention == JkrEnergyConvention::surface_energy ? 2.0 * p_.surface_energy
                                                              : p_.surface_energy;
    c_ = std::sqrt(2.0 * constants::pi * w_ / p_.effective_youngs_modulus);
  }

  const JkrParams& params() const { return p_; }
  double work_of_adhesion() const { return w_; }  ///< w [J/m^2]

  /// F(a) [N], > 0 repulsive.
  double force_from_contact_radius(double a, double r_star) const {
    const double e = p_.effective_youngs_modulus;
    return 4.0 * e * a * a * a / (3.0 * r_star) -
           std::sqrt(8.0 * constants::pi * w_ * e * a * a * a);
  }
  /// delta(a) [m].
  double overlap_from_contact_radius(double a, double r_star) const {
    return a * a / r_star - c_ * std::sqrt(a);
  }

  /// Contact radius at the displacement-controlled separation point, a_c [m].
  double separation_contact_radius(double r_star) const {
    return std::cbrt(constants::pi * w_ * r_star * r_star / (8.0 * p_.effective_youngs_modulus));
  }
  /// delta_c [m] (<= 0): the most negative overlap the contact survives.
  double separation_overlap(double r_star) const {
    const double ac = separation_contact_radius(r_star);
    return -3.0 * ac * ac / r_star;
  }
  /// Magnitude of the pull-off force 1.5 pi w R* [N] (tensile maximum of F(a)).
  double pull_off_force(double r_star) const { return 1.5 * constants::pi * w_ * r_star; }
  /// Zero-load contact radius a_0 [m].
  double zero_load_contact_radius(double r_star) const {
    return std::cbrt(4.5 * constants::pi * w_ * r_star * r_star / p_.effective_youngs_modulus);
  }

  /// Contact radius on the stable branch for overlap delta [m]; for delta <= delta_c
  /// (no equilibrium: the contact has broken) returns a_c.
  double contact_radius(double delta, double r_star) const {
    if (w_ == 0.0) return delta > 0 ? std::sqrt(r_star * delta) : 0.0;  // Hertz
    const double cr = c_ * r_star;
    const double rd = r_star * delta;
    const double u_c = std::cbrt(0.25 * cr);
    auto g = [&](double u) { return u * u * u * u - cr * u - rd; };
    if (g(u_c) >= 0.0) return u_c * u_c;  // delta <= delta_c
    double lo = u_c;
    double hi = std::fmax(
        u_c, std::fmax(std::cbrt(2.0 * cr), std::sqrt(std::sqrt(2.0 * std::fmax(rd, 0.0)))));
    double u = hi;  // g(hi) >= 0; Newton from above is monotone for a convex increasing g
    for (int it = 0; it < 200; ++it) {
      const double gu = g(u);
      if (gu == 0.0) break;
      if (gu > 0.0)
        hi = u;
      else
        lo = u;
      const double dg = 4.0 * u * u * u - cr;
      double next = dg > 0.0 ? u - gu / dg : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: bisect
      if (std::fabs(next - u) <= 2e-16 * u) {
        u = next;
        break;
      }
      u = next;
    }
    return u * u;
  }

  /// Elastic–adhesive normal force [N] (> 0 repulsive) with hysteresis: forms at
  /// delta >= 0, persists to delta_c, breaks below it (state updated).
  double normal_force(double delta, double r_star, JkrState& s) const {
    if (!s.in_contact && delta >= 0.0) s.in_contact = true;
    if (s.in_contact && delta < separation_overlap(r_star)) s.in_contact = false;
    if (!s.in_contact) return 0.0;
    return force_from_contact_radius(contact_radius(delta, r_star), r_star);
  }

  /// Normal force on particle i (no damping, no tangential part: those come from the
  /// Hertz–Mindlin law the JKR force replaces the normal elastic part of).
  ContactForce evaluate(const ContactGeometry& g, JkrState& s) const {
    ContactForce out;
    out.normal_force = normal_force(g.overlap, g.reduced_radius, s);
    out.force = -out.normal_force * g.normal;
    return out;
  }

 private:
  JkrParams p_;
  double w_ = 0;  ///< work of adhesion [J/m^2]
  double c_ = 0;  ///< sqrt(2 pi w / E*) [m^{1/2}]
};

}  // namespace fbvv::contact
