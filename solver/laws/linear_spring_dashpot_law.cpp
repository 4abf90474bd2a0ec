// Case face of the linear spring-dashpot unit (see linear_spring_dashpot_law.hpp):
// its [contact] keys, checks, contact duration (Kuwagi K12 with the K37 dashpot),
// construction and LIGGGHTS constants.
#include "solver/laws/linear_spring_dashpot_law.hpp"

#include <fmt/core.h>

#include <cmath>
#include <ostream>

#include "solver/contact/damping.hpp"
#include "solver/core/constants.hpp"
#include "solver/io/case.hpp"
#include "solver/io/case_checker.hpp"
#include "solver/io/contact_time_scale.hpp"
#include "solver/io/toml_reader.hpp"
#include "solver/laws/wall_settings.hpp"

namespace fbvv::laws {

bool LinearSpringDashpotLaw::selected_by(const io::Case& c) {
  return c.contact.model == kModel && !c.sintering.enabled &&
         c.cohesion.model == io::CohesionModel::none;
}

void LinearSpringDashpotLaw::read_keys(io::TableReader& t, io::ContactSettings& c) {
  c.normal_stiffness =
      t.required_number("normal_stiffness", "k_n [N/m] of the linear spring-dashpot");
  c.tangential_stiffness = t.number("tangential_stiffness")
                               .value_or(kDefaultTangentialStiffnessRatio * c.normal_stiffness);
  if (auto et = t.number("tangential_restitution")) {
    if (!(*et > 0 && *et <= 1))
      t.fail("tangential_restitution",
             fmt::format("found {:.6g}; allowed: 0 < e_t <= 1 (leave unset for the value of "
                         "restitution)",
                         *et));
    c.tangential_restitution = *et;
  }
  const std::string dm = t.choice("damping_mass", {"reduced", "particle"}, "reduced");
  c.damping_mass = dm == "reduced" ? io::DampingMass::reduced : io::DampingMass::particle;
}

void LinearSpringDashpotLaw::check(const io::Case& c, const io::Checker& ck) {
  const auto& k = c.contact;
  using io::detail::num;
  ck.positive(k.normal_stiffness, "contact.normal_stiffness", "the normal stiffness k_n [N/m]");
  ck.require(std::isfinite(k.tangential_stiffness) && k.tangential_stiffness >= 0,
             "contact.tangential_stiffness",
             fmt::format("found {}; allowed: k_t >= 0 [N/m] (default 2/7 k_n)",
                         num(k.tangential_stiffness)));
  ck.require(std::isnan(k.tangential_restitution)
                 ? false
                 : (k.tangential_restitution < 0 ||
                    (k.tangential_restitution > 0 && k.tangential_restitution <= 1)),
             "contact.tangential_restitution",
             fmt::format("found {}; allowed: 0 < e_t <= 1 (or unset: same as restitution)",
                         num(k.tangential_restitution)));
  for (std::size_t i = 0; i < c.walls.size(); ++i)
    ck.require(c.walls[i].material == io::WallMaterial::rigid, fmt::format("walls[{}].material", i),
               "a wall of finite stiffness needs contact.model = \"hertz_mindlin\" or \"jkr\" "
               "(the linear law's stiffness is contact.normal_stiffness, for walls too)");
}

void LinearSpringDashpotLaw::contact_duration(const io::Case& c, const io::Collision& k,
                                              io::ContactTimeScale& t) {
  const auto& cs = c.contact;
  const bool reduced = cs.damping_mass == io::DampingMass::reduced;
  const double md = reduced ? k.reduced_mass : k.damping_mass;
  const double gamma = contact::damping_ratio_from_restitution(cs.restitution);
  const double eta = contact::linear_dashpot_coefficient(gamma, cs.normal_stiffness, md);
  t.duration = contact::linear_contact_duration(cs.normal_stiffness, k.reduced_mass, eta);
  t.formula = fmt::format(
      "linear spring-dashpot: t_contact = pi / sqrt(k_n/m* - (eta_n/(2 m*))^2) with "
      "k_n = {:.6g} N/m, m* = {:.6g} kg, eta_n = 2 gamma sqrt(k_n m_d) = {:.6g} kg/s "
      "(gamma = {:.6g} from e = {:.6g}, m_d = {} = {:.6g} kg)",
      cs.normal_stiffness, k.reduced_mass, eta, gamma, cs.restitution,
      reduced ? "m*" : "particle mass", md);
  if (!std::isfinite(t.duration)) {
    // Overdamped: the pair never rebounds; the stiffness still sets the time scale.
    t.duration = constants::pi * std::sqrt(k.reduced_mass / cs.normal_stiffness);
    t.formula += "; the dashpot is overdamped, so the undamped pi sqrt(m*/k_n) is used";
  }
}

contact::LinearSpringDashpotParams LinearSpringDashpotLaw::particle_params(const io::Case& c) {
  const auto& cs = c.contact;
  contact::LinearSpringDashpotParams p;
  p.normal_stiffness = cs.normal_stiffness;
  p.tangential_stiffness = cs.tangential_stiffness;
  p.restitution = cs.restitution;
  p.tangential_restitution =
      cs.tangential_restitution > 0 ? cs.tangential_restitution : cs.restitution;
  p.friction = cs.friction;
  p.damping_uses_particle_mass = cs.damping_mass == io::DampingMass::particle;
  return p;
}

contact::LinearSpringDashpotParams LinearSpringDashpotLaw::wall_params(const io::Case& c) {
  contact::LinearSpringDashpotParams p = particle_params(c);
  p.friction = default_wall_friction(c);
  return p;
}

contact::LinearSpringDashpotParams LinearSpringDashpotLaw::wall_params(const io::Case& c,
                                                                       const io::WallSpec& w) {
  contact::LinearSpringDashpotParams p = wall_params(c);
  p.friction = wall_friction(c, w);
  return p;
}

LawPair<LinearSpringDashpotLaw::Model> LinearSpringDashpotLaw::build(const io::Case& c) {
  LawPair<Model> laws{Model(particle_params(c)), Model(wall_params(c))};
  if (has_wall_of_its_own(c))
    for (const auto& w : c.walls) laws.walls.emplace_back(wall_params(c, w));
  return laws;
}

void LinearSpringDashpotLaw::liggghts_variables(const io::Case& c, double particle_mass,
                                                std::ostream& out) {
  // hooke/stiffness without absolute damping: F = k delta + gamma m_eff v, so
  // gamma [1/s] = eta / m_eff = 2 zeta sqrt(k / m_eff) (m_eff = m* for pairs, m for
  // walls): the unit's own dashpots divided by the mass.
  const Model law(particle_params(c));
  const double m = particle_mass, m_pair = 0.5 * m;  // monodisperse beds
  const contact::Dashpots pair = law.dashpots(m_pair, m), wall = law.dashpots(m, m);
  const auto& cs = c.contact;
  out << fmt::format("variable kn equal {:.17g}\nvariable kt equal {:.17g}\n", cs.normal_stiffness,
                     cs.tangential_stiffness);
  out << fmt::format("variable gn_pp equal {:.17g}\nvariable gn_pw equal {:.17g}\n",
                     pair.normal / m_pair, wall.normal / m);
  out << fmt::format("variable gt_pp equal {:.17g}\nvariable gt_pw equal {:.17g}\n",
                     pair.tangential / m_pair, wall.tangential / m);
}

}  // namespace fbvv::laws
