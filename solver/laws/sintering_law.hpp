// Contact-law unit: the linear spring-dashpot with a sintering solid bridge and
// optional van der Waals cohesion (Kuwagi 2000 §2.3.3, Eq. 5-20, 34-37; S2 Table 3
// Eq. 5-6): contact.model = "linear" with [sintering] enabled or [cohesion] on. Pairs
// interact while touching, within the vdW range, or held by a neck (NeckState).
#pragma once
#include <array>
#include <string_view>

#include "solver/contact/sintering_linear.hpp"
#include "solver/laws/law_unit.hpp"
#include "solver/laws/linear_spring_dashpot_law.hpp"

namespace fbvv::laws {

struct SinteringLaw {
  using Model = contact::SinteringLinear;
  using Coefficients = contact::Dashpots;

  // --- DEM face ---
  static Coefficients coefficients(const Model& m, const PairMasses& pm) {
    return m.bridge().spring().dashpots(pm.reduced_mass, pm.particle_mass);
  }
  static double range(const Model& m) { return m.range(); }
  /// Clearly out of the vdW range and unbonded (the margin keeps this test below the
  /// exact one that decides every pair near the edge).
  static bool out_of_reach(const Model& m, double dist2, double rsum, const PairState& s) {
    const double reach = rsum + m.range();
    return !s.neck.active() && dist2 > reach * reach * (1.0 + 1e-9);
  }
  static bool interacts(const Model& m, double overlap, double, const PairState& s) {
    return m.acts(-overlap, s.neck);
  }
  static contact::ContactForce force(const Model& m, const Coefficients& eta,
                                     contact::ContactGeometry& g, PairState& s, double time,
                                     double dt) {
    const contact::SolidBridgeForce f = m.evaluate(g, eta, s.tangential_spring, s.neck, time, dt);
    s.in_contact = g.overlap > 0.0;
    return f.contact;
  }
  /// Spring energy of the bulk spring–dashpot (also in tension while bonded); the vdW
  /// potential is not included.
  static double elastic_energy(const Model& m, const contact::ContactGeometry& g,
                               const PairState& s) {
    const auto& p = m.spring_params();
    return 0.5 * p.normal_stiffness * g.overlap * g.overlap +
           0.5 * p.tangential_stiffness * s.tangential_spring.squaredNorm();
  }

  // --- Case face (sintering_law.cpp) ---
  static constexpr std::string_view kModel = LinearSpringDashpotLaw::kModel;
  static constexpr std::string_view kDescription =
      "the linear spring-dashpot with sintering necks and van der Waals cohesion";
  static constexpr auto kKeys = LinearSpringDashpotLaw::kKeys;
  static constexpr bool kNeedsYoungsModulus = false;  // [sintering] asks for it itself
  static constexpr bool kFormsAgglomerates = true;
  static bool selected_by(const io::Case& c);
  static void read_keys(io::TableReader& t, io::ContactSettings& c) {
    LinearSpringDashpotLaw::read_keys(t, c);
  }
  static void check(const io::Case& c, const io::Checker& ck) {
    LinearSpringDashpotLaw::check(c, ck);
  }
  static void contact_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t) {
    LinearSpringDashpotLaw::contact_duration(c, k, t);
  }
  static LawPair<Model> build(const io::Case& c);
  static void liggghts_variables(const io::Case& c, double particle_mass, std::ostream& out) {
    LinearSpringDashpotLaw::liggghts_variables(c, particle_mass, out);
  }
};

}  // namespace fbvv::laws
