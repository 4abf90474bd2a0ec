// Drag reaction on the gas (momentum_exchange.hpp).
#include "solver/coupling/momentum_exchange.hpp"

namespace fbvv::coupling {

void assemble_gas_drag(const ParticleCellMap& map, const DragEntries& e,
                       const std::vector<double>& fluid_volume, double depth, GasDragInput& out) {
  const int nc = static_cast<int>(fluid_volume.size());
  Eigen::VectorXd C = Eigen::VectorXd::Zero(nc);
  out.particle_velocity[0].setZero(nc);
  out.particle_velocity[1].setZero(nc);
  const double inv_depth = 1.0 / depth;
  for (std::size_t i = 0; i < map.particle_count(); ++i)
    for (int s = 0; s < max_cells_per_particle; ++s) {
      const int c = map.cell(i, s);
      const std::size_t k = i * max_cells_per_particle + s;
      if (c < 0 || e.drag[k] == 0) continue;
      const double wc = map.weight(i, s) * e.drag[k] * inv_depth;
      C[c] += wc;
      out.particle_velocity[0][c] += wc * e.reference_velocity[k].dot(map.radial_direction(i, s));
      out.particle_velocity[1][c] += wc * e.reference_velocity[k].y();
    }
  out.beta.setZero(nc);
  for (int c = 0; c < nc; ++c) {
    if (C[c] <= 0 || fluid_volume[c] <= 0) continue;
    out.beta[c] = C[c] / fluid_volume[c];
    out.particle_velocity[0][c] /= C[c];
    out.particle_velocity[1][c] /= C[c];
  }
}

Vec3 total_gas_drag_source(const GasDragInput& drag, const std::vector<double>& fluid_volume,
                           const GasAtCells& gas) {
  Vec3 s = Vec3::Zero();
  for (int c = 0; c < static_cast<int>(fluid_volume.size()); ++c) {
    if (drag.beta[c] == 0) continue;
    const double k = fluid_volume[c] * drag.beta[c];
    s.x() -= k * (gas.velocity[0][c] - drag.particle_velocity[0][c]);
    s.y() -= k * (gas.velocity[1][c] - drag.particle_velocity[1][c]);
  }
  return s;
}

}  // namespace fbvv::coupling
