// The stability rule of a case: the duration of the shortest binary collision the
// case can have, and the largest time step it allows,
//   dt <= t_contact / simulation.min_steps_per_contact.
// Linear spring–dashpot (Kuwagi K12, K37): t_contact = pi / sqrt(k_n/m* - (eta_n/2m*)^2),
//   eta_n = 2 gamma(e) sqrt(k_n m_d), m_d = m* ("reduced") or the particle mass.
// Hertz: t_contact = 3.218065 (m*^2 / (K^2 v))^(1/5) (exact; see hertz_mindlin.hpp), K = (4/3) E*
// sqrt(R*),
//   undamped (damping only lengthens it), v = the reference impact velocity.
// JKR: the Hertz duration, or the half period pi sqrt(m*/k_0) of small oscillations
//   about the zero-load equilibrium, k_0 = (6/5) E* a_0, when that is shorter.
// The collisions considered are those the DEM can produce: two moving particles (the
// two smallest), a moving particle on a fixed one, and a moving particle on a wall.
#pragma once
#include <optional>
#include <string>

#include "solver/io/case.hpp"

namespace fbvv::io {

struct ContactTimeScale {
  double duration = 0;         ///< t_contact [s]
  double max_time_step = 0;    ///< t_contact / min_steps_per_contact [s]
  double reduced_mass = 0;     ///< m* of that collision [kg]
  double reduced_radius = 0;   ///< R* of that collision [m]
  double impact_velocity = 0;  ///< Hertz: approach speed used [m/s]; 0 for linear
  std::string collision;       ///< which collision, e.g. "two moving particles of radius ..."
  std::string formula;         ///< the formula with its numbers
};

/// One candidate collision of a case: a moving body i (radius r_i) and its partner j.
struct Collision {
  std::string what;       ///< e.g. "two moving particles of radius ..."
  double reduced_mass;    ///< m* as the DEM computes it (fixed partner: m_i) [kg]
  double reduced_radius;  ///< R* [m]
  double damping_mass;    ///< the smaller mass of the two, for the "particle" reading [kg]
  bool wall;              ///< rigid partner with no elastic compliance (Hertz E*)
  double approach_speed;  ///< upper bound at t = 0 [m/s]
};

/// The shortest collision of a case whose particle, material and contact values are
/// valid (validate_case checks them first). nullopt when the case cannot have a
/// collision (fewer than two bodies that can meet, or no moving particle).
std::optional<ContactTimeScale> shortest_contact(const Case& c);

}  // namespace fbvv::io
