// Geometry of the conical spouted bed's vessel (S2 Fig. 1; docs/decisions.md, "Cone
// geometry"): a vertical axis along +y through x = z = 0; the distributor (the gas
// inlet) is a disc of radius R_i at y = y_0; above it a frustum widens at the half-angle
// theta = gamma/2 up to the top radius R_o, reached at the cone height
// H_c = (R_o - R_i) / tan(theta); above that a cylinder of radius R_o up to the column
// top y_0 + H_col. Shared by the DEM walls, the gas-grid mask, the bed filling and the
// semi-analytic fixed-bed reference, so that all of them see one vessel.
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/core/constants.hpp"

namespace fbvv {

struct ConeGeometry {
  double inlet_radius = 0.03;      ///< R_i [m] (S2: inlet diameter 0.06 m)
  double top_radius = 0.06;        ///< R_o [m] (S2: top diameter 0.12 m), > R_i
  double included_angle_deg = 30;  ///< gamma, the full cone angle [deg], in (0, 180)
  double column_height = 0.25;     ///< distributor to the column top [m], >= cone_height()
  double base_height = 0;          ///< y_0, the height of the distributor [m]

  /// theta = gamma / 2 [rad].
  double half_angle() const { return 0.5 * included_angle_deg * constants::pi / 180.0; }
  /// H_c: distributor to the top of the conical section [m].
  double cone_height() const { return (top_radius - inlet_radius) / std::tan(half_angle()); }
  /// Vessel radius at height h above the distributor [m] (R_i below 0, R_o above H_c).
  double radius_at_height(double h) const {
    const double r = inlet_radius + std::max(h, 0.0) * std::tan(half_angle());
    return std::min(r, top_radius);
  }
  /// Cross-section at height h above the distributor [m^2].
  double area_at_height(double h) const {
    const double r = radius_at_height(h);
    return constants::pi * r * r;
  }
  /// Vessel volume from the distributor up to height h (frustum, then cylinder) [m^3].
  double volume_to_height(double h) const {
    const double hc = cone_height();
    const double hf = std::clamp(h, 0.0, hc);
    const double r1 = radius_at_height(hf), r0 = inlet_radius;
    const double frustum = constants::pi * hf / 3.0 * (r0 * r0 + r0 * r1 + r1 * r1);
    return frustum + (h > hc ? constants::pi * top_radius * top_radius * (h - hc) : 0.0);
  }
};

}  // namespace fbvv
