// Moments and bounds of the particle-size distributions of random insertion
// (constant, uniform, truncated Gaussian, discrete classes by number or by weight), as
// the case checks need them: the smallest diameter (stability rule), the largest
// (region size), the mean particle volume (packing-fraction bound), and the Sauter mean
// d32 = E[d^3]/E[d^2] (= 1 / sum_i w_i/d_i for mass fractions w_i; the reference
// diameter of the conical-bed paper's Bond number, S2 §3.3). A weight-fraction table
// is drawn by number with n_i = (w_i/d_i^3) / sum_k (w_k/d_k^3) (the mass of class i is
// n_i d_i^3 in proportion). The insertion itself is in solver/sim/random_insertion.
#pragma once
#include <vector>

#include "solver/io/case.hpp"

namespace fbvv::io {

/// Smallest diameter the distribution can draw [m] (Gaussian: diameter_min).
double smallest_diameter(const RandomInsertion& r);
/// Largest diameter the distribution can draw [m] (Gaussian: diameter_max).
double largest_diameter(const RandomInsertion& r);

/// Probability that an untruncated draw of the Gaussian falls in
/// [diameter_min, diameter_max] (the acceptance rate of the truncation).
double gaussian_window_probability(const RandomInsertion& r);

/// E[d^k] over the (truncated, normalised) distribution [m^k], k = 2 or 3.
double diameter_moment(const RandomInsertion& r, int k);

/// Number fraction of each class [1] (discrete: class_fractions as given;
/// weight_fractions: n_i = (w_i/d_i^3) / sum_k (w_k/d_k^3)); empty for the others.
std::vector<double> class_number_fractions(const RandomInsertion& r);

/// Sauter mean diameter d32 = E[d^3]/E[d^2] [m] of a valid distribution; for weight
/// fractions 1 / sum_i (w_i/d_i) (w normalised), the same number without the detour
/// via n_i (contact::sauter_mean_diameter).
double sauter_mean_diameter(const RandomInsertion& r);

/// Mean volume of one particle [m^3] in 3D (pi/6 E[d^3]), or mean disc area [m^2]
/// in 2D (pi/4 E[d^2]): the one-layer bed fills an area.
double mean_particle_measure(const RandomInsertion& r, int dimension);

}  // namespace fbvv::io
