// Gas domain of a conical vessel (cone_gas_domain.hpp).
#include "solver/coupling/cone_gas_domain.hpp"

#include <cmath>

#include "common/error.hpp"

namespace fbvv::coupling {

ConeGasDomain cone_gas_domain(const ConeGeometry& cone, int cells_r, int cells_y,
                              double inlet_pipe) {
  if (cells_r < 1 || cells_y < 2)
    throw InputError("cone gas grid: needs >= 1 radial and >= 2 axial cells");
  if (!(inlet_pipe >= 0) || !std::isfinite(inlet_pipe))
    throw InputError("cone gas grid: inlet_pipe must be finite and >= 0 [m]");
  if (!(cone.inlet_radius > 0 && cone.top_radius > cone.inlet_radius))
    throw InputError("cone: need 0 < inlet_radius < top_radius [m]");
  if (!(cone.included_angle_deg > 0 && cone.included_angle_deg < 180))
    throw InputError("cone: included_angle must lie in (0, 180) deg");
  if (!(cone.column_height > 0)) throw InputError("cone: column_height must be > 0 [m]");
  const double y0 = cone.base_height, top = y0 + cone.column_height;
  ConeGasDomain d;
  d.grid = {cells_r,
            cells_y,
            0.0,
            cone.top_radius,
            y0 - inlet_pipe,
            top,
            fluid::CoordinateSystem::axisymmetric};
  const double hc = cone.cone_height();
  if (inlet_pipe > 0) {
    d.wall.y.push_back(y0 - inlet_pipe);
    d.wall.w.push_back(cone.inlet_radius);
  }
  d.wall.y.push_back(y0);
  d.wall.w.push_back(cone.inlet_radius);
  if (y0 + hc < top) {
    d.wall.y.insert(d.wall.y.end(), {y0 + hc, top});
    d.wall.w.insert(d.wall.w.end(), {cone.top_radius, cone.top_radius});
  } else {
    d.wall.y.push_back(top);
    d.wall.w.push_back(cone.radius_at_height(cone.column_height));
  }
  return d;
}

fluid::BoundaryConditions cone_boundary_conditions(const fluid::StaggeredGrid& grid, double u_in,
                                                   bool no_slip_outer_wall) {
  fluid::BoundaryConditions bc(grid);
  bc.wall(fluid::Side::west, fluid::BoundaryKind::free_slip_wall)
      .wall(fluid::Side::east, no_slip_outer_wall ? fluid::BoundaryKind::no_slip_wall
                                                  : fluid::BoundaryKind::free_slip_wall)
      .uniform_inlet(fluid::Side::south, u_in)
      .pressure_outlet(fluid::Side::north, 0.0);
  return bc;
}

}  // namespace fbvv::coupling
