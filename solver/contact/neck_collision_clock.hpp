// Collision-time correction of the neck clock (Kuwagi 2000 Eq. 9-15; physics.md §1.5).
// The softened spring (k = 800 N/m) makes collisions last t_d,Hooke instead of the real
// t_d,Hertz, so during a collision's deformation period the neck clock runs at
//   rate = t_d,Hertz / t_d,Hooke                     (K9, K10: t_neck = t_neck,0 + t_c rate)
// and the neck at the end of the softened collision equals the one at the end of the
// Hertzian collision (K14 gives x from t_neck). The durations:
//   "paper": K11 t_d,Hertz = 2.44 (m^2 / (alpha^2 v_r))^{1/5}, m the particle mass
//            (Kuwagi's nomenclature), alpha = E sqrt(d_p) / (3 (1 - nu^2)) (K13);
//            K12 t_d,Hooke = pi sqrt(m*/k) (m read as the pair's reduced mass, the
//            duration the DEM actually integrates).
//   "exact": t_d,Hertz = 3.218065 (m*^2 / (K^2 v_r))^{1/5}, K = (4/3) E* sqrt(R*) of the
//            pair (hertz_contact_duration), t_d,Hooke = pi / sqrt(k/m* - (eta/2m*)^2),
//            the damped linear duration.
// For two equal spheres the two agree to 0.04 % (2.44 is the exact 2.4388 rounded);
// physics.md's 2.9432 is the delta_max/v coefficient, not the (m*^2/(K^2 v))^{1/5} one
// (docs/decisions.md, "Sintering").
// The deformation period of a collision starts at contact onset and ends when the
// overlap returns to zero or when the contact time reaches t_d,Hooke (a contact that
// stays loaded), whichever comes first. K15 (clock catch-up at the end of the
// deformation period: t_neck = t_neck,0 + t_c1) is an option, off by default as in the
// paper. The rate is capped at 1 (a very slow approach never makes the neck grow faster
// than real time).
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/linear_spring_dashpot.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::contact {

enum class HertzTimeCoefficient { paper, exact };

struct NeckClockParams {
  HertzTimeCoefficient coefficient = HertzTimeCoefficient::paper;
  bool catch_up = false;  ///< K15 (not applied in the paper)
};

/// K13: alpha = E sqrt(d_p) / (3 (1 - nu^2)) [N/m^{3/2}] (= K of two equal spheres).
inline double kuwagi_alpha(double youngs_modulus, double poisson_ratio, double diameter) {
  return youngs_modulus * std::sqrt(diameter) / (3.0 * (1.0 - poisson_ratio * poisson_ratio));
}
/// K11 as printed: 2.44 (m^2 / (alpha^2 v_r))^{1/5} [s].
inline double kuwagi_hertz_duration(double mass, double alpha, double approach_speed) {
  return 2.44 * std::pow(mass * mass / (alpha * alpha * approach_speed), 0.2);
}
/// K12: pi sqrt(m / k) [s].
inline double kuwagi_hooke_duration(double mass, double stiffness) {
  return constants::pi * std::sqrt(mass / stiffness);
}

struct CollisionDurations {
  double hertz = 0;  ///< t_d,Hertz [s]
  double hooke = 0;  ///< t_d,Hooke [s] (also the longest deformation period)
};

/// Clock rate of K10, capped at 1.
inline double neck_clock_rate(const CollisionDurations& d) {
  return d.hertz > 0.0 && d.hertz < d.hooke ? d.hertz / d.hooke : 1.0;
}

/// Per-contact state of the collision clock.
struct CollisionClockState {
  double collision_time = 0;   ///< t_c: contact time since the onset [s]
  double rate = 1;             ///< neck-clock rate while deforming
  double deformation_end = 0;  ///< t_c1: contact time at which the deformation period ends [s]
  bool deforming = false;
};

/// Starts a collision: t_c = 0, the deformation period lasts at most t_d,Hooke.
inline void begin_collision(CollisionClockState& c, const CollisionDurations& d) {
  c.collision_time = 0;
  c.rate = neck_clock_rate(d);
  c.deformation_end = d.hooke;
  c.deforming = true;
}

/// Ends the deformation period at contact time t (the overlap returned to zero), if
/// earlier than the current end.
inline void end_deformation_at(CollisionClockState& c, double contact_time) {
  if (c.deforming) c.deformation_end = std::min(c.deformation_end, contact_time);
}

/// Neck-time increment for the contact-time interval [t_from, t_to]: the part inside
/// the deformation period runs at the clock rate, the rest at rate 1.
inline double neck_time_increment(const CollisionClockState& c, double t_from, double t_to) {
  const double len = t_to - t_from;
  if (!c.deforming || len <= 0.0) return std::max(len, 0.0);
  const double slow = std::clamp(c.deformation_end - t_from, 0.0, len);
  return c.rate * slow + (len - slow);
}

/// The two durations of one collision in the chosen mode.
///   particle_mass: m of K11 (mass of particle i); reduced_mass: m*;
///   alpha: K13 for the pair's particles; hertz_k: (4/3) E* sqrt(R*) of the pair;
///   stiffness, damping: k and eta of the softened linear spring; v_r: approach speed.
inline CollisionDurations collision_durations(HertzTimeCoefficient mode, double particle_mass,
                                              double reduced_mass, double alpha, double hertz_k,
                                              double stiffness, double damping,
                                              double approach_speed) {
  CollisionDurations d;
  if (mode == HertzTimeCoefficient::paper) {
    d.hertz = kuwagi_hertz_duration(particle_mass, alpha, approach_speed);
    d.hooke = kuwagi_hooke_duration(reduced_mass, stiffness);
  } else {
    d.hertz = hertz_contact_duration(reduced_mass, hertz_k, approach_speed);
    d.hooke = linear_contact_duration(stiffness, reduced_mass, damping);
  }
  return d;
}

}  // namespace fbvv::contact
