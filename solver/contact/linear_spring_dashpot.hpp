// Linear spring–dashpot contact with Coulomb friction (Tsuji et al.; Kuwagi 2000
// Eq. 34–37; S2 Table 3 Eq. 8, 10).
//   F_n = k_n delta_n + eta_n v_n                 (on i along -n; v_n approach speed)
//   F_t = -(k_t delta_t + eta_t v_t)              if |F_t| <= mu |F_n|
//   F_t = -mu |F_n| t                             otherwise; spring truncated to mu|F_n|/k_t
//   eta = 2 gamma sqrt(k m),  gamma from e (K37);  m = m* or m_i (DampingMass)
// mu = inf reproduces Kuwagi's assumption 7 (contacts never slide).
#pragma once
#include <cmath>

#include "solver/contact/contact_geometry.hpp"
#include "solver/contact/coulomb_limit.hpp"
#include "solver/contact/damping.hpp"

namespace fbvv::contact {

/// eta = 2 gamma sqrt(k m) [kg/s]: the dashpot of a spring k [N/m] with damping ratio
/// gamma on mass m [kg] (K37).
inline double linear_dashpot_coefficient(double gamma, double k, double m) {
  return 2.0 * gamma * std::sqrt(k * m);
}

/// The two dashpot coefficients of one contact [kg/s]: they depend on the pair's masses
/// only, so the force loop computes them once per pair of particle types.
struct Dashpots {
  double normal = 0;      ///< eta_n
  double tangential = 0;  ///< eta_t
};

struct LinearSpringDashpotParams {
  double normal_stiffness = 0;      ///< k_n [N/m]
  double tangential_stiffness = 0;  ///< k_t [N/m]
  double restitution = 1;           ///< e in (0, 1]
  double tangential_restitution = 1;
  double friction = INFINITY;               ///< mu (inf: no sliding)
  bool damping_uses_particle_mass = false;  ///< K37 "m" read as m_i instead of m*
};

class LinearSpringDashpot {
 public:
  explicit LinearSpringDashpot(const LinearSpringDashpotParams& p)
      : p_(p),
        gamma_n_(damping_ratio_from_restitution(p.restitution)),
        gamma_t_(damping_ratio_from_restitution(p.tangential_restitution)) {}

  const LinearSpringDashpotParams& params() const { return p_; }

  /// Normal damping coefficient eta_n [kg/s] for a contact.
  double normal_damping(const ContactGeometry& g) const {
    return linear_dashpot_coefficient(gamma_n_, p_.normal_stiffness, damping_mass(g));
  }
  double tangential_damping(const ContactGeometry& g) const {
    return linear_dashpot_coefficient(gamma_t_, p_.tangential_stiffness, damping_mass(g));
  }
  /// Both dashpots for a pair of masses m* and (m_i + m_j)/2 [kg].
  Dashpots dashpots(double reduced_mass, double particle_mass) const {
    const double m = p_.damping_uses_particle_mass ? particle_mass : reduced_mass;
    return {linear_dashpot_coefficient(gamma_n_, p_.normal_stiffness, m),
            linear_dashpot_coefficient(gamma_t_, p_.tangential_stiffness, m)};
  }

  /// Force on i; advances the tangential spring (stored per contact) by one step.
  ContactForce evaluate(const ContactGeometry& g, Vec3& tangential_spring, double dt) const {
    return evaluate(g, dashpots(g.reduced_mass, g.particle_mass), tangential_spring, dt);
  }
  /// The same with the pair's dashpots given (computed once per type pair).
  ContactForce evaluate(const ContactGeometry& g, const Dashpots& eta, Vec3& tangential_spring,
                        double dt) const {
    ContactForce out;
    const Vec3& n = g.normal;
    const double vn = g.relative_velocity.dot(n);  // > 0 approaching
    out.normal_force = p_.normal_stiffness * g.overlap + eta.normal * vn;
    const Vec3 vt = g.relative_velocity - vn * n;
    advance_tangential_spring(tangential_spring, g, dt);
    Vec3 ft = -p_.tangential_stiffness * tangential_spring - eta.tangential * vt;
    out.sliding = apply_coulomb_limit(ft, tangential_spring, p_.tangential_stiffness,
                                      p_.friction * std::abs(out.normal_force));
    out.tangential_force = ft;
    out.force = -out.normal_force * n + ft;
    return out;
  }

 private:
  double damping_mass(const ContactGeometry& g) const {
    return p_.damping_uses_particle_mass ? g.particle_mass : g.reduced_mass;
  }
  LinearSpringDashpotParams p_;
  double gamma_n_;
  double gamma_t_;
};

/// Duration of a linear spring–dashpot collision [s]:
/// t_d = pi / sqrt(k/m* - (eta/(2 m*))^2)  (Kuwagi K12 for eta = 0).
inline double linear_contact_duration(double k, double reduced_mass, double eta) {
  const double w2 = k / reduced_mass - std::pow(eta / (2.0 * reduced_mass), 2);
  return w2 > 0 ? constants::pi / std::sqrt(w2) : INFINITY;
}

}  // namespace fbvv::contact
