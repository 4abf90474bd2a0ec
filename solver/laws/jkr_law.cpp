// Case face of the JKR unit (see jkr_law.hpp): the energy keys (Gamma or w, exactly
// one), checks, the Hertz or small-oscillation contact duration, construction.
#include "solver/laws/jkr_law.hpp"

#include <fmt/core.h>

#include <ostream>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/io/case.hpp"
#include "solver/io/case_checker.hpp"
#include "solver/io/contact_time_scale.hpp"
#include "solver/io/toml_reader.hpp"
#include "solver/laws/elastic_moduli.hpp"
#include "solver/laws/hertz_mindlin_law.hpp"
#include "solver/laws/wall_settings.hpp"

namespace fbvv::laws {
namespace {

contact::JkrEnergyConvention convention(const io::ContactSettings& cs) {
  return cs.jkr_energy_input == io::JkrEnergyInput::surface_energy
             ? contact::JkrEnergyConvention::surface_energy
             : contact::JkrEnergyConvention::work_of_adhesion;
}

}  // namespace

bool JkrLaw::selected_by(const io::Case& c) {
  // Its adhesion is its own: no van der Waals on top, no sintering necks.
  return c.contact.model == kModel && c.cohesion.model == io::CohesionModel::none &&
         !c.sintering.enabled;
}

void JkrLaw::read_keys(io::TableReader& t, io::ContactSettings& c) {
  HertzMindlinLaw::read_hertz_keys(t, c);
  const auto gamma = t.number("surface_energy");
  const auto w = t.number("work_of_adhesion");
  if (gamma && w)
    t.fail("work_of_adhesion",
           "both surface_energy and work_of_adhesion are given; give exactly one (the work "
           "of adhesion is w = 2 surface_energy)");
  if (!gamma && !w)
    t.missing("surface_energy",
              "the surface energy Gamma [J/m^2] of each surface (w = 2 Gamma), or "
              "work_of_adhesion w [J/m^2]");
  c.jkr_energy = gamma ? *gamma : *w;
  c.jkr_energy_input =
      gamma ? io::JkrEnergyInput::surface_energy : io::JkrEnergyInput::work_of_adhesion;
  c.walls_cohesive = t.boolean("walls_cohesive").value_or(false);
}

void JkrLaw::check(const io::Case& c, const io::Checker& ck) {
  HertzMindlinLaw::check_hertz(c, ck, kModel);
  const auto& k = c.contact;
  const bool gamma = k.jkr_energy_input == io::JkrEnergyInput::surface_energy;
  ck.require(std::isfinite(k.jkr_energy) && k.jkr_energy > 0,
             gamma ? "contact.surface_energy" : "contact.work_of_adhesion",
             fmt::format("found {}; allowed: {} > 0 [J/m^2] (without adhesion use "
                         "contact.model = \"hertz_mindlin\")",
                         io::detail::num(k.jkr_energy), gamma ? "Gamma" : "w"));
}

void JkrLaw::contact_duration(const io::Case& c, const io::Collision& k, io::ContactTimeScale& t) {
  const double e_star = HertzMindlinLaw::hertz_duration(c, k, t);
  const auto& cs = c.contact;
  if ((k.wall && !cs.walls_cohesive) || !(cs.jkr_energy > 0)) return;
  // A slow adhesive contact oscillates about the zero-load equilibrium a_0 with the
  // stiffness dF/d delta = (6/5) E* a_0; strong adhesion makes it faster than the
  // Hertz collision, and then it sets the time scale.
  const contact::Jkr jkr({e_star, cs.jkr_energy, convention(cs)});
  const double a0 = jkr.zero_load_contact_radius(k.reduced_radius);
  const double k0 = 1.2 * e_star * a0;
  const double t0 = constants::pi * std::sqrt(k.reduced_mass / k0);
  if (t0 < t.duration) {
    const double hertz = t.duration;
    t.duration = t0;
    t.formula = fmt::format(
        "JKR: t_contact = pi sqrt(m*/k_0), k_0 = (6/5) E* a_0 = {:.6g} N/m, a_0 = (9 pi w "
        "R*^2 / (2 E*))^(1/3) = {:.6g} m with w = {:.6g} J/m^2, E* = {:.6g} Pa, R* = {:.6g} "
        "m, m* = {:.6g} kg (shorter than the Hertz collision at v = {:.6g} m/s, {:.6g} s)",
        k0, a0, jkr.work_of_adhesion(), e_star, k.reduced_radius, k.reduced_mass, t.impact_velocity,
        hertz);
  }
}

/// JKR particle–particle law; the rigid wall is non-cohesive (w = 0: Hertz–Mindlin)
/// unless contact.walls_cohesive.
LawPair<JkrLaw::Model> JkrLaw::build(const io::Case& c) {
  const auto& cs = c.contact;
  auto params = [&](const EffectiveModuli& em, double mu, bool cohesive) {
    contact::JkrDemParams p;
    p.jkr.effective_youngs_modulus = em.youngs;
    p.jkr.surface_energy = cohesive ? cs.jkr_energy : 0.0;
    p.jkr.convention = convention(cs);
    p.effective_shear_modulus = em.shear;
    p.restitution = cs.restitution;
    p.friction = mu;
    return p;
  };
  LawPair<Model> laws{
      Model(params(particle_pair_moduli(c), cs.friction, true)),
      Model(params(rigid_wall_moduli(c), default_wall_friction(c), cs.walls_cohesive))};
  if (has_wall_of_its_own(c))
    for (const auto& w : c.walls)
      laws.walls.emplace_back(
          params(wall_moduli(c, w), wall_friction(c, w), wall_cohesive(w, cs.walls_cohesive)));
  return laws;
}

void JkrLaw::liggghts_variables(const io::Case& c, double, std::ostream&) {
  throw InputError(
      fmt::format("--export-liggghts: the LIGGGHTS decks of fbvv bench have no "
                  "JKR contact (case uses contact.model = \"{}\")",
                  c.contact.model));
}

}  // namespace fbvv::laws
