// Moments and bounds of the particle-size distributions of random insertion
// (constant, uniform, truncated Gaussian, discrete by number), as the case checks
// need them: the smallest diameter (stability rule), the largest (region size) and
// the mean particle volume (packing-fraction bound). The insertion itself is in
// solver/sim/random_insertion.
#pragma once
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

/// Mean volume of one particle [m^3] in 3D (pi/6 E[d^3]), or mean disc area [m^2]
/// in 2D (pi/4 E[d^2]): the one-layer bed fills an area.
double mean_particle_measure(const RandomInsertion& r, int dimension);

}  // namespace fbvv::io
