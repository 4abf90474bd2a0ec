// The van der Waals cohesion of a case (see cohesion_inputs.hpp); the Bond number's
// reference diameter defaults to the Sauter mean of a weight-fraction insertion; a
// coarse-grained case's attraction is scaled to its parcels.
#include "solver/laws/cohesion_inputs.hpp"

#include "solver/io/case.hpp"
#include "solver/io/size_distribution.hpp"

namespace fbvv::laws {

std::optional<contact::VanDerWaalsParams> van_der_waals_params(const io::Case& c) {
  const auto& h = c.cohesion;
  if (h.model == io::CohesionModel::none) return std::nullopt;
  contact::VanDerWaalsParams v;
  v.min_separation = h.min_separation;
  v.cutoff_separation = h.max_separation;
  v.wall_cohesion = h.walls_cohesive;
  if (h.hamaker_constant >= 0) {
    v.hamaker_constant = h.hamaker_constant;
  } else {
    // d_ref: as given, or (0, a case built in code) the Sauter mean of a weight-fraction
    // insertion, the default a case file writes into the Case.
    // (A coarse-grained case holds the parcels' sizes: the real Sauter mean is 1/l of it.)
    const auto& r = c.particles.random;
    const double d_ref =
        h.reference_diameter == 0 && r && r->distribution == io::SizeDistribution::weight_fractions
            ? io::sauter_mean_diameter(*r) / c.coarse_graining.factor
            : h.reference_diameter;
    v.hamaker_constant = contact::hamaker_from_granular_bond_number(
        h.bond_number, d_ref, c.material.density, c.simulation.gravity.norm(), h.min_separation);
  }
  // Coarse graining: a parcel pair's R* is l times the real pair's, which scales the
  // attraction by l; H_eff = H x cohesion_factor / l makes it l^2 (tensile strength) or
  // l^3 (Bond number) times the real one. h_min and h_max stay the real gaps.
  const io::CoarseGraining& cg = c.coarse_graining;
  v.hamaker_constant *= cg.cohesion_factor() / cg.factor;
  return v;
}

}  // namespace fbvv::laws
