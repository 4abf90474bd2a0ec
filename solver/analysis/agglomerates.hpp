// Agglomerate analysis of a contact graph (Kuwagi 2000 §2.3.4, §3.2, Table 2, Table 3,
// Fig. 8; physics.md §1.6).
//  - A "true agglomerate" is a connected component of the graph whose edges are the
//    sintered necks that survive the rebound criterion (rebound_criterion.hpp).
//  - A "superficial agglomerate" is a connected component of the graph whose edges are
//    physical contacts or necks (any neck, surviving or not).
//  - Only components of at least `min_size` particles count as agglomerates (default
//    2: a single particle is not an agglomerate); components are labelled 0, 1, ... in
//    the order of their smallest particle index (deterministic).
//  - Contact points (Table 2): total = pairs in physical contact or holding a neck;
//    sintered = pairs whose neck survives; physical-only = total - sintered.
//  - Mean bonds per particle (Table 3: "the number of neighbour particles sintered to a
//    particle, per particle, in agglomerates of 3 to 100 particles"): over all
//    particles of the true agglomerates of size in [3, 100], the mean number of surviving
//    necks a particle has, i.e. sum(2 E_a) / sum(N_a) pooled over those agglomerates.
//  - Size distributions (Fig. 8): per agglomerate size s, the number of agglomerates of
//    that size, the cumulative oversize number (agglomerates of size >= s) and its
//    fraction, and the cumulative oversize mass fraction (mass in agglomerates of size
//    >= s over the mass of all agglomerates counted).
// Particle–wall contacts are not edges (the wall is not a particle).
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

namespace fbvv::analysis {

/// One particle–particle contact at the instant of analysis.
struct ContactEdge {
  std::size_t i = 0;
  std::size_t j = 0;
  bool in_contact = false;     ///< physical contact (overlap > 0)
  bool has_neck = false;       ///< a sintered neck holds the pair
  bool neck_survives = false;  ///< the neck survives the rebound criterion (F_rep < F_c)
};

struct Agglomerate {
  std::size_t label = 0;
  std::size_t size = 0;   ///< number of primary particles
  double mass = 0;        ///< [kg]
  std::size_t bonds = 0;  ///< edges of the graph inside the component
  std::size_t first_particle = 0;
};

/// One row of the size distribution.
struct SizeClass {
  std::size_t size = 0;                   ///< particles per agglomerate
  std::size_t count = 0;                  ///< agglomerates of exactly this size
  double mass = 0;                        ///< their total mass [kg]
  std::size_t cumulative_count = 0;       ///< agglomerates of size >= this
  double cumulative_number_fraction = 0;  ///< cumulative_count / number of agglomerates
  double cumulative_mass_fraction = 0;    ///< mass in agglomerates of size >= this / their total
};

struct ComponentAnalysis {
  std::vector<std::size_t> label_of_particle;  ///< component label of every particle
  std::vector<Agglomerate> components;         ///< every component (singletons too), by label
  std::size_t agglomerate_count = 0;           ///< components with size >= min_size
  std::size_t particles_in_agglomerates = 0;
  std::size_t largest_size = 0;
  double mean_size = 0;                      ///< number-mean size of the agglomerates
  std::vector<SizeClass> size_distribution;  ///< increasing size, agglomerates only
};

struct ContactPointCounts {
  std::size_t total = 0;          ///< physical contact or neck
  std::size_t sintered = 0;       ///< surviving neck
  std::size_t physical_only = 0;  ///< total - sintered
  double physical_fraction = 0;   ///< physical_only / total (0 if no contact)
};

struct AgglomerateOptions {
  std::size_t min_size = 2;        ///< smallest component counted as an agglomerate
  std::size_t bonds_min_size = 3;  ///< Table 3 size window
  std::size_t bonds_max_size = 100;
};

struct AgglomerateAnalysis {
  ComponentAnalysis true_agglomerates;
  ComponentAnalysis superficial_agglomerates;
  ContactPointCounts contact_points;
  double mean_bonds_per_particle = 0;      ///< Table 3 definition (0 if no such agglomerate)
  std::size_t bonds_window_particles = 0;  ///< particles in true agglomerates of 3..100
  std::size_t bonds_window_agglomerates = 0;
};

/// Connected components of the graph of N particles whose edges are the listed pairs
/// (union–find; labels by smallest member). Throws fbvv::InputError for an index >= N,
/// a self-contact, a repeated pair, or a mass array of the wrong size.
ComponentAnalysis connected_components(
    std::size_t particle_count, const std::vector<double>& masses,
    const std::vector<std::pair<std::size_t, std::size_t>>& edges, std::size_t min_size = 2);

/// True and superficial agglomerates, contact-point counts and the Table 3 bond number.
/// masses: one per particle [kg].
AgglomerateAnalysis analyse_agglomerates(std::size_t particle_count,
                                         const std::vector<double>& masses,
                                         const std::vector<ContactEdge>& contacts,
                                         const AgglomerateOptions& options = {});

}  // namespace fbvv::analysis
