// Cut-cell geometry of a cone: cell volumes and face apertures against the exact
// volume and cross-sections of the frustum (and of a planar wedge).
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/fluid/geometry_mask.hpp"

using namespace fbvv::fluid;
using fbvv::constants::pi;

namespace {
// S2-like cone: bottom radius 0.03 m, top 0.06 m over 0.05 m, cylinder above. The grid
// lines do not coincide with the wall anywhere, so every cut case occurs.
constexpr double r_bottom = 0.03, r_top = 0.06, cone_h = 0.05, column_h = 0.08;

double exact_radius(double z) {
  return z < cone_h ? r_bottom + (r_top - r_bottom) * z / cone_h : r_top;
}
/// Volume per radian below height z.
double exact_volume_below(double z) {
  const double zc = std::min(z, cone_h), rc = exact_radius(zc);
  const double cone = zc * (r_bottom * r_bottom + r_bottom * rc + rc * rc) / 6.0;
  return cone + (z > cone_h ? 0.5 * r_top * r_top * (z - cone_h) : 0.0);
}
}  // namespace

TEST(GeometryMask, OpenMaskIsAllOnes) {
  const StaggeredGrid g({3, 2, 0, 1, 0, 1, CoordinateSystem::planar});
  const auto m = open_mask(g);
  for (double t : m.cell_fraction) EXPECT_EQ(t, 1.0);
  for (double t : m.x_aperture) EXPECT_EQ(t, 1.0);
  EXPECT_EQ(m.y_aperture.size(), 3u * 3u);
  EXPECT_FALSE(m.has_cut_walls);
}

TEST(GeometryMask, ConeVolumeIsExactRowByRow) {
  const StaggeredGrid g({23, 37, 0.0, 0.0637, 0.0, column_h, CoordinateSystem::axisymmetric});
  const auto prof = conical_profile(0.0, r_bottom, cone_h, r_top, column_h);
  const auto m = profile_mask(g, prof, 0.0);
  for (int j = 0; j < g.ny(); ++j) {
    double v = 0;
    for (int i = 0; i < g.nx(); ++i) v += m.cell_fraction[g.cell(i, j)] * g.cell_volume(i, j);
    const double exact =
        exact_volume_below(g.y_face_position(j + 1)) - exact_volume_below(g.y_face_position(j));
    EXPECT_NEAR(v, exact, 1e-14 * exact) << "row " << j;  // exact Simpson: round-off only
  }
}

TEST(GeometryMask, ConeHorizontalFacesHaveTheExactCrossSection) {
  const StaggeredGrid g({23, 37, 0.0, 0.0637, 0.0, column_h, CoordinateSystem::axisymmetric});
  const auto m = profile_mask(g, conical_profile(0.0, r_bottom, cone_h, r_top, column_h), 0.0);
  for (int j = 0; j <= g.ny(); ++j) {
    double a = 0;
    for (int i = 0; i < g.nx(); ++i) a += m.y_aperture[g.y_face(i, j)] * g.y_face_area(i, j);
    const double r = exact_radius(g.y_face_position(j));
    EXPECT_NEAR(a, 0.5 * r * r, 1e-14) << "level " << j;  // per radian: R^2/2
  }
}

TEST(GeometryMask, ConeVerticalFacesAreOpenBelowTheWall) {
  const StaggeredGrid g({23, 37, 0.0, 0.0637, 0.0, column_h, CoordinateSystem::axisymmetric});
  const auto m = profile_mask(g, conical_profile(0.0, r_bottom, cone_h, r_top, column_h), 0.0);
  // Open length of the cylinder r = r_f inside the cone: the part of [z_a, z_b] where
  // R(z) > r_f; R is increasing, so it is [max(z_a, z*), z_b] with R(z*) = r_f.
  for (int i = 1; i <= g.nx(); ++i) {
    const double rf = g.x_face_position(i);
    const double zstar = rf <= r_bottom ? -1.0
                         : rf >= r_top  ? 1e9
                                        : (rf - r_bottom) / (r_top - r_bottom) * cone_h;
    for (int j = 0; j < g.ny(); ++j) {
      const double za = g.y_face_position(j), zb = g.y_face_position(j + 1);
      const double open = std::clamp(zb - std::max(za, zstar), 0.0, zb - za);
      EXPECT_NEAR(m.x_aperture[g.x_face(i, j)], open / (zb - za), 1e-12) << i << "," << j;
    }
  }
}

TEST(GeometryMask, PlanarWedgeAreaAndWidthAreExact) {
  // Symmetric wedge about x = 0.01 in a box that cuts it off-centre.
  const StaggeredGrid g({31, 19, -0.05, 0.07, 0.0, 0.05, CoordinateSystem::planar});
  WallProfile p = conical_profile(0.0, 0.02, 0.05, 0.045, 0.05);
  p.x_axis = 0.01;
  const auto m = profile_mask(g, p, 0.0);
  double area = 0;
  for (int c = 0; c < g.cell_count(); ++c) area += m.cell_fraction[c] * g.dx() * g.dy();
  EXPECT_NEAR(area, 0.05 * (0.02 + 0.045), 1e-15);  // trapezoid of half-widths 0.02, 0.045
  for (int j = 0; j <= g.ny(); ++j) {
    double w = 0;
    for (int i = 0; i < g.nx(); ++i) w += m.y_aperture[g.y_face(i, j)] * g.dx();
    EXPECT_NEAR(w, 2.0 * p.half_width(g.y_face_position(j)), 1e-14);
  }
}

TEST(GeometryMask, SliversAreDroppedWithTheirFaces) {
  // A wall just inside a grid line leaves slivers of fraction ~1e-8 in column 10.
  const StaggeredGrid g({20, 4, 0.0, 1.0, 0.0, 1.0, CoordinateSystem::planar});
  WallProfile p;
  p.y = {0.0, 1.0};
  p.w = {0.5 + 1e-9, 0.5 + 1e-9};
  p.x_axis = 0.0;
  const auto m = profile_mask(g, p, 1e-6);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(m.cell_fraction[g.cell(10, j)], 0.0);
    EXPECT_EQ(m.x_aperture[g.x_face(10, j)], 0.0);  // closed towards the fluid
    EXPECT_EQ(m.cell_fraction[g.cell(9, j)], 1.0);
  }
  const auto keep = profile_mask(g, p, 0.0);
  EXPECT_NEAR(keep.cell_fraction[g.cell(10, 0)], 1e-9 / g.dx(), 1e-12);
}

TEST(GeometryMask, BadProfilesAreRejected) {
  const StaggeredGrid g({4, 4, 0.0, 1.0, 0.0, 1.0, CoordinateSystem::axisymmetric});
  WallProfile p;
  p.y = {0.0, 0.5};
  p.w = {0.3, 0.4};
  EXPECT_THROW(profile_mask(g, p), fbvv::InputError);  // does not cover y_max
  p.y = {0.0, 1.0};
  p.w = {0.3, -0.1};
  EXPECT_THROW(profile_mask(g, p), fbvv::InputError);  // w <= 0
  p.w = {0.3, 0.4};
  p.y = {1.0, 0.0};
  EXPECT_THROW(profile_mask(g, p), fbvv::InputError);  // not increasing
  p.y = {0.0, 1.0};
  p.x_axis = 0.2;
  EXPECT_THROW(profile_mask(g, p), fbvv::InputError);  // axisymmetric axis must be 0
  p.x_axis = 0;
  EXPECT_THROW(profile_mask(g, p, 1.5), fbvv::InputError);
  EXPECT_THROW(conical_profile(0, -1, 1, 1, 1), fbvv::InputError);
  GeometryMask bad = open_mask(g);
  bad.x_aperture[0] = 1.5;
  EXPECT_THROW(validate_mask(bad, g), fbvv::InputError);
}
