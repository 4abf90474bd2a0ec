// Unit tests: seeded random insertion (solver/sim/random_insertion.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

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

// ------------------------------------------------ weight fractions (S2 Fig. 3 PSDs)

/// A Gaussian-like table by mass: classes 30..90 um, mass fractions summing to 1.
io::RandomInsertion weight_table(std::size_t n) {
  io::RandomInsertion s;
  s.count = n;
  s.distribution = io::SizeDistribution::weight_fractions;
  s.class_diameters = {30e-6, 40e-6, 50e-6, 60e-6, 70e-6, 80e-6, 90e-6};
  s.class_weight_fractions = {0.01, 0.045, 0.243, 0.42, 0.232, 0.04, 0.01};
  s.region_min = Vec3(0, 0, 0);
  s.region_max = Vec3(2e-3, 2e-3, 2e-3);
  return s;
}

// N draws of a class k with probability n_k; Y = d_k^3, Q = d_k^2, Z_i = Y 1[k = i].
// The sampled mass fraction of class i is w^_i = mean(Z_i)/mean(Y) and the sampled
// Sauter mean d32^ = mean(Y)/mean(Q). By the delta method (first order in 1/N, the
// ratio of two means) their standard errors are
//   SE(w^_i)^2 = E[(Z_i - w_i Y)^2] / (N M3^2)
//              = [n_i d_i^6 (1 - w_i)^2 + w_i^2 (M6 - n_i d_i^6)] / (N M3^2),
//   SE(d32^)^2 = E[(Y - d32 Q)^2] / (N M2^2) = sum_j n_j d_j^4 (d_j - d32)^2 / (N M2^2),
// with Mk = sum_j n_j d_j^k the number moments. Each estimate must lie within 4 SE of
// the table (a false alarm per quantity has probability 6e-5; the draws are seeded,
// so the test is deterministic). N = 2e5 makes the delta method's O(1/N) bias
// negligible against the O(1/sqrt(N)) SE.
TEST(RandomInsertion, WeightFractionDrawsMatchTheTableWithinTheSamplingError) {
  const auto s = weight_table(1);
  const std::size_t k = s.class_diameters.size();
  const std::size_t n_draws = 200000;
  std::vector<double> count(k, 0);
  Random rng(2026);
  for (std::size_t draw = 0; draw < n_draws; ++draw) {
    const double d = draw_diameter(s, rng);
    std::size_t i = 0;
    while (i < k && s.class_diameters[i] != d) ++i;
    ASSERT_LT(i, k) << "drew a diameter that is not a class: " << d;
    count[i] += 1;
  }
  // Number fractions of the table and its number moments.
  std::vector<double> n(k);
  double norm = 0;
  for (std::size_t i = 0; i < k; ++i) {
    n[i] = s.class_weight_fractions[i] / std::pow(s.class_diameters[i], 3);
    norm += n[i];
  }
  double m2 = 0, m3 = 0, m6 = 0;
  for (std::size_t i = 0; i < k; ++i) {
    n[i] /= norm;
    m2 += n[i] * std::pow(s.class_diameters[i], 2);
    m3 += n[i] * std::pow(s.class_diameters[i], 3);
    m6 += n[i] * std::pow(s.class_diameters[i], 6);
  }
  double sampled_mass = 0, sampled_area = 0;
  for (std::size_t i = 0; i < k; ++i) {
    sampled_mass += count[i] * std::pow(s.class_diameters[i], 3);
    sampled_area += count[i] * std::pow(s.class_diameters[i], 2);
  }
  const double big_n = static_cast<double>(n_draws);
  double worst_sigmas = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double w = s.class_weight_fractions[i];
    const double d6 = std::pow(s.class_diameters[i], 6);
    const double se =
        std::sqrt((n[i] * d6 * (1 - w) * (1 - w) + w * w * (m6 - n[i] * d6)) / (big_n * m3 * m3));
    const double sampled = count[i] * std::pow(s.class_diameters[i], 3) / sampled_mass;
    EXPECT_LE(std::abs(sampled - w), 4 * se) << "class " << i << ": sampled mass fraction "
                                             << sampled << ", table " << w << ", SE " << se;
    worst_sigmas = std::max(worst_sigmas, std::abs(sampled - w) / se);
    // The bound is tight enough to see the classic mistake of drawing the mass
    // fractions as if they were number fractions (mass share w_i d_i^3 / sum w_j d_j^3).
    double wrong_norm = 0;
    for (std::size_t j = 0; j < k; ++j)
      wrong_norm += s.class_weight_fractions[j] * std::pow(s.class_diameters[j], 3);
    if (i == 0) {
      EXPECT_GT(std::abs(w * std::pow(s.class_diameters[0], 3) / wrong_norm - w), 40 * se);
    }
  }
  const double d32 = 1.0 / [&] {
    double x = 0;
    for (std::size_t i = 0; i < k; ++i) x += s.class_weight_fractions[i] / s.class_diameters[i];
    return x;
  }();
  double var_d32 = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double d = s.class_diameters[i];
    var_d32 += n[i] * std::pow(d, 4) * (d - d32) * (d - d32);
  }
  const double se_d32 = std::sqrt(var_d32 / big_n) / m2;
  EXPECT_NEAR(sampled_mass / sampled_area, d32, 4 * se_d32);
  RecordProperty("worst_mass_fraction_error_in_se", std::to_string(worst_sigmas));
  RecordProperty("sauter_mean_error_in_se",
                 std::to_string(std::abs(sampled_mass / sampled_area - d32) / se_d32));
}

TEST(RandomInsertion, WeightFractionInsertionIsSeededAndDrawsOnlyTableClasses) {
  dem::PeriodicBox box{Vec3::Zero(), Vec3(2e-3, 2e-3, 2e-3), {false, false, false}};
  dem::ParticleStore a, b, c;
  insert_random_particles(weight_table(400), 3, 1730, 7, box, a);
  insert_random_particles(weight_table(400), 3, 1730, 7, box, b);
  insert_random_particles(weight_table(400), 3, 1730, 8, box, c);
  ASSERT_EQ(a.size(), 400u);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.position, b.position);
  EXPECT_NE(a.radius, c.radius);
  const auto s = weight_table(1);
  std::set<double> drawn;
  for (double r : a.radius) drawn.insert(2 * r);
  for (double d : drawn)
    EXPECT_NE(std::find(s.class_diameters.begin(), s.class_diameters.end(), d),
              s.class_diameters.end())
        << d;
  EXPECT_GE(drawn.size(), 5u);  // of the 6 classes above 1 % by number
  expect_no_overlap(a, box);
}

}  // namespace
}  // namespace fbvv::sim
