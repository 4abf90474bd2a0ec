// Unit tests: linear spring–dashpot law and damping relations (Kuwagi K34–K37).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/damping.hpp"
#include "solver/contact/linear_spring_dashpot.hpp"

namespace fbvv::contact {
namespace {

ContactGeometry geometry(double overlap, Vec3 v) {
  ContactGeometry g;
  g.normal = Vec3::UnitX();
  g.overlap = overlap;
  g.relative_velocity = v;
  g.relative_velocity_half = v;
  g.reduced_mass = 1.6e-8;
  g.particle_mass = 3.2e-8;
  g.reduced_radius = 5e-5;
  return g;
}

TEST(Damping, RestitutionRoundTrip) {
  for (double e : {0.1, 0.5, 0.9, 0.999}) {
    EXPECT_NEAR(restitution_from_damping_ratio(damping_ratio_from_restitution(e)), e, 1e-14);
  }
  EXPECT_EQ(damping_ratio_from_restitution(1.0), 0.0);
}

TEST(LinearSpringDashpot, NormalForceIsSpringPlusDashpot) {
  LinearSpringDashpotParams p{800, 800 * 2.0 / 7.0, 0.9, 0.9, INFINITY, false};
  LinearSpringDashpot law(p);
  Vec3 spring = Vec3::Zero();
  const auto g = geometry(1e-6, Vec3(0.3, 0, 0));
  const auto f = law.evaluate(g, spring, 1e-6);
  const double eta = 2 * damping_ratio_from_restitution(0.9) * std::sqrt(800 * 1.6e-8);
  EXPECT_NEAR(f.normal_force, 800 * 1e-6 + eta * 0.3, 1e-15);
  EXPECT_NEAR(f.force.x(), -f.normal_force, 1e-18);  // pushes i away from j
}

TEST(LinearSpringDashpot, ParticleMassReadingDampsMore) {
  LinearSpringDashpotParams p{800, 0, 0.9, 0.9, INFINITY, false};
  auto q = p;
  q.damping_uses_particle_mass = true;
  const auto g = geometry(1e-6, Vec3(0.3, 0, 0));
  EXPECT_NEAR(LinearSpringDashpot(q).normal_damping(g) / LinearSpringDashpot(p).normal_damping(g),
              std::sqrt(2.0), 1e-12);
}

TEST(LinearSpringDashpot, CoulombCapTruncatesSpring) {
  LinearSpringDashpotParams p{800, 800, 1.0, 1.0, 0.1, false};
  LinearSpringDashpot law(p);
  Vec3 spring(0, 1e-5, 0);  // large stored tangential displacement
  const auto g = geometry(1e-6, Vec3::Zero());
  const auto f = law.evaluate(g, spring, 1e-6);
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(f.tangential_force.norm(), 0.1 * 800 * 1e-6, 1e-15);
  EXPECT_NEAR(spring.norm() * 800, 0.1 * 800 * 1e-6, 1e-15);
}

TEST(LinearSpringDashpot, InfiniteFrictionNeverSlides) {
  LinearSpringDashpotParams p{800, 800, 1.0, 1.0, INFINITY, false};
  LinearSpringDashpot law(p);
  Vec3 spring(0, 1e-3, 0);
  const auto f = law.evaluate(geometry(1e-9, Vec3::Zero()), spring, 1e-6);
  EXPECT_FALSE(f.sliding);
  EXPECT_NEAR(f.tangential_force.y(), -0.8, 1e-12);
}

TEST(LinearSpringDashpot, SpringRotatesIntoTangentPlane) {
  Vec3 spring(1, 1, 0);
  rotate_into_tangent_plane(spring, Vec3::UnitX());
  EXPECT_NEAR(spring.x(), 0.0, 1e-15);
  EXPECT_NEAR(spring.norm(), std::sqrt(2.0), 1e-15);
}

TEST(LinearSpringDashpot, ContactDuration) {
  EXPECT_NEAR(linear_contact_duration(800, 1.6e-8, 0), M_PI * std::sqrt(1.6e-8 / 800), 1e-18);
  EXPECT_TRUE(std::isinf(linear_contact_duration(1, 1, 10)));  // overdamped
}

}  // namespace
}  // namespace fbvv::contact
