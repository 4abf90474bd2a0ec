// Shear coefficients of cut walls: A_w t_a^2 / d and A_w t_a t_b / d against hand
// values for a vertical and a 45-degree wall.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "solver/fluid/cut_wall_shear.hpp"

using namespace fbvv::fluid;

TEST(CutWallShear, VerticalWallActsOnTheTangentialComponentOnly) {
  const StaggeredGrid g({10, 4, 0.0, 1.0, 0.0, 1.0, CoordinateSystem::planar});
  WallProfile p;  // right wall at x = 0.43 (inside cell 4, centre 0.45 is solid side)
  p.y = {0.0, 1.0};
  p.w = {0.43, 0.43};
  p.x_axis = 0.0;  // the mirror wall at x = -0.43 lies outside the grid
  const auto c = cut_wall_shear(g, p, 0.01);
  // v-nodes of column 4 (x_c = 0.45) sit beyond the wall: d = d_min = 0.01 * 0.1;
  // column 3 (x_c = 0.35) has the wall outside its control volume [0.3, 0.4].
  for (int j = 1; j < 4; ++j) {
    EXPECT_NEAR(c.own[1][g.y_face(4, j)], 0.25 / 0.001, 1e-9);
    EXPECT_EQ(c.own[1][g.y_face(3, j)], 0.0);
    EXPECT_EQ(c.cross[1][g.y_face(4, j)], 0.0);
  }
  // u-nodes: t_x = 0, no shear on the normal component.
  for (double x : c.own[0]) EXPECT_EQ(x, 0.0);
  // u-node at x = 0.4 whose control volume [0.35, 0.45] holds the wall: still zero.
  EXPECT_EQ(c.own[0][g.x_face(4, 1)], 0.0);
}

TEST(CutWallShear, DistanceIsMeasuredToTheWallLine) {
  const StaggeredGrid g({10, 4, 0.0, 1.0, 0.0, 1.0, CoordinateSystem::planar});
  WallProfile p;
  p.y = {0.0, 1.0};
  p.w = {0.48, 0.48};  // inside cell 4 (x in [0.4, 0.5]), node at 0.45 is 0.03 away
  const auto c = cut_wall_shear(g, p, 0.01);
  EXPECT_NEAR(c.own[1][g.y_face(4, 2)], 0.25 / 0.03, 1e-9);
}

TEST(CutWallShear, SlopedWallSplitsIntoOwnAndCrossParts) {
  // 45-degree planar wedge: t = (1, 1)/sqrt 2 on the right wall, (-1, 1)/sqrt 2 on the
  // left: own = cross on the right, own = -cross on the left, for both components.
  const StaggeredGrid g({16, 8, -1.0, 1.0, 0.0, 1.0, CoordinateSystem::planar});
  WallProfile p;
  p.y = {0.0, 1.0};
  p.w = {0.0 + 0.1, 1.0 + 0.1};
  const auto c = cut_wall_shear(g, p, 0.05);
  int right = 0, left = 0;
  for (int a = 0; a < 2; ++a)
    for (std::size_t f = 0; f < c.own[a].size(); ++f) {
      if (c.own[a][f] == 0) continue;
      EXPECT_NEAR(std::abs(c.cross[a][f]), c.own[a][f], 1e-12 * c.own[a][f]);
      (c.cross[a][f] > 0 ? right : left)++;
    }
  EXPECT_GT(right, 0);
  EXPECT_EQ(right, left);  // mirror symmetric
}

TEST(CutWallShear, WallOnTheDomainBoundaryIsLeftToTheBoundaryConditions) {
  const StaggeredGrid g({4, 4, 0.0, 1.0, 0.0, 1.0, CoordinateSystem::axisymmetric});
  WallProfile p;
  p.y = {0.0, 1.0};
  p.w = {1.0, 1.0};  // the cylinder wall is the grid's r_max
  const auto c = cut_wall_shear(g, p);
  for (int a = 0; a < 2; ++a)
    for (double x : c.own[a]) EXPECT_EQ(x, 0.0);
}

TEST(CutWallShear, BadDistanceFraction) {
  const StaggeredGrid g({4, 4, 0.0, 1.0, 0.0, 1.0, CoordinateSystem::planar});
  WallProfile p;
  p.y = {0.0, 1.0};
  p.w = {0.3, 0.4};
  EXPECT_THROW(cut_wall_shear(g, p, 0.0), fbvv::InputError);
}
