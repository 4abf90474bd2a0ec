// Grid convergence index (solver/analysis/grid_convergence): exact on f(h) = f0 + C h^p.
#include "solver/analysis/grid_convergence.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace fbvv::analysis {
namespace {

TEST(GridConvergence, RecoversTheOrderAndLimitOfAPowerLaw) {
  // f = 2 + 0.3 h^1.7 on non-constant ratios (1.4 and 1.43): the fixed-point iteration
  // must find p = 1.7 and f_ext = 2 to round-off.
  const double h1 = 1.0, h2 = 1.4, h3 = 2.0;
  auto f = [](double h) { return 2.0 + 0.3 * std::pow(h, 1.7); };
  const auto g = grid_convergence(h1, h2, h3, f(h1), f(h2), f(h3));
  EXPECT_NEAR(g.order, 1.7, 1e-9);
  EXPECT_NEAR(g.extrapolated, 2.0, 1e-12);
  EXPECT_FALSE(g.oscillatory);
  const double rp = std::pow(1.4, 1.7);
  EXPECT_NEAR(g.approximate_error, std::abs((f(h2) - f(h1)) / f(h1)), 1e-15);
  EXPECT_NEAR(g.gci_fine, 1.25 * g.approximate_error / (rp - 1), 1e-12);
  EXPECT_NEAR(g.extrapolated_error, std::abs((2.0 - f(h1)) / 2.0), 1e-12);
}

TEST(GridConvergence, ConstantRatioNeedsNoIterationAndHandlesDecreasingSolutions) {
  auto f = [](double h) { return 5.0 - 0.2 * h * h; };
  const auto g = grid_convergence(0.5, 1.0, 2.0, f(0.5), f(1.0), f(2.0));
  EXPECT_NEAR(g.order, 2.0, 1e-12);
  EXPECT_NEAR(g.extrapolated, 5.0, 1e-12);
}

TEST(GridConvergence, OscillatoryAndConvergedCasesAreFlagged) {
  const auto osc = grid_convergence(1.0, 2.0, 4.0, 1.0, 1.1, 1.05);
  EXPECT_TRUE(osc.oscillatory);
  const auto same = grid_convergence(1.0, 2.0, 4.0, 3.0, 3.0, 3.1);
  EXPECT_TRUE(std::isnan(same.order));
  EXPECT_EQ(same.extrapolated, 3.0);
}

TEST(GridConvergence, RefusesBadSizes) {
  EXPECT_THROW(grid_convergence(1.0, 1.0, 2.0, 1, 2, 3), InputError);
  EXPECT_THROW(grid_convergence(2.0, 1.0, 3.0, 1, 2, 3), InputError);
  EXPECT_THROW(grid_convergence(1.0, 2.0, 3.0, 1, NAN, 3), InputError);
}

}  // namespace
}  // namespace fbvv::analysis
