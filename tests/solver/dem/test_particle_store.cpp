// Unit tests: particle store (solver/dem/particle_store.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/dem/particle_store.hpp"

namespace fbvv::dem {
namespace {

TEST(ParticleStore, MassAndInertiaOfSolidSphere) {
  ParticleStore p;
  p.add(Vec3::Zero(), Vec3(1, 0, 0), Vec3::Zero(), 100e-6, 7800, false);
  const double m = 4.0 / 3.0 * constants::pi * 1e-12 * 7800;  // Kuwagi shot, 3.27e-8 kg
  EXPECT_NEAR(p.mass[0], m, 1e-22);
  EXPECT_NEAR(1.0 / p.inverse_inertia[0], 0.4 * m * 1e-8, 1e-30);
}

TEST(ParticleStore, FixedParticlesHaveNoInverseMassOrVelocity) {
  ParticleStore p;
  p.add(Vec3::Zero(), Vec3(1, 2, 3), Vec3(4, 5, 6), 1e-3, 1000, true);
  EXPECT_EQ(p.inverse_mass[0], 0.0);
  EXPECT_EQ(p.inverse_inertia[0], 0.0);
  EXPECT_EQ(p.velocity[0], Vec3::Zero());
  EXPECT_GT(p.mass[0], 0.0);
}

TEST(ParticleStore, PermuteReordersEveryArrayConsistently) {
  ParticleStore p;
  for (int i = 0; i < 4; ++i)
    p.add(Vec3(i, 0, 0), Vec3(0, i, 0), Vec3::Zero(), 1e-3 * (i + 1), 1000, false);
  p.permute({2, 0, 3, 1});
  EXPECT_EQ(p.id[0], 2u);
  EXPECT_EQ(p.position[0].x(), 2.0);
  EXPECT_EQ(p.velocity[3].y(), 1.0);
  EXPECT_DOUBLE_EQ(p.radius[2], 4e-3);
}

}  // namespace
}  // namespace fbvv::dem
