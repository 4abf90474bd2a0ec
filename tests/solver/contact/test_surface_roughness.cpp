// Unit tests: micro-contact roughness model (Kuwagi K16-K18).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/kuczynski_neck_growth.hpp"
#include "solver/contact/surface_roughness.hpp"

namespace fbvv::contact {
namespace {

TEST(SurfaceRoughness, KuwagiCases) {
  const auto c1 = kuwagi_roughness(RoughnessCase::smooth);
  const auto c2 = kuwagi_roughness(RoughnessCase::three_micro_contacts);
  const auto c3 = kuwagi_roughness(RoughnessCase::nine_micro_contacts);
  EXPECT_EQ(c1.micro_contacts, 1);
  EXPECT_DOUBLE_EQ(c1.curvature_radius, 100e-6);
  EXPECT_EQ(c2.micro_contacts, 3);
  EXPECT_DOUBLE_EQ(c2.curvature_radius, 10e-6);
  EXPECT_EQ(c3.micro_contacts, 9);
  EXPECT_DOUBLE_EQ(c3.curvature_radius, 10e-6);
}

TEST(SurfaceRoughness, StrengthRatiosK17K18) {
  const auto c1 = kuwagi_roughness(RoughnessCase::smooth);
  const double r2 =
      bridge_strength_ratio(kuwagi_roughness(RoughnessCase::three_micro_contacts), c1);
  const double r3 = bridge_strength_ratio(kuwagi_roughness(RoughnessCase::nine_micro_contacts), c1);
  EXPECT_NEAR(r2, 3 * std::pow(10.0, -6.0 / 7.0), 1e-14);
  EXPECT_NEAR(r3, 9 * std::pow(10.0, -6.0 / 7.0), 1e-14);
  EXPECT_NEAR(r2, 0.417, 5e-4);  // printed to 3 decimals: half a unit of the last digit
  EXPECT_NEAR(r3, 1.25, 5e-3);   // printed to 2 decimals
  EXPECT_GT(r3, 1.0);            // Case 3 > Case 1 > Case 2 (Fig. 3)
  EXPECT_LT(r2, 1.0);
}

TEST(SurfaceRoughness, RatioEqualsRatioOfNeckAreasFromTheGrowthLaw) {
  KuczynskiParams p;
  p.diffusivity = 4.45e-11;
  for (auto rc : {RoughnessCase::three_micro_contacts, RoughnessCase::nine_micro_contacts}) {
    const auto r = kuwagi_roughness(rc);
    const auto ref = kuwagi_roughness(RoughnessCase::smooth);
    for (double t : {1e-5, 0.1, 10.0}) {
      KuczynskiParams pr = p, pref = p;
      pr.curvature_radius = r.curvature_radius;
      pref.curvature_radius = ref.curvature_radius;
      const double ratio = total_neck_area(r, kuczynski_surface_radius(pr, t)) /
                           total_neck_area(ref, kuczynski_surface_radius(pref, t));
      EXPECT_NEAR(ratio, bridge_strength_ratio(r, ref), 1e-12);
    }
  }
}

TEST(SurfaceRoughness, VolumeDiffusionExponent) {
  const SurfaceRoughness a{4, 20e-6}, ref{1, 100e-6};
  EXPECT_NEAR(bridge_strength_ratio(a, ref, NeckGrowthMechanism::volume_diffusion),
              4 * std::pow(0.2, 4.0 / 5.0), 1e-14);
}

TEST(SurfaceRoughness, TotalArea) {
  EXPECT_NEAR(total_neck_area({9, 10e-6}, 2e-6), 9 * 3.14159265358979323846 * 4e-12, 1e-25);
}

TEST(SurfaceRoughness, RejectsBadParameters) {
  try {
    validate(SurfaceRoughness{0, 10e-6});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sintering.micro_contacts"), std::string::npos);
  }
  EXPECT_THROW(validate(SurfaceRoughness{3, -1.0}), InputError);
  EXPECT_THROW(kuwagi_roughness(RoughnessCase::smooth, 0.0), InputError);
  EXPECT_THROW(bridge_strength_ratio({3, 0.0}, {1, 1e-4}), InputError);
}

}  // namespace
}  // namespace fbvv::contact
