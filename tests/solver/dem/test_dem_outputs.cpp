// Unit tests: the run outputs the DEM system provides: per-wall loads
// (DemSystem::wall_load), per-wall contact laws (walls of finite stiffness) and the
// per-contact statistics (solver/dem/contact_statistics.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/damping.hpp"
#include "solver/core/constants.hpp"
#include "solver/core/random.hpp"
#include "solver/dem/contact_statistics.hpp"
#include "solver/dem/dem_system.hpp"
#include "solver/dem/impact_interpolation.hpp"
#include "tests/solver/dem/hooke_laws.hpp"

namespace fbvv::dem {
namespace {

using constants::pi;

using testing::hooke;

LawPair<contact::HertzMindlin> hertz(double e_young, double nu, double e_wall, double nu_wall) {
  contact::HertzMindlinParams p;
  p.effective_youngs_modulus = contact::effective_youngs_modulus(e_young, nu, e_young, nu);
  p.effective_shear_modulus = contact::effective_shear_modulus(e_young, nu, e_young, nu);
  p.restitution = 1.0;
  p.friction = 0.0;
  contact::HertzMindlinParams pw = p;
  pw.effective_youngs_modulus = contact::effective_youngs_modulus(e_young, nu, INFINITY, 0);
  pw.effective_shear_modulus = contact::effective_shear_modulus(e_young, nu, INFINITY, 0);
  LawPair<contact::HertzMindlin> laws{contact::HertzMindlin(p), contact::HertzMindlin(pw)};
  if (std::isfinite(e_wall)) {
    contact::HertzMindlinParams own = pw;
    own.effective_youngs_modulus = contact::effective_youngs_modulus(e_young, nu, e_wall, nu_wall);
    own.effective_shear_modulus = contact::effective_shear_modulus(e_young, nu, e_wall, nu_wall);
    laws.walls.emplace_back(own);
  }
  return laws;
}

DemSettings settings(double dt, Vec3 g, double l) {
  DemSettings s;
  s.time_step = dt;
  s.gravity = g;
  s.box.min = Vec3(0, 0, 0);
  s.box.max = Vec3(l, l, l);
  return s;
}

/// A box of 200 particles with six walls, after `steps` steps on `threads` threads.
DemSystem shaken_box(int threads, int steps) {
  ParticleStore p;
  Random rng(7);
  for (int i = 0; i < 200; ++i)
    p.add(Vec3(rng.uniform(0.001, 0.019), rng.uniform(0.001, 0.019), rng.uniform(0.001, 0.019)),
          Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)), Vec3::Zero(), 0.6e-3,
          2500, false);
  std::vector<Wall> walls;
  for (int k = 0; k < 3; ++k) {
    walls.push_back({"lo", Vec3::Zero(), Vec3::Unit(k), Vec3::Zero()});
    walls.push_back({"hi", Vec3(0.02, 0.02, 0.02), -Vec3::Unit(k), Vec3::Zero()});
  }
  DemSettings s = settings(1e-6, Vec3(0, -9.81, 0), 0.02);
  s.threads = threads;
  s.adaptive_threads = false;  // the thread count under test, also on a busy machine
  s.parallel_threshold = 0;    // really use the threads
  DemSystem sys(p, walls, hooke(500, 0.7, 0.4), s);
  sys.advance(steps);
  return sys;
}

TEST(WallLoad, IsTheSumOfTheWallsContactForces) {
  const DemSystem sys = shaken_box(1, 2000);
  const std::size_t n = sys.particles().size();
  double total = 0;
  for (std::size_t w = 0; w < sys.walls().walls.size(); ++w) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) sum += sys.wall_force(w, i).force;
    EXPECT_NEAR((sys.wall_load(w) - sum).norm(), 0.0, 1e-12 * (1 + sum.norm())) << "wall " << w;
    total += sys.wall_load(w).norm();
  }
  EXPECT_GT(total, 0.0);  // the walls were hit
}

TEST(WallLoad, DoesNotDependOnThreadCount) {
  const DemSystem a = shaken_box(1, 2000), b = shaken_box(2, 2000);
  for (std::size_t w = 0; w < a.walls().walls.size(); ++w)
    EXPECT_EQ(a.wall_load(w), b.wall_load(w)) << "wall " << w;
}

TEST(WallLoad, FloorCarriesTheWeightOfAParticleAtRest) {
  ParticleStore p;
  p.add(Vec3(0.01, 1e-3, 0.01), Vec3::Zero(), Vec3::Zero(), 1e-3, 2500, false);
  std::vector<Wall> walls = {{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()}};
  DemSystem sys(p, walls, hooke(1000, 0.5, 0.5), settings(1e-6, Vec3(0, -9.81, 0), 0.02));
  sys.advance(100000);
  const double weight = sys.particles().mass[0] * 9.81;
  EXPECT_NEAR(sys.wall_load(0).y(), weight, 1e-9 * weight);
}

TEST(WallLaws, AWallOfTheParticlesMaterialLengthensTheImpactByTwoToTheFifth) {
  // Hertz: t_H ~ E*^(-2/5); a same-material wall halves E* against a rigid one.
  auto duration = [](bool soft) {
    ParticleStore p;
    p.add(Vec3(0.01, 1.0001e-3, 0.01), Vec3(0, -1, 0), Vec3::Zero(), 1e-3, 2500, false);
    std::vector<Wall> walls = {{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()}};
    DemSystem sys(p, walls, hertz(7e10, 0.3, soft ? 7e10 : INFINITY, 0.3),
                  settings(2e-9, Vec3::Zero(), 0.02));
    ContactStatistics stats;
    stats.observe(sys);
    while (stats.completed().empty() && sys.step_count() < 100000) {
      sys.step();
      stats.observe(sys);
    }
    EXPECT_EQ(stats.completed().size(), 1u);
    return stats.completed().empty() ? 0.0 : stats.completed()[0].duration;
  };
  EXPECT_NEAR(duration(true) / duration(false), std::pow(2.0, 0.4), 2e-3);
}

TEST(WallLaws, ARigidEntryGivesTheDefaultWallsResultsBitForBit) {
  auto run = [](bool with_entry) {
    ParticleStore p;
    p.add(Vec3(0.01, 1.0001e-3, 0.01), Vec3(0.3, -1, 0), Vec3::Zero(), 1e-3, 2500, false);
    std::vector<Wall> walls = {{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()}};
    auto laws = hertz(7e10, 0.3, INFINITY, 0.3);
    if (with_entry) laws.walls.push_back(laws.wall);
    DemSystem sys(p, walls, laws, settings(2e-9, Vec3::Zero(), 0.02));
    sys.advance(5000);
    return std::make_pair(sys.particles().position[0], sys.particles().angular_velocity[0]);
  };
  EXPECT_EQ(run(false), run(true));
}

/// Two equal particles head-on (or one on a floor), linear law: closed-form duration
/// pi/w_d and restitution e.
struct Impact {
  ContactStatistics stats;
  double m_star = 0, k = 1000, e = 0.7, v = 0.5;
};

Impact head_on(bool wall, bool swap_order) {
  Impact im;
  constexpr double r = 1e-3, rho = 2500;
  ParticleStore p;
  std::vector<Wall> walls;
  if (wall) {
    walls.push_back({"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()});
    p.add(Vec3(0.01, r + 1e-5, 0.01), Vec3(0.1, -im.v, 0), Vec3::Zero(), r, rho, false);
  } else {
    const Vec3 xa(0.01 - r - 5e-6, 0.01, 0.01), xb(0.01 + r + 5e-6, 0.01, 0.01);
    const Vec3 va(im.v / 2, 0, 0), vb(-im.v / 2, 0, 0);
    if (swap_order) {
      p.add(xb, vb, Vec3::Zero(), r, rho, false);
      p.add(xa, va, Vec3::Zero(), r, rho, false);
    } else {
      p.add(xa, va, Vec3::Zero(), r, rho, false);
      p.add(xb, vb, Vec3::Zero(), r, rho, false);
    }
  }
  const double m = 4.0 / 3.0 * pi * r * r * r * rho;
  im.m_star = wall ? m : m / 2;
  DemSystem sys(p, walls, hooke(im.k, im.e, 0.0), settings(1e-6, Vec3::Zero(), 0.02));
  im.stats.observe(sys);
  for (int s = 0; s < 2000; ++s) {
    sys.step();
    im.stats.observe(sys);
  }
  return im;
}

TEST(ContactStatistics, HeadOnImpactMatchesTheLinearClosedForm) {
  for (bool wall : {false, true}) {
    const Impact im = head_on(wall, false);
    ASSERT_EQ(im.stats.completed().size(), 1u) << (wall ? "wall" : "pair");
    const ContactRecord& c = im.stats.completed()[0];
    const double eta =
        2 * contact::damping_ratio_from_restitution(im.e) * std::sqrt(im.k * im.m_star);
    const double wd = std::sqrt(im.k / im.m_star - std::pow(eta / (2 * im.m_star), 2));
    EXPECT_EQ(c.wall, wall);
    EXPECT_NEAR(c.duration, pi / wd, 2e-3 * pi / wd);
    EXPECT_NEAR(c.restitution(), im.e, 2e-3);
    EXPECT_NEAR(c.impact_normal_velocity, im.v, 1e-12);
    EXPECT_GT(c.peak_overlap, 0.0);
    EXPECT_GT(c.peak_normal_force, 0.0);
    EXPECT_EQ(im.stats.in_progress(), 0u);
    if (wall) {  // frictionless: the tangential velocity passes unchanged
      EXPECT_NEAR(c.impact_tangential_velocity, 0.1, 1e-12);
      EXPECT_NEAR(c.rebound_tangential_velocity, 0.1, 1e-12);
    }
  }
}

TEST(ContactStatistics, DoNotDependOnTheParticleOrder) {
  const ContactRecord a = head_on(false, false).stats.completed().at(0);
  const ContactRecord b = head_on(false, true).stats.completed().at(0);
  EXPECT_EQ(a.a, 0u);  // ids are input order: the lower id is body a
  EXPECT_EQ(b.a, 0u);
  EXPECT_NEAR(a.duration, b.duration, 1e-15);
  EXPECT_NEAR(a.peak_overlap, b.peak_overlap, 1e-18);
  EXPECT_NEAR(a.restitution(), b.restitution(), 1e-12);
}

TEST(ContactStatistics, KeepAtMostTheirRecordLimitAndCountTheRest) {
  // A particle bouncing on a floor under gravity: many impacts, one kept.
  ParticleStore p;
  p.add(Vec3(0.01, 1.2e-3, 0.01), Vec3::Zero(), Vec3::Zero(), 1e-3, 2500, false);
  std::vector<Wall> walls = {{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()}};
  DemSystem sys(p, walls, hooke(1000, 0.9, 0.0), settings(1e-6, Vec3(0, -9.81, 0), 0.02));
  ContactStatistics stats(1);
  stats.observe(sys);
  for (int s = 0; s < 100000; ++s) {
    sys.step();
    stats.observe(sys);
  }
  EXPECT_EQ(stats.completed().size(), 1u);
  EXPECT_GE(stats.not_recorded(), 2u);
}

TEST(ContactStatistics, AContactTouchingAtTheStartIsNotRecorded) {
  ParticleStore p;  // pressed 1 um into the floor at t = 0, settles there
  p.add(Vec3(0.01, 0.999e-3, 0.01), Vec3::Zero(), Vec3::Zero(), 1e-3, 2500, false);
  std::vector<Wall> walls = {{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()}};
  DemSystem sys(p, walls, hooke(1000, 0.5, 0.5), settings(1e-6, Vec3(0, -9.81, 0), 0.02));
  ContactStatistics stats;
  stats.observe(sys);
  for (int s = 0; s < 1000; ++s) {
    sys.step();
    stats.observe(sys);
  }
  EXPECT_EQ(stats.unobserved_starts(), 1u);
  EXPECT_TRUE(stats.completed().empty());
}

TEST(ImpactInterpolation, StartSeparationAndPeakAreExactForTheirModels) {
  // Linear gap: -1 at t = 0, +1 at t = 1 crosses at 0.5.
  EXPECT_DOUBLE_EQ(contact_start_time(0.0, -1.0, 1.0, 1.0), 0.5);
  // Overlap 1 - s^2 sampled at s = -1 (0), s = 0 (1, rate 0): separates at s = 1.
  EXPECT_NEAR(separation_offset(0.0, 1.0, 0.0, 1.0, 2), 1.0, 1e-15);
  // Parabola 1 - (s - 0.25)^2 sampled at -1, 0, 1.
  auto y = [](double s) { return 1 - (s - 0.25) * (s - 0.25); };
  EXPECT_NEAR(parabolic_peak(y(-1), y(0), y(1)), 1.0, 1e-15);
}

}  // namespace
}  // namespace fbvv::dem
