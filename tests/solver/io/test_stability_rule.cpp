// The stability rule dt <= t_contact / min_steps_per_contact: the shortest collision
// of a case against an independent reference (the collision integrated as an ODE
// with RK4 until the overlap returns to zero), the choice of the colliding pair
// (two smallest moving particles, a fixed particle, a wall), and the error message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <regex>

#include "solver/io/case_file.hpp"
#include "solver/io/contact_time_scale.hpp"
#include "tests/solver/io/case_text.hpp"

namespace fbvv::io {
namespace {

using ::testing::HasSubstr;
using namespace fbvv::io::testing;

constexpr double kPi = 3.14159265358979323846;

double sphere_mass(double r, double rho) {
  return 4.0 / 3.0 * kPi * r * r * r * rho;
}

/// Time for the overlap x of m x'' = -force(x, x') to go from 0 (approach speed v0)
/// back to 0, by RK4 with `steps_per_estimate` steps per rough duration and a final
/// linear interpolation of the zero crossing. Independent of the solver's formulas.
double integrate_collision(const std::function<double(double, double)>& force, double m, double v0,
                           double rough_duration) {
  const double h = rough_duration / 200000.0;
  double x = 0, v = v0, t = 0;
  auto acc = [&](double xx, double vv) { return force(std::max(xx, 0.0), vv) / m; };
  while (true) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (t > 0 && xn <= 0) return t + h * x / (x - xn);
    x = xn;
    v = vn;
    t += h;
    if (t > 100 * rough_duration) return INFINITY;
  }
}

/// Damping ratio from restitution, written out from Kuwagi K37.
double gamma_of(double e) {
  return -std::log(e) / std::sqrt(std::log(e) * std::log(e) + kPi * kPi);
}

// Linear law, kFullCase: the two smallest moving particles are the random ones
// (d = 0.18 mm); damping_mass = "particle" damps with the smaller particle mass.
TEST(StabilityRule, LinearPairMatchesIntegratedCollision) {
  const Case c = load_case_string(kFullCase, "case.toml");
  const auto t = shortest_contact(c);
  ASSERT_TRUE(t.has_value());
  const double m = sphere_mass(0.9e-4, 7800.0);
  const double m_star = m / 2;
  const double k = 800.0;
  const double eta = 2 * gamma_of(0.9) * std::sqrt(k * m);
  EXPECT_NEAR(t->reduced_mass, m_star, 1e-15 * m_star);
  EXPECT_THAT(t->collision, HasSubstr("two moving particles of radius 9e-05 m and 9e-05 m"));
  // RK4 at 2e5 steps per collision: truncation error ~ (h w)^4 ~ 1e-18, the crossing
  // interpolation error ~ h^2 a / v ~ 1e-11 relative; 1e-8 is ample.
  const double ref = integrate_collision([&](double x, double v) { return -(k * x + eta * v); },
                                         m_star, 1.0, 1.2e-5);
  EXPECT_NEAR(t->duration, ref, 1e-8 * ref);
  EXPECT_NEAR(t->max_time_step, t->duration / 10.0, 1e-15);
}

TEST(StabilityRule, ReducedDampingMassUsesMStar) {
  const std::string text =
      replace_line(kFullCase, "damping_mass = \"particle\"", "damping_mass = \"reduced\"");
  const auto t = shortest_contact(load_case_string(text, "case.toml"));
  ASSERT_TRUE(t.has_value());
  const double m_star = sphere_mass(0.9e-4, 7800.0) / 2;
  const double k = 800.0;
  const double eta = 2 * gamma_of(0.9) * std::sqrt(k * m_star);
  const double ref = integrate_collision([&](double x, double v) { return -(k * x + eta * v); },
                                         m_star, 1.0, 1.2e-5);
  EXPECT_NEAR(t->duration, ref, 1e-8 * ref);
}

TEST(StabilityRule, OverdampedPairFallsBackToTheUndampedDuration) {
  // "particle" damping mass with e = 0.01: gamma = 0.826 > 1/sqrt(2), the pair with
  // m* = m/2 is overdamped; the rule then uses pi sqrt(m*/k).
  std::string text = replace_line(kFullCase, "restitution = 0.9", "restitution = 0.01");
  const auto t = shortest_contact(load_case_string(text, "case.toml"));
  ASSERT_TRUE(t.has_value());
  const double m_star = sphere_mass(0.9e-4, 7800.0) / 2;
  EXPECT_NEAR(t->duration, kPi * std::sqrt(m_star / 800.0), 1e-12 * t->duration);
  EXPECT_THAT(t->formula, HasSubstr("overdamped"));
}

TEST(StabilityRule, AMovingParticleOnAFixedOneUsesItsOwnMass) {
  // One moving and one fixed particle, no walls: the only collision is the moving
  // particle on the fixed one, with m* = m of the moving particle (as the DEM does).
  const std::string text =
      replace_line(kMinimalCase, "radius = 1e-4",
                   "radius = 1e-4\n\n[[particles.list]]\nposition = [0.001, 0.001, 0.001]\n"
                   "radius = 5e-5\nfixed = true");
  const auto t = shortest_contact(load_case_string(text, "case.toml"));
  ASSERT_TRUE(t.has_value());
  const double m = sphere_mass(1e-4, 7800.0);
  const double eta = 2 * gamma_of(0.9) * std::sqrt(800.0 * m);
  const double ref =
      integrate_collision([&](double x, double v) { return -(800.0 * x + eta * v); }, m, 1.0, 2e-5);
  EXPECT_NEAR(t->duration, ref, 1e-8 * ref);
  EXPECT_THAT(t->collision, HasSubstr("on a fixed particle of radius 5e-05 m"));
}

TEST(StabilityRule, ALoneParticleCannotCollide) {
  const Case c = load_case_string(
      replace_line(kMinimalCase, "time_step = 1e-6", "time_step = 1e-3"), "case.toml");
  EXPECT_FALSE(shortest_contact(c).has_value());  // so any dt is accepted
}

// Hertz: the particle–wall collision (rigid wall: E* = E/(1-nu^2), R* = R, m* = m) is
// shorter than the particle–particle one for equal spheres by (1/2)^(1/5).
TEST(StabilityRule, HertzWallCollisionMatchesIntegratedCollision) {
  const Case c = load_case_string(kHertzCase, "case.toml");
  const auto t = shortest_contact(c);
  ASSERT_TRUE(t.has_value());
  EXPECT_THAT(t->collision, HasSubstr("on a wall"));
  const double r = 15e-6, E = 1.3e8, nu = 0.33;
  const double m = sphere_mass(r, 1730.0);
  const double k_wall = 4.0 / 3.0 * E / (1 - nu * nu) * std::sqrt(r);
  // v = max(reference_impact_velocity 0.5, initial approach 0.2 + wall 0) = 0.5 m/s.
  EXPECT_DOUBLE_EQ(t->impact_velocity, 0.5);
  const double ref = integrate_collision(
      [&](double x, double) { return -k_wall * std::pow(x, 1.5); }, m, 0.5, 1e-6);
  // The solver computes the exact constant (Gamma functions); RK4 at this step is good to ~1e-6.
  EXPECT_NEAR(t->duration, ref, 2e-5 * ref);

  // The pair collision, integrated the same way, is longer.
  const double k_pair = 4.0 / 3.0 * E / (2 * (1 - nu * nu)) * std::sqrt(r / 2);
  const double pair = integrate_collision(
      [&](double x, double) { return -k_pair * std::pow(x, 1.5); }, m / 2, 0.5, 1e-6);
  EXPECT_GT(pair, t->duration);
  EXPECT_NEAR(t->duration / pair, std::pow(0.5, 0.2), 1e-4);
}

TEST(StabilityRule, HertzUsesTheLargestInitialApproachSpeedWhenAboveTheReference) {
  // The first particle moves at 2 m/s toward the floor: v = 2 m/s > 0.5 m/s.
  const std::string text =
      replace_line(kHertzCase, "velocity = [0.0, -0.2, 0.0]", "velocity = [0.0, -2.0, 0.0]");
  const auto t = shortest_contact(load_case_string(text, "case.toml"));
  ASSERT_TRUE(t.has_value());
  EXPECT_DOUBLE_EQ(t->impact_velocity, 2.0);
  const double r = 15e-6, E = 1.3e8, nu = 0.33;
  const double k_wall = 4.0 / 3.0 * E / (1 - nu * nu) * std::sqrt(r);
  const double ref =
      integrate_collision([&](double x, double) { return -k_wall * std::pow(x, 1.5); },
                          sphere_mass(r, 1730.0), 2.0, 1e-6);
  EXPECT_NEAR(t->duration, ref, 2e-5 * ref);
}

/// The number after `label` in `msg`.
double number_after(const std::string& msg, const std::string& label) {
  const auto pos = msg.find(label);
  EXPECT_NE(pos, std::string::npos) << "no \"" << label << "\" in: " << msg;
  if (pos == std::string::npos) return NAN;
  return std::stod(msg.substr(pos + label.size()));
}

TEST(StabilityRule, UnstableLinearTimeStepMessage) {
  // t_contact = 1.213e-5 s for the 0.18 mm pair; dt = 2e-6 s > t_contact / 10.
  const std::string text = replace_line(kFullCase, "time_step = 1e-6", "time_step = 2e-6");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "time_step = 2e-6"))));
  EXPECT_THAT(msg, HasSubstr("simulation.time_step: dt = 2e-06 s is unstable"));
  EXPECT_THAT(msg, HasSubstr("Rule: dt <= t_contact / simulation.min_steps_per_contact"));

  const double m = sphere_mass(0.9e-4, 7800.0);
  const double m_star = m / 2, k = 800.0;
  const double eta = 2 * gamma_of(0.9) * std::sqrt(k * m);
  const double t_ref = kPi / std::sqrt(k / m_star - std::pow(eta / (2 * m_star), 2));
  // Printed with 6 significant digits: relative rounding <= 5e-6.
  EXPECT_NEAR(number_after(msg, "t_contact = "), t_ref, 1e-5 * t_ref);
  EXPECT_NEAR(number_after(msg, "Largest allowed dt: "), t_ref / 10, 1e-5 * t_ref / 10);
}

TEST(StabilityRule, UnstableHertzTimeStepMessage) {
  // The wall collision lasts ~8.6e-7 s: dt = 2e-7 s breaks 10 steps per contact.
  const std::string text = replace_line(kHertzCase, "time_step = 1e-8", "time_step = 2e-7");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "time_step = 2e-7"))));
  EXPECT_THAT(msg, HasSubstr("simulation.time_step: dt = 2e-07 s is unstable"));
  EXPECT_THAT(msg, HasSubstr("on a wall"));
  EXPECT_THAT(msg, HasSubstr("Hertz: t_contact = 3.218 (m*^2 / (K^2 v))^(1/5)"));
  const double r = 15e-6, E = 1.3e8, nu = 0.33;
  const double m = sphere_mass(r, 1730.0);
  const double k_wall = 4.0 / 3.0 * E / (1 - nu * nu) * std::sqrt(r);
  const double t_ref = integrate_collision(
      [&](double x, double) { return -k_wall * std::pow(x, 1.5); }, m, 0.5, 1e-6);
  EXPECT_NEAR(number_after(msg, "Largest allowed dt: "), t_ref / 10, 3e-5 * t_ref / 10);
}

TEST(StabilityRule, MinStepsPerContactScalesTheLimit) {
  // dt = 1e-6 s passes with 10 steps per contact (t_contact = 1.21e-5 s) but not 20.
  EXPECT_NO_THROW(load_case_string(kFullCase, "case.toml"));
  const std::string text =
      replace_line(kFullCase, "min_steps_per_contact = 10", "min_steps_per_contact = 20");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr("simulation.time_step"));
  EXPECT_THAT(msg, HasSubstr("/ 20 = "));
}

}  // namespace
}  // namespace fbvv::io
