// Contact-law unit: Hertz-Mindlin with van der Waals cohesion (the conical spouted-bed
// paper's law: S2 Table 3 Eq. 5-6 and Table 4; physics.md §1.3-1.4),
// contact.model = "hertz_mindlin" with [cohesion] on. The Hamaker attraction
// F = H R* / (6 max(gap, h_min)^2) acts on every pair within h_max, touching (clipped at
// h_min) or not; touching pairs add the Hertz-Mindlin contact (EDEM damping, Mindlin
// tangential spring, Coulomb cap on |F_n| of the elastic-plus-damping force alone, so
// cohesion does not raise the friction limit). Walls attract only with
// cohesion.walls_cohesive. The stored energy is the contact's (the vdW potential is
// not included, as in the sintering unit).
#pragma once
#include <array>
#include <optional>
#include <string_view>

#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/van_der_waals.hpp"
#include "solver/laws/hertz_mindlin_law.hpp"
#include "solver/laws/law_unit.hpp"

namespace fbvv::laws {

/// The physics of one side (pairs, or walls): the contact and its attraction.
struct HertzMindlinVdw {
  contact::HertzMindlin contact;
  std::optional<contact::VanDerWaals> vdw;  ///< nullopt: no attraction on this side
  /// Largest surface gap at which the attraction acts [m] (0: none).
  double range() const { return vdw ? vdw->params().cutoff_separation : 0.0; }
};

struct HertzMindlinVdwLaw {
  using Model = HertzMindlinVdw;
  using Coefficients = NoCoefficients;

  // --- DEM face ---
  static Coefficients coefficients(const Model&, const PairMasses&) { return {}; }
  static double range(const Model& m) { return m.range(); }
  static bool out_of_reach(const Model& m, double dist2, double rsum, const PairState&) {
    const double reach = rsum + m.range();
    return dist2 > reach * reach * (1.0 + 1e-9);  // the exact test below decides the edge
  }
  static bool interacts(const Model& m, double overlap, double, const PairState&) {
    return overlap > 0.0 || -overlap <= m.range();
  }
  static contact::ContactForce force(const Model& m, const Coefficients&,
                                     contact::ContactGeometry& g, PairState& s, double, double dt) {
    contact::ContactForce f;
    if (g.overlap > 0.0) {
      g.first_step = !s.in_contact;
      f = m.contact.evaluate(g, s.tangential_spring, dt);
      s.in_contact = true;
    } else if (s.in_contact) {  // separated this step: the contact's history ends
      s.reset();
    }
    if (m.vdw) {
      const double attraction = m.vdw->attraction(g.reduced_radius, -g.overlap);
      f.normal_force -= attraction;
      f.force += attraction * g.normal;
    }
    return f;
  }
  static double elastic_energy(const Model& m, const contact::ContactGeometry& g,
                               const PairState& s) {
    return g.overlap > 0.0 ? HertzMindlinLaw::elastic_energy(m.contact, g, s) : 0.0;
  }

  // --- Case face (hertz_mindlin_vdw_law.cpp) ---
  static constexpr std::string_view kModel = HertzMindlinLaw::kModel;
  static constexpr std::string_view kDescription = "Hertz-Mindlin with van der Waals cohesion";
  static constexpr auto kKeys = HertzMindlinLaw::kKeys;
  static constexpr bool kNeedsYoungsModulus = true;
  static constexpr bool kFormsAgglomerates = true;
  static bool selected_by(const io::Case& c);
  static void read_keys(io::TableReader& t, io::ContactSettings& c) {
    HertzMindlinLaw::read_keys(t, c);
  }
  static void check(const io::Case& c, const io::Checker& ck) { HertzMindlinLaw::check(c, ck); }
  static void contact_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t) {
    HertzMindlinLaw::contact_duration(c, k, t);
  }
  static LawPair<Model> build(const io::Case& c);
  static void liggghts_variables(const io::Case& c, double particle_mass, std::ostream& out);
};

}  // namespace fbvv::laws
