// Gidaspow drag with shape and scale factors (S2 Table 2 Eq. 4–8): both branches
// against closed forms, the jump at eps = 0.8, phi and xi scaling, the smooth blend,
// the single-particle limit, and parameter checks.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/coupling/gidaspow_drag.hpp"
#include "solver/coupling/wen_yu.hpp"

using namespace fbvv::coupling;
using fbvv::constants::pi;

namespace {
// TiO2 agglomerates in air at 300 K (S2 Table 5).
GidaspowParams air(double phi = 0.82, double xi = 1.0) {
  GidaspowParams p;
  p.viscosity = 1.846e-5;
  p.density = 1.177;
  p.shape_factor = phi;
  p.drag_scale = xi;
  return p;
}
constexpr double d = 58e-6;

double dense_closed(double eps, double slip, const GidaspowParams& p) {
  const double es = 1 - eps, pd = p.shape_factor * d;
  return 150 * es * es * p.viscosity / (eps * pd * pd) + 1.75 * es * p.density * slip / pd;
}
double dilute_closed(double eps, double slip, const GidaspowParams& p) {
  const double re = p.density * slip * p.shape_factor * d / p.viscosity;
  const double cd =
      eps * re < 1000 ? 24 / (eps * re) * (1 + 0.15 * std::pow(eps * re, 0.687)) : 0.44;
  return 0.75 * cd * (1 - eps) * eps * p.density * slip / d * std::pow(eps, -2.65);
}
}  // namespace

TEST(GidaspowDrag, BranchesMatchTheClosedForms) {
  const auto p = air();
  for (double slip : {1e-3, 0.05, 0.6, 40.0}) {
    for (double eps : {0.4, 0.6, 0.79}) {
      const double b = gidaspow_beta(eps, d, slip, p), e = dense_closed(eps, slip, p);
      EXPECT_NEAR(b, e, 1e-12 * e);
    }
    for (double eps : {0.8, 0.9, 0.99}) {
      const double b = gidaspow_beta(eps, d, slip, p), e = dilute_closed(eps, slip, p);
      EXPECT_NEAR(b, e, 1e-12 * e);
    }
  }
}

TEST(GidaspowDrag, JumpAtTheSwitchIsReal) {
  const auto p = air(1.0);
  const double below = gidaspow_beta(std::nextafter(0.8, 0.0), d, 0.05, p);
  const double at = gidaspow_beta(0.8, d, 0.05, p);
  EXPECT_NEAR(below, dense_closed(0.8, 0.05, p), 1e-9 * below);
  EXPECT_NEAR(at, dilute_closed(0.8, 0.05, p), 1e-12 * at);
  // Stokes limits: dense 150 eps_p^2 mu / (eps d^2), dilute 18 eps_p mu eps^-2.65 / d^2,
  // ratio 150 eps_p / (18 eps^-1.65) = 1.1533 at eps = 0.8: the switch steps down 13 %.
  const double s0 = 1e-15;
  const double ratio =
      gidaspow_beta(std::nextafter(0.8, 0.0), d, s0, p) / gidaspow_beta(0.8, d, s0, p);
  EXPECT_NEAR(ratio, 150 * 0.2 / (18 * std::pow(0.8, -1.65)), 1e-9);
  EXPECT_GT(below / at, 1.0);
}

TEST(GidaspowDrag, ShapeFactorScaling) {
  // Dense viscous part ~ phi^-2, inertial part ~ phi^-1; dilute Stokes regime ~ phi^-1
  // (through Re), dilute Newton regime independent of phi.
  const auto p1 = air(1.0), p2 = air(0.82);
  const double eps = 0.5;
  const double visc1 = gidaspow_beta(eps, d, 0.0, p1), visc2 = gidaspow_beta(eps, d, 0.0, p2);
  EXPECT_NEAR(visc2 / visc1, std::pow(0.82, -2), 1e-12);
  const double in1 = gidaspow_beta(eps, d, 1.0, p1) - visc1,
               in2 = gidaspow_beta(eps, d, 1.0, p2) - visc2;
  EXPECT_NEAR(in2 / in1, 1 / 0.82, 1e-12);
  const double slip_stokes = 1e-17;  // eps Re ~ 1e-20
  EXPECT_NEAR(gidaspow_beta(0.9, d, slip_stokes, p2) / gidaspow_beta(0.9, d, slip_stokes, p1),
              1 / 0.82, 1e-11);
  const double slip_newton = 5e3 * p1.viscosity / (p1.density * 0.82 * d * 0.9);
  EXPECT_NEAR(gidaspow_beta(0.9, d, slip_newton, p2) / gidaspow_beta(0.9, d, slip_newton, p1), 1.0,
              1e-13);
}

TEST(GidaspowDrag, DragScaleIsLinear) {
  const double vp = pi * d * d * d / 6;
  for (double eps : {0.5, 0.95}) {
    const double c1 = gidaspow_particle_coefficient(eps, d, vp, 0.2, air(0.82, 1.0));
    const double c3 = gidaspow_particle_coefficient(eps, d, vp, 0.2, air(0.82, 0.3));
    EXPECT_NEAR(c3 / c1, 0.3, 1e-15);
    EXPECT_NEAR(c1, vp * gidaspow_beta(eps, d, 0.2, air()) / (1 - eps), 1e-12 * c1);
  }
}

TEST(GidaspowDrag, SingleParticleLimitIsStokesAndWenYu) {
  // eps -> 1: the particle force V_p beta/(1 - eps) is finite; at Re -> 0 it is
  // 3 pi mu d / phi, and at phi = 1 it equals Kuwagi's Wen–Yu force.
  const double vp = pi * d * d * d / 6;
  const auto p = air(0.82);
  EXPECT_NEAR(gidaspow_particle_coefficient(1.0, d, vp, 0.0, p), 3 * pi * p.viscosity * d / 0.82,
              1e-12 * 3 * pi * p.viscosity * d);
  const auto p1 = air(1.0);
  for (double eps : {0.85, 1.0})
    for (double slip : {0.01, 0.5, 300.0}) {
      // Gidaspow per particle = Wen–Yu per particle / eps (the extra eps of eps rho_g).
      const double g = gidaspow_particle_coefficient(eps, d, vp, slip, p1);
      const double w = wen_yu_particle_coefficient(eps, d, slip, p1.viscosity, p1.density);
      EXPECT_NEAR(g, w * eps, 1e-12 * g);
    }
}

TEST(GidaspowDrag, SmoothBlendIsContinuousAndHasTheRightLimits) {
  auto p = air(0.82);
  p.smooth_blend = true;
  EXPECT_NEAR(gidaspow_blend_weight(0.8), 0.5, 1e-13);
  // w = 1/2 + atan(262.5 (eps_p - 0.2))/pi ~ 1 - 1/(262.5 pi (eps_p - 0.2)) far from 0.8.
  EXPECT_NEAR(gidaspow_blend_weight(0.4), 1 - 1 / (262.5 * pi * 0.4), 1e-5);
  EXPECT_NEAR(gidaspow_blend_weight(1.0), 1 / (262.5 * pi * 0.2), 1e-4);
  EXPECT_LT(gidaspow_blend_weight(1.0), 0.007);
  const double a = gidaspow_beta(0.8 - 1e-9, d, 0.05, p), b = gidaspow_beta(0.8 + 1e-9, d, 0.05, p);
  EXPECT_NEAR(a, b, 1e-6 * a);
  const auto q = air(0.82);
  EXPECT_NEAR(gidaspow_beta(0.8, d, 0.05, p),
              0.5 * (dense_closed(0.8, 0.05, q) + dilute_closed(0.8, 0.05, q)), 1e-12 * b);
}

TEST(GidaspowDrag, BadParameters) {
  EXPECT_NO_THROW(validate(air()));
  auto check = [](GidaspowParams p, const char* name) {
    try {
      validate(p);
      ADD_FAILURE() << name;
    } catch (const fbvv::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  auto p = air();
  p.shape_factor = 0;
  check(p, "shape_factor");
  p = air();
  p.shape_factor = 1.2;
  check(p, "shape_factor");
  p = air();
  p.drag_scale = -0.2;
  check(p, "drag_scale");
  p = air();
  p.viscosity = -1;
  check(p, "viscosity");
  p = air();
  p.switch_voidage = 0;
  check(p, "switch_voidage");
}
