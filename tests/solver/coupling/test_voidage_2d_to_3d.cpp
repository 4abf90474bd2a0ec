// 2D area fraction to 3D voidage: both conversions at their limits (empty cell,
// hexagonal close packing), monotonicity, and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/coupling/voidage_2d_to_3d.hpp"

using namespace fbvv::coupling;
using fbvv::constants::pi;

namespace {
const double hex_2d = 1.0 - pi / (2.0 * std::sqrt(3.0));  // densest 2D packing
const double fcc_3d = 1.0 - pi / (3.0 * std::sqrt(2.0));  // densest 3D packing
}  // namespace

TEST(Voidage2DTo3D, HoomansLimits) {
  EXPECT_EQ(hoomans_voidage(1.0), 1.0);
  EXPECT_NEAR(hoomans_voidage(hex_2d), fcc_3d, 1e-15);
  EXPECT_NEAR(hoomans_voidage(0.0), 1.0 - 2.0 / std::sqrt(pi * std::sqrt(3.0)), 1e-15);
}

TEST(Voidage2DTo3D, LayerLimits) {
  const double d = 200e-6;
  EXPECT_EQ(layer_voidage(1.0, d, d), 1.0);
  // One diameter thick: solid fraction 2/3 of the area fraction.
  EXPECT_NEAR(layer_voidage(hex_2d, d, d), 1.0 - (2.0 / 3.0) * (1.0 - hex_2d), 1e-15);
  EXPECT_NEAR(layer_voidage(hex_2d, d, d), 0.39540, 1e-5);
  // A thicker layer dilutes: delta = 2d halves the solid fraction.
  EXPECT_NEAR(1 - layer_voidage(0.5, d, 2 * d), 0.5 * (1 - layer_voidage(0.5, d, d)), 1e-15);
  // From volumes: one sphere in a d x d cell one diameter deep.
  EXPECT_NEAR(layer_voidage_from_volume(pi * d * d * d / 6, d * d, d), 1 - pi / 6, 1e-15);
  EXPECT_NEAR(layer_voidage_from_volume(pi * d * d * d / 6, d * d, d),
              layer_voidage(1 - pi / 4, d, d), 1e-15);
}

TEST(Voidage2DTo3D, BothAreMonotoneAndHoomansIsDenserNearPacking) {
  double prev_h = -1, prev_l = -1;
  for (double e = hex_2d; e <= 1.0; e += 0.01) {
    const double h = voidage_3d(Voidage2DTo3D::hoomans, e, 1e-4, 1e-4);
    const double l = voidage_3d(Voidage2DTo3D::layer, e, 1e-4, 1e-4);
    EXPECT_GT(h, prev_h);
    EXPECT_GT(l, prev_l);
    // Hoomans is denser near close packing; the curves cross at eps_2D ~ 0.40
    // ((2/sqrt(pi sqrt 3)) s^1.5 = (2/3) s at s = 1 - eps_2D = 0.604).
    if (e < 0.39) {
      EXPECT_LT(h, l);
    }
    if (e > 0.41) {
      EXPECT_GT(h, l);
    }
    prev_h = h;
    prev_l = l;
  }
}

TEST(Voidage2DTo3D, BadInput) {
  EXPECT_THROW(hoomans_voidage(1.1), fbvv::InputError);
  EXPECT_THROW(hoomans_voidage(-0.1), fbvv::InputError);
  EXPECT_THROW(layer_voidage(0.5, 0.0, 1e-4), fbvv::InputError);
  EXPECT_THROW(layer_voidage(0.5, 1e-4, 0.0), fbvv::InputError);
  EXPECT_THROW(layer_voidage(0.0, 1e-4, 0.5e-4), fbvv::InputError);  // cannot hold them
  EXPECT_THROW(layer_voidage_from_volume(1.0, 1.0, 0.5), fbvv::InputError);
  EXPECT_EQ(voidage_conversion_from_string("layer", "k"), Voidage2DTo3D::layer);
  try {
    voidage_conversion_from_string("square", "coupling.voidage_conversion");
    FAIL();
  } catch (const fbvv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coupling.voidage_conversion"), std::string::npos);
  }
}
