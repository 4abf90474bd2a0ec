// Hysteresis area and bubbling onset of a velocity ramp (solver/analysis/ramp_hysteresis).
#include "solver/analysis/ramp_hysteresis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace fbvv::analysis {
namespace {

TEST(RampHysteresis, TheAreaBetweenTwoBrokenLinesIsTheirTriangle) {
  // Up: 1000 u to a peak of 60 Pa at 0.06 m/s, 50 Pa from 0.07; down: 1000 u to 50 Pa
  // at 0.05 m/s, then 50 Pa. The up branch lies above by a triangle of base 0.05-0.07
  // and height 10 Pa at 0.06: area 0.5 x 0.02 x 10 = 0.1 Pa m/s.
  PressureCurve up{{0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08},
                   {10, 20, 30, 40, 50, 60, 50, 50}};
  // The down branch is listed from the top level down, as the ramp records it.
  PressureCurve down{{0.08, 0.07, 0.06, 0.05, 0.04, 0.03, 0.02, 0.01},
                     {50, 50, 50, 50, 40, 30, 20, 10}};
  EXPECT_NEAR(hysteresis_area(up, down), 0.1, 1e-14);
  EXPECT_NEAR(hysteresis_area(down, up), -0.1, 1e-14);  // the sign says which lies above
}

TEST(RampHysteresis, BranchesOnDifferentLevelsAreComparedOnTheirCommonSpan) {
  // Two parallel lines 5 Pa apart, sampled on different velocities: area 5 x span.
  PressureCurve up{{0.0, 0.03, 0.1}, {5, 35, 105}};
  PressureCurve down{{0.02, 0.05, 0.07, 0.12}, {20, 50, 70, 120}};
  EXPECT_NEAR(hysteresis_area(up, down), 5 * (0.1 - 0.02), 1e-13);
}

TEST(RampHysteresis, BadBranchesAreRefused) {
  EXPECT_THROW(hysteresis_area({{0.1}, {1}}, {{0.1, 0.2}, {1, 2}}), InputError);
  EXPECT_THROW(hysteresis_area({{0.1, 0.2}, {1, NAN}}, {{0.1, 0.2}, {1, 2}}), InputError);
  EXPECT_THROW(hysteresis_area({{0.1, 0.2}, {1, 2}}, {{0.3, 0.4}, {1, 2}}), InputError);
  EXPECT_THROW(hysteresis_area({{0.1, 0.1}, {1, 2}}, {{0.1, 0.2}, {1, 2}}), InputError);
}

TEST(BubblingOnset, IsWhereTheFluctuationCrossesTheThreshold) {
  const std::vector<double> u = {0.1, 0.2, 0.3, 0.4};
  const std::vector<double> sd = {1.0, 2.0, 6.0, 9.0};
  ASSERT_TRUE(bubbling_onset(u, sd, 4.0));
  EXPECT_NEAR(*bubbling_onset(u, sd, 4.0), 0.25, 1e-15);
  EXPECT_EQ(*bubbling_onset(u, sd, 0.5), 0.1);  // the first level already fluctuates
  EXPECT_FALSE(bubbling_onset(u, sd, 10.0));    // none reaches it
  EXPECT_THROW(bubbling_onset(u, {1.0, 2.0}, 1.0), InputError);
  EXPECT_THROW(bubbling_onset({0.2, 0.1}, {1.0, 2.0}, 1.0), InputError);
}

}  // namespace
}  // namespace fbvv::analysis
