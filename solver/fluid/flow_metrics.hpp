// The finite-volume metrics the equations use: the fluid volume of each cell
// (theta V) and the open area of each face (a A), from the grid and the geometry
// mask; and the role of every velocity node given the boundary conditions.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/fluid/boundary_conditions.hpp"
#include "solver/fluid/geometry_mask.hpp"
#include "solver/fluid/staggered_grid.hpp"

namespace fbvv::fluid {

struct FlowMetrics {
  std::vector<double> fluid_volume;  ///< per cell [m^3 per m or per radian]
  std::vector<double> open_area[2];  ///< per face of each axis [m^2 per m or per radian]
};

FlowMetrics flow_metrics(const StaggeredGrid& grid, const GeometryMask& mask);

/// fixed: closed by the mask, a wall, or an inlet (value known); interior: full
/// control volume over the halves of two cells; outlet_low/high: a pressure-outlet
/// face at the low/high end of its axis, solved on the half cell inside.
enum class NodeType : std::uint8_t { fixed, interior, outlet_low, outlet_high };

std::vector<NodeType> classify_nodes(const StaggeredGrid& grid, const FlowMetrics& metrics,
                                     const BoundaryConditions& bc, int axis);

/// The condition on the tangential velocity at node k (0..n) of a side: the value
/// (a neighbouring face of the side is a no-slip wall or an inlet; a closed face
/// counts as a no-slip wall), zero normal gradient (an outlet: the shear stress is
/// then mu du_n/dt, the transpose part only), or zero shear stress (free slip,
/// symmetry).
enum class TangentialCondition : std::uint8_t { dirichlet, zero_gradient, zero_shear };

TangentialCondition tangential_condition(const BoundaryConditions& bc, const FlowMetrics& metrics,
                                         const StaggeredGrid& grid, Side s, int k);

}  // namespace fbvv::fluid
