// Unit tests: solid-bridge sintering law (Kuwagi §2.3.3, K5, K8-K20).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/damping.hpp"
#include "solver/contact/solid_bridge.hpp"

namespace fbvv::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kMass = 7800 * kPi * std::pow(200e-6, 3) / 6;

LinearSpringDashpotParams kuwagi_spring(double e = 0.9) {
  LinearSpringDashpotParams s;
  s.normal_stiffness = 800;
  s.tangential_stiffness = 800;
  s.restitution = e;
  s.tangential_restitution = e;
  s.friction = INFINITY;
  return s;
}

ContactGeometry geometry(double overlap, double vn, Vec3 vt = Vec3::Zero()) {
  ContactGeometry g;
  g.normal = Vec3::UnitX();
  g.overlap = overlap;
  g.relative_velocity = g.relative_velocity_half = vn * Vec3::UnitX() + vt;
  g.reduced_mass = kMass / 2;
  g.particle_mass = kMass;
  g.reduced_radius = 50e-6;
  return g;
}

SolidBridgeParams started_at(double t0) {
  SolidBridgeParams p;
  p.sintering_start_time = t0;
  return p;
}

TEST(SolidBridge, BeforeSinteringStartItIsTheSpringDashpot) {
  SolidBridge bridge(started_at(0.5), kuwagi_spring());
  LinearSpringDashpot lsd(kuwagi_spring());
  NeckState s;
  Vec3 spring_a = Vec3::Zero(), spring_b = Vec3::Zero();
  const auto g = geometry(1e-7, 0.05, Vec3(0, 0.01, 0));
  const auto f = bridge.evaluate(g, spring_a, s, 0.1, 1e-6);
  const auto ref = lsd.evaluate(g, spring_b, 1e-6);
  EXPECT_DOUBLE_EQ(f.contact.normal_force, ref.normal_force);
  EXPECT_NEAR((f.contact.force - ref.force).norm(), 0.0, 1e-18);
  EXPECT_NEAR((spring_a - spring_b).norm(), 0.0, 1e-24);
  EXPECT_FALSE(s.bonded);
  EXPECT_EQ(s.neck_time, 0.0);
  EXPECT_TRUE(s.touching);
}

TEST(SolidBridge, NeckFormsAndGrowsByKuczynski) {
  const auto p = started_at(0.0);
  SolidBridge bridge(p, kuwagi_spring());
  NeckState s;
  Vec3 spring = Vec3::Zero();
  const auto g = geometry(1e-8, 0.0);  // resting contact: no approach, clock rate 1
  const double dt = 1e-6;
  for (int n = 1; n <= 1000; ++n) bridge.evaluate(g, spring, s, n * dt, dt);
  EXPECT_TRUE(s.bonded);
  EXPECT_NEAR(s.neck_time, 1000 * dt, 1e-15);
  KuczynskiParams k = kuczynski_params(p);
  EXPECT_NEAR(s.neck_radius, kuczynski_surface_radius(k, s.neck_time), 1e-20);
  EXPECT_NEAR(bridge.tensile_strength(s.neck_radius), 4.0e6 * kPi * s.neck_radius * s.neck_radius,
              1e-18);
  EXPECT_NEAR(bridge.shear_strength(s.neck_radius), 1.6e7 * kPi * s.neck_radius * s.neck_radius,
              1e-18);
}

TEST(SolidBridge, SinteringStartInsideAStep) {
  SolidBridge bridge(started_at(0.5), kuwagi_spring());
  NeckState s;
  Vec3 spring = Vec3::Zero();
  const auto g = geometry(1e-8, 0.0);
  bridge.evaluate(g, spring, s, 0.5 - 0.25e-6, 1e-6);
  EXPECT_FALSE(s.bonded);
  bridge.evaluate(g, spring, s, 0.5 + 0.75e-6, 1e-6);
  EXPECT_TRUE(s.bonded);
  EXPECT_NEAR(s.neck_time, 0.75e-6, 1e-15);  // t - t_start at t = 0.5 s: ulp(0.5) = 1.1e-16
}

TEST(SolidBridge, RoughnessCasesScaleTheStrength) {
  auto p = started_at(0.0);
  SolidBridge smooth(p, kuwagi_spring());
  p.roughness = kuwagi_roughness(RoughnessCase::nine_micro_contacts);
  SolidBridge nine(p, kuwagi_spring());
  p.roughness = kuwagi_roughness(RoughnessCase::three_micro_contacts);
  SolidBridge three(p, kuwagi_spring());
  const double t = 0.2;
  auto fc = [&](const SolidBridge& b) { return b.tensile_strength(b.neck_radius(t)); };
  EXPECT_NEAR(fc(three) / fc(smooth), 3 * std::pow(10.0, -6.0 / 7.0), 1e-12);
  EXPECT_NEAR(fc(nine) / fc(smooth), 9 * std::pow(10.0, -6.0 / 7.0), 1e-12);
}

TEST(SolidBridge, BondedContactPullsAtNegativeOverlap) {
  SolidBridge bridge(started_at(0.0), kuwagi_spring());
  NeckState s;
  Vec3 spring = Vec3::Zero();
  const double dt = 1e-6;
  int n = 0;
  for (; n < 20000; ++n) bridge.evaluate(geometry(1e-9, 0.0), spring, s, (n + 1) * dt, dt);
  const double strength = bridge.tensile_strength(s.neck_radius);
  const double delta = -0.5 * strength / 800;  // half the strength in tension
  const auto f = bridge.evaluate(geometry(delta, 0.0), spring, s, (n + 1) * dt, dt);
  EXPECT_EQ(f.rupture, NeckRupture::none);
  EXPECT_TRUE(s.bonded);
  EXPECT_FALSE(s.touching);
  EXPECT_NEAR(f.contact.normal_force, 800 * delta, 1e-18);  // assumption 1: same spring
  EXPECT_GT(f.contact.force.x(), 0.0);                      // pulls i towards j
}

TEST(SolidBridge, TensileRuptureResetsTheClockAndEndsTheContact) {
  SolidBridge bridge(started_at(0.0), kuwagi_spring());
  NeckState s;
  Vec3 spring = Vec3::Zero();
  const double dt = 1e-6;
  int n = 0;
  for (; n < 20000; ++n) bridge.evaluate(geometry(1e-9, 0.0), spring, s, (n + 1) * dt, dt);
  ++n;
  const double strength = bridge.tensile_strength(bridge.neck_radius(s.neck_time + dt));
  const auto f = bridge.evaluate(geometry(-1.01 * strength / 800, 0.0), spring, s, n * dt, dt);
  EXPECT_EQ(f.rupture, NeckRupture::tensile);
  EXPECT_FALSE(s.bonded);
  EXPECT_FALSE(s.active());
  EXPECT_EQ(s.neck_time, 0.0);
  EXPECT_EQ(s.real_neck_time, 0.0);
  EXPECT_EQ(s.neck_radius, 0.0);
  EXPECT_EQ(s.ruptures, 1);
  EXPECT_EQ(f.contact.force.norm(), 0.0);
  // Next step still apart: nothing.
  const auto f2 = bridge.evaluate(geometry(-1e-7, 0.0), spring, s, (n + 1) * dt, dt);
  EXPECT_EQ(f2.contact.force.norm(), 0.0);
  EXPECT_FALSE(s.bonded);
}

TEST(SolidBridge, CompressionNeverRupturesTheNeck) {
  SolidBridge bridge(started_at(0.0), kuwagi_spring(1.0));
  NeckState s;
  Vec3 spring = Vec3::Zero();
  // A compressive force far above sigma sum A of a young neck.
  for (int n = 1; n <= 100; ++n) {
    const auto f = bridge.evaluate(geometry(1e-4, 0.0), spring, s, n * 1e-6, 1e-6);
    EXPECT_EQ(f.rupture, NeckRupture::none);
    EXPECT_GT(f.contact.normal_force, bridge.tensile_strength(s.neck_radius));
  }
  EXPECT_TRUE(s.bonded);
}

TEST(SolidBridge, ShearRuptureThenCoulombContactAndANewNeck) {
  auto spring_params = kuwagi_spring(1.0);
  spring_params.friction = 0.3;
  SolidBridge bridge(started_at(0.0), spring_params);
  NeckState s;
  Vec3 spring = Vec3::Zero();
  const double dt = 1e-6, vt = 0.01;
  int n = 0;
  NeckRupture r = NeckRupture::none;
  double last_shear = 0, last_strength = 0;
  for (; n < 100000 && r == NeckRupture::none; ++n) {
    const auto f =
        bridge.evaluate(geometry(1e-8, 0.0, Vec3(0, vt, 0)), spring, s, (n + 1) * dt, dt);
    r = f.rupture;
    if (r == NeckRupture::none) {
      last_shear = f.contact.tangential_force.norm();
      last_strength = bridge.shear_strength(s.neck_radius);
      EXPECT_LT(last_shear, last_strength);
      EXPECT_FALSE(f.contact.sliding);  // bonded: no Coulomb cap (0.3 * 8e-6 N << shear)
    } else {
      // After rupture this step: the Coulomb-capped spring-dashpot.
      EXPECT_TRUE(f.contact.sliding);
      EXPECT_NEAR(f.contact.tangential_force.norm(), 0.3 * 800 * 1e-8, 1e-15);
    }
  }
  ASSERT_EQ(r, NeckRupture::shear);
  EXPECT_GT(last_shear, 0.0);
  EXPECT_EQ(s.neck_time, 0.0);
  EXPECT_FALSE(s.bonded);
  EXPECT_TRUE(s.touching);
  // Still touching: a new neck grows from zero at the next step (assumption 2).
  bridge.evaluate(geometry(1e-8, 0.0), spring, s, (n + 1) * dt, dt);
  EXPECT_TRUE(s.bonded);
  EXPECT_NEAR(s.neck_time, dt, 1e-18);
}

TEST(SolidBridge, CollisionClockGivesTheHertzNeckTime) {
  for (auto mode : {HertzTimeCoefficient::paper, HertzTimeCoefficient::exact}) {
    auto p = started_at(0.0);
    p.clock.coefficient = mode;
    SolidBridge bridge(p, kuwagi_spring(1.0));
    NeckState s;
    Vec3 spring = Vec3::Zero();
    const double v = 0.1, dt = 1e-8;
    const auto g0 = geometry(0.5 * v * dt, v);  // onset half a step ago
    const auto d = bridge.collision_durations(g0, v);
    const double w = std::sqrt(800 / (kMass / 2));
    double t = 0.5 * dt;  // time since onset
    bridge.evaluate(g0, spring, s, 1.0, dt);
    EXPECT_NEAR(s.neck_time, d.hertz / d.hooke * 0.5 * dt, 1e-20);
    int n = 1;
    // Undamped linear collision, exact trajectory x = v sin(w t)/w.
    while (true) {
      t += dt;
      const auto g = geometry(v * std::sin(w * t) / w, v * std::cos(w * t));
      bridge.evaluate(g, spring, s, 1.0 + n * dt, dt);
      ++n;
      if (g.overlap <= 0) break;
    }
    // The neck time at the end of the softened collision equals t_d,Hertz (plus the
    // sub-step after the overlap crossed zero, which runs at rate 1).
    const double expected = d.hertz + std::max(0.0, t - std::max(d.hooke, 3.14159265358979 / w));
    EXPECT_NEAR(s.neck_time, expected, 1e-3 * d.hertz) << static_cast<int>(mode);
    EXPECT_FALSE(s.clock.deforming);
  }
}

TEST(SolidBridge, CatchUpRestoresRealTimeAtTheEndOfDeformation) {
  auto p = started_at(0.0);
  p.clock.catch_up = true;
  SolidBridge bridge(p, kuwagi_spring(1.0));
  NeckState s;
  Vec3 spring = Vec3::Zero();
  const double v = 0.1, dt = 1e-7;
  bridge.evaluate(geometry(v * dt, v), spring, s, dt, dt);  // onset one step ago
  EXPECT_LT(s.neck_time, s.real_neck_time);
  // Stay loaded (overlap > 0, no rebound) past t_d,Hooke.
  for (int n = 2; n < 400; ++n) bridge.evaluate(geometry(1e-7, 0.0), spring, s, n * dt, dt);
  EXPECT_FALSE(s.clock.deforming);
  EXPECT_NEAR(s.neck_time, s.real_neck_time, 1e-18);
  EXPECT_NEAR(s.real_neck_time, 399 * dt, 1e-15);
}

TEST(SolidBridge, RejectsBadParameters) {
  auto expect_named = [](SolidBridgeParams p, const char* name) {
    try {
      SolidBridge b(p, kuwagi_spring());
      FAIL() << "accepted bad " << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  SolidBridgeParams p;
  p.tensile_strength = 0;
  expect_named(p, "sintering.tensile_strength");
  p = {};
  p.shear_strength = -1;
  expect_named(p, "sintering.shear_strength");
  p = {};
  p.temperature = NAN;
  expect_named(p, "sintering.temperature");
  p = {};
  p.lattice_constant = 0;
  expect_named(p, "sintering.lattice_constant");
  p = {};
  p.roughness.micro_contacts = 0;
  expect_named(p, "sintering.micro_contacts");
  p = {};
  p.mechanism = NeckGrowthMechanism::volume_diffusion;
  expect_named(p, "sintering.mechanism");
  p.diffusivity_model = DiffusivityModel::given;
  expect_named(p, "sintering.diffusivity");
  p = {};
  p.sintering_start_time = -1;
  expect_named(p, "sintering.start_time");
  p = {};
  p.poisson_ratio = 0.5;
  expect_named(p, "sintering.poisson_ratio");
  auto bad_spring = kuwagi_spring();
  bad_spring.normal_stiffness = 0;
  EXPECT_THROW(SolidBridge(SolidBridgeParams{}, bad_spring), InputError);
}

}  // namespace
}  // namespace fbvv::contact
