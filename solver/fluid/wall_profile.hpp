// The outline of a column whose walls are not grid lines: a piecewise-linear wall
// w(y) (half-width about the centre line x = x_axis in planar coordinates, or the
// radius R(z) in axisymmetric ones). The fluid occupies |x - x_axis| < w(y)
// (planar, a symmetric wedge/channel) or r < w(z) (axisymmetric, a body of
// revolution). A cone is two points; a cone with a cylindrical freeboard is three.
// The conical bed of S2 (§4.2 of the physics notes: bottom diameter 0.06 m, top
// 0.12 m, height not given in the paper) is built with conical_profile().
#pragma once
#include <vector>

#include "solver/fluid/staggered_grid.hpp"

namespace fbvv::fluid {

struct WallProfile {
  std::vector<double> y;  ///< heights of the vertices [m], strictly increasing
  std::vector<double> w;  ///< half-width or radius at each vertex [m], > 0
  double x_axis = 0;      ///< planar: x of the centre line [m]; axisymmetric: must be 0

  /// w at height y (linear between vertices; y must lie in [y.front(), y.back()]).
  double half_width(double at_y) const;
  int segment_count() const { return static_cast<int>(y.size()) - 1; }
};

/// Cone from y_bottom (radius bottom_radius) to y_bottom + cone_height (top_radius),
/// continued as a cylinder of radius top_radius up to column_top when column_top is
/// above the cone (no freeboard point otherwise).
WallProfile conical_profile(double y_bottom, double bottom_radius, double cone_height,
                            double top_radius, double column_top);

/// Throws fbvv::InputError unless the profile is usable on `grid`: at least two
/// vertices, strictly increasing y covering [y_min, y_max] of the grid, w > 0 and
/// finite, x_axis = 0 for axisymmetric grids.
void validate_profile(const WallProfile& profile, const StaggeredGrid& grid);

}  // namespace fbvv::fluid
