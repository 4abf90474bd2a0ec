// Size-distribution moments against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/io/size_distribution.hpp"

namespace fbvv::io {
namespace {

TEST(SizeDistribution, UniformMoments) {
  RandomInsertion r;
  r.distribution = SizeDistribution::uniform;
  r.diameter_min = 1.0;
  r.diameter_max = 3.0;
  // E[d^3] = (3^4 - 1^4) / (4 * 2) = 10, E[d^2] = (27 - 1) / 6.
  EXPECT_DOUBLE_EQ(diameter_moment(r, 3), 10.0);
  EXPECT_DOUBLE_EQ(diameter_moment(r, 2), 26.0 / 6.0);
  EXPECT_EQ(smallest_diameter(r), 1.0);
  EXPECT_EQ(largest_diameter(r), 3.0);
}

TEST(SizeDistribution, WideGaussianWindowGivesTheUntruncatedMoments) {
  // +-8 std: the truncated moments equal mu^3 + 3 mu s^2 and mu^2 + s^2 to ~1e-14;
  // Simpson with 2000 panels is exact to ~1e-12 here.
  RandomInsertion r;
  r.distribution = SizeDistribution::gaussian;
  r.diameter = 10.0;
  r.diameter_std = 1.0;
  r.diameter_min = 2.0;
  r.diameter_max = 18.0;
  EXPECT_NEAR(diameter_moment(r, 3), 1000.0 + 30.0, 1e-9);
  EXPECT_NEAR(diameter_moment(r, 2), 101.0, 1e-10);
  EXPECT_NEAR(gaussian_window_probability(r), 1.0, 1e-14);
}

TEST(SizeDistribution, SymmetricThreeSigmaWindow) {
  // Truncated at +-3 std: E[d^2] = mu^2 + s^2 (1 - 2*3 phi(3) / (2 Phi(3) - 1)).
  RandomInsertion r;
  r.distribution = SizeDistribution::gaussian;
  r.diameter = 5.0;
  r.diameter_std = 1.0;
  r.diameter_min = 2.0;
  r.diameter_max = 8.0;
  const double phi3 = std::exp(-4.5) / std::sqrt(2 * M_PI);
  const double p = std::erf(3.0 / std::sqrt(2.0));
  EXPECT_NEAR(gaussian_window_probability(r), p, 1e-14);
  EXPECT_NEAR(diameter_moment(r, 2), 25.0 + 1.0 - 6.0 * phi3 / p, 1e-10);
}

TEST(SizeDistribution, DiscreteMomentsAndBounds) {
  RandomInsertion r;
  r.distribution = SizeDistribution::discrete;
  r.class_diameters = {1.0, 2.0, 4.0};
  r.class_fractions = {0.5, 0.5, 0.0};  // the 4.0 class is empty
  EXPECT_DOUBLE_EQ(diameter_moment(r, 3), 0.5 * 1 + 0.5 * 8);
  EXPECT_EQ(smallest_diameter(r), 1.0);
  EXPECT_EQ(largest_diameter(r), 2.0);
  EXPECT_DOUBLE_EQ(mean_particle_measure(r, 2), M_PI / 4 * (0.5 * 1 + 0.5 * 4));
}

TEST(SizeDistribution, WeightFractionsByNumberAndSauterMean) {
  // Classes 1, 2, 4 (m) with mass fractions 0.2, 0.3, 0.5 (closed forms by hand):
  // n_i ~ w_i/d_i^3 = 0.2, 0.0375, 0.0078125, sum 0.2453125.
  RandomInsertion r;
  r.distribution = SizeDistribution::weight_fractions;
  r.class_diameters = {1.0, 2.0, 4.0};
  r.class_weight_fractions = {0.2, 0.3, 0.5};
  const double s = 0.2 + 0.0375 + 0.0078125;
  const auto n = class_number_fractions(r);
  ASSERT_EQ(n.size(), 3u);
  EXPECT_NEAR(n[0], 0.2 / s, 1e-15);
  EXPECT_NEAR(n[1], 0.0375 / s, 1e-15);
  EXPECT_NEAR(n[2], 0.0078125 / s, 1e-15);
  // E[d^3] = sum n_i d_i^3 = (sum w_i) / s = 1/s; E[d^2] = (0.2 + 0.15 + 0.125)/s.
  EXPECT_NEAR(diameter_moment(r, 3), 1.0 / s, 1e-13);
  EXPECT_NEAR(diameter_moment(r, 2), 0.475 / s, 1e-13);
  // d32 = 1 / sum(w_i/d_i) = 1 / (0.2 + 0.15 + 0.125) = E[d^3]/E[d^2].
  EXPECT_NEAR(sauter_mean_diameter(r), 1.0 / 0.475, 1e-14);
  EXPECT_NEAR(sauter_mean_diameter(r), diameter_moment(r, 3) / diameter_moment(r, 2), 1e-14);
  EXPECT_NEAR(mean_particle_measure(r, 3), M_PI / 6 / s, 1e-13);
  EXPECT_EQ(smallest_diameter(r), 1.0);
  EXPECT_EQ(largest_diameter(r), 4.0);
  r.class_weight_fractions = {0.0, 0.5, 0.5};  // an empty class is never drawn
  EXPECT_EQ(smallest_diameter(r), 2.0);
}

TEST(SizeDistribution, SauterMeanOfTheOtherDistributions) {
  RandomInsertion r;
  r.distribution = SizeDistribution::constant;
  r.diameter = 58e-6;
  EXPECT_NEAR(sauter_mean_diameter(r), 58e-6, 1e-20);
  r.distribution = SizeDistribution::uniform;  // (b^4 - a^4)/4 / ((b^3 - a^3)/3) on [1, 3]
  r.diameter_min = 1.0;
  r.diameter_max = 3.0;
  EXPECT_NEAR(sauter_mean_diameter(r), (80.0 / 4) / (26.0 / 3), 1e-14);
  r.distribution = SizeDistribution::discrete;  // by number: (0.5 + 4) / (0.5 + 2)
  r.class_diameters = {1.0, 2.0};
  r.class_fractions = {0.5, 0.5};
  EXPECT_NEAR(sauter_mean_diameter(r), 4.5 / 2.5, 1e-14);
}

}  // namespace
}  // namespace fbvv::io
