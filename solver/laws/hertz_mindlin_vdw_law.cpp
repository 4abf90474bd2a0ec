// Case face of the Hertz-Mindlin + van der Waals unit (see hertz_mindlin_vdw_law.hpp):
// the Hertz-Mindlin laws of the case with its [cohesion] attraction added.
#include "solver/laws/hertz_mindlin_vdw_law.hpp"

#include <fmt/core.h>

#include "common/error.hpp"
#include "solver/io/case.hpp"
#include "solver/laws/cohesion_inputs.hpp"
#include "solver/laws/wall_settings.hpp"

namespace fbvv::laws {

bool HertzMindlinVdwLaw::selected_by(const io::Case& c) {
  return c.contact.model == kModel && c.cohesion.model != io::CohesionModel::none &&
         !c.sintering.enabled;
}

LawPair<HertzMindlinVdwLaw::Model> HertzMindlinVdwLaw::build(const io::Case& c) {
  const LawPair<contact::HertzMindlin> hm = HertzMindlinLaw::build(c);
  const contact::VanDerWaalsParams vdw = *van_der_waals_params(c);
  auto cohesion = [&](bool on) {
    return on ? std::optional(contact::VanDerWaals(vdw)) : std::nullopt;
  };
  LawPair<Model> laws{Model{hm.particle, contact::VanDerWaals(vdw)},
                      Model{hm.wall, cohesion(vdw.wall_cohesion)}};
  for (std::size_t w = 0; w < hm.walls.size(); ++w)  // one per wall, or none
    laws.walls.push_back(
        Model{hm.walls[w], cohesion(wall_cohesive(c.walls[w], vdw.wall_cohesion))});
  return laws;
}

void HertzMindlinVdwLaw::liggghts_variables(const io::Case& c, double, std::ostream&) {
  throw InputError(
      fmt::format("--export-liggghts: the LIGGGHTS decks of fbvv bench have no van "
                  "der Waals cohesion (case uses contact.model = \"{}\" with "
                  "[cohesion])",
                  c.contact.model));
}

}  // namespace fbvv::laws
