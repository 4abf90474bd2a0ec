// Case face of the sintering unit (see sintering_law.hpp): the solid-bridge and van
// der Waals parameters of a case (Kuwagi 2000 Table 1 defaults; Bo_g -> H, S2 Eq. 6).
#include "solver/laws/sintering_law.hpp"

#include <cmath>
#include <optional>

#include "solver/io/case.hpp"
#include "solver/laws/cohesion_inputs.hpp"
#include "solver/laws/wall_settings.hpp"

namespace fbvv::laws {
namespace {

contact::SolidBridgeParams make_bridge_params(const io::Case& c) {
  const auto& s = c.sintering;
  contact::SolidBridgeParams b;
  // Sintering off (cohesion only): the bridge never forms.
  b.sintering_start_time = s.enabled ? s.start_time : INFINITY;
  b.temperature = s.temperature;
  b.surface_tension = s.surface_tension;
  b.lattice_constant = s.lattice_constant;
  b.tensile_strength = s.tensile_strength;
  b.shear_strength = s.shear_strength;
  b.mechanism = s.mechanism == io::SinteringMechanism::surface_diffusion
                    ? contact::NeckGrowthMechanism::surface_diffusion
                    : contact::NeckGrowthMechanism::volume_diffusion;
  if (s.diffusivity > 0) {
    b.diffusivity_model = contact::DiffusivityModel::given;
    b.diffusivity = s.diffusivity;
  }
  switch (s.roughness) {
    case io::SinteringRoughness::smooth:
      b.roughness = {1, s.curvature_radius};
      break;
    case io::SinteringRoughness::three_micro_contacts:
      b.roughness = {3, s.grain_radius};
      break;
    case io::SinteringRoughness::nine_micro_contacts:
      b.roughness = {9, s.grain_radius};
      break;
    case io::SinteringRoughness::custom:
      b.roughness = {s.micro_contacts, s.curvature_radius};
      break;
  }
  b.clock.coefficient = s.clock == io::NeckClockMode::paper ? contact::HertzTimeCoefficient::paper
                                                            : contact::HertzTimeCoefficient::exact;
  b.clock.catch_up = s.clock_catch_up;
  // The neck clock's Hertz time needs E; a cohesion-only run never uses it.
  if (c.material.youngs_modulus > 0) b.youngs_modulus = c.material.youngs_modulus;
  b.poisson_ratio = c.material.poisson_ratio;
  b.wall_youngs_modulus = s.wall_youngs_modulus;
  b.wall_poisson_ratio = s.wall_poisson_ratio;
  return b;
}

}  // namespace

bool SinteringLaw::selected_by(const io::Case& c) {
  return c.contact.model == kModel &&
         (c.sintering.enabled || c.cohesion.model != io::CohesionModel::none);
}

LawPair<SinteringLaw::Model> SinteringLaw::build(const io::Case& c) {
  const contact::SolidBridgeParams b = make_bridge_params(c);
  const auto vdw = van_der_waals_params(c);
  LawPair<Model> laws{
      Model(b, LinearSpringDashpotLaw::particle_params(c), contact::BridgePartner::particle, vdw),
      Model(b, LinearSpringDashpotLaw::wall_params(c), contact::BridgePartner::wall, vdw)};
  if (has_wall_of_its_own(c))
    for (const auto& w : c.walls) {
      auto on_wall = vdw;
      if (on_wall) on_wall->wall_cohesion = wall_cohesive(w, on_wall->wall_cohesion);
      laws.walls.emplace_back(b, LinearSpringDashpotLaw::wall_params(c, w),
                              contact::BridgePartner::wall, on_wall);
    }
  return laws;
}

}  // namespace fbvv::laws
