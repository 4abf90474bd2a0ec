// Unit tests: JKR adhesive contact (closed forms against direct searches of the law).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/jkr.hpp"

namespace fbvv::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Golden-section search for the minimiser of a unimodal f on [lo, hi] (independent of
/// the closed forms under test).
double argmin(const std::function<double(double)>& f, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
  for (int i = 0; i < 200; ++i) {
    if (f(c) < f(d))
      b = d;
    else
      a = c;
    c = b - g * (b - a);
    d = a + g * (b - a);
  }
  return 0.5 * (a + b);
}

// TiO2-like agglomerates (S2 Table 5): E = 1.3e8 Pa, nu = 0.33; two 58 um spheres.
const double kEStar = effective_youngs_modulus(1.3e8, 0.33, 1.3e8, 0.33);
const double kRStar = 14.5e-6;
const double kGamma = 0.05;  // J/m^2

TEST(Jkr, PullOffForceIsTheTensileMinimumOfTheLaw) {
  Jkr jkr({kEStar, kGamma, JkrEnergyConvention::surface_energy});
  const double a0 = jkr.zero_load_contact_radius(kRStar);
  const auto f = [&](double a) { return jkr.force_from_contact_radius(a, kRStar); };
  const double a_min = argmin(f, 1e-3 * a0, a0);
  // Flat minimum: the value is accurate to ~eps even though a_min is to ~sqrt(eps).
  EXPECT_NEAR(f(a_min), -jkr.pull_off_force(kRStar), 1e-10 * jkr.pull_off_force(kRStar));
  EXPECT_NEAR(jkr.pull_off_force(kRStar), 1.5 * kPi * (2 * kGamma) * kRStar, 1e-20);
  EXPECT_NEAR(a_min, a0 / std::cbrt(4.0), 1e-6 * a0);
}

TEST(Jkr, SeparationIsTheMinimumOverlap) {
  Jkr jkr({kEStar, kGamma});
  const double a0 = jkr.zero_load_contact_radius(kRStar);
  const auto d = [&](double a) { return jkr.overlap_from_contact_radius(a, kRStar); };
  const double a_c = argmin(d, 1e-4 * a0, a0);
  const double dc = jkr.separation_overlap(kRStar);
  EXPECT_LT(dc, 0.0);
  EXPECT_NEAR(d(a_c), dc, 1e-10 * std::abs(dc));
  EXPECT_NEAR(dc, -a0 * a0 / (2 * std::cbrt(6.0) * kRStar), 1e-12 * std::abs(dc));
  EXPECT_NEAR(jkr.separation_contact_radius(kRStar), a_c, 1e-6 * a0);
  // Force at the break: -(5/6) pi w R*.
  EXPECT_NEAR(jkr.force_from_contact_radius(jkr.separation_contact_radius(kRStar), kRStar),
              -5.0 / 6.0 * kPi * 2 * kGamma * kRStar, 1e-12 * jkr.pull_off_force(kRStar));
}

TEST(Jkr, ZeroLoadRadius) {
  Jkr jkr({kEStar, kGamma});
  const double a0 = jkr.zero_load_contact_radius(kRStar);
  EXPECT_NEAR(jkr.force_from_contact_radius(a0, kRStar), 0.0, 1e-12 * jkr.pull_off_force(kRStar));
  EXPECT_NEAR(a0, std::cbrt(9 * kPi * kGamma * kRStar * kRStar / kEStar), 1e-15);
}

TEST(Jkr, ContactRadiusInvertsTheOverlapLaw) {
  Jkr jkr({kEStar, kGamma});
  const double dc = jkr.separation_overlap(kRStar);
  const double ac = jkr.separation_contact_radius(kRStar);
  for (double q : {0.9999999, 0.999, 0.9, 0.5, 0.0, -0.5, -3.0, -30.0, -1e3, -1e5}) {
    const double delta = q * dc;  // from just above delta_c to deep compression
    const double a = jkr.contact_radius(delta, kRStar);
    EXPECT_GE(a, ac * (1 - 1e-12));
    EXPECT_NEAR(jkr.overlap_from_contact_radius(a, kRStar), delta,
                1e-12 * std::max(std::abs(delta), std::abs(dc)))
        << "delta = " << delta;
  }
  EXPECT_NEAR(jkr.contact_radius(1.5 * dc, kRStar), ac, 1e-15);  // no equilibrium: a_c
}

TEST(Jkr, ReducesToHertzWithoutAdhesion) {
  Jkr jkr({kEStar, 0.0});
  JkrState s;
  const double delta = 1e-7;
  EXPECT_NEAR(jkr.normal_force(delta, kRStar, s),
              hertz_constant(kEStar, kRStar) * std::pow(delta, 1.5),
              1e-12 * hertz_constant(kEStar, kRStar) * std::pow(delta, 1.5));
  EXPECT_EQ(jkr.normal_force(-1e-12, kRStar, s), 0.0);
  EXPECT_FALSE(s.in_contact);
}

TEST(Jkr, WorkOfAdhesionConvention) {
  Jkr by_surface({kEStar, kGamma, JkrEnergyConvention::surface_energy});
  Jkr by_work({kEStar, kGamma, JkrEnergyConvention::work_of_adhesion});
  EXPECT_DOUBLE_EQ(by_surface.work_of_adhesion(), 2 * kGamma);
  EXPECT_DOUBLE_EQ(by_work.work_of_adhesion(), kGamma);
  EXPECT_NEAR(by_work.pull_off_force(kRStar), 1.5 * kPi * kGamma * kRStar, 1e-20);  // printed
  EXPECT_NEAR(by_surface.pull_off_force(kRStar), 3 * kPi * kGamma * kRStar, 1e-20);
  // The printed force law in terms of Gamma (surface-energy convention):
  const double a = 2e-6;
  EXPECT_NEAR(by_surface.force_from_contact_radius(a, kRStar),
              -4 * std::sqrt(kPi * kGamma * kEStar) * std::pow(a, 1.5) +
                  4 * kEStar * a * a * a / (3 * kRStar),
              1e-15);
  EXPECT_NEAR(by_surface.overlap_from_contact_radius(a, kRStar),
              a * a / kRStar - 2 * std::sqrt(kPi * kGamma * a / kEStar), 1e-20);
}

TEST(Jkr, HysteresisFormsAtZeroAndBreaksAtSeparationDistance) {
  Jkr jkr({kEStar, kGamma});
  JkrState s;
  const double dc = jkr.separation_overlap(kRStar);
  // Approach: no force at negative overlap before contact.
  EXPECT_EQ(jkr.normal_force(0.5 * dc, kRStar, s), 0.0);
  EXPECT_FALSE(s.in_contact);
  // Contact forms at delta = 0 with the JKR jump-in force -(4/3) pi w R*.
  const double f0 = jkr.normal_force(0.0, kRStar, s);
  EXPECT_TRUE(s.in_contact);
  EXPECT_NEAR(f0, -4.0 / 3.0 * kPi * 2 * kGamma * kRStar, 1e-10 * std::abs(f0));
  // Separation: still attached at negative overlap down to delta_c.
  EXPECT_LT(jkr.normal_force(0.5 * dc, kRStar, s), 0.0);
  EXPECT_TRUE(s.in_contact);
  EXPECT_LT(jkr.normal_force(dc, kRStar, s), 0.0);
  EXPECT_TRUE(s.in_contact);
  EXPECT_EQ(jkr.normal_force(dc * (1 + 1e-9), kRStar, s), 0.0);
  EXPECT_FALSE(s.in_contact);
  // Back to 0.5 delta_c: not re-formed until delta >= 0.
  EXPECT_EQ(jkr.normal_force(0.5 * dc, kRStar, s), 0.0);
}

TEST(Jkr, EvaluateReturnsForceOnI) {
  Jkr jkr({kEStar, kGamma});
  JkrState s;
  ContactGeometry g;
  g.normal = Vec3::UnitY();
  g.overlap = 1e-6;
  g.reduced_radius = kRStar;
  const auto f = jkr.evaluate(g, s);
  EXPECT_GT(f.normal_force, 0.0);  // compressed well past a_0: repulsive
  EXPECT_NEAR(f.force.y(), -f.normal_force, 0.0);
}

TEST(Jkr, RejectsBadParameters) {
  try {
    Jkr jkr({0.0, kGamma});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("jkr.effective_youngs_modulus"), std::string::npos);
  }
  try {
    Jkr jkr({kEStar, -1.0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("jkr.surface_energy"), std::string::npos);
  }
}

}  // namespace
}  // namespace fbvv::contact
