// Boundary conditions of the gas on the four sides of the rectangular grid, one
// entry per boundary face (Patankar 1980 §6.7; Kuwagi 2000 §2.4; S2 §3.3):
//
//  no_slip_wall     normal and tangential velocity = 0 (tangential: the wall value
//                   `tangential_velocity`, 0 unless the wall moves)
//  free_slip_wall   normal velocity = 0, zero shear; also the symmetry plane and the
//                   axis r = 0 of an axisymmetric grid
//  velocity_inlet   given superficial normal velocity U_s = eps u (mass flux rho U_s A
//                   whatever the voidage next to it) and given tangential velocity
//  pressure_outlet  given static pressure at the face; zero normal gradient of both
//                   velocity components (the face velocity is solved from the momentum
//                   of the half cell next to the face)
//
// The normal velocity is the coordinate component (positive along +x or +y), so an
// inlet on the south side has U_s > 0, one on the north side U_s < 0; the builders
// below take speeds into the domain and do the sign. Tangential values sit at the
// nodes of the tangential velocity along the side (n + 1 per side: the corners of the
// faces), so a manufactured solution can prescribe them exactly.
// A face the geometry mask closes is a wall whatever is set here.
#pragma once
#include <string>
#include <vector>

#include "solver/fluid/staggered_grid.hpp"

namespace fbvv::fluid {

enum class BoundaryKind { no_slip_wall, free_slip_wall, velocity_inlet, pressure_outlet };

enum class Side { west = 0, east = 1, south = 2, north = 3 };  ///< x_min, x_max, y_min, y_max

std::string to_string(BoundaryKind k);
std::string to_string(Side s);

/// Normal axis of a side (0 for west/east, 1 for south/north).
inline int normal_axis(Side s) {
  return s == Side::west || s == Side::east ? 0 : 1;
}
/// +1 for the side at the high end of its axis (east, north), -1 otherwise.
inline int outward_sign(Side s) {
  return s == Side::east || s == Side::north ? 1 : -1;
}

struct SideConditions {
  std::vector<BoundaryKind> kind;           ///< per boundary face
  std::vector<double> normal_velocity;      ///< per face: superficial eps*u along +axis [m/s]
  std::vector<double> pressure;             ///< per face: outlet static pressure [Pa]
  std::vector<double> tangential_velocity;  ///< per tangential node (faces + 1) [m/s]
};

class BoundaryConditions {
 public:
  /// Every side a no-slip wall.
  explicit BoundaryConditions(const StaggeredGrid& grid);

  SideConditions& side(Side s) { return sides_[static_cast<int>(s)]; }
  const SideConditions& side(Side s) const { return sides_[static_cast<int>(s)]; }
  int face_count(Side s) const { return static_cast<int>(side(s).kind.size()); }

  /// Whole side one kind of wall.
  BoundaryConditions& wall(Side s, BoundaryKind wall_kind);
  /// Whole side an inlet with uniform superficial speed into the domain [m/s].
  BoundaryConditions& uniform_inlet(Side s, double superficial_speed);
  /// Faces `faces` of side s become inlets with speed `jet_speed` (superficial, into
  /// the domain); the rest of the side keeps its kind (e.g. the distributor plate).
  BoundaryConditions& nozzle_inlet(Side s, const std::vector<int>& faces, double jet_speed);
  /// Whole side a pressure outlet at `pressure` [Pa].
  BoundaryConditions& pressure_outlet(Side s, double pressure);

  /// Throws fbvv::InputError unless every side has the right sizes for `grid`, finite
  /// values, the axis r = 0 is free-slip (axisymmetric grids with r_min = 0).
  void validate(const StaggeredGrid& grid) const;

  bool has_pressure_outlet() const;

 private:
  SideConditions sides_[4];
};

/// Indices of n nozzles, one cell wide, spaced evenly across `face_count` faces:
/// nozzle k sits at round((k + 1/2) face_count / n - 1/2). For Kuwagi's 21-cell
/// bottom this gives faces 3, 10, 17 (gaps of 3, 6, 6, 3 cells).
std::vector<int> evenly_spaced_nozzles(int face_count, int nozzle_count);

/// Jet speed of a distributor whose nozzles together carry the superficial velocity
/// u0 of the whole side: u0 * (side open area) / (nozzle area).
double nozzle_jet_speed(const StaggeredGrid& grid, Side s, const std::vector<int>& faces,
                        double superficial_velocity);

}  // namespace fbvv::fluid
