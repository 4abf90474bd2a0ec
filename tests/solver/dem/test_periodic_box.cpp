// Unit tests: minimum-image separation and wrapping (solver/dem/periodic_box.hpp).
#include <gtest/gtest.h>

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
