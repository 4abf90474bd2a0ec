// Unit tests: DEM system integration (solver/dem/dem_system.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <omp.h>

#include "solver/core/random.hpp"
#include "solver/dem/dem_system.hpp"
#include "tests/solver/dem/hooke_laws.hpp"

namespace fbvv::dem {
namespace {

using testing::hooke;

DemSettings settings(int dim, double dt, Vec3 g, double l) {
  DemSettings s;
  s.dimension = dim;
  s.time_step = dt;
  s.gravity = g;
  s.box.min = Vec3(0, 0, dim == 2 ? -1e-4 : 0);
  s.box.max = Vec3(l, l, dim == 2 ? 1e-4 : l);
  return s;
}

TEST(DemSystem, FreeFallIsExactForConstantAcceleration) {
  ParticleStore p;
  p.add(Vec3(0.5, 0.5, 0.5), Vec3(0.1, 0.2, 0.0), Vec3::Zero(), 1e-3, 2500, false);
  DemSystem sys(p, {}, hooke(100, 0.9, 0.5), settings(3, 1e-4, Vec3(0, -9.81, 0), 1.0));
  sys.advance(1000);
  const double t = 0.1;
  // Exact up to round-off: 1000 additions to |x| ~ 0.5 lose at most ~1000 ulp(0.5) = 1.1e-13.
  EXPECT_NEAR(sys.particles().position[0].x(), 0.5 + 0.1 * t, 2e-13);
  EXPECT_NEAR(sys.particles().position[0].y(), 0.5 + 0.2 * t - 0.5 * 9.81 * t * t, 2e-13);
  EXPECT_NEAR(sys.particles().velocity[0].y(), 0.2 - 9.81 * t, 2e-12);
}

TEST(DemSystem, HeadOnCollisionConservesMomentum) {
  ParticleStore p;
  p.add(Vec3(0.01 - 1.05e-3, 0.01, 0.01), Vec3(0.3, 0, 0), Vec3::Zero(), 1e-3, 2500, false);
  p.add(Vec3(0.01 + 1.05e-3, 0.01, 0.01), Vec3(-0.1, 0, 0), Vec3::Zero(), 1e-3, 2500, false);
  DemSystem sys(p, {}, hooke(1000, 0.8, INFINITY), settings(3, 1e-6, Vec3::Zero(), 0.02));
  const Vec3 p0 = sys.linear_momentum();
  sys.advance(2000);
  EXPECT_LT((sys.linear_momentum() - p0).norm(), 1e-18);
  EXPECT_LT(sys.particles().velocity[0].x(), 0.0);  // they bounced
}

TEST(DemSystem, TwoDimensionalRunsStayInPlane) {
  ParticleStore p;
  Random rng(3);
  for (int i = 0; i < 30; ++i)
    p.add(Vec3(0.002 + 0.0025 * (i % 6), 0.002 + 0.0025 * (i / 6), 0),
          Vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0), Vec3(0, 0, rng.uniform(-50, 50)),
          1e-3, 2500, false);
  std::vector<Wall> walls = {{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()},
                             {"left", Vec3::Zero(), Vec3::UnitX(), Vec3::Zero()},
                             {"right", Vec3(0.02, 0, 0), -Vec3::UnitX(), Vec3::Zero()}};
  DemSystem sys(p, walls, hooke(1000, 0.5, 0.5), settings(2, 2e-6, Vec3(0, -9.81, 0), 0.02));
  sys.advance(20000);
  for (std::size_t i = 0; i < sys.particles().size(); ++i) {
    EXPECT_EQ(sys.particles().position[i].z(), 0.0);
    EXPECT_EQ(sys.particles().velocity[i].z(), 0.0);
    EXPECT_EQ(sys.particles().angular_velocity[i].x(), 0.0);
    EXPECT_EQ(sys.particles().angular_velocity[i].y(), 0.0);
    EXPECT_GT(sys.particles().position[i].y(), 0.0);  // the floor holds them
  }
}

TEST(DemSystem, ResultsDoNotDependOnThreadCount) {
  auto run = [](int threads) {
    ParticleStore p;
    Random rng(11);
    for (int i = 0; i < 200; ++i)
      p.add(Vec3(rng.uniform(0.001, 0.019), rng.uniform(0.001, 0.019), rng.uniform(0.001, 0.019)),
            Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)), Vec3::Zero(), 0.6e-3,
            2500, false);
    std::vector<Wall> walls;
    for (int k = 0; k < 3; ++k) {
      walls.push_back({"lo", Vec3::Zero(), Vec3::Unit(k), Vec3::Zero()});
      walls.push_back({"hi", Vec3(0.02, 0.02, 0.02), -Vec3::Unit(k), Vec3::Zero()});
    }
    DemSettings s = settings(3, 1e-6, Vec3(0, -9.81, 0), 0.02);
    s.threads = threads;
    s.adaptive_threads = false;  // the thread count under test, also on a busy machine
    s.parallel_threshold = 0;    // really use the threads
    DemSystem sys(p, walls, hooke(500, 0.7, 0.4), s);
    sys.advance(3000);
    return sys.particles().position;
  };
  const auto a = run(1);
  const auto b = run(2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "particle " << i;
}

TEST(DemSystem, MovingWallPushesParticle) {
  ParticleStore p;
  p.add(Vec3(0.01, 0.0011, 0.01), Vec3::Zero(), Vec3::Zero(), 1e-3, 2500, false);
  std::vector<Wall> walls = {{"piston", Vec3::Zero(), Vec3::UnitY(), Vec3(0, 0.05, 0)}};
  DemSystem sys(p, walls, hooke(1000, 0.9, 0.5), settings(3, 1e-6, Vec3::Zero(), 0.02));
  sys.advance(20000);
  EXPECT_GT(sys.particles().velocity[0].y(), 0.05);
}

// A sphere squeezed between two walls oscillates with omega = sqrt(2 k / m) and never
// leaves them. Velocity Verlet is stable for omega dt < 2: just below, the motion stays
// bounded; above it grows (|lambda| = 6.85 per step at omega dt = 3) until the position
// overflows, and the step that finds it throws, naming the particle and the time.
TEST(DemSystem, UnstableTimeStepIsReportedAsParticleDivergence) {
  constexpr double r = 1e-3, k = 100, squeeze = 1e-4;
  const double m = 2500 * 4.0 / 3.0 * 3.141592653589793 * r * r * r;
  const double omega = std::sqrt(2 * k / m);
  auto squeezed = [&](double dt) {
    ParticleStore p;
    p.add(Vec3(r - 0.5 * squeeze, 0.5, 0.5), Vec3(0.01, 0, 0), Vec3::Zero(), r, 2500, false);
    std::vector<Wall> walls = {
        {"left", Vec3::Zero(), Vec3::UnitX(), Vec3::Zero()},
        {"right", Vec3(2 * r - squeeze, 0, 0), -Vec3::UnitX(), Vec3::Zero()}};
    return DemSystem(p, walls, hooke(k, 1.0, 0.5), settings(3, dt, Vec3::Zero(), 1.0));
  };
  DemSystem stable = squeezed(0.9 * 2 / omega);
  EXPECT_NO_THROW(stable.advance(5000));
  EXPECT_LT(std::abs(stable.particles().position[0].x() - (r - 0.5 * squeeze)), squeeze);

  DemSystem unstable = squeezed(1.5 * 2 / omega);
  try {
    unstable.advance(5000);
    FAIL() << "no divergence reported";
  } catch (const ParticleDivergence& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diverged at t = "), std::string::npos) << msg;
    EXPECT_NE(msg.find("particle 0 (id 0)"), std::string::npos) << msg;
    // Reported once the particle has been thrown through a wall and out of the box: the
    // amplitude grows from 1e-4 m by |lambda| = 6.85 per step while both walls press
    // (omega dt = 3), so it passes the ~1e-3 m to a wall's plane after 2 steps and is found
    // at the next neighbour build (every step at this speed); not at once, and long before
    // the squared displacement would overflow (186 steps).
    EXPECT_NE(msg.find("passed through wall"), std::string::npos) << msg;
    EXPECT_GE(unstable.step_count(), 2u);
    EXPECT_LE(unstable.step_count(), 5u);
  }
}

// Walls are checked only against the particles listed near them at the last
// neighbour build: every particle touching a wall must be listed, and its contact
// must be the one a brute-force check of every particle finds.
TEST(DemSystem, WallCandidatesCoverEveryWallContact) {
  ParticleStore p;
  Random rng(7);
  for (int i = 0; i < 60; ++i)
    p.add(Vec3(0.0015 + 0.0025 * (i % 7), 0.0015 + 0.0025 * (i / 7), 0),
          Vec3(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 0), Vec3::Zero(), 1e-3, 2500, false);
  std::vector<Wall> walls = {{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()},
                             {"left", Vec3::Zero(), Vec3::UnitX(), Vec3::Zero()},
                             {"right", Vec3(0.018, 0, 0), -Vec3::UnitX(), Vec3::Zero()}};
  // The box (the neighbour-search region) holds every particle: the column is open at
  // the top, and a particle above the box would have left the domain.
  DemSystem sys(p, walls, hooke(1000, 0.5, 0.5), settings(2, 2e-6, Vec3(0, -9.81, 0), 0.03));
  std::size_t contacts_seen = 0;
  for (int block = 0; block < 100; ++block) {
    sys.advance(100);
    const auto& q = sys.particles();
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const auto& listed = sys.wall_candidates(w);
      ASSERT_TRUE(std::is_sorted(listed.begin(), listed.end()));
      for (std::size_t i = 0; i < q.size(); ++i) {
        const double overlap = q.radius[i] - walls[w].distance(q.position[i], sys.time());
        if (overlap <= 0) {
          EXPECT_EQ(sys.wall_force(w, i).overlap, 0.0);
          continue;
        }
        ++contacts_seen;
        EXPECT_TRUE(std::binary_search(listed.begin(), listed.end(), i))
            << "wall " << w << " particle " << i;
        EXPECT_EQ(sys.wall_force(w, i).overlap, overlap);
      }
    }
  }
  EXPECT_GT(contacts_seen, 100u);
}

}  // namespace
}  // namespace fbvv::dem
