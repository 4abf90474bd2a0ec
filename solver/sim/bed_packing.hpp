// The packing of the particles in a cone now (analysis/cone_bed_packing.hpp): slabs of
// half the particles' mean diameter. Shared by the settled-bed metrics of a cone run
// and the bed height per ramp level.
#pragma once
#include "solver/analysis/cone_bed_packing.hpp"
#include "solver/dem/particle_store.hpp"

namespace fbvv::sim {

/// `sector_fraction` = sector angle / 360 deg; the store must hold particles.
inline analysis::ConeBedPacking bed_packing(const ConeGeometry& g, double sector_fraction,
                                            const dem::ParticleStore& ps) {
  double mean_d = 0;
  for (double R : ps.radius) mean_d += 2 * R;
  mean_d /= static_cast<double>(ps.size());
  return analysis::cone_bed_packing(g, sector_fraction, ps.position, ps.radius, ps.mass,
                                    0.5 * mean_d);
}

}  // namespace fbvv::sim
