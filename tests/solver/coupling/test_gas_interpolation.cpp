// Interpolation to particles: cloud-in-cell is exact for fields linear in x and y
// between the first and last cell centres; the cell-centre pressure gradient is exact
// for a linear pressure.
#include <gtest/gtest.h>

#include "solver/core/random.hpp"
#include "solver/coupling/gas_interpolation.hpp"

using namespace fbvv;
using namespace fbvv::coupling;

TEST(GasInterpolation, CloudInCellExactForLinearFields) {
  const fluid::StaggeredGrid g({6, 9, 0.0, 6e-3, -1e-3, 8e-3});
  Eigen::VectorXd fx(g.cell_count()), fy(g.cell_count());
  auto fa = [](double x, double y) { return 0.3 + 120 * x - 70 * y; };
  auto fb = [](double x, double y) { return -2.0 + 15 * x + 400 * y; };
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      fx[g.cell(i, j)] = fa(g.x_center(i), g.y_center(j));
      fy[g.cell(i, j)] = fb(g.x_center(i), g.y_center(j));
    }
  Random rng(11);
  std::vector<Vec3> x;
  for (int k = 0; k < 200; ++k)
    x.push_back(
        {rng.uniform(g.x_center(0), g.x_center(5)), rng.uniform(g.y_center(0), g.y_center(8)), 0});
  ParticleCellMap map(g, MappingKernel::cloud_in_cell);
  map.update(x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 v = interpolate_to_particle(map, i, fx, fy);
    EXPECT_NEAR(v.x(), fa(x[i].x(), x[i].y()), 1e-13);
    EXPECT_NEAR(v.y(), fb(x[i].x(), x[i].y()), 1e-13);
  }
  // Cell-centre kernel: piecewise constant (the containing cell's value).
  ParticleCellMap cc(g, MappingKernel::cell_centre);
  cc.update({{2.2e-3, 3.7e-3, 0}});
  EXPECT_EQ(interpolate_to_particle(cc, 0, fx, fy).x(), fx[g.cell(2, 4)]);
}

TEST(GasInterpolation, PressureGradientOfLinearPressure) {
  const fluid::StaggeredGrid g({4, 5, 0.0, 4e-3, 0.0, 5e-3});
  const auto mask = fluid::open_mask(g);
  Eigen::VectorXd p(g.cell_count()), gx, gy;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i)
      p[g.cell(i, j)] = 7 + 300 * g.x_center(i) - 9000 * g.y_center(j);
  cell_pressure_gradient(g, mask, p, gx, gy);
  for (int c = 0; c < g.cell_count(); ++c) {
    EXPECT_NEAR(gx[c], 300, 1e-9);
    EXPECT_NEAR(gy[c], -9000, 1e-9);
  }
}
