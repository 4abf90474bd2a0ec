// Kuwagi 2000 Eq. 29–33 per particle (kuwagi_particle_force.hpp).
#include "solver/coupling/kuwagi_particle_force.hpp"

namespace fbvv::coupling {

void kuwagi_particle_coefficients(const ParticleCellMap& map, const VoidageField& voidage,
                                  const std::vector<double>& fluid_volume, const GasAtCells& gas,
                                  const std::vector<Vec3>& velocity,
                                  const std::vector<double>& radius, double depth,
                                  const KuwagiDragParams& params, bool k30_buoyancy,
                                  DragEntries& out, double coarse_graining) {
  const std::size_t n = map.particle_count();
  const int nc = static_cast<int>(fluid_volume.size());
  out.resize(n);
  // Mean particle velocity per cell (weights sum_i w_ic), in the cell's own frame:
  // (radial along each slot's d_k, axial, azimuthal).
  std::vector<Vec3> mean(nc, Vec3::Zero());
  std::vector<double> wsum(nc, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (int s = 0; s < max_cells_per_particle; ++s) {
      const int c = map.cell(i, s);
      if (c < 0) continue;
      const Vec3& v = velocity[i];
      mean[c] += map.weight(i, s) *
                 Vec3(v.dot(map.radial_direction(i, s)), v.y(), v.dot(map.azimuthal_unit(i)));
      wsum[c] += map.weight(i, s);
    }
  for (int c = 0; c < nc; ++c)
    if (wsum[c] > 0) mean[c] /= wsum[c];
  // Per particle: each writes its own slots only, so threads give the same entries.
  const auto np = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (np > kParallelParticles)
  for (std::ptrdiff_t ii = 0; ii < np; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    // A parcel of l^3 particles: the correlations take the real diameter; the dense
    // Ergun force is per volume (shared by the cell's parcels), the dilute Wen-Yu force
    // per particle (x l^3).
    const double d = 2.0 * radius[i] / coarse_graining;
    const double particles_per_parcel = coarse_graining * coarse_graining * coarse_graining;
    const double vp = sphere_volume(radius[i]);
    for (int s = 0; s < max_cells_per_particle; ++s) {
      const int c = map.cell(i, s);
      const std::size_t k = i * max_cells_per_particle + s;
      if (c < 0 || fluid_volume[c] <= 0 || map.weight(i, s) == 0) continue;
      const double eps = voidage.voidage[c];
      const Vec3 u = slot_gas_velocity(map, i, s, c, gas);
      if (kuwagi_is_dense(eps, params)) {
        // The cell's mean velocity seen from this slot (the same slip for every slot of
        // the cell: d_k, e_y and phi_hat are orthonormal).
        const Vec3 vbar = mean[c].x() * map.radial_direction(i, s) + mean[c].y() * Vec3::UnitY() +
                          mean[c].z() * map.azimuthal_unit(i);
        const Vec3 slip = map.in_gas_frame(u - vbar);
        const double beta = kuwagi_dense_gas_beta(eps, d, slip.norm(), params);
        const double n_cell = wsum[c] / depth;
        out.drag[k] = beta * fluid_volume[c] / n_cell;
        out.buoyancy[k] = k30_buoyancy ? vp * beta / eps : 0.0;
        out.reference_velocity[k] = vbar;
      } else {
        const Vec3 slip = map.in_gas_frame(u - velocity[i]);
        out.drag[k] =
            particles_per_parcel * kuwagi_dilute_particle_coefficient(eps, d, slip.norm(), params);
        out.reference_velocity[k] = velocity[i];
      }
    }
  }
}

}  // namespace fbvv::coupling
