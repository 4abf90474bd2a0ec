// Test support: the linear spring-dashpot law pair the DEM tests use (k_t = 2/7 k_n,
// e_t = e), particle-particle and particle-wall alike.
#pragma once
#include "solver/laws/registry.hpp"

namespace fbvv::dem::testing {

inline LawPair<contact::LinearSpringDashpot> hooke(double k, double e, double mu) {
  contact::LinearSpringDashpotParams p;
  p.normal_stiffness = k;
  p.tangential_stiffness = laws::LinearSpringDashpotLaw::kDefaultTangentialStiffnessRatio * k;
  p.restitution = e;
  p.tangential_restitution = e;
  p.friction = mu;
  return {contact::LinearSpringDashpot(p), contact::LinearSpringDashpot(p)};
}

}  // namespace fbvv::dem::testing
