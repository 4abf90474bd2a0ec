// Unit tests: minimum-image separation and wrapping (solver/dem/periodic_box.hpp); the
// minimum-image shift without the library call equals std::nearbyint (round half to
// even) to the bit, ties and signed zeros included, so separations are unchanged.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "solver/dem/periodic_box.hpp"

namespace fbvv::dem {
namespace {

TEST(PeriodicBox, MinimumImage) {
  PeriodicBox b{Vec3::Zero(), Vec3(1, 2, 3), {true, false, true}};
  const Vec3 d = b.separation(Vec3(0.05, 0.1, 0.1), Vec3(0.95, 1.9, 2.9));
  EXPECT_NEAR(d.x(), -0.1, 1e-15);
  EXPECT_NEAR(d.y(), 1.8, 1e-15);  // not periodic in y
  EXPECT_NEAR(d.z(), -0.2, 1e-15);
}

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

TEST(PeriodicBox, NearestImageShiftEqualsNearbyintToTheBit) {
  const double special[] = {0.0,
                            -0.0,
                            0.5,
                            -0.5,
                            1.5,
                            -1.5,
                            2.5,
                            -2.5,
                            0.49999999999999994,
                            0.5000000000000001,
                            1.4999999999999998,
                            -1.4999999999999998,
                            1.0,
                            -1.0,
                            3.7,
                            -1e300,
                            1e-300,
                            INFINITY,
                            -INFINITY};
  for (double q : special)
    EXPECT_EQ(bits(PeriodicBox::nearest_image_shift(q)), bits(std::nearbyint(q))) << q;
  EXPECT_TRUE(std::isnan(PeriodicBox::nearest_image_shift(NAN)));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int n = 0; n < 200000; ++n) {
    const double q = u(rng);
    ASSERT_EQ(bits(PeriodicBox::nearest_image_shift(q)), bits(std::nearbyint(q))) << q;
  }
}

TEST(PeriodicBox, WrapMapsIntoBox) {
  PeriodicBox b{Vec3(-1, 0, 0), Vec3(1, 1, 1), {true, true, false}};
  Vec3 x(1.25, -0.25, 5.0);
  b.wrap(x);
  EXPECT_NEAR(x.x(), -0.75, 1e-15);
  EXPECT_NEAR(x.y(), 0.75, 1e-15);
  EXPECT_EQ(x.z(), 5.0);  // not periodic: untouched
}

}  // namespace
}  // namespace fbvv::dem
