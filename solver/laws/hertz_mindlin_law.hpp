// Contact-law unit: Hertz-Mindlin no-slip with viscous damping (S2 Table 4, EDEM
// form), contact.model = "hertz_mindlin". Its stiffnesses depend on the overlap, so it
// keeps no per-pair constants beyond m* and R*.
#pragma once
#include <array>
#include <string_view>

#include "solver/contact/hertz_mindlin.hpp"
#include "solver/laws/law_unit.hpp"

namespace fbvv::laws {

struct HertzMindlinLaw {
  using Model = contact::HertzMindlin;
  using Coefficients = NoCoefficients;

  // --- DEM face ---
  static Coefficients coefficients(const Model&, const PairMasses&) { return {}; }
  static double range(const Model&) { return 0.0; }
  static bool out_of_reach(const Model&, double dist2, double rsum, const PairState&) {
    return dist2 >= rsum * rsum;
  }
  static bool interacts(const Model&, double overlap, double, const PairState&) {
    return overlap > 0.0;
  }
  static contact::ContactForce force(const Model& m, const Coefficients&,
                                     contact::ContactGeometry& g, PairState& s, double, double dt) {
    g.first_step = !s.in_contact;
    const contact::ContactForce f = m.evaluate(g, s.tangential_spring, dt);
    s.in_contact = true;
    return f;
  }
  static double elastic_energy(const Model& m, const contact::ContactGeometry& g,
                               const PairState& s);

  // --- Case face (hertz_mindlin_law.cpp) ---
  static constexpr std::string_view kModel = "hertz_mindlin";
  static constexpr std::string_view kDescription = "Hertz-Mindlin";
  static constexpr std::array<std::string_view, 1> kKeys = {"reference_impact_velocity"};
  /// material.youngs_modulus is required (the law is built from moduli).
  static constexpr bool kNeedsYoungsModulus = true;
  static constexpr bool kFormsAgglomerates = false;
  static bool selected_by(const io::Case& c);
  static void read_keys(io::TableReader& t, io::ContactSettings& c);
  static void check(const io::Case& c, const io::Checker& ck);
  static void contact_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t);
  static LawPair<Model> build(const io::Case& c);
  static void liggghts_variables(const io::Case& c, double particle_mass, std::ostream& out);

  /// The Hertz duration of collision k (also the JKR unit's, before its own check);
  /// returns E* of that collision [Pa].
  static double hertz_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t);
  /// Reads reference_impact_velocity and checks the material's E (shared with JKR).
  static void read_hertz_keys(io::TableReader& t, io::ContactSettings& c);
  static void check_hertz(const io::Case& c, const io::Checker& ck, std::string_view model);
};

inline double HertzMindlinLaw::elastic_energy(const Model& m, const contact::ContactGeometry& g,
                                              const PairState& s) {
  const auto& p = m.params();
  const double k = contact::hertz_constant(p.effective_youngs_modulus, g.reduced_radius);
  const double s_t = 8.0 * p.effective_shear_modulus * std::sqrt(g.reduced_radius * g.overlap);
  return 0.4 * k * std::pow(g.overlap, 2.5) + 0.5 * s_t * s.tangential_spring.squaredNorm();
}

}  // namespace fbvv::laws
