// Unit tests: Coulomb's limit on the tangential force (solver/contact/coulomb_limit.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/coulomb_limit.hpp"

namespace fbvv::contact {
namespace {

TEST(CoulombLimit, BelowTheLimitNothingChanges) {
  Vec3 ft(0.3, -0.4, 0), spring(1e-6, 2e-6, 0);
  EXPECT_FALSE(apply_coulomb_limit(ft, spring, 100.0, 1.0));
  EXPECT_EQ(ft, Vec3(0.3, -0.4, 0));
  EXPECT_EQ(spring, Vec3(1e-6, 2e-6, 0));
}

TEST(CoulombLimit, AboveTheLimitForceScaledAndSpringTruncated) {
  Vec3 ft(3.0, -4.0, 0), spring(1, 1, 1);
  EXPECT_TRUE(apply_coulomb_limit(ft, spring, 100.0, 2.5));
  EXPECT_NEAR(ft.norm(), 2.5, 1e-15);
  EXPECT_NEAR(ft.x(), 1.5, 1e-15);  // direction kept
  EXPECT_NEAR(ft.y(), -2.0, 1e-15);
  EXPECT_NEAR((spring + ft / 100.0).norm(), 0.0, 1e-18);  // the spring carries the cap
}

TEST(CoulombLimit, InfiniteFrictionAndNoSpring) {
  Vec3 ft(3.0, 0, 0), spring(1, 0, 0);
  // mu = inf: the cap is inf (or NaN at zero normal force): never slides.
  EXPECT_FALSE(apply_coulomb_limit(ft, spring, 100.0, INFINITY));
  EXPECT_FALSE(apply_coulomb_limit(ft, spring, 100.0, INFINITY * 0.0));
  // No spring (k_t = 0): only the force is capped.
  EXPECT_TRUE(apply_coulomb_limit(ft, spring, 0.0, 1.0));
  EXPECT_EQ(spring, Vec3(1, 0, 0));
  EXPECT_NEAR(ft.x(), 1.0, 1e-15);
}

}  // namespace
}  // namespace fbvv::contact
