// The van der Waals cohesion of a case (see cohesion_inputs.hpp).
#include "solver/laws/cohesion_inputs.hpp"

#include "solver/io/case.hpp"

namespace fbvv::laws {

std::optional<contact::VanDerWaalsParams> van_der_waals_params(const io::Case& c) {
  const auto& h = c.cohesion;
  if (h.model == io::CohesionModel::none) return std::nullopt;
  contact::VanDerWaalsParams v;
  v.min_separation = h.min_separation;
  v.cutoff_separation = h.max_separation;
  v.wall_cohesion = h.walls_cohesive;
  v.hamaker_constant = h.hamaker_constant >= 0
                           ? h.hamaker_constant
                           : contact::hamaker_from_granular_bond_number(
                                 h.bond_number, h.reference_diameter, c.material.density,
                                 c.simulation.gravity.norm(), h.min_separation);
  return v;
}

}  // namespace fbvv::laws
