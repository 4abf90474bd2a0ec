// The gas domain of a conical vessel (ConeGeometry, solver/core/cone_geometry.hpp) on
// an axisymmetric r–z grid (docs/coupling.md, "Axisymmetric coupling"): r in
// [0, R_o], y from the distributor (or from a particle-free inlet pipe of radius R_i
// below it) to the column top, the cut-cell wall R(y) = R_i below and at the
// distributor, the frustum R_i + (y - y_0) tan(theta) up to R_o, then the cylinder R_o
// (S2 Fig. 1). The boundary conditions: the axis r = 0 a symmetry line (free slip),
// the uniform inlet of superficial velocity U_in over the bottom face (the mask closes
// it beyond R_i, so the flow is U_in pi R_i^2 exactly), a pressure outlet at the top,
// the outer grid line r = R_o (the cylinder wall) free- or no-slip.
#pragma once
#include "solver/core/cone_geometry.hpp"
#include "solver/fluid/boundary_conditions.hpp"
#include "solver/fluid/staggered_grid.hpp"
#include "solver/fluid/wall_profile.hpp"

namespace fbvv::coupling {

struct ConeGasDomain {
  fluid::GridSpec grid;
  fluid::WallProfile wall;
};

/// cells_r x cells_y cells over r in [0, R_o] and y in [y_0 - inlet_pipe, y_0 + H_col]
/// (inlet_pipe >= 0 [m]: a straight pipe of radius R_i below the distributor). Throws
/// fbvv::InputError naming the bad argument.
ConeGasDomain cone_gas_domain(const ConeGeometry& cone, int cells_r, int cells_y,
                              double inlet_pipe = 0);

/// The boundary conditions above on `grid`, inlet superficial velocity u_in [m/s].
fluid::BoundaryConditions cone_boundary_conditions(const fluid::StaggeredGrid& grid, double u_in,
                                                   bool no_slip_outer_wall);

}  // namespace fbvv::coupling
