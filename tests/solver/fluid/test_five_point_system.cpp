// Fixed-pattern five-point system: in-place coefficients and both solvers on a
// Poisson problem whose discrete solution is known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/fluid/five_point_system.hpp"

using namespace fbvv::fluid;

namespace {
/// (shift - Laplace) x = f with x = i^2 + 2 j^2 + i j on the interior and Dirichlet values
/// moved to the right-hand side; the 5-point Laplacian of a quadratic is exact (-6),
/// so the solution is known to round-off.
void assemble(FivePointSystem& s, double shift) {
  const int m0 = s.m0(), m1 = s.m1();
  auto exact = [](int i, int j) { return double(i * i + 2 * j * j + i * j); };
  s.clear();
  for (int j = 0; j < m1; ++j)
    for (int i = 0; i < m0; ++i) {
      const int r = i + m0 * j;
      s.coeff(r, Neighbour::diag) = 4.0 + shift;
      s.rhs()[r] = -6.0 + shift * exact(i, j);
      auto nb = [&](bool inside, Neighbour n, int ii, int jj) {
        if (inside)
          s.coeff(r, n) = -1.0;
        else
          s.rhs()[r] += exact(ii, jj);
      };
      nb(i > 0, Neighbour::minus0, i - 1, j);
      nb(i + 1 < m0, Neighbour::plus0, i + 1, j);
      nb(j > 0, Neighbour::minus1, i, j - 1);
      nb(j + 1 < m1, Neighbour::plus1, i, j + 1);
    }
}
}  // namespace

TEST(FivePointSystem, PatternAndNeighbours) {
  FivePointSystem s(4, 3);
  EXPECT_EQ(s.size(), 12);
  EXPECT_FALSE(s.has(0, Neighbour::minus0));
  EXPECT_TRUE(s.has(5, Neighbour::plus1));
  EXPECT_EQ(s.neighbour_row(5, Neighbour::plus1), 9);
  EXPECT_EQ(s.matrix().nonZeros(), 12 + 2 * (3 * 3) + 2 * (4 * 2));
  s.coeff(5, Neighbour::minus1) = 2.5;
  EXPECT_EQ(s.matrix().coeff(5, 1), 2.5);
  s.clear();
  EXPECT_EQ(s.matrix().coeff(5, 1), 0.0);
}

TEST(FivePointSystem, SolversReproduceTheExactDiscreteSolution) {
  for (int shift : {0, 1}) {
    FivePointSystem s(9, 7);
    assemble(s, shift);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(s.size());
    PressureLinearSolver direct(PressureSolverKind::direct);
    direct.solve(s, x, 1e-14, 1000);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(s.size());
    PressureLinearSolver cg(PressureSolverKind::conjugate_gradient);
    cg.solve(s, y, 1e-14, 1000);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(s.size());
    MomentumLinearSolver bicg;
    bicg.solve(s, z, 1e-14, 1000);
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 9; ++i) {
        const double e = i * i + 2 * j * j + i * j;
        EXPECT_NEAR(x[i + 9 * j], e, 1e-10 * (1 + e));
        EXPECT_NEAR(y[i + 9 * j], e, 1e-9 * (1 + e));
        EXPECT_NEAR(z[i + 9 * j], e, 1e-9 * (1 + e));
      }
  }
}
