// Per-contact history carried from step to step: the tangential spring (Mindlin /
// Tsuji incremental displacement). It lives in the contact table, keyed by the
// particle pair, and survives neighbour-list rebuilds.
#pragma once
#include "solver/core/vec.hpp"

namespace fbvv::dem {

struct PairState {
  Vec3 tangential_spring = Vec3::Zero();  ///< accumulated tangential displacement [m]
  bool in_contact = false;                ///< touching at the last force evaluation

  /// True when the state carries history worth keeping across a rebuild.
  bool active() const { return in_contact; }
  void reset() {
    tangential_spring.setZero();
    in_contact = false;
  }
};

}  // namespace fbvv::dem
