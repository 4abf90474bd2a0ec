// vv20(): the ASME V&V 20 comparison error and validation uncertainty, on numbers whose
// root-sum-square is exact (3-4-5 and 2-3-6-7 triples), and the handling of contributions
// that were not estimated.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/vv20.hpp"

namespace fbvv::validation {
namespace {

TEST(Vv20, RootSumSquareOfTheThreeContributions) {
  const Vv20 v = vv20(0.43, 0.37, 0.02, 0.03, 0.06);  // sqrt(4 + 9 + 36) = 7 (x 0.01)
  EXPECT_NEAR(v.comparison_error, 0.06, 1e-15);
  EXPECT_NEAR(v.u_val, 0.07, 1e-15);
  EXPECT_EQ(v.contributions, 3);
  EXPECT_TRUE(v.within());
}

TEST(Vv20, NotEstimatedContributionsAreLeftOut) {
  const Vv20 v = vv20(0.30, 0.37, 0.03, 0.04, NAN);  // 3-4-5
  EXPECT_NEAR(v.comparison_error, -0.07, 1e-15);
  EXPECT_NEAR(v.u_val, 0.05, 1e-15);
  EXPECT_EQ(v.contributions, 2);
  EXPECT_FALSE(v.within());  // |E| = 0.07 > 0.05: the model error is about E
  EXPECT_TRUE(std::isnan(v.u_experiment));
}

TEST(Vv20, NothingEstimatedBoundsNothing) {
  const Vv20 v = vv20(0.37, 0.37, NAN, NAN, NAN);
  EXPECT_EQ(v.comparison_error, 0.0);
  EXPECT_TRUE(std::isnan(v.u_val));
  EXPECT_EQ(v.contributions, 0);
  EXPECT_FALSE(v.within());  // E = 0, but no uncertainty was estimated
}

}  // namespace
}  // namespace fbvv::validation
