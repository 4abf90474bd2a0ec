// Unit tests: Hertz–Mindlin law, effective moduli, Hertz closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/hertz_mindlin.hpp"

namespace fbvv::contact {
namespace {

TEST(HertzMindlin, EffectiveModuli) {
  const double e = 8e10, nu = 0.28;
  EXPECT_NEAR(effective_youngs_modulus(e, nu, e, nu), e / (2 * (1 - nu * nu)), 1e-3);
  EXPECT_NEAR(effective_youngs_modulus(e, nu, INFINITY, 0), e / (1 - nu * nu), 1e-3);
  EXPECT_NEAR(effective_shear_modulus(e, nu, e, nu), e / (4 * (2 - nu) * (1 + nu)), 1e-3);
}

TEST(HertzMindlin, UndampedNormalForceIsHertz) {
  HertzMindlinParams p{4e10, 1.5e10, 1.0, INFINITY};
  HertzMindlin law(p);
  ContactGeometry g;
  g.normal = Vec3::UnitZ();
  g.overlap = 1e-7;
  g.relative_velocity = g.relative_velocity_half = Vec3::Zero();
  g.reduced_mass = 1e-8;
  g.reduced_radius = 5e-5;
  Vec3 s = Vec3::Zero();
  const auto f = law.evaluate(g, s, 1e-8);
  EXPECT_NEAR(f.normal_force, hertz_constant(4e10, 5e-5) * std::pow(1e-7, 1.5), 1e-12);
}

TEST(HertzMindlin, DurationCoefficientMatchesKuwagiK11WithParticleMass) {
  // 3.218065 with m*; written with m = 2 m* (two equal spheres) it is 2.4388 ~ K11's 2.44.
  EXPECT_NEAR(hertz_duration_coefficient(), 3.218065, 1e-6);
  EXPECT_NEAR(hertz_duration_coefficient() * std::pow(4.0, -0.2), 2.4388, 1e-4);
}

}  // namespace
}  // namespace fbvv::contact
