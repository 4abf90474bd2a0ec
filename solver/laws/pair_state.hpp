// Per-contact history carried from step to step: the tangential spring (Mindlin /
// Tsuji incremental displacement), for the sintering law the neck state (Kuwagi 2000
// Eq. 5-20: neck time, radius, collision clock, bonded flag) and for the JKR law the
// hysteresis flag (JkrState: the adhesive contact exists, also at negative overlap
// down to delta_c). It lives in the contact table, keyed by the particle pair, and
// survives neighbour-list rebuilds while active(): touching, held by a neck, or a JKR
// contact at negative overlap.
#pragma once
#include "solver/contact/jkr.hpp"
#include "solver/contact/solid_bridge.hpp"
#include "solver/core/vec.hpp"

namespace fbvv::laws {

struct PairState {
  Vec3 tangential_spring = Vec3::Zero();  ///< accumulated tangential displacement [m]
  bool in_contact = false;                ///< touching at the last force evaluation
  contact::JkrState jkr;                  ///< JKR contact formed (unused by the other laws)
  contact::NeckState neck;                ///< sintering neck (unused by the other laws)

  /// True when the state carries history worth keeping across a rebuild.
  bool active() const { return in_contact || neck.active() || jkr.in_contact; }
  void reset() {
    tangential_spring.setZero();
    in_contact = false;
    neck = contact::NeckState{};
    jkr = contact::JkrState{};
  }
};

}  // namespace fbvv::laws

namespace fbvv::dem {
using laws::PairState;
}  // namespace fbvv::dem
