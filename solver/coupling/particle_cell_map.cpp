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
    : grid_(&grid),
      kernel_(kernel),
      axisymmetric_(grid.axisymmetric()),
      has_axis_(grid.axisymmetric() && grid.spec().x_min == 0) {}

namespace {
/// Lower cell index and weight of the upper one along one axis for cloud-in-cell:
/// the coordinate in cell-centre units, clamped to [0, n - 1].
void cic_axis(double x, double x_min, double h, int n, int& lo, double& w_hi) {
  double s = (x - x_min) / h - 0.5;
  s = std::clamp(s, 0.0, static_cast<double>(n - 1));
  lo = std::min(static_cast<int>(std::floor(s)), std::max(n - 2, 0));
  w_hi = n > 1 ? s - lo : 0.0;
}

/// One axis's (up to) two entries: cell index along the axis, weight, mirrored.
struct AxisEntry {
  int index[2] = {0, 0};
  double weight[2] = {1.0, 0.0};
  bool mirrored[2] = {false, false};
};
}  // namespace

void ParticleCellMap::update(const std::vector<Vec3>& positions) {
  const auto& g = *grid_;
  const auto& sp = g.spec();
  const std::size_t n = positions.size();
  cell_.assign(n * max_cells_per_particle, -1);
  weight_.assign(n * max_cells_per_particle, 0.0);
  mirrored_.assign(n * max_cells_per_particle, 0);
  radial_.assign(n, Vec3::UnitX());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = positions[i];
    double x = p.x();
    if (axisymmetric_) {
      x = std::hypot(p.x(), p.z());
      if (x > 0) radial_[i] = Vec3(p.x() / x, 0.0, p.z() / x);
    }
    const double y = p.y();
    if (!(x >= sp.x_min && x <= sp.x_max && y >= sp.y_min && y <= sp.y_max))
      throw InputError("coupling: particle " + std::to_string(i) +
                       (axisymmetric_ ? " lies outside the gas grid (r = sqrt(x^2 + z^2) and y "
                                        "must lie in the grid's bounds)"
                                      : " lies outside the gas grid (x, y must lie in the "
                                        "grid's bounds)"));
    AxisEntry ax, ay;  // along x (or r) and y
    if (kernel_ == MappingKernel::cell_centre) {
      ax.index[0] = std::min(static_cast<int>((x - sp.x_min) / g.dx()), g.nx() - 1);
      ay.index[0] = std::min(static_cast<int>((y - sp.y_min) / g.dy()), g.ny() - 1);
    } else {
      double wx, wy;
      cic_axis(x, sp.x_min, g.dx(), g.nx(), ax.index[0], wx);
      cic_axis(y, sp.y_min, g.dy(), g.ny(), ay.index[0], wy);
      ax.index[1] = std::min(ax.index[0] + 1, g.nx() - 1);
      ay.index[1] = std::min(ay.index[0] + 1, g.ny() - 1);
      ax.weight[0] = 1 - wx;
      ax.weight[1] = wx;
      ay.weight[0] = 1 - wy;
      ay.weight[1] = wy;
    }
    // The axis half cell: both kernels put the whole x-weight on the axis cell there
    // (cloud-in-cell clamps), split between the cell and its mirror (see the header).
    if (has_axis_ && x < 0.5 * g.dx()) {
      ax.index[0] = ax.index[1] = 0;
      ax.weight[0] = 0.5 + x / g.dx();
      ax.weight[1] = 0.5 - x / g.dx();
      ax.mirrored[1] = true;
    }
    int* c = &cell_[i * max_cells_per_particle];
    double* w = &weight_[i * max_cells_per_particle];
    unsigned char* m = &mirrored_[i * max_cells_per_particle];
    int k = 0;
    const int nax = (kernel_ == MappingKernel::cell_centre && !ax.mirrored[1]) ? 1 : 2;
    const int nay = kernel_ == MappingKernel::cell_centre ? 1 : 2;
    for (int b = 0; b < nay; ++b)
      for (int a = 0; a < nax; ++a, ++k) {
        c[k] = g.cell(ax.index[a], ay.index[b]);
        w[k] = ax.weight[a] * ay.weight[b];
        m[k] = ax.mirrored[a] ? 1 : 0;
      }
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

Vec3 ParticleCellMap::gather_vector(std::size_t i, const double* f_r, const double* f_y) const {
  Vec3 v = Vec3::Zero();
  for (int s = 0; s < max_cells_per_particle; ++s) {
    const int c = cell(i, s);
    if (c < 0) continue;
    v += weight(i, s) * (f_r[c] * radial_direction(i, s) + f_y[c] * Vec3::UnitY());
  }
  return v;
}

}  // namespace fbvv::coupling
