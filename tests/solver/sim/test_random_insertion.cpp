// Unit tests: seeded random insertion (solver/sim/random_insertion.hpp).
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "solver/core/random.hpp"
#include "solver/sim/random_insertion.hpp"

namespace fbvv::sim {
namespace {

io::RandomInsertion spec(std::size_t n) {
  io::RandomInsertion s;
  s.count = n;
  s.distribution = io::SizeDistribution::gaussian;
  s.diameter = 200e-6;
  s.diameter_std = 20e-6;
  s.diameter_min = 150e-6;
  s.diameter_max = 250e-6;
  s.region_min = Vec3(0, 0, 0);
  s.region_max = Vec3(4e-3, 4e-3, 4e-3);
  return s;
}

void expect_no_overlap(const dem::ParticleStore& p, const dem::PeriodicBox& box) {
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      ASSERT_GE(box.separation(p.position[i], p.position[j]).norm(), p.radius[i] + p.radius[j]);
}

TEST(RandomInsertion, PlacesAllWithoutOverlapInsideRegion) {
  dem::PeriodicBox box{Vec3::Zero(), Vec3(4e-3, 4e-3, 4e-3), {false, false, false}};
  dem::ParticleStore p;
  insert_random_particles(spec(500), 3, 7800, 42, box, p);
  ASSERT_EQ(p.size(), 500u);
  expect_no_overlap(p, box);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p.position[i][k] - p.radius[i], 0.0);
      EXPECT_LE(p.position[i][k] + p.radius[i], 4e-3);
    }
}

TEST(RandomInsertion, PeriodicImagesDoNotOverlap) {
  dem::PeriodicBox box{Vec3::Zero(), Vec3(4e-3, 4e-3, 4e-3), {true, true, false}};
  dem::ParticleStore p;
  insert_random_particles(spec(500), 3, 7800, 1, box, p);
  expect_no_overlap(p, box);
}

TEST(RandomInsertion, SameSeedSameParticles) {
  dem::PeriodicBox box{Vec3::Zero(), Vec3(4e-3, 4e-3, 4e-3), {false, false, false}};
  dem::ParticleStore a, b, c;
  insert_random_particles(spec(100), 3, 7800, 5, box, a);
  insert_random_particles(spec(100), 3, 7800, 5, box, b);
  insert_random_particles(spec(100), 3, 7800, 6, box, c);
  EXPECT_EQ(a.position, b.position);
  EXPECT_NE(a.position, c.position);
}

TEST(RandomInsertion, ImpossibleInsertionNamesTheKey) {
  dem::PeriodicBox box{Vec3::Zero(), Vec3(4e-3, 4e-3, 4e-3), {false, false, false}};
  dem::ParticleStore p;
  try {
    insert_random_particles(spec(20000), 3, 7800, 5, box, p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particles.random.count"), std::string::npos);
  }
}

TEST(RandomInsertion, GaussianDiametersStayInBounds) {
  Random rng(3);
  const auto s = spec(1);
  double sum = 0;
  for (int i = 0; i < 20000; ++i) {
    const double d = draw_diameter(s, rng);
    ASSERT_GT(d, 150e-6);
    ASSERT_LT(d, 250e-6);
    sum += d;
  }
  EXPECT_NEAR(sum / 20000, 200e-6, 1e-6);  // symmetric truncation keeps the mean
}

}  // namespace
}  // namespace fbvv::sim
