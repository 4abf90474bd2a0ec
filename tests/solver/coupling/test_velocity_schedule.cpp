// Velocity schedules: level timing, up/down branches, averaging windows, the
// pressure-drop probe on a linear pressure, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/coupling/pressure_drop_probe.hpp"
#include "solver/coupling/velocity_schedule.hpp"

using namespace fbvv;
using namespace fbvv::coupling;

TEST(VelocitySchedule, SteppedRampTiming) {
  const auto s = VelocitySchedule::stepped_ramp({0.1, 0.2, 0.3}, 0.5, 0.25);
  ASSERT_EQ(s.level_count(), 5);  // 0.1 0.2 0.3 0.2 0.1
  EXPECT_DOUBLE_EQ(s.total_duration(), 3.75);
  EXPECT_EQ(s.velocity(0.0), 0.1);
  EXPECT_EQ(s.velocity(0.74), 0.1);
  EXPECT_EQ(s.velocity(0.76), 0.2);
  EXPECT_EQ(s.velocity(1.6), 0.3);
  EXPECT_EQ(s.velocity(2.3), 0.2);
  EXPECT_EQ(s.level_branch(3), RampBranch::down);
  EXPECT_EQ(s.velocity(10.0), 0.1);
  EXPECT_FALSE(s.averaging(0.49));
  EXPECT_TRUE(s.averaging(0.51));
  EXPECT_FALSE(s.averaging(0.76));
  EXPECT_TRUE(s.averaging(3.7));
  EXPECT_FALSE(s.averaging(3.76));
}

TEST(VelocitySchedule, AveragerBranches) {
  const auto s = VelocitySchedule::stepped_ramp({1.0, 2.0, 3.0}, 0.5, 0.5);
  LevelAverager avg(s);
  for (int k = 0; k < 500; ++k) {
    const double t = (k + 0.5) * 0.01;  // 100 samples per level
    avg.add(t, 10.0 * s.velocity(t) + (s.averaging(t) ? 0.0 : 1e6));
  }
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(avg.samples(k), 50);
    EXPECT_DOUBLE_EQ(avg.mean(k), 10.0 * s.level_velocity(k));
  }
  std::vector<double> u, m;
  avg.branch(RampBranch::up, u, m);
  EXPECT_EQ(u, (std::vector<double>{1, 2, 3}));
  avg.branch(RampBranch::down, u, m);
  EXPECT_EQ(u, (std::vector<double>{3, 2, 1}));  // the top level starts the down branch
  EXPECT_EQ(m, (std::vector<double>{30, 20, 10}));
}

TEST(VelocitySchedule, AveragerFluctuationIsTheSampleStandardDeviation) {
  const auto s = VelocitySchedule::stepped_ramp({1.0, 2.0}, 0.5, 0.5);
  LevelAverager avg(s);
  // In each window alternately mean - a and mean + a (a = the level velocity), 50
  // samples: the sample standard deviation is a sqrt(50 / 49).
  for (int k = 0; k < 300; ++k) {
    const double t = (k + 0.5) * 0.01;
    const double a = s.velocity(t);
    avg.add(t, 1e3 + (k % 2 ? a : -a));
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(avg.mean(k), 1e3, 1e-10);
    EXPECT_NEAR(avg.stddev(k), s.level_velocity(k) * std::sqrt(50.0 / 49.0), 1e-9);
  }
  EXPECT_EQ(avg.branch_stddev(RampBranch::down).size(), 2u);  // the top level and 1.0
  EXPECT_NEAR(avg.branch_stddev(RampBranch::down)[1], std::sqrt(50.0 / 49.0), 1e-9);
  LevelAverager empty(s);
  EXPECT_TRUE(std::isnan(empty.stddev(0)));
}

TEST(VelocitySchedule, ConstantAndBadInput) {
  const auto c = VelocitySchedule::constant(0.4, 0.2, 1.0);
  EXPECT_EQ(c.velocity(100.0), 0.4);
  EXPECT_FALSE(c.averaging(0.1));
  EXPECT_TRUE(c.averaging(50.0));
  EXPECT_THROW(VelocitySchedule::stepped_ramp({0.2, 0.1}, 0.1, 0.1), InputError);
  EXPECT_THROW(VelocitySchedule::stepped_ramp({0.1, 0.2}, -1, 0.1), InputError);
  EXPECT_THROW(VelocitySchedule::stepped_ramp({0.1, 0.2}, 0.1, 0.0), InputError);
  EXPECT_THROW(VelocitySchedule::constant(NAN, 0.1, 0.1), InputError);
}

TEST(PressureDropProbe, LinearPressure) {
  const fluid::StaggeredGrid g({3, 10, 0.0, 3e-3, 0.0, 10e-3});
  const auto mask = fluid::open_mask(g);
  Eigen::VectorXd p(g.cell_count());
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) p[g.cell(i, j)] = 500 - 2e4 * g.y_center(j);
  const PressureDropProbe probe(g, 1.3e-3, 7.9e-3);
  EXPECT_NEAR(probe.measure(mask, p), 2e4 * 6.6e-3, 1e-9);
  // The boundary half cells extrapolate: exact for a linear pressure, up to the faces.
  const PressureDropProbe whole(g, 0.0, 10e-3);
  EXPECT_NEAR(whole.measure(mask, p), 2e4 * 10e-3, 1e-9);
  const PressureDropProbe low(g, 0.1e-3, 5e-3);
  EXPECT_NEAR(low.measure(mask, p), 2e4 * 4.9e-3, 1e-9);
  EXPECT_THROW(PressureDropProbe(g, -0.1e-3, 5e-3), InputError);
  EXPECT_THROW(PressureDropProbe(g, 5e-3, 10.1e-3), InputError);
  EXPECT_THROW(PressureDropProbe(g, 5e-3, 4e-3), InputError);
}
