// Contact-law unit: the linear spring-dashpot with Coulomb friction (Tsuji et al.;
// Kuwagi 2000 Eq. 34-37), contact.model = "linear" without sintering or cohesion.
// Per type pair it precomputes the dashpots eta = 2 gamma sqrt(k m) (K37), so a
// contact costs no square root beyond its distance and spring rotation.
#pragma once
#include <array>
#include <string_view>

#include "solver/contact/linear_spring_dashpot.hpp"
#include "solver/laws/law_unit.hpp"

namespace fbvv::laws {

struct LinearSpringDashpotLaw {
  using Model = contact::LinearSpringDashpot;
  using Coefficients = contact::Dashpots;

  // --- DEM face ---
  static Coefficients coefficients(const Model& m, const PairMasses& pm) {
    return m.dashpots(pm.reduced_mass, pm.particle_mass);
  }
  static double range(const Model&) { return 0.0; }
  static bool out_of_reach(const Model&, double dist2, double rsum, const PairState&) {
    return dist2 >= rsum * rsum;
  }
  static bool interacts(const Model&, double overlap, double, const PairState&) {
    return overlap > 0.0;
  }
  static contact::ContactForce force(const Model& m, const Coefficients& eta,
                                     contact::ContactGeometry& g, PairState& s, double, double dt) {
    g.first_step = !s.in_contact;
    const contact::ContactForce f = m.evaluate(g, eta, s.tangential_spring, dt);
    s.in_contact = true;
    return f;
  }
  static double elastic_energy(const Model& m, const contact::ContactGeometry& g,
                               const PairState& s) {
    const auto& p = m.params();
    return 0.5 * p.normal_stiffness * g.overlap * g.overlap +
           0.5 * p.tangential_stiffness * s.tangential_spring.squaredNorm();
  }

  // --- Case face (linear_spring_dashpot_law.cpp) ---
  static constexpr std::string_view kModel = "linear";
  static constexpr std::string_view kDescription = "the linear spring-dashpot";
  static constexpr std::array<std::string_view, 4> kKeys = {
      "normal_stiffness", "tangential_stiffness", "tangential_restitution", "damping_mass"};
  /// material.youngs_modulus is required (the law is built from moduli).
  static constexpr bool kNeedsYoungsModulus = false;
  static constexpr bool kFormsAgglomerates = false;
  /// k_t = 2/7 k_n unless given (the ratio of a sphere's rolling and sliding inertia).
  static constexpr double kDefaultTangentialStiffnessRatio = 2.0 / 7.0;
  static bool selected_by(const io::Case& c);
  static void read_keys(io::TableReader& t, io::ContactSettings& c);
  static void check(const io::Case& c, const io::Checker& ck);
  static void contact_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t);
  static LawPair<Model> build(const io::Case& c);
  static void liggghts_variables(const io::Case& c, double particle_mass, std::ostream& out);

  /// The particle and wall parameters of a case (shared with the sintering unit).
  static contact::LinearSpringDashpotParams particle_params(const io::Case& c);
  static contact::LinearSpringDashpotParams wall_params(const io::Case& c);
  /// Of wall w (its own friction).
  static contact::LinearSpringDashpotParams wall_params(const io::Case& c, const io::WallSpec& w);
};

}  // namespace fbvv::laws
