// Sintering contact for DEM runs (Kuwagi 2000 §2.3.3, Eq. 5-20, 34-37; S2 Table 3
// Eq. 5-6): the linear spring–dashpot with a solid bridge (solid_bridge.hpp) that
// forms after the sintering start and holds the pair in tension, plus optional van der
// Waals cohesion (van_der_waals.hpp) acting for surface gaps up to h_max.
//   F = F_bridge(spring–dashpot, K19/K20 rupture) + F_vdw(gap)      (on i)
// The vdW attraction acts on every pair within the cut-off, touching (clipped at
// h_min) or not, bonded or not; the K19/K20 rupture test uses the bridge's spring
// force alone (the bridge strength is compared with the load the neck carries).
// A pair interacts while it is touching, within the vdW range, or held by a neck
// (NeckState::active()): acts() tells the force loop which pairs to evaluate.
#pragma once
#include <cmath>
#include <optional>

#include "solver/contact/contact_geometry.hpp"
#include "solver/contact/solid_bridge.hpp"
#include "solver/contact/van_der_waals.hpp"

namespace fbvv::contact {

class SinteringLinear {
 public:
  /// `partner` selects the bridge's Hertz time (K13) and whether the vdW force is the
  /// particle–wall one (applied only with VanDerWaalsParams::wall_cohesion).
  SinteringLinear(const SolidBridgeParams& bridge, const LinearSpringDashpotParams& spring,
                  BridgePartner partner, std::optional<VanDerWaalsParams> vdw = std::nullopt)
      : bridge_(bridge, spring, partner), partner_(partner) {
    if (vdw) {
      vdw_.emplace(*vdw);
      const bool acts_here = partner == BridgePartner::particle || vdw->wall_cohesion;
      range_ = acts_here && vdw->hamaker_constant > 0.0 ? vdw->cutoff_separation : 0.0;
    }
  }

  const SolidBridge& bridge() const { return bridge_; }
  const std::optional<VanDerWaals>& van_der_waals() const { return vdw_; }
  const LinearSpringDashpotParams& spring_params() const { return bridge_.spring().params(); }

  /// Largest surface gap at which an unbonded pair feels a force [m] (0: contact only).
  double range() const { return range_; }

  /// True when the pair at surface gap `gap` (= -overlap) [m] must be evaluated.
  bool acts(double gap, const NeckState& s) const {
    return gap < 0.0 || (range_ > 0.0 && gap <= range_) || s.active();
  }

  /// Force on i for the step ending at `time` [s] of length dt [s]; advances the
  /// tangential spring and the neck state.
  SolidBridgeForce evaluate(const ContactGeometry& g, Vec3& tangential_spring, NeckState& s,
                            double time, double dt) const {
    return evaluate(g, bridge_.spring().dashpots(g.reduced_mass, g.particle_mass),
                    tangential_spring, s, time, dt);
  }
  /// The same with the pair's dashpots given (computed once per type pair).
  SolidBridgeForce evaluate(const ContactGeometry& g, const Dashpots& eta, Vec3& tangential_spring,
                            NeckState& s, double time, double dt) const {
    SolidBridgeForce out = bridge_.evaluate(g, eta, tangential_spring, s, time, dt);
    if (range_ > 0.0 && -g.overlap <= range_) {
      const ContactForce fv =
          partner_ == BridgePartner::particle ? vdw_->evaluate(g) : vdw_->evaluate_wall(g);
      out.contact.force += fv.force;
      out.contact.normal_force += fv.normal_force;
    }
    return out;
  }

 private:
  SolidBridge bridge_;
  BridgePartner partner_;
  std::optional<VanDerWaals> vdw_;
  double range_ = 0;
};

}  // namespace fbvv::contact
