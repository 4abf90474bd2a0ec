// Staggered grid: indexing, positions, and the planar / axisymmetric metrics against
// the exact volumes and areas of the domain.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/fluid/staggered_grid.hpp"

using namespace fbvv::fluid;

TEST(StaggeredGrid, IndexingAndPositions) {
  const StaggeredGrid g({21, 82, 0.0, 0.0153, 0.0, 0.06, CoordinateSystem::planar});
  EXPECT_EQ(g.cell_count(), 21 * 82);
  EXPECT_EQ(g.x_face_count(), 22 * 82);
  EXPECT_EQ(g.y_face_count(), 21 * 83);
  EXPECT_EQ(g.cell(3, 2), 3 + 21 * 2);
  EXPECT_EQ(g.x_face(21, 1), 21 + 22 * 1);
  EXPECT_EQ(g.y_face(20, 82), 20 + 21 * 82);
  EXPECT_DOUBLE_EQ(g.dx(), 0.0153 / 21);
  EXPECT_DOUBLE_EQ(g.x_center(0), 0.5 * g.dx());
  EXPECT_DOUBLE_EQ(g.x_face_position(21), 0.0153);
  EXPECT_DOUBLE_EQ(g.y_face_position(82), 0.06);
}

TEST(StaggeredGrid, PlanarVolumesAndAreasAreExact) {
  const StaggeredGrid g({7, 5, -1.0, 2.0, 0.5, 3.0, CoordinateSystem::planar});
  double v = 0;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) v += g.cell_volume(i, j);
  EXPECT_NEAR(v, 3.0 * 2.5, 1e-13);  // per metre of depth
  double side = 0, bottom = 0;
  for (int j = 0; j < g.ny(); ++j) side += g.x_face_area(0, j);
  for (int i = 0; i < g.nx(); ++i) bottom += g.y_face_area(i, 0);
  EXPECT_NEAR(side, 2.5, 1e-14);
  EXPECT_NEAR(bottom, 3.0, 1e-14);
}

TEST(StaggeredGrid, AxisymmetricVolumesAndAreasArePerRadian) {
  // Annulus r in [0.1, 0.4], z in [0, 0.3]: V = (r1^2 - r0^2)/2 H per radian, the
  // outer wall r1 H, the bottom (r1^2 - r0^2)/2; the midpoint r_c dr is exact for
  // the area of an annulus, so these hold to round-off.
  const StaggeredGrid g({9, 4, 0.1, 0.4, 0.0, 0.3, CoordinateSystem::axisymmetric});
  double v = 0, bottom = 0, outer = 0, inner = 0;
  for (int j = 0; j < g.ny(); ++j) {
    for (int i = 0; i < g.nx(); ++i) v += g.cell_volume(i, j);
    outer += g.x_face_area(g.nx(), j);
    inner += g.x_face_area(0, j);
  }
  for (int i = 0; i < g.nx(); ++i) bottom += g.y_face_area(i, 0);
  EXPECT_NEAR(v, 0.5 * (0.16 - 0.01) * 0.3, 1e-15);
  EXPECT_NEAR(bottom, 0.5 * (0.16 - 0.01), 1e-15);
  EXPECT_NEAR(outer, 0.4 * 0.3, 1e-15);
  EXPECT_NEAR(inner, 0.1 * 0.3, 1e-15);
  // Cell volume equals the annular ring exactly: (r_e^2 - r_w^2)/2 dz = r_c dr dz.
  const double re = g.x_face_position(4), rw = g.x_face_position(3);
  EXPECT_NEAR(g.cell_volume(3, 0), 0.5 * (re * re - rw * rw) * g.dy(), 1e-16);
}

TEST(StaggeredGrid, AxisZeroHasZeroArea) {
  const StaggeredGrid g({4, 4, 0.0, 1.0, 0.0, 1.0, CoordinateSystem::axisymmetric});
  EXPECT_EQ(g.x_face_area(0, 2), 0.0);
}

TEST(StaggeredGrid, BadParametersNameTheField) {
  auto msg = [](GridSpec s) {
    try {
      StaggeredGrid g(s);
    } catch (const fbvv::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(msg({0, 4, 0, 1, 0, 1, CoordinateSystem::planar}).find("nx"), std::string::npos);
  EXPECT_NE(msg({4, -1, 0, 1, 0, 1, CoordinateSystem::planar}).find("ny"), std::string::npos);
  EXPECT_NE(msg({4, 4, 1, 1, 0, 1, CoordinateSystem::planar}).find("x_max"), std::string::npos);
  EXPECT_NE(msg({4, 4, 0, 1, 2, 1, CoordinateSystem::planar}).find("y_max"), std::string::npos);
  EXPECT_NE(msg({4, 4, -0.1, 1, 0, 1, CoordinateSystem::axisymmetric}).find("x_min"),
            std::string::npos);
  EXPECT_NE(msg({4, 4, 0, NAN, 0, 1, CoordinateSystem::planar}).find("x_max"), std::string::npos);
}
