// Piecewise-linear wall outline (see wall_profile.hpp).
#include "solver/fluid/wall_profile.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"

namespace fbvv::fluid {

double WallProfile::half_width(double at_y) const {
  if (at_y <= y.front()) return w.front();
  if (at_y >= y.back()) return w.back();
  const auto it = std::upper_bound(y.begin(), y.end(), at_y);
  const auto k = static_cast<std::size_t>(it - y.begin()) - 1;
  const double s = (at_y - y[k]) / (y[k + 1] - y[k]);
  return w[k] + s * (w[k + 1] - w[k]);
}

WallProfile conical_profile(double y_bottom, double bottom_radius, double cone_height,
                            double top_radius, double column_top) {
  if (!(bottom_radius > 0) || !std::isfinite(bottom_radius))
    throw InputError("cone: bottom_radius must be > 0");
  if (!(top_radius > 0) || !std::isfinite(top_radius))
    throw InputError("cone: top_radius must be > 0");
  if (!(cone_height > 0) || !std::isfinite(cone_height))
    throw InputError("cone: cone_height must be > 0");
  WallProfile p;
  p.y = {y_bottom, y_bottom + cone_height};
  p.w = {bottom_radius, top_radius};
  if (column_top > y_bottom + cone_height) {
    p.y.push_back(column_top);
    p.w.push_back(top_radius);
  }
  return p;
}

void validate_profile(const WallProfile& p, const StaggeredGrid& grid) {
  if (p.y.size() < 2 || p.y.size() != p.w.size())
    throw InputError("wall profile: needs >= 2 vertices with one half-width (w) per height (y)");
  for (std::size_t k = 0; k < p.y.size(); ++k) {
    if (!std::isfinite(p.y[k]) || !std::isfinite(p.w[k]) || !(p.w[k] > 0))
      throw InputError("wall profile: w[" + std::to_string(k) + "] must be finite and > 0");
    if (k > 0 && !(p.y[k] > p.y[k - 1]))
      throw InputError("wall profile: y must be strictly increasing (vertex " + std::to_string(k) +
                       ")");
  }
  const double tol = 1e-12 * (grid.spec().y_max - grid.spec().y_min);
  if (p.y.front() > grid.spec().y_min + tol || p.y.back() < grid.spec().y_max - tol)
    throw InputError("wall profile: y must cover the grid's [y_min, y_max]");
  if (grid.axisymmetric() && p.x_axis != 0)
    throw InputError("wall profile: x_axis must be 0 on an axisymmetric grid (the axis r = 0)");
}

}  // namespace fbvv::fluid
