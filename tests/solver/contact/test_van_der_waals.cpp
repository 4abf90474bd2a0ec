// Unit tests: van der Waals (Hamaker) cohesion, cut-offs, Bond number <-> Hamaker.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/contact/van_der_waals.hpp"

namespace fbvv::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

ContactGeometry gap_geometry(double gap, double r_star) {
  ContactGeometry g;
  g.normal = Vec3::UnitX();
  g.overlap = -gap;
  g.relative_velocity = g.relative_velocity_half = Vec3::Zero();
  g.reduced_radius = r_star;
  return g;
}

TEST(VanDerWaals, EqualSpheresGivePrintedParticleParticleForm) {
  VanDerWaals vdw({1.2e-19, 0.5e-9, 15e-6, false});
  const double r = 29e-6, h = 3e-9;
  // S2-T3(5): H R / (12 h^2) with R the particle radius, i.e. R* = R/2 in H R*/(6 h^2).
  EXPECT_NEAR(vdw.attraction(r / 2, h), 1.2e-19 * r / (12 * h * h),
              1e-15 * vdw.attraction(r / 2, h));
}

TEST(VanDerWaals, WallUsesParticleRadius) {
  VanDerWaals vdw({1.2e-19, 0.5e-9, 15e-6, true});
  const double r = 29e-6, h = 3e-9;
  const auto f = vdw.evaluate_wall(gap_geometry(h, r));            // wall: R* = R_i
  EXPECT_NEAR(-f.normal_force, 1.2e-19 * r / (6 * h * h), 1e-24);  // S2-T3(6)
}

TEST(VanDerWaals, NonCohesiveWallsByDefault) {
  VanDerWaals vdw({1.2e-19, 0.5e-9, 15e-6, false});
  const auto f = vdw.evaluate_wall(gap_geometry(1e-9, 29e-6));
  EXPECT_EQ(f.normal_force, 0.0);
  EXPECT_EQ(f.force.norm(), 0.0);
}

TEST(VanDerWaals, ClippedBelowMinimumSeparation) {
  VanDerWaals vdw({1e-19, 0.5e-9, 15e-6, false});
  const double fmax = 1e-19 * 1e-5 / (6 * 0.25e-18);
  EXPECT_DOUBLE_EQ(vdw.attraction(1e-5, 0.5e-9), fmax);
  EXPECT_DOUBLE_EQ(vdw.attraction(1e-5, 0.1e-9), fmax);
  EXPECT_DOUBLE_EQ(vdw.attraction(1e-5, -2e-7), fmax);  // overlapping: clipped too
  EXPECT_DOUBLE_EQ(vdw.max_attraction(1e-5), fmax);
  EXPECT_LT(vdw.attraction(1e-5, 0.6e-9), fmax);
}

TEST(VanDerWaals, ZeroBeyondCutoff) {
  VanDerWaals vdw({1e-19, 0.5e-9, 15e-6, false});
  EXPECT_GT(vdw.attraction(1e-5, 15e-6), 0.0);
  EXPECT_EQ(vdw.attraction(1e-5, 15e-6 * (1 + 1e-12)), 0.0);
  EXPECT_TRUE(vdw.in_range(15e-6));
  EXPECT_FALSE(vdw.in_range(15.0001e-6));
}

TEST(VanDerWaals, ForceOnIPointsTowardsJ) {
  VanDerWaals vdw({1e-19, 0.5e-9, 15e-6, false});
  const auto f = vdw.evaluate(gap_geometry(2e-9, 1e-5));
  EXPECT_LT(f.normal_force, 0.0);  // attractive
  EXPECT_GT(f.force.x(), 0.0);     // along +n, from i to j
  EXPECT_NEAR(f.force.x(), -f.normal_force, 0.0);
}

TEST(VanDerWaals, InverseSquareLaw) {
  VanDerWaals vdw({1e-19, 0.5e-9, 15e-6, false});
  EXPECT_NEAR(vdw.attraction(1e-5, 2e-9) / vdw.attraction(1e-5, 4e-9), 4.0, 1e-14);
}

TEST(VanDerWaals, BondNumberAndHamakerAreInverse) {
  const double d = 58e-6, rho = 1730, g = 9.81, hmin = 0.5e-9;
  for (double bo : {5.0, 15.0, 25.0, 50.0}) {
    const double h = hamaker_from_granular_bond_number(bo, d, rho, g, hmin);
    // Independent arithmetic: F_max = Bo m g, m = rho pi d^3/6, F_max = H (d/4)/(6 h_min^2).
    const double m = rho * kPi * d * d * d / 6;
    EXPECT_NEAR(h, bo * m * g * 24 * hmin * hmin / d, 1e-14 * h);
    EXPECT_NEAR(granular_bond_number(h, d, rho, g, hmin), bo, 1e-12 * bo);
    // The force law itself gives Bo_g for the reference pair (R* = d/4) at contact.
    VanDerWaals vdw({h, hmin, 15e-6, false});
    EXPECT_NEAR(vdw.max_attraction(d / 4) / (m * g), bo, 1e-12 * bo);
  }
}

TEST(VanDerWaals, PrintedHamakerConstantIsFarAboveTheBondNumbers) {
  // physics.md §6: H = 1.2e-19 J with d = 58 um gives about 1 uN, Bo_g ~ 670, not 5-50.
  const double bo = granular_bond_number(1.2e-19, 58e-6, 1730, 9.81, 0.5e-9);
  EXPECT_GT(bo, 500.0);
  EXPECT_LT(bo, 800.0);
}

TEST(VanDerWaals, SauterMeanDiameter) {
  const std::vector<double> d{1.0, 2.0}, w{0.5, 0.5};
  EXPECT_NEAR(sauter_mean_diameter(d, w), 1.0 / (0.5 / 1 + 0.5 / 2), 1e-15);
  const std::vector<double> w2{2.0, 2.0};  // normalised
  EXPECT_NEAR(sauter_mean_diameter(d, w2), 4.0 / 3.0, 1e-15);
  const std::vector<double> one{58e-6}, full{1.0};
  EXPECT_DOUBLE_EQ(sauter_mean_diameter(one, full), 58e-6);
}

TEST(VanDerWaals, RejectsBadParameters) {
  auto expect_named = [](VanDerWaalsParams p, const char* name) {
    try {
      VanDerWaals vdw(p);
      FAIL() << "accepted bad " << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  expect_named({-1e-19, 0.5e-9, 15e-6, false}, "van_der_waals.hamaker_constant");
  expect_named({1e-19, 0.0, 15e-6, false}, "van_der_waals.min_separation");
  expect_named({1e-19, 0.5e-9, 0.4e-9, false}, "van_der_waals.cutoff_separation");
  expect_named({1e-19, 0.5e-9, NAN, false}, "van_der_waals.cutoff_separation");
  EXPECT_THROW(hamaker_from_granular_bond_number(-1, 58e-6, 1730, 9.81, 0.5e-9), InputError);
  EXPECT_THROW(granular_bond_number(1e-19, 0, 1730, 9.81, 0.5e-9), InputError);
  const std::vector<double> d{1.0, 2.0}, w{0.5};
  EXPECT_THROW(sauter_mean_diameter(d, w), InputError);
}

}  // namespace
}  // namespace fbvv::contact
