// Contact-law unit: JKR adhesion with Hertz-Mindlin damping and friction (Johnson,
// Kendall & Roberts 1971; S2 Table 4), contact.model = "jkr". Its contacts persist at
// negative overlap down to delta_c (JkrState in PairState).
#pragma once
#include <array>
#include <string_view>

#include "solver/contact/jkr_dem.hpp"
#include "solver/laws/law_unit.hpp"

namespace fbvv::laws {

struct JkrLaw {
  using Model = contact::JkrDem;
  using Coefficients = NoCoefficients;

  // --- DEM face ---
  static Coefficients coefficients(const Model&, const PairMasses&) { return {}; }
  /// A contact forms on touching; formed ones are kept by the state (PairState::active()).
  static double range(const Model& m) { return m.range(); }
  static bool out_of_reach(const Model&, double dist2, double rsum, const PairState& s) {
    return dist2 >= rsum * rsum && !s.jkr.in_contact;
  }
  static bool interacts(const Model& m, double overlap, double r_star, const PairState& s) {
    return m.acts(overlap, r_star, s.jkr);
  }
  static contact::ContactForce force(const Model& m, const Coefficients&,
                                     contact::ContactGeometry& g, PairState& s, double, double dt) {
    g.first_step = !s.jkr.in_contact;
    const contact::ContactForce f = m.evaluate(g, s.tangential_spring, s.jkr, dt);
    s.in_contact = g.overlap > 0.0;
    return f;
  }
  /// Elastic + surface energy of a formed contact and the tangential spring's energy.
  static double elastic_energy(const Model& m, const contact::ContactGeometry& g,
                               const PairState& s) {
    return m.potential(g.overlap, g.reduced_radius) +
           0.5 * m.tangential_stiffness(g.overlap, g.reduced_radius) *
               s.tangential_spring.squaredNorm();
  }

  // --- Case face (jkr_law.cpp) ---
  static constexpr std::string_view kModel = "jkr";
  static constexpr std::string_view kDescription = "the JKR adhesive contact";
  static constexpr std::array<std::string_view, 4> kKeys = {
      "surface_energy", "work_of_adhesion", "walls_cohesive", "reference_impact_velocity"};
  /// material.youngs_modulus is required (the law is built from moduli).
  static constexpr bool kNeedsYoungsModulus = true;
  static constexpr bool kFormsAgglomerates = true;
  static bool selected_by(const io::Case& c);
  static void read_keys(io::TableReader& t, io::ContactSettings& c);
  static void check(const io::Case& c, const io::Checker& ck);
  static void contact_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t);
  static LawPair<Model> build(const io::Case& c);
  static void liggghts_variables(const io::Case& c, double particle_mass, std::ostream& out);
};

}  // namespace fbvv::laws
