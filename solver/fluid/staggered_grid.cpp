// Staggered grid metrics (see staggered_grid.hpp).
#include "solver/fluid/staggered_grid.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace fbvv::fluid {

StaggeredGrid::StaggeredGrid(const GridSpec& spec) : spec_(spec) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("fluid grid: " + what);
  };
  require(spec.nx >= 1, "nx must be >= 1 (got " + std::to_string(spec.nx) + ")");
  require(spec.ny >= 1, "ny must be >= 1 (got " + std::to_string(spec.ny) + ")");
  require(std::isfinite(spec.x_min) && std::isfinite(spec.x_max) && spec.x_max > spec.x_min,
          "x_max must be finite and > x_min");
  require(std::isfinite(spec.y_min) && std::isfinite(spec.y_max) && spec.y_max > spec.y_min,
          "y_max must be finite and > y_min");
  require(spec.coordinates == CoordinateSystem::planar || spec.x_min >= 0,
          "x_min (the radius r_min) must be >= 0 in axisymmetric coordinates");
  dx_ = (spec.x_max - spec.x_min) / spec.nx;
  dy_ = (spec.y_max - spec.y_min) / spec.ny;
}

double StaggeredGrid::cell_volume(int i, int) const {
  return axisymmetric() ? x_center(i) * dx_ * dy_ : dx_ * dy_;
}

double StaggeredGrid::x_face_area(int i, int) const {
  return axisymmetric() ? x_face_position(i) * dy_ : dy_;
}

double StaggeredGrid::y_face_area(int i, int) const {
  return axisymmetric() ? x_center(i) * dx_ : dx_;
}

}  // namespace fbvv::fluid
