// A wall shaped as the inside of a cone frustum (or of a cylinder, tan_half_angle = 0):
// the points at axial distance s in [0, length] from `base` along the unit `axis` and at
// radius r(s) = radius + s tan(theta) from it. Particles live inside (r < r(s)).
//
// nearest() finds the exact nearest point of the frustum surface to a point x. The
// surface is a surface of revolution, so the nearest point lies in the meridional
// half-plane through x (for x off the axis): there the surface is the segment from
// (r, s) = (radius, 0) to (radius + length tan(theta), length), and the nearest point of a
// segment is the projection onto its line, clamped to its ends. Off the ends (near the
// rims) the nearest point is the rim circle and the normal points from the rim to x.
// The signed distance is > 0 inside; the normal points into the domain (towards x when
// x is inside). On the axis (r = 0) every meridian is as near; the half-plane through a
// fixed direction perpendicular to the axis is taken (a particle on the axis is a whole
// vessel radius from the wall, so no contact depends on it).
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/core/vec.hpp"

namespace fbvv {

struct WallPoint {
  double distance = 0;          ///< signed distance of x from the surface [m], > 0 inside
  Vec3 normal = Vec3::UnitY();  ///< unit normal into the domain at the nearest point
};

struct FrustumSurface {
  Vec3 base = Vec3::Zero();   ///< centre of the circle at s = 0 [m]
  Vec3 axis = Vec3::UnitY();  ///< unit axis, s grows along it
  double radius = 0;          ///< r(0) [m] > 0
  double tan_half_angle = 0;  ///< dr/ds = tan(theta), >= 0 (0: a cylinder)
  double length = 0;          ///< axial extent [m] > 0

  double radius_at(double s) const { return radius + s * tan_half_angle; }

  /// Nearest point of the surface to x (see the file comment). `shift` is the frustum's
  /// rigid displacement (velocity x time) [m].
  WallPoint nearest(const Vec3& x, const Vec3& shift = Vec3::Zero()) const {
    const Vec3 q = x - base - shift;
    const double s = q.dot(axis);
    const Vec3 radial = q - s * axis;
    const double r = radial.norm();
    const Vec3 r_hat = r > 0 ? Vec3(radial / r) : perpendicular();
    const double cos_t = 1.0 / std::sqrt(1.0 + tan_half_angle * tan_half_angle);
    const double sin_t = tan_half_angle * cos_t;
    // Inward normal of the meridian line in (r, s): (-cos, sin); distance to the line.
    const double line_distance = (radius - r) * cos_t + s * sin_t;
    // Position along the segment (its direction (sin, cos)), 0 .. length / cos.
    const double along = (r - radius) * sin_t + s * cos_t;
    const double segment = length / cos_t;
    WallPoint w;
    if (along >= 0 && along <= segment) {
      w.distance = line_distance;
      w.normal = -cos_t * r_hat + sin_t * axis;
      return w;
    }
    const double end_s = along < 0 ? 0.0 : length;
    const double dr = r - radius_at(end_s), ds = s - end_s;
    const double d = std::sqrt(dr * dr + ds * ds);
    const double side = line_distance >= 0 ? 1.0 : -1.0;
    w.distance = side * d;
    w.normal =
        d > 0 ? Vec3(side * (dr * r_hat + ds * axis) / d) : Vec3(-cos_t * r_hat + sin_t * axis);
    return w;
  }

 private:
  /// A fixed unit vector perpendicular to the axis.
  Vec3 perpendicular() const {
    const Vec3 trial = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitZ();
    return (trial - trial.dot(axis) * axis).normalized();
  }
};

}  // namespace fbvv
