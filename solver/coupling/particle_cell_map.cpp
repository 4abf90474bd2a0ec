// Particle-to-cell weights (particle_cell_map.hpp).
#include "solver/coupling/particle_cell_map.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace fbvv::coupling {

MappingKernel mapping_kernel_from_string(const std::string& s, const std::string& key) {
  if (s == "cell_centre") return MappingKernel::cell_centre;
  if (s == "cloud_in_cell") return MappingKernel::cloud_in_cell;
  throw InputError(key + ": unknown mapping kernel '" + s +
                   "' (allowed: cell_centre, cloud_in_cell)");
}

ParticleCellMap::ParticleCellMap(const fluid::StaggeredGrid& grid, MappingKernel kernel)
    : grid_(&grid), kernel_(kernel) {
  if (grid.axisymmetric())
    throw InputError("coupling: the particle-cell mapping needs a planar gas grid");
}

namespace {
/// Lower cell index and weight of the upper one along one axis for cloud-in-cell:
/// the coordinate in cell-centre units, clamped to [0, n - 1].
void cic_axis(double x, double x_min, double h, int n, int& lo, double& w_hi) {
  double s = (x - x_min) / h - 0.5;
  s = std::clamp(s, 0.0, static_cast<double>(n - 1));
  lo = std::min(static_cast<int>(std::floor(s)), std::max(n - 2, 0));
  w_hi = n > 1 ? s - lo : 0.0;
}
}  // namespace

void ParticleCellMap::update(const std::vector<Vec3>& positions) {
  const auto& g = *grid_;
  const auto& sp = g.spec();
  const std::size_t n = positions.size();
  cell_.assign(n * max_cells_per_particle, -1);
  weight_.assign(n * max_cells_per_particle, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = positions[i].x(), y = positions[i].y();
    if (!(x >= sp.x_min && x <= sp.x_max && y >= sp.y_min && y <= sp.y_max))
      throw InputError("coupling: particle " + std::to_string(i) +
                       " lies outside the gas grid (x, y must lie in the grid's bounds)");
    int* c = &cell_[i * max_cells_per_particle];
    double* w = &weight_[i * max_cells_per_particle];
    if (kernel_ == MappingKernel::cell_centre) {
      const int ci = std::min(static_cast<int>((x - sp.x_min) / g.dx()), g.nx() - 1);
      const int cj = std::min(static_cast<int>((y - sp.y_min) / g.dy()), g.ny() - 1);
      c[0] = g.cell(ci, cj);
      w[0] = 1.0;
      continue;
    }
    int i0, j0;
    double wx, wy;
    cic_axis(x, sp.x_min, g.dx(), g.nx(), i0, wx);
    cic_axis(y, sp.y_min, g.dy(), g.ny(), j0, wy);
    const int i1 = std::min(i0 + 1, g.nx() - 1), j1 = std::min(j0 + 1, g.ny() - 1);
    c[0] = g.cell(i0, j0);
    w[0] = (1 - wx) * (1 - wy);
    c[1] = g.cell(i1, j0);
    w[1] = wx * (1 - wy);
    c[2] = g.cell(i0, j1);
    w[2] = (1 - wx) * wy;
    c[3] = g.cell(i1, j1);
    w[3] = wx * wy;
  }
}

void ParticleCellMap::scatter(const std::vector<double>& per_particle,
                              std::vector<double>& per_cell) const {
  per_cell.assign(grid_->cell_count(), 0.0);
  const std::size_t n = particle_count();
  for (std::size_t i = 0; i < n; ++i)
    for (int s = 0; s < max_cells_per_particle; ++s) {
      const int c = cell(i, s);
      if (c >= 0) per_cell[c] += weight(i, s) * per_particle[i];
    }
}

double ParticleCellMap::gather(std::size_t i, const double* per_cell) const {
  double v = 0;
  for (int s = 0; s < max_cells_per_particle; ++s) {
    const int c = cell(i, s);
    if (c >= 0) v += weight(i, s) * per_cell[c];
  }
  return v;
}

}  // namespace fbvv::coupling
