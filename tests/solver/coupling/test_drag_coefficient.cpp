// Standard drag coefficient (Kuwagi Eq. 33): Stokes limit, Newton regime, and the
// small jump of the Schiller–Naumann curve at Re = 1000.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/coupling/drag_coefficient.hpp"

using namespace fbvv::coupling;

TEST(DragCoefficient, StokesLimit) {
  EXPECT_EQ(drag_coefficient_times_reynolds(0.0), 24.0);
  // 0.15 Re^0.687 < 1e-11 below Re = 1e-15.
  EXPECT_NEAR(standard_drag_coefficient(1e-16) / stokes_drag_coefficient(1e-16), 1.0, 1e-11);
  EXPECT_NEAR(standard_drag_coefficient(1.0), 24.0 * 1.15, 1e-14);
}

TEST(DragCoefficient, NewtonRegime) {
  EXPECT_EQ(standard_drag_coefficient(1000.0), 0.44);
  EXPECT_EQ(standard_drag_coefficient(2.5e4), 0.44);
}

TEST(DragCoefficient, JumpAtTheNewtonSwitchIsBelowHalfAPercent) {
  const double below = 24.0 / 1000.0 * (1.0 + 0.15 * std::pow(1000.0, 0.687));
  EXPECT_NEAR(standard_drag_coefficient(std::nextafter(1000.0, 0.0)), below, 1e-13);
  EXPECT_LT(std::abs(0.44 / below - 1.0), 5e-3);
  EXPECT_GT(0.44, below);  // the curve steps up by 0.36 %
}
