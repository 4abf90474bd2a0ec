// Which part of each cell and face is open to the gas: the cut-cell (FAVOR-type)
// description of walls that are not grid lines (Hirt & Sicilian 1985).
//
//   cell_fraction  theta_c = (fluid volume of the cell) / (nominal cell volume)
//   x/y_aperture   a_f     = (open area of the face)    / (nominal face area)
//
// Both are computed exactly for a piecewise-linear wall profile (wall_profile.hpp):
// between the heights where the wall crosses a cell's edges the open width is linear
// in y, so the volume integrand (open width, or r dr across it) is a polynomial of
// degree <= 2 and Simpson's rule on each piece is exact. The discrete column
// therefore has exactly the cone's volume and, at every height, exactly its
// cross-section (the flux area the Ergun pressure drop depends on). Cells whose
// fraction is below min_cell_fraction are dropped (fraction and apertures set to 0);
// the volume this loses is at most min_cell_fraction of a cell per dropped cell.
//
// Sloped walls also exert shear on the gas; the coefficients for it are in
// CutWallShear (cut_wall_shear.hpp).
#pragma once
#include <vector>

#include "solver/fluid/staggered_grid.hpp"
#include "solver/fluid/wall_profile.hpp"

namespace fbvv::fluid {

struct GeometryMask {
  std::vector<double> cell_fraction;  ///< theta per cell, in [0, 1]
  std::vector<double> x_aperture;     ///< per x-face, in [0, 1]
  std::vector<double> y_aperture;     ///< per y-face, in [0, 1]
  bool has_cut_walls = false;         ///< built from a wall profile

  const std::vector<double>& aperture(int axis) const {
    return axis == 0 ? x_aperture : y_aperture;
  }
};

/// Every cell and face fully open (a rectangular column).
GeometryMask open_mask(const StaggeredGrid& grid);

/// The region inside `profile` (see wall_profile.hpp), exact fractions and apertures.
GeometryMask profile_mask(const StaggeredGrid& grid, const WallProfile& profile,
                          double min_cell_fraction = 1e-6);

/// Throws fbvv::InputError unless the mask's arrays fit `grid` and lie in [0, 1].
void validate_mask(const GeometryMask& mask, const StaggeredGrid& grid);

}  // namespace fbvv::fluid
