// Unit tests: Kuczynski neck growth (Kuwagi K5, K6, K14).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/kuczynski_neck_growth.hpp"

namespace fbvv::contact {
namespace {

KuczynskiParams kuwagi_case1(double diffusivity = 4.45e-11) {
  KuczynskiParams p;  // Table 1 defaults
  p.diffusivity = diffusivity;
  p.curvature_radius = 100e-6;
  return p;
}

TEST(Kuczynski, SurfaceDiffusionSeventhPowerLaw) {
  const auto p = kuwagi_case1();
  // Independent arithmetic of K5 with the Table 1 numbers.
  const double c =
      56 * 1.72 * std::pow(2.89e-10, 4) * 4.45e-11 * std::pow(100e-6, 3) / (1.38e-23 * 1273);
  EXPECT_NEAR(kuczynski_surface_rate_constant(p), c, 1e-13 * c);
  for (double t : {1e-6, 1e-3, 1.0, 100.0}) {
    const double x = kuczynski_surface_radius(p, t);
    EXPECT_NEAR(std::pow(x, 7), c * t, 1e-12 * c * t);
    EXPECT_NEAR(kuczynski_surface_time(p, x), t, 1e-12 * t);
  }
  EXPECT_EQ(kuczynski_surface_radius(p, 0.0), 0.0);
}

TEST(Kuczynski, VolumeDiffusionFifthPowerLaw) {
  const auto p = kuwagi_case1(1e-14);
  const double c =
      10 * 1.72 * std::pow(2.89e-10, 3) * 1e-14 * std::pow(100e-6, 2) / (1.38e-23 * 1273);
  EXPECT_NEAR(kuczynski_volume_rate_constant(p), c, 1e-13 * c);
  const double x = kuczynski_volume_radius(p, 2.5);
  EXPECT_NEAR(std::pow(x, 5), c * 2.5, 1e-12 * c * 2.5);
  EXPECT_NEAR(kuczynski_volume_time(p, x), 2.5, 1e-12);
}

TEST(Kuczynski, LogLogSlopes) {
  const auto p = kuwagi_case1();
  const double s7 =
      std::log(kuczynski_surface_radius(p, 10.0) / kuczynski_surface_radius(p, 1e-4)) /
      std::log(1e5);
  const double s5 =
      std::log(kuczynski_volume_radius(p, 10.0) / kuczynski_volume_radius(p, 1e-4)) / std::log(1e5);
  EXPECT_NEAR(s7, 1.0 / 7.0, 1e-13);
  EXPECT_NEAR(s5, 1.0 / 5.0, 1e-13);
}

TEST(Kuczynski, K14RescalingMatchesDirectLaw) {
  const auto p = kuwagi_case1();
  const double t0 = 3e-6, t = 0.37;
  const double x0 = kuczynski_surface_radius(p, t0);
  EXPECT_NEAR(kuczynski_rescale(x0, t0, t, 7), kuczynski_surface_radius(p, t),
              1e-13 * kuczynski_surface_radius(p, t));
}

TEST(Kuczynski, GrowthRateIsTheTimeDerivative) {
  const double c = 1.7e-38;
  const double t = 0.01, h = 1e-7;
  const double dxdt =
      (neck_radius_from_time(c, 7, t + h) - neck_radius_from_time(c, 7, t - h)) / (2 * h);
  EXPECT_NEAR(neck_growth_rate(c, 7, neck_radius_from_time(c, 7, t)), dxdt, 1e-7 * dxdt);
}

TEST(Kuczynski, PrecomputedLawEqualsFreeFunctions) {
  const auto p = kuwagi_case1();
  KuczynskiNeckGrowth s(p, NeckGrowthMechanism::surface_diffusion);
  KuczynskiNeckGrowth v(p, NeckGrowthMechanism::volume_diffusion);
  EXPECT_EQ(s.exponent(), 7);
  EXPECT_EQ(v.exponent(), 5);
  EXPECT_DOUBLE_EQ(s.radius(0.2), kuczynski_surface_radius(p, 0.2));
  EXPECT_DOUBLE_EQ(v.radius(0.2), kuczynski_volume_radius(p, 0.2));
  EXPECT_NEAR(s.time(s.radius(0.2)), 0.2, 1e-14);
}

TEST(Kuczynski, Magnitudes) {
  // Case 1 at 1273 K after 0.1 s: a few micrometres (x^7 = C t, C ~ 1.7e-38 m^7/s).
  const double x = kuczynski_surface_radius(kuwagi_case1(), 0.1);
  EXPECT_GT(x, 2e-6);
  EXPECT_LT(x, 4e-6);
}

TEST(Kuczynski, RejectsBadParameters) {
  auto p = kuwagi_case1();
  p.diffusivity = 0;
  try {
    KuczynskiNeckGrowth g(p, NeckGrowthMechanism::surface_diffusion);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sintering.diffusivity"), std::string::npos) << e.what();
  }
  p = kuwagi_case1();
  p.temperature = -5;
  EXPECT_THROW(validate(p), InputError);
  p = kuwagi_case1();
  p.curvature_radius = NAN;
  EXPECT_THROW(validate(p), InputError);
}

}  // namespace
}  // namespace fbvv::contact
