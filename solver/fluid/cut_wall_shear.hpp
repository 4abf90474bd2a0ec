// Shear of a sloped (cut-cell) wall on the gas: the no-slip wall inside a momentum
// control volume pulls on the tangential velocity with
//
//   F_a = -mu eps (u . t) t_a A_w / d  = -mu eps (c_aa u_a + c_ab u_b)
//   c_aa = sum A_w t_a^2 / d,   c_ab = sum A_w t_a t_b / d
//
// (t the wall's unit tangent in the x–y plane, A_w the wall area inside the control
// volume — length, or length times the mid-segment radius per radian — and d the
// distance from the velocity node to the wall line, clipped below at d_min; a node on
// the solid side gets d_min and is pinned to rest). This is the first-order
// immersed-wall stress used with cut cells; grid-aligned domain walls are treated
// by the boundary conditions instead and are skipped here. A free-slip cut wall
// simply omits the term (normal flow is already zero through the apertures).
#pragma once
#include <vector>

#include "solver/fluid/staggered_grid.hpp"
#include "solver/fluid/wall_profile.hpp"

namespace fbvv::fluid {

struct CutWallShear {
  /// Per velocity node of each axis (index 0: x-faces, 1: y-faces) [m^2/m].
  std::vector<double> own[2];    ///< c_aa
  std::vector<double> cross[2];  ///< c_ab (multiplies the other component at the node)
};

/// Zero coefficients (no cut walls).
CutWallShear no_cut_wall_shear(const StaggeredGrid& grid);

/// Coefficients of the walls of `profile`; d_min = min_distance_fraction * min(dx, dy).
CutWallShear cut_wall_shear(const StaggeredGrid& grid, const WallProfile& profile,
                            double min_distance_fraction = 0.05);

}  // namespace fbvv::fluid
