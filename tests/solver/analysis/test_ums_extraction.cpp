// u_ms extraction on synthetic pressure-drop curves with known answers: two exact
// lines (with and without the origin constraint), a noisy curve, a curved (Ergun)
// fixed-bed branch, the fluidization peak (exact parabola, end point, plateau ties),
// and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/analysis/ums_extraction.hpp"
#include "solver/core/random.hpp"

using namespace fbvv::analysis;

namespace {
/// Defluidization curve sampled from high to low velocity: dP = k u below u0, the
/// plateau k u0 above (the order of the samples must not matter).
PressureCurve broken_line(double u0, double k, double offset, int n, double u_max) {
  PressureCurve c;
  for (int i = n - 1; i >= 0; --i) {
    const double u = u_max * i / (n - 1);
    c.velocity.push_back(u);
    c.pressure_drop.push_back(u < u0 ? offset + k * u : offset + k * u0);
  }
  return c;
}
}  // namespace

TEST(UmsExtraction, TwoExactLinesGiveTheirIntersection) {
  // u0 = 0.37 lies between samples (spacing 0.7/34): the answer is exact anyway.
  const auto c = broken_line(0.37, 1500.0, 0.0, 35, 0.7);
  const auto r = extract_defluidization(c);
  EXPECT_NEAR(r.u_ms, 0.37, 1e-12);
  EXPECT_NEAR(r.plateau, 1500.0 * 0.37, 1e-9);
  EXPECT_NEAR(r.slope, 1500.0, 1e-9);
  EXPECT_LT(r.rms_residual, 1e-9);
  DefluidizationOptions o;
  o.through_origin = true;
  EXPECT_NEAR(extract_defluidization(c, o).u_ms, 0.37, 1e-12);
}

TEST(UmsExtraction, InterceptIsFittedUnlessForcedThroughTheOrigin) {
  const auto c = broken_line(0.42, 900.0, 25.0, 30, 0.8);  // offset 25 Pa (e.g. a screen)
  EXPECT_NEAR(extract_defluidization(c).u_ms, 0.42, 1e-12);
  EXPECT_NEAR(extract_defluidization(c).intercept, 25.0, 1e-9);
  DefluidizationOptions o;
  o.through_origin = true;
  EXPECT_GT(std::abs(extract_defluidization(c, o).u_ms - 0.42),
            1e-3);  // the constraint is wrong here
}

TEST(UmsExtraction, NoisyCurveWithinTheNoiseLevel) {
  fbvv::Random rng(7);
  auto c = broken_line(0.5, 1000.0, 0.0, 60, 1.0);
  for (double& p : c.pressure_drop) p += 2.0 * (rng.uniform() - 0.5);  // +-1 Pa on 500 Pa
  const auto r = extract_defluidization(c);
  // Line fit of ~30 points with +-1 Pa noise: the intercept with the plateau moves by
  // about noise / (slope sqrt(n)) ~ 2e-4 m/s.
  EXPECT_NEAR(r.u_ms, 0.5, 2e-3);
}

TEST(UmsExtraction, ErgunShapedFixedBedBranch) {
  // dP = a u + b u^2 below u0 (Ergun's viscous + inertial terms), flat above. The
  // straight-line definition is not exact on a curved branch: the least-squares line
  // of u^2 on [0, u0] is u0 u - u0^2/6, so the line meets the plateau at
  //   u0 (1 + b u0 / (6 (a + b u0)))   (continuous limit of the fit),
  // 4 % beyond u0 here; the discrete sampling moves it by less than a sample spacing.
  const double a = 800, b = 600, u0 = 0.45;
  PressureCurve c;
  for (int i = 0; i < 91; ++i) {
    const double u = 0.9 * i / 90;
    c.velocity.push_back(u);
    c.pressure_drop.push_back(u < u0 ? a * u + b * u * u : a * u0 + b * u0 * u0);
  }
  const auto r = extract_defluidization(c);
  // The best split hands the last curved point(s) below u0 to the plateau, lowering
  // its mean slightly (0.06 % here).
  EXPECT_NEAR(r.plateau, a * u0 + b * u0 * u0, 1e-3 * (a * u0 + b * u0 * u0));
  EXPECT_NEAR(r.u_ms, u0 * (1 + b * u0 / (6 * (a + b * u0))), 0.01);
  EXPECT_GT(r.u_ms, u0);
}

TEST(UmsExtraction, FluidizationPeakOfAnExactParabola) {
  // dP rises, overshoots around u = 0.413 as an exact parabola, then settles.
  PressureCurve c;
  const double up = 0.413, pk = 620.0, curv = 8e4;
  for (int i = 0; i < 40; ++i) {
    const double u = 0.02 * i;
    double p = pk - curv * (u - up) * (u - up);
    if (u > 0.52) p = 500.0;
    if (u < 0.3) p = (pk - curv * (0.3 - up) * (0.3 - up)) * u / 0.3;
    c.velocity.push_back(u);
    c.pressure_drop.push_back(p);
  }
  const auto r = extract_fluidization_peak(c);
  EXPECT_TRUE(r.interpolated);
  EXPECT_NEAR(r.u_peak, up, 1e-12);
  EXPECT_NEAR(r.peak, pk, 1e-9);
  DefluidizationResult d;
  d.plateau = 500.0;
  EXPECT_NEAR(pressure_overshoot(r, d), 620.0 / 500.0 - 1.0, 1e-12);
}

TEST(UmsExtraction, PeakAtTheEndIsTheSample) {
  PressureCurve c{{0.1, 0.2, 0.3}, {1, 2, 3}};
  const auto r = extract_fluidization_peak(c);
  EXPECT_FALSE(r.interpolated);
  EXPECT_EQ(r.u_peak, 0.3);
  EXPECT_EQ(r.peak_index, 2);
}

TEST(UmsExtraction, BadInput) {
  EXPECT_THROW(extract_defluidization({{0.1, 0.2}, {1.0}}), fbvv::InputError);
  EXPECT_THROW(extract_defluidization({{0.1, 0.2, 0.3}, {1, 2, 2}}), fbvv::InputError);  // < 6
  EXPECT_THROW(extract_defluidization({{0, 1, 2, 3, 4, NAN}, {0, 1, 2, 3, 3, 3}}),
               fbvv::InputError);
  // Falling "fixed-bed" line: not a defluidization curve.
  EXPECT_THROW(extract_defluidization({{0, 1, 2, 3, 4, 5, 6}, {9, 8, 7, 6, 6, 6, 6}}),
               fbvv::InputError);
  DefluidizationOptions o;
  o.min_points = 1;
  EXPECT_THROW(extract_defluidization(broken_line(0.3, 1, 0, 10, 1), o), fbvv::InputError);
  EXPECT_THROW(extract_fluidization_peak({{0.1, 0.2}, {1, 2}}), fbvv::InputError);
  EXPECT_THROW(pressure_overshoot({}, {}), fbvv::InputError);
}

TEST(UmsExtraction, AnIntersectionOutsideTheSampledVelocitiesIsAnError) {
  // The lowest three levels are a fixed bed dP = 1000 u and the two highest a plateau
  // of 26 Pa: the lines meet at 26 mm/s, far beyond the highest level sampled (5 mm/s).
  PressureCurve c;
  c.velocity = {0.001, 0.002, 0.003, 0.004, 0.005};
  c.pressure_drop = {1.0, 2.0, 3.0, 26.0, 26.0};
  try {
    extract_defluidization(c, {2, false});
    ADD_FAILURE() << "an extrapolated u_ms was returned";
  } catch (const fbvv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the sampled velocities"), std::string::npos)
        << e.what();
  }
}
