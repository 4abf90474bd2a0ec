// Seeded random insertion of non-overlapping spheres in a box region, with sizes
// drawn from a constant, uniform, truncated-Gaussian or discrete distribution (classes
// by number, or by weight: n_i ~ w_i/d_i^3, the conical-bed PSDs of S2 Fig. 3).
#pragma once
#include <vector>

#include "solver/core/random.hpp"
#include "solver/dem/particle_store.hpp"
#include "solver/dem/periodic_box.hpp"
#include "solver/io/case.hpp"

namespace fbvv::sim {

/// Draws one diameter [m] from the distribution.
double draw_diameter(const io::RandomInsertion& spec, Random& rng);

/// Appends spec.count particles to `store` (which may already hold explicit ones),
/// never overlapping each other, existing particles or `walls` (a sphere is kept only
/// where it lies wholly inside every wall: a cone's frustum walls cut the box region).
/// Throws InputError naming `particles.random.count` when a particle cannot be placed in
/// max_attempts tries.
void insert_random_particles(const io::RandomInsertion& spec, int dimension, double density,
                             std::uint64_t seed, const dem::PeriodicBox& box,
                             dem::ParticleStore& store,
                             const std::vector<io::WallSpec>& walls = {});

}  // namespace fbvv::sim
