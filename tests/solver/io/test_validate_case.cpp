// validate_case on cases built in code: the same checks as for files, with the
// offending field named by its TOML key (no file line exists).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/io/case_file.hpp"

namespace fbvv::io {
namespace {

using ::testing::HasSubstr;

/// Two Kuwagi steel shots colliding head-on, written in code.
Case head_on_pair() {
  Case c;
  c.name = "code-built";
  c.simulation.dimension = 3;
  c.simulation.time_step = 1e-7;
  c.simulation.end_time = 1e-4;
  c.simulation.gravity = Vec3::Zero();
  c.domain.min = Vec3(-1e-3, -1e-3, -1e-3);
  c.domain.max = Vec3(1e-3, 1e-3, 1e-3);
  c.material.density = 7800;
  c.contact.normal_stiffness = 800;
  c.contact.tangential_stiffness = 800 * 2.0 / 7.0;
  c.contact.restitution = 0.9;
  ParticleSpec a, b;
  a.position = Vec3(-2e-4, 0, 0);
  a.velocity = Vec3(0.5, 0, 0);
  a.radius = 1e-4;
  b.position = Vec3(2e-4, 0, 0);
  b.velocity = Vec3(-0.5, 0, 0);
  b.radius = 1e-4;
  c.particles.list = {a, b};
  return c;
}

std::string error_of(const Case& c) {
  try {
    validate_case(c);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

TEST(ValidateCase, AValidCodeBuiltCasePasses) {
  EXPECT_NO_THROW(validate_case(head_on_pair()));
}

TEST(ValidateCase, NamesTheTomlKeyAndTheCase) {
  Case c = head_on_pair();
  c.contact.restitution = 1.5;
  const std::string msg = error_of(c);
  EXPECT_THAT(msg, HasSubstr("case \"code-built\": contact.restitution: found 1.5"));
  EXPECT_THAT(msg, HasSubstr("allowed: 0 < e <= 1"));
}

TEST(ValidateCase, SentinelsMeanTheDefaults) {
  Case c = head_on_pair();
  c.contact.tangential_restitution = -1;  // same as restitution
  c.contact.wall_friction = -1;           // same as friction
  EXPECT_NO_THROW(validate_case(c));
  c.contact.tangential_restitution = 0.0;  // not a sentinel: e_t must be > 0
  EXPECT_THAT(error_of(c), HasSubstr("contact.tangential_restitution"));
}

TEST(ValidateCase, WallNormalsMustBeUnitVectors) {
  Case c = head_on_pair();
  WallSpec w;
  w.name = "floor";
  w.point = Vec3(0, -1e-3, 0);
  w.normal = Vec3(0, 2, 0);
  c.walls.push_back(w);
  EXPECT_THAT(error_of(c), HasSubstr("walls[0].normal: [0, 2, 0] has length 2"));
  c.walls[0].normal = Vec3::Zero();
  EXPECT_THAT(error_of(c), HasSubstr("walls[0].normal: the normal is the zero vector"));
}

TEST(ValidateCase, UntruncatedGaussianIsRejected) {
  // solver/sim reads diameter_min <= 0 as "no truncation"; the stability rule needs
  // a smallest diameter, so validation demands one.
  Case c = head_on_pair();
  RandomInsertion r;
  r.count = 5;
  r.distribution = SizeDistribution::gaussian;
  r.diameter = 1e-4;
  r.diameter_std = 1e-5;
  r.region_min = Vec3(-1e-3, 5e-4, -1e-3);
  r.region_max = Vec3(1e-3, 1e-3, 1e-3);
  c.particles.random = r;
  EXPECT_THAT(error_of(c), HasSubstr("particles.random.diameter_min"));
  c.particles.random->diameter_min = 7e-5;
  c.particles.random->diameter_max = 1.3e-4;
  EXPECT_NO_THROW(validate_case(c));
}

TEST(ValidateCase, ZeroCountAndNoParticles) {
  Case c = head_on_pair();
  c.particles.random = RandomInsertion{};
  EXPECT_THAT(error_of(c), HasSubstr("particles.random.count: found 0"));
  c.particles.random.reset();
  c.particles.list.clear();
  EXPECT_THAT(error_of(c), HasSubstr("particles: the case has no particles"));
}

TEST(ValidateCase, HertzNeedsYoungsModulusAndReducedDamping) {
  Case c = head_on_pair();
  c.contact.model = "hertz_mindlin";
  EXPECT_THAT(error_of(c), HasSubstr("material.youngs_modulus"));
  c.material.youngs_modulus = 8e10;
  c.material.poisson_ratio = 0.28;
  c.contact.damping_mass = DampingMass::particle;
  EXPECT_THAT(error_of(c), HasSubstr("contact.damping_mass"));
  c.contact.damping_mass = DampingMass::reduced;
  // Steel Hertz pair at 1 m/s: t_contact = 8.87e-7 s, so dt = 1e-7 s is too coarse.
  EXPECT_THAT(error_of(c), HasSubstr("simulation.time_step"));
  c.simulation.time_step = 5e-8;
  EXPECT_NO_THROW(validate_case(c));
}

TEST(ValidateCase, UnstableTimeStepInCode) {
  Case c = head_on_pair();
  c.simulation.time_step = 5e-6;
  c.simulation.end_time = 1e-4;
  const std::string msg = error_of(c);
  EXPECT_THAT(msg, HasSubstr("simulation.time_step: dt = 5e-06 s is unstable"));
  EXPECT_THAT(msg, HasSubstr("Largest allowed dt: "));
}

TEST(ValidateCase, OverlapsHonourPeriodicImages) {
  // Two particles 1.5e-4 apart across the periodic x face (centres at -9.5e-4 and
  // +9.5e-4 in a box 2e-3 wide: image distance 1e-4 < 2e-4).
  Case c = head_on_pair();
  c.domain.periodic = {true, false, false};
  c.particles.list[0].position = Vec3(-9.5e-4, 0, 0);
  c.particles.list[1].position = Vec3(9.5e-4, 0, 0);
  EXPECT_THAT(error_of(c), HasSubstr("particles.list[0]: overlaps particles.list[1]"));
  c.domain.periodic = {false, false, false};
  EXPECT_THAT(error_of(c), HasSubstr("outside the domain"));  // no image: r pokes out
}

}  // namespace
}  // namespace fbvv::io
