// Agglomerate analysis of one instant of a DEM run (Kuwagi 2000 §2.3.4, Eq. 21-28,
// Tables 2-3, Fig. 8; docs/physics-sintering.md "Agglomerates in run output").
// From the DemSystem at the end of a step (forces of that step evaluated) every
// particle pair that touches or holds a neck, and every such particle–wall pair, is
// sampled: overlap x_0, normal approach rate v_0 = (v_i - v_j).n, the load sum F_0 of
// all other forces (analysis::pair_compressive_force on the particles' total force
// minus this contact's force, plus this contact's own van der Waals attraction, which
// is a load and not part of the spring–dashpot of K21), the neck radius, its area
// sum A = n_c pi x^2 and strength F_c = sigma_neck sum A (K8, K16-18). The rebound
// criterion (K21-K28; paper approximation by default, exact option) decides whether
// each neck survives; analysis::analyse_agglomerates then gives the true and
// superficial agglomerates, the contact-point counts and the Table 3 bond number.
#pragma once
#include <cstddef>
#include <vector>

#include "solver/analysis/agglomerates.hpp"
#include "solver/analysis/rebound_criterion.hpp"
#include "solver/dem/dem_system.hpp"

namespace fbvv::sim {

struct AgglomerateSnapshotOptions {
  analysis::ReboundMethod method = analysis::ReboundMethod::paper;
  analysis::AgglomerateOptions agglomerates;
};

/// One sampled contact: a particle pair (i, j) or particle i and wall j.
struct SnapshotContact {
  std::size_t i = 0;
  std::size_t j = 0;  ///< partner particle, or the wall index when `wall`
  bool wall = false;
  bool in_contact = false;       ///< overlap > 0
  bool has_neck = false;         ///< a neck holds the pair (NeckState::bonded)
  bool neck_survives = false;    ///< the neck survives the rebound criterion
  bool overdamped = false;       ///< eta >= 2 sqrt(m* k): F_rep taken as max(k x_0, sum F_0)
  double overlap = 0;            ///< x_0 [m]
  double approach_velocity = 0;  ///< v_0 [m/s], > 0 approaching
  double compressive_force = 0;  ///< sum F_0 [N], > 0 pushes the pair together
  double neck_radius = 0;        ///< x of one micro-contact [m]
  double neck_area = 0;          ///< sum A [m^2]
  double strength = 0;           ///< F_c = sigma_neck sum A [N]
  double repulsion_force = 0;    ///< F_rep (K28) [N]; 0 without a neck
};

struct AgglomerateSnapshot {
  double time = 0;                             ///< [s]
  std::size_t min_size = 2;                    ///< smallest agglomerate counted
  std::vector<SnapshotContact> contacts;       ///< particle pairs
  std::vector<SnapshotContact> wall_contacts;  ///< particle–wall pairs
  analysis::AgglomerateAnalysis analysis;      ///< Tables 2-3, Fig. 8 (particle graph)
  std::size_t necks = 0;                       ///< particle pairs holding a neck
  std::size_t necks_broken = 0;                ///< of those, failing the rebound criterion
  double mean_neck_area = 0;                   ///< over surviving particle necks [m^2] (0: none)
  std::size_t wall_contact_total = 0;          ///< particle–wall pairs touching or bonded
  std::size_t wall_contact_sintered = 0;       ///< with a surviving neck
  std::size_t overdamped_contacts = 0;         ///< necks where K21 does not oscillate
  /// Particles whose true component (a single particle included) holds at least one
  /// surviving wall neck, and their fraction of all particles.
  std::size_t wall_attached_particles = 0;
  double wall_attached_fraction = 0;
};

/// Samples the contacts of `sys` (whose laws are `laws`, the variant the system was
/// built with) and runs the agglomerate analysis. Laws without necks (linear,
/// Hertz–Mindlin) give physical contacts only.
AgglomerateSnapshot analyse_agglomerate_snapshot(const dem::DemSystem& sys,
                                                 const dem::ContactLaws& laws,
                                                 const AgglomerateSnapshotOptions& options = {});

/// Per-particle true-agglomerate label for snapshots: agglomerates (size >= min_size)
/// numbered 0, 1, ... by their smallest particle index; -1 for the other particles.
std::vector<int> true_agglomerate_labels(const AgglomerateSnapshot& s);

}  // namespace fbvv::sim
