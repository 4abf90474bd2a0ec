// Gidaspow with phi and xi per particle (gidaspow_particle_force.hpp).
#include "solver/coupling/gidaspow_particle_force.hpp"

namespace fbvv::coupling {

void gidaspow_particle_coefficients(const ParticleCellMap& map, const VoidageField& voidage,
                                    const std::vector<double>& fluid_volume, const GasAtCells& gas,
                                    const std::vector<Vec3>& velocity,
                                    const std::vector<double>& radius, const GidaspowParams& params,
                                    DragEntries& out, double coarse_graining) {
  const std::size_t n = map.particle_count();
  out.resize(n);
  // Per particle: each writes its own slots only, so threads give the same entries.
  const auto np = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (np > kParallelParticles)
  for (std::ptrdiff_t ii = 0; ii < np; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    // A parcel: beta from the real diameter, over the parcel's volume (l^3 particles).
    const double d = 2.0 * radius[i] / coarse_graining;
    const double vp = sphere_volume(radius[i]);
    for (int s = 0; s < max_cells_per_particle; ++s) {
      const int c = map.cell(i, s);
      const std::size_t k = i * max_cells_per_particle + s;
      if (c < 0 || fluid_volume[c] <= 0 || map.weight(i, s) == 0) continue;
      const double eps = voidage.voidage[c];
      const Vec3 slip = map.in_gas_frame(slot_gas_velocity(map, i, s, c, gas) - velocity[i]);
      out.drag[k] = gidaspow_particle_coefficient(eps, d, vp, slip.norm(), params);
      out.reference_velocity[k] = velocity[i];
    }
  }
}

}  // namespace fbvv::coupling
