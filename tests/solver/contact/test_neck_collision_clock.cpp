// Unit tests: collision-time correction of the neck clock (Kuwagi K9-K15).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/neck_collision_clock.hpp"

namespace fbvv::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Kuwagi Table 1 steel shot.
const double kE = 8.0e10, kNu = 0.28, kD = 200e-6, kRho = 7800;
const double kMass = kRho * kPi * kD * kD * kD / 6;

TEST(NeckCollisionClock, AlphaIsTheHertzConstantOfTwoEqualSpheres) {
  const double e_star = effective_youngs_modulus(kE, kNu, kE, kNu);
  EXPECT_NEAR(kuwagi_alpha(kE, kNu, kD), hertz_constant(e_star, kD / 4),
              1e-12 * kuwagi_alpha(kE, kNu, kD));
}

TEST(NeckCollisionClock, PaperK11WithParticleMassIsTheExactHertzTime) {
  const double alpha = kuwagi_alpha(kE, kNu, kD);
  for (double v : {0.01, 0.1, 1.0}) {
    const double paper = kuwagi_hertz_duration(kMass, alpha, v);
    const double exact = hertz_contact_duration(kMass / 2, alpha, v);
    EXPECT_NEAR(paper / exact, 2.44 / 2.438836, 2e-5);  // 2.44 = 2.4388 rounded
  }
}

TEST(NeckCollisionClock, HookeDurationK12) {
  EXPECT_NEAR(kuwagi_hooke_duration(kMass / 2, 800), kPi * std::sqrt(kMass / 2 / 800), 1e-20);
  // Damped linear duration (exact mode) is longer than K12 by 1/sqrt(1 - gamma^2).
  const double eta = 0.1 * 2 * std::sqrt(800 * kMass / 2);
  const auto d = collision_durations(HertzTimeCoefficient::exact, kMass, kMass / 2, 0,
                                     kuwagi_alpha(kE, kNu, kD), 800, eta, 0.1);
  EXPECT_NEAR(d.hooke, kuwagi_hooke_duration(kMass / 2, 800) / std::sqrt(1 - 0.01), 1e-18);
}

TEST(NeckCollisionClock, RateIsHertzOverHookeCappedAtOne) {
  EXPECT_NEAR(neck_clock_rate({1e-6, 1.4e-5}), 1e-6 / 1.4e-5, 1e-16);
  EXPECT_EQ(neck_clock_rate({2e-5, 1.4e-5}), 1.0);
  EXPECT_EQ(neck_clock_rate({INFINITY, 1.4e-5}), 1.0);
  // Kuwagi steel at 0.1 m/s: about 0.1 (the "1.4 times at most" of K15: ratio^{-1/7}).
  const double alpha = kuwagi_alpha(kE, kNu, kD);
  const auto d = collision_durations(HertzTimeCoefficient::paper, kMass, kMass / 2, alpha, alpha,
                                     800, 0.0, 0.1);
  const double r = neck_clock_rate(d);
  EXPECT_GT(r, 0.08);
  EXPECT_LT(r, 0.12);
  EXPECT_NEAR(std::pow(1 / r, 1.0 / 7.0), 1.4, 0.05);
}

TEST(NeckCollisionClock, IncrementSplitsTheDeformationPeriod) {
  CollisionClockState c;
  begin_collision(c, {1e-6, 1e-5});
  EXPECT_TRUE(c.deforming);
  EXPECT_DOUBLE_EQ(c.deformation_end, 1e-5);
  EXPECT_NEAR(neck_time_increment(c, 0, 4e-6), 0.1 * 4e-6, 1e-20);             // all slow
  EXPECT_NEAR(neck_time_increment(c, 8e-6, 12e-6), 0.1 * 2e-6 + 2e-6, 1e-20);  // straddles
  EXPECT_NEAR(neck_time_increment(c, 11e-6, 12e-6), 1e-6, 1e-20);              // after
  end_deformation_at(c, 5e-6);  // the overlap returned to zero earlier
  EXPECT_NEAR(neck_time_increment(c, 4e-6, 6e-6), 0.1 * 1e-6 + 1e-6, 1e-20);
  end_deformation_at(c, 7e-6);  // never extends it
  EXPECT_DOUBLE_EQ(c.deformation_end, 5e-6);
  c.deforming = false;
  EXPECT_DOUBLE_EQ(neck_time_increment(c, 0, 3e-6), 3e-6);
  // A whole collision at the clock rate gives exactly t_d,Hertz.
  begin_collision(c, {1.3e-6, 1.42e-5});
  EXPECT_NEAR(neck_time_increment(c, 0, 1.42e-5), 1.3e-6, 1e-18);
}

}  // namespace
}  // namespace fbvv::contact
