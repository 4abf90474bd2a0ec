// FrustumSurface::nearest against a brute-force search over the surface (a fine grid in
// (s, phi) refined around its best point), for points inside, outside, near both rims
// and at the axis; and the closed-form distance of a point in its meridional plane.
#include "solver/core/frustum_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solver/core/constants.hpp"

namespace fbvv {
namespace {

using constants::pi;

/// Smallest |x - y| over the surface points y(s, phi) = r(s) e_r(phi) + s axis (base at
/// the origin, axis +y): a 400 x 720 grid, then four refinements around the best node.
double brute_force_distance(const FrustumSurface& f, const Vec3& x, Vec3* nearest_point) {
  double best = std::numeric_limits<double>::infinity(), best_s = 0, best_phi = 0;
  double s_lo = 0, s_hi = f.length, p_lo = -pi, p_hi = pi;
  for (int level = 0; level < 5; ++level) {
    const int ns = 400, np = 720;
    for (int i = 0; i <= ns; ++i)
      for (int j = 0; j <= np; ++j) {
        const double s = s_lo + (s_hi - s_lo) * i / ns;
        const double phi = p_lo + (p_hi - p_lo) * j / np;
        const Vec3 y = f.radius_at(s) * Vec3(std::cos(phi), 0, std::sin(phi)) + s * f.axis;
        const double d = (x - y).norm();
        if (d < best) {
          best = d;
          best_s = s;
          best_phi = phi;
        }
      }
    const double ds = 4 * (s_hi - s_lo) / ns, dp = 4 * (p_hi - p_lo) / np;
    s_lo = std::max(0.0, best_s - ds);
    s_hi = std::min(f.length, best_s + ds);
    p_lo = best_phi - dp;
    p_hi = best_phi + dp;
  }
  *nearest_point =
      f.radius_at(best_s) * Vec3(std::cos(best_phi), 0, std::sin(best_phi)) + best_s * f.axis;
  return best;
}

FrustumSurface test_cone() {
  return {Vec3::Zero(), Vec3::UnitY(), 0.03, std::tan(15.0 * pi / 180), 0.112};
}

TEST(FrustumSurface, NearestPointMatchesBruteForceSearch) {
  const FrustumSurface f = test_cone();
  // Inside, mid-height; inside near the lower rim (nearest point: the rim); inside near
  // the upper rim; outside the wall; above the top outside; on the axis.
  const Vec3 points[] = {{0.02, 0.05, 0.01},   {0.028, 0.0005, 0.0}, {0.0, 0.1125, -0.05},
                         {0.05, 0.03, 0.02},   {0.07, 0.13, 0.0},    {0.0, 0.06, 0.0},
                         {-0.01, 0.001, 0.025}};
  for (const Vec3& x : points) {
    Vec3 y;
    const double d_ref = brute_force_distance(f, x, &y);
    const WallPoint w = f.nearest(x);
    // The grid's last refinement has a spacing of ~1e-8 m in s and ~1e-7 rad.
    EXPECT_NEAR(std::abs(w.distance), d_ref, 1e-8) << x.transpose();
    // The nearest point: x - distance * normal.
    if (x.head<1>().norm() + std::abs(x.z()) > 0) {
      EXPECT_NEAR((x - w.distance * w.normal - y).norm(), 0.0, 1e-6) << x.transpose();
    }
    EXPECT_NEAR(w.normal.norm(), 1.0, 1e-14);
  }
}

TEST(FrustumSurface, SignIsPositiveInsideNegativeOutside) {
  const FrustumSurface f = test_cone();
  EXPECT_GT(f.nearest(Vec3(0.01, 0.05, 0)).distance, 0);
  EXPECT_LT(f.nearest(Vec3(0.05, 0.05, 0)).distance, 0);
  // Inside, the normal points from the wall to the point; outside, into the domain.
  const Vec3 out(0.05, 0.05, 0);
  EXPECT_LT(f.nearest(out).normal.x(), 0);
}

TEST(FrustumSurface, MeridionalDistanceIsTheClosedForm) {
  // In its meridional plane a point at (r, s) is (r(s) - r) cos(theta) from the wall.
  const FrustumSurface f = test_cone();
  const double theta = std::atan(f.tan_half_angle);
  for (double phi : {0.0, 1.0, 2.5, -2.0}) {
    const double r = 0.025, s = 0.04;
    const Vec3 x = r * Vec3(std::cos(phi), 0, std::sin(phi)) + s * f.axis;
    const WallPoint w = f.nearest(x);
    EXPECT_NEAR(w.distance, (f.radius_at(s) - r) * std::cos(theta), 1e-15);
    const Vec3 n_exact =
        -std::cos(theta) * Vec3(std::cos(phi), 0, std::sin(phi)) + std::sin(theta) * f.axis;
    EXPECT_NEAR((w.normal - n_exact).norm(), 0.0, 1e-15);
  }
}

TEST(FrustumSurface, CylinderIsTheZeroAngleFrustum) {
  const FrustumSurface c{Vec3(0, 1, 0), Vec3::UnitY(), 0.06, 0.0, 0.2};
  const WallPoint w = c.nearest(Vec3(0.0, 1.1, 0.05));
  EXPECT_NEAR(w.distance, 0.01, 1e-15);
  EXPECT_NEAR((w.normal - Vec3(0, 0, -1)).norm(), 0.0, 1e-15);
  // A rigid shift moves the wall with it.
  EXPECT_NEAR(c.nearest(Vec3(0.0, 1.1, 0.05), Vec3(0, 0, 0.01)).distance, 0.02, 1e-15);
}

}  // namespace
}  // namespace fbvv
