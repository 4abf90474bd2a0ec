// The packing of a bed of spheres in the conical vessel (issue "Conical spouted bed",
// item 8; docs/decisions.md, "The cone's initial bed"): its height, voidage and bulk
// density, defined so that a settled bed of any number of layers, of any size
// distribution, gets the numbers S2 quotes for its beds (h0 and the bulk density).
//
// Horizontal slabs of thickness dy cut the vessel (the sector of the cone the particles
// fill); each sphere's volume is split exactly among the slabs (spherical caps:
// V_below(z) = pi t^2 (3R - t) / 3, t = z - (y_c - R) clamped to [0, 2R]), so a slab's
// solid fraction phi_k = V_solid,k / V_vessel,k is exact for the particle volumes, the
// vessel volume that of the frustum/cylinder between the slab's faces.
//   - The core solid fraction phi_core: the median of phi_k over the slabs more than two
//     mean diameters above the distributor (wall layering) and below half the bed's top
//     (the 98th percentile of the particle tops: a few particles thrown up do not count).
//   - The bed height h_b: the lowest height, from two mean diameters up, where phi(y)
//     (linear between the slab centres) falls to phi_core / 2 (the free surface,
//     half-way down the surface layer's density drop).
//   - The bed voidage eps = 1 - V_solid / V_vessel(h_b), over every particle, and the bulk
//     density rho_b = M / V_vessel(h_b): what S2 quotes as 223-233 kg/m^3.
#pragma once
#include <vector>

#include "solver/core/cone_geometry.hpp"
#include "solver/core/vec.hpp"

namespace fbvv::analysis {

struct ConeBedPacking {
  double height = 0;                                     ///< h_b above the distributor [m]
  double voidage = 0;                                    ///< eps over V_vessel(h_b) [1]
  double bulk_density = 0;                               ///< M / V_vessel(h_b) [kg/m^3]
  double core_solid_fraction = 0;                        ///< phi_core [1]
  double mass = 0;                                       ///< M, every particle [kg]
  double solid_volume = 0;                               ///< V_solid [m^3]
  std::vector<double> slab_height, slab_solid_fraction;  ///< slab centres [m], phi_k
};

/// `sector_fraction` = sector angle / 360 deg (1 for the full cone); `slab` = dy [m]
/// (> 0); `radius` and `mass` per particle. InputError on an empty bed or bad sizes.
ConeBedPacking cone_bed_packing(const ConeGeometry& g, double sector_fraction,
                                const std::vector<Vec3>& position,
                                const std::vector<double>& radius, const std::vector<double>& mass,
                                double slab);

}  // namespace fbvv::analysis
