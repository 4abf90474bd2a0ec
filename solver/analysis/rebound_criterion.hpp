// Neck-survival criterion for the agglomerate analysis (Kuwagi 2000 §2.3.4, Eq. 21-28;
// physics.md §1.6). The overlap x of a contact sampled at t_c = 0 with overlap x_0,
// rate v_0 = dx/dt and a constant compressive load sum F_0 obeys (K21)
//   m x'' + eta x' + k x = sum F_0,
// with the exact solution (K22-K24), lambda = eta/(2m), omega = sqrt(4mk - eta^2)/(2m):
//   x(t) = exp(-lambda t) A sin(omega t + beta) + sum F_0 / k,   A = sqrt(C1^2 + C2^2),
//   C1 = x_0 - sum F_0/k,  C2 = (2 m v_0 + eta C1) / sqrt(4mk - eta^2),  beta = atan2(C1, C2).
// (K24 prints beta = atan(C1/C2), right only for C2 > 0; atan2 keeps A > 0.)
// Paper approximation (K25-K28): zeros of A sin(omega t + beta) + sum F_0/k = 0 (the
// decay dropped), i.e. omega t + beta = -asin(s) or pi + asin(s), s = sum F_0/(k A); t*_1
// <= 0 <= t*_2 the zeros around the compression phase that contains t = 0, t_m = (t*_1 +
// t*_2)/2 (where omega t_m + beta = pi/2), F_rep = k x(t_m) with the decay kept (K28).
// Exact option: t*_1 = the last up-crossing of the exact x(t) before 0, t*_2 the first
// down-crossing after 0 (GSL Brent on brackets between consecutive extrema, where x is
// monotone), and the exact maximum of x on the unimodal stretch containing t = 0
// (x' = 0 at omega t + beta = atan2(omega, lambda) + 2 pi n, closed form).
// Special cases (docs/decisions.md, "Agglomerate analysis"): if the overlap never
// reaches zero (s >= 1 for the approximation; no crossing for the exact solution) the
// missing zero is reported as -inf/+inf and t_m is the maximum between the minima around
// t = 0 (a minimum exactly at t = 0 starts the next stretch); for a stretched
// bond (x_0 <= 0) the next compression phase is analysed.
// Criterion: F_rep < F_c -> the neck survives and the pair is in the same true
// agglomerate; F_rep >= F_c -> it breaks.
#pragma once
#include <cmath>

namespace fbvv::analysis {

struct ReboundInput {
  double mass = 0;               ///< m of K21: the pair's reduced mass m* [kg] > 0
  double stiffness = 0;          ///< k [N/m] > 0
  double damping = 0;            ///< eta [kg/s], 0 <= eta < 2 sqrt(m k)
  double overlap = 0;            ///< x_0 [m] (> 0 touching)
  double approach_velocity = 0;  ///< v_0 = dx/dt at t_c = 0 [m/s] (> 0 approaching)
  double compressive_force = 0;  ///< sum F_0 [N] (> 0 pushes the pair together)
};

/// Throws fbvv::InputError naming the first invalid field.
void validate(const ReboundInput& in);

/// K22-K24: the exact solution of K21.
class DampedOverlap {
 public:
  explicit DampedOverlap(const ReboundInput& in);
  double overlap(double t) const;   ///< x(t) [m] (K22)
  double velocity(double t) const;  ///< dx/dt [m/s] (K23)
  double c1() const { return c1_; }
  double c2() const { return c2_; }
  double amplitude() const { return amplitude_; }  ///< sqrt(C1^2 + C2^2) [m]
  double phase() const { return phase_; }          ///< beta = atan2(C1, C2)
  double omega() const { return omega_; }          ///< [rad/s]
  double decay() const { return decay_; }          ///< lambda = eta/(2m) [1/s]
  double offset() const { return offset_; }        ///< sum F_0 / k [m]

 private:
  double c1_, c2_, amplitude_, phase_, omega_, decay_, offset_;
};

struct ReboundAnalysis {
  double t1 = 0;               ///< t*_1 [s]: zero overlap before the phase (-inf if none)
  double t2 = 0;               ///< t*_2 [s]: separation (+inf if it never separates)
  double t_m = 0;              ///< time of the maximum repulsion [s]
  double max_overlap = 0;      ///< x_max = x(t_m) [m]
  double repulsion_force = 0;  ///< F_rep = k x_max [N]
};

enum class ReboundMethod { paper, exact };

/// K25-K28 as in the paper (with atan2 for beta).
ReboundAnalysis rebound_paper(const ReboundInput& in);
/// Exact zeros (GSL Brent) and exact maximum of K22.
ReboundAnalysis rebound_exact(const ReboundInput& in);
ReboundAnalysis analyse_rebound(const ReboundInput& in, ReboundMethod method);

/// Kuwagi's criterion: the neck survives the rebound if F_rep < F_c.
inline bool neck_survives_rebound(const ReboundAnalysis& r, double bridge_strength) {
  return r.repulsion_force < bridge_strength;
}

/// sum F_0 for a pair from the other forces on its particles (everything but this
/// contact), projected on the contact normal n (from i to j):
/// m* (F_i.n / m_i - F_j.n / m_j), the load in the pair's relative equation of motion
/// (a wall partner: mass_j = inf, the load is F_i.n).
inline double pair_compressive_force(double mass_i, double mass_j, double force_i_normal,
                                     double force_j_normal) {
  if (std::isinf(mass_j)) return force_i_normal;
  const double m_star = mass_i * mass_j / (mass_i + mass_j);
  return m_star * (force_i_normal / mass_i - force_j_normal / mass_j);
}

}  // namespace fbvv::analysis
