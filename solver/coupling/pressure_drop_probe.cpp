// Pressure-drop probe (pressure_drop_probe.hpp).
#include "solver/coupling/pressure_drop_probe.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace fbvv::coupling {

PressureDropProbe::PressureDropProbe(const fluid::StaggeredGrid& grid, double y_low, double y_high)
    : grid_(&grid), y_low_(y_low), y_high_(y_high) {
  const double lo = grid.y_face_position(0), hi = grid.y_face_position(grid.ny());
  if (grid.ny() < 2) throw InputError("pressure-drop probe: the grid needs at least two cell rows");
  if (!(y_low < y_high) || y_low < lo - 1e-12 || y_high > hi + 1e-12)
    throw InputError("pressure-drop probe: need y_low < y_high within the column [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "] m");
}

double PressureDropProbe::pressure_at(const fluid::StaggeredGrid& g,
                                      const fluid::GeometryMask& mask, const Eigen::VectorXd& p,
                                      double y) {
  // Row coordinate: 0 at the first cell centre; [-0.5, 0) and (ny - 1, ny - 0.5] are the
  // boundary half cells, where t < 0 or t > 1 extrapolates from the outermost two rows.
  const double s = std::clamp((y - g.y_center(0)) / g.dy(), -0.5, g.ny() - 0.5);
  const int j0 = std::clamp(static_cast<int>(std::floor(s)), 0, std::max(g.ny() - 2, 0));
  const int j1 = std::min(j0 + 1, g.ny() - 1);
  const double t = s - j0;
  auto row = [&](int j) {
    double sum = 0, vol = 0;
    for (int i = 0; i < g.nx(); ++i) {
      const int c = g.cell(i, j);
      const double v = mask.cell_fraction[c] * g.cell_volume(i, j);
      sum += v * p[c];
      vol += v;
    }
    if (vol <= 0) throw InputError("pressure-drop probe: no open cell in row " + std::to_string(j));
    return sum / vol;
  };
  return (1 - t) * row(j0) + t * row(j1);
}

double PressureDropProbe::measure(const fluid::GeometryMask& mask,
                                  const Eigen::VectorXd& pressure) const {
  return pressure_at(*grid_, mask, pressure, y_low_) - pressure_at(*grid_, mask, pressure, y_high_);
}

}  // namespace fbvv::coupling
