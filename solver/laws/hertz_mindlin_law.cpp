// Case face of the Hertz-Mindlin unit (see hertz_mindlin_law.hpp): its key, checks,
// Hertz contact duration, construction from the moduli and LIGGGHTS constants.
#include "solver/laws/hertz_mindlin_law.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <ostream>

#include "solver/io/case.hpp"
#include "solver/io/case_checker.hpp"
#include "solver/io/contact_time_scale.hpp"
#include "solver/io/toml_reader.hpp"
#include "solver/laws/elastic_moduli.hpp"
#include "solver/laws/wall_settings.hpp"

namespace fbvv::laws {

bool HertzMindlinLaw::selected_by(const io::Case& c) {
  // Cohesive cases are the Hertz-Mindlin + van der Waals unit's.
  return c.contact.model == kModel && c.cohesion.model == io::CohesionModel::none;
}

void HertzMindlinLaw::read_hertz_keys(io::TableReader& t, io::ContactSettings& c) {
  c.reference_impact_velocity =
      t.number("reference_impact_velocity").value_or(c.reference_impact_velocity);
}

void HertzMindlinLaw::read_keys(io::TableReader& t, io::ContactSettings& c) {
  read_hertz_keys(t, c);
}

void HertzMindlinLaw::check_hertz(const io::Case& c, const io::Checker& ck,
                                  std::string_view model) {
  using io::detail::num;
  ck.require(c.material.youngs_modulus > 0, "material.youngs_modulus",
             fmt::format("contact.model = \"{}\" needs a Young's modulus > 0 [Pa]", model));
  ck.require(c.contact.damping_mass == io::DampingMass::reduced, "contact.damping_mass",
             "\"particle\" applies to the linear spring-dashpot (Kuwagi K37) only; "
             "Hertz-Mindlin and JKR damp with m*");
  const double v = c.contact.reference_impact_velocity;
  ck.require(std::isfinite(v) && v > 0, "contact.reference_impact_velocity",
             fmt::format("found {}; allowed: a speed > 0 [m/s]", num(v)));
}

void HertzMindlinLaw::check(const io::Case& c, const io::Checker& ck) {
  check_hertz(c, ck, kModel);
}

double HertzMindlinLaw::hertz_duration(const io::Case& c, const io::Collision& k,
                                       io::ContactTimeScale& t) {
  const auto& cs = c.contact;
  const double e_star = k.wall ? rigid_wall_moduli(c).youngs : particle_pair_moduli(c).youngs;
  const double kh = contact::hertz_constant(e_star, k.reduced_radius);
  const double v = std::max(cs.reference_impact_velocity, k.approach_speed);
  t.impact_velocity = v;
  t.duration = contact::hertz_contact_duration(k.reduced_mass, kh, v);
  t.formula = fmt::format(
      "Hertz: t_contact = 3.218 (m*^2 / (K^2 v))^(1/5), K = (4/3) E* sqrt(R*) = {:.6g} "
      "N/m^1.5 with E* = {:.6g} Pa, R* = {:.6g} m, m* = {:.6g} kg, v = {:.6g} m/s "
      "(the larger of contact.reference_impact_velocity = {:.6g} m/s and the largest "
      "approach speed at t = 0, {:.6g} m/s)",
      kh, e_star, k.reduced_radius, k.reduced_mass, v, cs.reference_impact_velocity,
      k.approach_speed);
  return e_star;
}

void HertzMindlinLaw::contact_duration(const io::Case& c, const io::Collision& k,
                                       io::ContactTimeScale& t) {
  hertz_duration(c, k, t);
}

LawPair<HertzMindlinLaw::Model> HertzMindlinLaw::build(const io::Case& c) {
  const auto& cs = c.contact;
  auto params = [&](const EffectiveModuli& em, double mu) {
    contact::HertzMindlinParams p;
    p.effective_youngs_modulus = em.youngs;
    p.effective_shear_modulus = em.shear;
    p.restitution = cs.restitution;
    p.friction = mu;
    return p;
  };
  LawPair<Model> laws{Model(params(particle_pair_moduli(c), cs.friction)),
                      Model(params(rigid_wall_moduli(c), default_wall_friction(c)))};
  if (has_wall_of_its_own(c))  // per-wall laws: the wall's moduli as a second body
    for (const auto& w : c.walls)
      laws.walls.emplace_back(params(wall_moduli(c, w), wall_friction(c, w)));
  return laws;
}

void HertzMindlinLaw::liggghts_variables(const io::Case& c, double, std::ostream& out) {
  out << fmt::format("variable youngs equal {:.17g}\nvariable poisson equal {:.17g}\n",
                     c.material.youngs_modulus, c.material.poisson_ratio);
  out << fmt::format("variable restitution equal {:.17g}\n", c.contact.restitution);
}

}  // namespace fbvv::laws
