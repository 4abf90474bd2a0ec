// Unit tests: the DEM-facing JKR law (solver/contact/jkr_dem.hpp): Hertz–Mindlin limit,
// energy, damping at the contact radius, hysteresis and parameter checks.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/jkr_dem.hpp"

namespace fbvv::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

// TiO2-like agglomerates (S2 Table 5): E = 1.3e8 Pa, nu = 0.33; two 58 um spheres.
const double kEStar = effective_youngs_modulus(1.3e8, 0.33, 1.3e8, 0.33);
const double kGStar = effective_shear_modulus(1.3e8, 0.33, 1.3e8, 0.33);
constexpr double kRStar = 14.5e-6;
constexpr double kMStar = 8.8e-11;  // about half a 58 um, 1730 kg/m^3 sphere [kg]
constexpr double kGamma = 0.05;     // J/m^2

JkrDemParams params(double gamma, double e = 0.5, double mu = 0.3) {
  JkrDemParams p;
  p.jkr = {kEStar, gamma, JkrEnergyConvention::surface_energy};
  p.effective_shear_modulus = kGStar;
  p.restitution = e;
  p.friction = mu;
  return p;
}

ContactGeometry geometry(double overlap) {
  ContactGeometry g;
  g.normal = Vec3(1, 0, 0);
  g.overlap = overlap;
  g.relative_velocity = Vec3(0.01, 0.004, -0.002);
  g.relative_velocity_half = Vec3(0.011, 0.0035, -0.0025);
  g.reduced_mass = kMStar;
  g.particle_mass = 2 * kMStar;
  g.reduced_radius = kRStar;
  return g;
}

TEST(JkrDem, WithoutAdhesionIsHertzMindlin) {
  const JkrDem jkr(params(0.0));
  HertzMindlinParams hp;
  hp.effective_youngs_modulus = kEStar;
  hp.effective_shear_modulus = kGStar;
  hp.restitution = 0.5;
  hp.friction = 0.3;
  const HertzMindlin hertz(hp);
  Vec3 s_jkr = Vec3(1e-9, 2e-9, 0), s_hertz = s_jkr;
  JkrState st;
  for (int step = 0; step < 3; ++step) {
    const ContactGeometry g = geometry(1e-8 * (1 + step));
    const ContactForce a = jkr.evaluate(g, s_jkr, st, 1e-8);
    const ContactForce b = hertz.evaluate(g, s_hertz, 1e-8);
    EXPECT_TRUE(st.in_contact);
    EXPECT_NEAR(a.normal_force, b.normal_force, 1e-12 * std::abs(b.normal_force));
    EXPECT_LE((a.force - b.force).norm(), 1e-12 * b.force.norm());
    EXPECT_LE((s_jkr - s_hertz).norm(), 1e-12 * s_hertz.norm());
    EXPECT_EQ(a.sliding, b.sliding);
  }
  // No adhesion: no force at zero or negative overlap, and the contact ends there.
  EXPECT_EQ(jkr.jkr().separation_overlap(kRStar), 0.0);
  EXPECT_FALSE(jkr.acts(-1e-12, kRStar, st));
}

TEST(JkrDem, PotentialIsTheIntegralOfTheForce) {
  // dU/d delta = F_JKR along the stable branch (central differences in a); U -> 0 as
  // a -> 0 is not required (U(a_c) > 0: separating at delta_c dissipates U(a_c)).
  const JkrDem law(params(kGamma));
  const Jkr& j = law.jkr();
  const double dc = j.separation_overlap(kRStar);
  for (double q : {0.99, 0.5, 0.0, -0.5, -1.0, -10.0, -100.0}) {
    const double delta = q * dc;
    const double a = j.contact_radius(delta, kRStar);
    const double h = 1e-5 * a;
    const double d_plus = j.overlap_from_contact_radius(a + h, kRStar);
    const double d_minus = j.overlap_from_contact_radius(a - h, kRStar);
    const double du = law.potential(d_plus, kRStar) - law.potential(d_minus, kRStar);
    const double f = j.force_from_contact_radius(a, kRStar);
    EXPECT_NEAR(du / (d_plus - d_minus), f, 1e-6 * j.pull_off_force(kRStar)) << "q = " << q;
  }
  // The zero-load equilibrium is the energy minimum (F = 0 there).
  const double a0 = j.zero_load_contact_radius(kRStar);
  const double d0 = j.overlap_from_contact_radius(a0, kRStar);
  EXPECT_LT(law.potential(d0, kRStar), law.potential(0.0, kRStar));
  EXPECT_LT(law.potential(d0, kRStar), law.potential(2 * d0, kRStar));
}

TEST(JkrDem, DampingAndTangentialStiffnessUseTheContactRadius) {
  const double e = 0.5;
  const JkrDem law(params(kGamma, e, INFINITY));
  const Jkr& j = law.jkr();
  const double delta = 0.5 * j.separation_overlap(kRStar);  // stretched: a > a_c > 0
  JkrState st;
  st.in_contact = true;
  Vec3 spring = Vec3::Zero();
  const ContactGeometry g = geometry(delta);
  const ContactForce f = law.evaluate(g, spring, st, 1e-8);
  const double a = j.contact_radius(delta, kRStar);
  const double beta = hertz_beta_from_restitution(e);
  const double eta_n = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2 * kEStar * a * kMStar);
  const double vn = g.relative_velocity.x();
  EXPECT_NEAR(f.normal_force, j.force_from_contact_radius(a, kRStar) + eta_n * vn,
              1e-12 * j.pull_off_force(kRStar));
  EXPECT_LT(f.normal_force - eta_n * vn, 0.0);  // adhesive at negative overlap
  EXPECT_NEAR(law.tangential_stiffness(delta, kRStar), 8 * kGStar * a, 1e-9 * kGStar * a);
  EXPECT_FALSE(f.sliding);  // mu = inf
}

TEST(JkrDem, ContactFormsOnTouchingAndBreaksBelowTheSeparationOverlap) {
  const JkrDem law(params(kGamma));
  const double dc = law.jkr().separation_overlap(kRStar);
  const double dc_expected =
      -3 * std::pow(kPi * 2 * kGamma * kRStar * kRStar / (8 * kEStar), 2.0 / 3) / kRStar;
  EXPECT_NEAR(dc, dc_expected, 1e-12 * std::abs(dc_expected));
  JkrState st;
  Vec3 spring = Vec3::Zero();
  // Approaching at negative overlap: nothing.
  EXPECT_FALSE(law.acts(0.5 * dc, kRStar, st));
  EXPECT_EQ(law.evaluate(geometry(0.5 * dc), spring, st, 1e-8).normal_force, 0.0);
  EXPECT_FALSE(st.in_contact);
  // Touching: formed, then held at negative overlap down to delta_c.
  ContactGeometry g = geometry(1e-10);
  g.first_step = true;
  law.evaluate(g, spring, st, 1e-8);
  EXPECT_TRUE(st.in_contact);
  EXPECT_GT(spring.norm(), 0.0);
  EXPECT_TRUE(law.acts(dc, kRStar, st));
  EXPECT_LT(law.evaluate(geometry(0.999 * dc), spring, st, 1e-8).normal_force, 0.0);
  EXPECT_TRUE(st.in_contact);
  // Below delta_c: broken, spring cleared, no force.
  const ContactForce f = law.evaluate(geometry(1.001 * dc), spring, st, 1e-8);
  EXPECT_FALSE(st.in_contact);
  EXPECT_EQ(f.normal_force, 0.0);
  EXPECT_EQ(f.force.norm(), 0.0);
  EXPECT_EQ(spring.norm(), 0.0);
  EXPECT_FALSE(law.acts(0.5 * dc, kRStar, st));  // not re-formed before touching again
}

TEST(JkrDem, RejectsBadParametersNamingThem) {
  auto message = [](const JkrDemParams& p) {
    try {
      JkrDem law(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  JkrDemParams p = params(kGamma);
  p.jkr.surface_energy = -0.1;
  EXPECT_NE(message(p).find("jkr.surface_energy"), std::string::npos);
  p = params(kGamma);
  p.effective_shear_modulus = 0;
  EXPECT_NE(message(p).find("jkr.effective_shear_modulus"), std::string::npos);
  p = params(kGamma, 0.0);
  EXPECT_NE(message(p).find("jkr.restitution"), std::string::npos);
  p = params(kGamma, 0.5, -1.0);
  EXPECT_NE(message(p).find("jkr.friction"), std::string::npos);
  EXPECT_EQ(message(params(kGamma, 1.0, INFINITY)), "");
}

}  // namespace
}  // namespace fbvv::contact
