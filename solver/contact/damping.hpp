// Restitution–damping relations.
//   Linear spring–dashpot (Tsuji; Kuwagi K37): eta = 2 gamma sqrt(k m),
//     gamma = -ln e / sqrt(ln^2 e + pi^2)  (damping ratio giving restitution e).
//   Hertz–Mindlin (EDEM form, S2 Table 4): eta = -2 sqrt(5/6) beta sqrt(S m*),
//     beta = ln e / sqrt(ln^2 e + pi^2).
#pragma once
#include <cmath>

#include "solver/core/constants.hpp"

namespace fbvv::contact {

/// Damping ratio gamma (K37) for restitution e in (0, 1]; 0 for e = 1.
inline double damping_ratio_from_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(l * l + constants::pi * constants::pi);
}

/// Restitution of a linear spring–dashpot with damping ratio gamma < 1.
inline double restitution_from_damping_ratio(double gamma) {
  return std::exp(-gamma * constants::pi / std::sqrt(1.0 - gamma * gamma));
}

/// Hertz–Mindlin beta = ln e / sqrt(ln^2 e + pi^2) (<= 0).
inline double hertz_beta_from_restitution(double e) {
  return -damping_ratio_from_restitution(e);
}

}  // namespace fbvv::contact
