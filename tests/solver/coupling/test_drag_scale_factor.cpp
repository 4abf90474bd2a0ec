// Unit tests: xi(Bo_g) of S2 Fig. 2 (solver/coupling/drag_scale_factor.hpp): the two
// printed points exactly, the stated interpolation (linear in log10 Bo_g) at the
// paper's other Bond numbers against values worked by hand, monotonicity, and refusal
// outside [5, 50] naming the key and the range.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "solver/coupling/drag_scale_factor.hpp"

namespace fbvv::coupling {
namespace {

using ::testing::HasSubstr;

TEST(DragScaleFactor, ThePrintedPoints) {
  EXPECT_DOUBLE_EQ(drag_scale_factor(5.0), 0.3);
  EXPECT_NEAR(drag_scale_factor(50.0), 0.2, 1e-15);
}

TEST(DragScaleFactor, LinearInLogBondNumberBetweenThem) {
  // xi = 0.3 - 0.1 log10(Bo/5): Bo 15 -> 0.3 - 0.1 log10 3 = 0.252287874528...,
  // Bo 25 -> 0.3 - 0.1 log10 5 = 0.230102999566..., Bo = 5 sqrt(10) -> 0.25 (midpoint).
  EXPECT_NEAR(drag_scale_factor(15.0), 0.25228787452803376, 1e-15);
  EXPECT_NEAR(drag_scale_factor(25.0), 0.23010299956639813, 1e-15);
  EXPECT_NEAR(drag_scale_factor(5.0 * std::sqrt(10.0)), 0.25, 1e-15);
  double previous = drag_scale_factor(5.0);
  for (double bo = 5.5; bo <= 50.0; bo += 0.5) {
    const double xi = drag_scale_factor(bo);
    EXPECT_LT(xi, previous) << bo;  // more cohesion, less drag (S2: u_mf rises with Bo_g)
    previous = xi;
  }
}

TEST(DragScaleFactor, RefusesToExtrapolate) {
  for (double bo : {4.999, 0.0, 50.001, 669.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                    std::numeric_limits<double>::infinity()}) {
    try {
      drag_scale_factor(bo, "cohesion.bond_number");
      ADD_FAILURE() << "accepted Bo_g = " << bo;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("cohesion.bond_number"));
      EXPECT_THAT(e.what(), HasSubstr("[5, 50]"));
      EXPECT_THAT(e.what(), HasSubstr("gas.drag_scale"));
    }
  }
}

}  // namespace
}  // namespace fbvv::coupling
