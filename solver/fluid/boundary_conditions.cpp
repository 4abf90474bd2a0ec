// Boundary conditions of the gas (see boundary_conditions.hpp).
#include "solver/fluid/boundary_conditions.hpp"

#include <cmath>

#include "common/error.hpp"

namespace fbvv::fluid {

std::string to_string(BoundaryKind k) {
  switch (k) {
    case BoundaryKind::no_slip_wall:
      return "no_slip_wall";
    case BoundaryKind::free_slip_wall:
      return "free_slip_wall";
    case BoundaryKind::velocity_inlet:
      return "velocity_inlet";
    case BoundaryKind::pressure_outlet:
      return "pressure_outlet";
  }
  return "?";
}

std::string to_string(Side s) {
  switch (s) {
    case Side::west:
      return "west";
    case Side::east:
      return "east";
    case Side::south:
      return "south";
    case Side::north:
      return "north";
  }
  return "?";
}

BoundaryConditions::BoundaryConditions(const StaggeredGrid& grid) {
  for (int k = 0; k < 4; ++k) {
    const int n = normal_axis(static_cast<Side>(k)) == 0 ? grid.ny() : grid.nx();
    sides_[k].kind.assign(n, BoundaryKind::no_slip_wall);
    sides_[k].normal_velocity.assign(n, 0.0);
    sides_[k].pressure.assign(n, 0.0);
    sides_[k].tangential_velocity.assign(n + 1, 0.0);
  }
}

BoundaryConditions& BoundaryConditions::wall(Side s, BoundaryKind wall_kind) {
  if (wall_kind != BoundaryKind::no_slip_wall && wall_kind != BoundaryKind::free_slip_wall)
    throw InputError("boundary " + to_string(s) + ": wall() takes no_slip_wall or free_slip_wall");
  auto& c = side(s);
  std::fill(c.kind.begin(), c.kind.end(), wall_kind);
  std::fill(c.normal_velocity.begin(), c.normal_velocity.end(), 0.0);
  std::fill(c.tangential_velocity.begin(), c.tangential_velocity.end(), 0.0);
  return *this;
}

BoundaryConditions& BoundaryConditions::uniform_inlet(Side s, double speed) {
  std::vector<int> all(side(s).kind.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  return nozzle_inlet(s, all, speed);
}

BoundaryConditions& BoundaryConditions::nozzle_inlet(Side s, const std::vector<int>& faces,
                                                     double jet_speed) {
  if (!std::isfinite(jet_speed))
    throw InputError("boundary " + to_string(s) + ": inlet speed must be finite");
  auto& c = side(s);
  for (int f : faces) {
    if (f < 0 || f >= static_cast<int>(c.kind.size()))
      throw InputError("boundary " + to_string(s) + ": nozzle face " + std::to_string(f) +
                       " outside [0, " + std::to_string(c.kind.size()) + ")");
    c.kind[f] = BoundaryKind::velocity_inlet;
    c.normal_velocity[f] = -outward_sign(s) * jet_speed;  // into the domain
    c.tangential_velocity[f] = c.tangential_velocity[f + 1] = 0.0;
  }
  return *this;
}

BoundaryConditions& BoundaryConditions::pressure_outlet(Side s, double pressure) {
  if (!std::isfinite(pressure))
    throw InputError("boundary " + to_string(s) + ": outlet pressure must be finite");
  auto& c = side(s);
  std::fill(c.kind.begin(), c.kind.end(), BoundaryKind::pressure_outlet);
  std::fill(c.pressure.begin(), c.pressure.end(), pressure);
  std::fill(c.normal_velocity.begin(), c.normal_velocity.end(), 0.0);
  return *this;
}

void BoundaryConditions::validate(const StaggeredGrid& grid) const {
  for (int k = 0; k < 4; ++k) {
    const Side s = static_cast<Side>(k);
    const auto& c = sides_[k];
    const std::size_t n = normal_axis(s) == 0 ? grid.ny() : grid.nx();
    const std::string where = "boundary " + to_string(s);
    if (c.kind.size() != n || c.normal_velocity.size() != n || c.pressure.size() != n ||
        c.tangential_velocity.size() != n + 1)
      throw InputError(where + ": needs " + std::to_string(n) +
                       " faces (kind, normal_velocity, pressure) and " + std::to_string(n + 1) +
                       " tangential_velocity nodes");
    for (std::size_t f = 0; f < n; ++f)
      if (!std::isfinite(c.normal_velocity[f]) || !std::isfinite(c.pressure[f]))
        throw InputError(where + ": normal_velocity and pressure must be finite");
    for (double t : c.tangential_velocity)
      if (!std::isfinite(t)) throw InputError(where + ": tangential_velocity must be finite");
    if (s == Side::west && grid.axisymmetric() && grid.spec().x_min == 0)
      for (auto kind : c.kind)
        if (kind != BoundaryKind::free_slip_wall)
          throw InputError(where + ": the axis r = 0 must be free_slip_wall (symmetry), got " +
                           to_string(kind));
  }
}

bool BoundaryConditions::has_pressure_outlet() const {
  for (const auto& c : sides_)
    for (auto k : c.kind)
      if (k == BoundaryKind::pressure_outlet) return true;
  return false;
}

std::vector<int> evenly_spaced_nozzles(int face_count, int nozzle_count) {
  if (nozzle_count < 1 || nozzle_count > face_count)
    throw InputError("nozzles: nozzle_count must be in [1, " + std::to_string(face_count) + "]");
  std::vector<int> out;
  for (int k = 0; k < nozzle_count; ++k)
    out.push_back(static_cast<int>(
        std::lround((k + 0.5) * static_cast<double>(face_count) / nozzle_count - 0.5)));
  return out;
}

double nozzle_jet_speed(const StaggeredGrid& grid, Side s, const std::vector<int>& faces,
                        double superficial_velocity) {
  const int axis = normal_axis(s);
  const int n = axis == 0 ? grid.ny() : grid.nx();
  const int k_face = outward_sign(s) > 0 ? grid.cells_along(axis) : 0;
  auto area = [&](int f) {
    return axis == 0 ? grid.x_face_area(k_face, f) : grid.y_face_area(f, k_face);
  };
  double total = 0, open = 0;
  for (int f = 0; f < n; ++f) total += area(f);
  for (int f : faces) {
    if (f < 0 || f >= n) throw InputError("nozzles: face index outside the side");
    open += area(f);
  }
  if (!(open > 0)) throw InputError("nozzles: the nozzles have no area");
  return superficial_velocity * total / open;
}

}  // namespace fbvv::fluid
