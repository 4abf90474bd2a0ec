// The DEM system: particles, walls, neighbour list with contact history, the contact
// laws of one registered law unit (solver/laws/registry.hpp), and the time integrator
// (Kuwagi 2000 Eq. 3–4). The force loop is one body for every law: the unit decides
// which pairs act and what force they carry.
//
// Integrator: velocity Verlet (kick–drift–kick), second order for translation and
// rotation. Dashpots depend on velocity, so the force at t_{n+1} is evaluated with
// the predicted velocity v* = v_{n+1/2} + (dt/2) a_n = v_{n+1} + O(dt^2), which
// keeps the scheme second order; tangential springs integrate the mid-step relative
// velocity v_{n+1/2}, consistent with the drift.
//
// 2D (dimension 2) is one particle layer in the x–y plane: z forces, and x/y
// torques, are zeroed, and the integrator moves only x, y and rotates only about z
// (velocities set from outside are brought into the plane by invalidate()).
#pragma once
#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "solver/contact/contact_geometry.hpp"
#include "solver/core/thread_budget.hpp"
#include "solver/dem/domain_exit.hpp"
#include "solver/dem/neighbor_list.hpp"
#include "solver/dem/pair_table.hpp"
#include "solver/dem/particle_store.hpp"
#include "solver/dem/periodic_box.hpp"
#include "solver/dem/walls.hpp"
#include "solver/laws/registry.hpp"

namespace fbvv::dem {

struct DemSettings {
  int dimension = 3;
  double time_step = 1e-6;      ///< [s]
  Vec3 gravity = Vec3::Zero();  ///< [m/s^2]
  PeriodicBox box;
  double skin = 0;  ///< neighbour skin [m]; <= 0: 0.2 x smallest radius
  /// Tangential-force lever arm: R_i (false) or R_i - delta/2 to the contact point (true).
  bool torque_arm_to_contact_point = false;
  /// "particle" reading of K37: damp with the particle mass instead of m*.
  bool damping_uses_particle_mass = false;
  /// Faces of the box where escaping particles are removed; an escape through any
  /// other non-periodic face stops the run (ParticleLeftDomain).
  OutletFaces outlets;
  int threads = 0;  ///< the most OpenMP threads; 0: the OpenMP default
  /// Use fewer threads while other programs keep the cores busy (ThreadBudget);
  /// false keeps `threads` fixed (benchmarks). Results do not depend on it.
  bool adaptive_threads = true;
  /// Loops over fewer particles (or pairs) than this run on one thread: a parallel
  /// region costs more than the work. Results do not depend on it.
  std::ptrdiff_t parallel_threshold = 2000;
};

/// Contact force of one list entry at the last evaluation (for diagnostics).
struct PairForce {
  Vec3 force = Vec3::Zero();       ///< on the row particle i [N]
  Vec3 n_cross_ft = Vec3::Zero();  ///< n x F_t: torque per unit lever arm [N]
  double overlap = 0;              ///< [m], 0 when not touching
  double normal_force = 0;         ///< signed, > 0 repulsive [N]
};

struct EnergyBreakdown {
  double translational = 0;  ///< sum m v^2 / 2 [J]
  double rotational = 0;     ///< sum I w^2 / 2 [J]
  double elastic = 0;        ///< springs of all contacts [J]
  double gravitational = 0;  ///< - sum m g.x [J]
  double total() const { return translational + rotational + elastic + gravitational; }
};

class DemSystem {
 public:
  DemSystem(ParticleStore particles, std::vector<Wall> walls, ContactLaws laws,
            DemSettings settings);

  /// Advances one time step. Throws fbvv::ParticleDivergence, naming the particle and
  /// the time, as soon as a position becomes non-finite, and ParticleLeftDomain when a
  /// particle has left the box through a face that is not an outlet (checked at each
  /// neighbour build).
  void step();
  /// Advances n steps.
  void advance(std::size_t n_steps);

  double time() const { return time_; }
  std::size_t step_count() const { return steps_; }
  const DemSettings& settings() const { return settings_; }
  const ParticleStore& particles() const { return particles_; }
  /// Mutable access (coupling sets external forces; tests set states). Call
  /// invalidate() after changing positions or the particle set.
  ParticleStore& particles() { return particles_; }
  void invalidate();
  const NeighborList& neighbors() const { return neighbors_; }
  const WallSet& walls() const { return walls_; }
  /// The contact laws the system runs.
  const ContactLaws& laws() const { return laws_; }
  const PairForce& pair_force(std::size_t k) const { return pair_force_[k]; }
  const PairForce& wall_force(std::size_t w, std::size_t i) const {
    return wall_force_[w * particles_.size() + i];
  }
  /// Total contact force wall w exerts on the particles at the last force evaluation
  /// (the sum of wall_force(w, i).force over the particles) [N].
  const Vec3& wall_load(std::size_t w) const { return wall_load_[w]; }
  /// Particles checked against wall w until the next neighbour build (ascending).
  const std::vector<std::uint32_t>& wall_candidates(std::size_t w) const {
    return wall_candidates_[w];
  }

  EnergyBreakdown energy() const;
  Vec3 linear_momentum() const;
  /// Total angular momentum about the origin, sum m x × v + I w [kg m^2/s].
  Vec3 angular_momentum() const;
  /// Number of touching particle pairs and particle–wall contacts.
  std::size_t contact_count() const;
  /// OpenMP threads the steps use now (at most settings().threads; fewer on a busy
  /// machine unless adaptive_threads is off).
  int threads() const { return thread_budget_.threads(); }
  /// Particles removed at outlets so far, in the order found.
  const std::vector<DomainExitEvent>& outlet_exits() const { return outlet_exits_; }

 private:
  /// Forces at the current state; history (tangential springs) advances by spring_dt
  /// (0 for the evaluation of an initial state).
  template <class Model>
  void compute_forces(const LawPair<Model>& laws, double spring_dt);
  template <class Model>
  double elastic_energy(const LawPair<Model>& laws) const;
  /// The law's per-type-pair constants, rebuilt when the particle types changed.
  template <class Unit>
  const PairTable<Unit>& pair_table(const LawPair<typename Unit::Model>& laws);
  /// Groups the particles by (radius, mass, fixed); none past kMaxParticleTypes.
  void assign_particle_types();
  laws::PairMasses pair_masses(std::size_t i, std::size_t j) const;
  void compute_forces(double spring_dt);
  template <int kDim>
  double kick_drift(double h, double dt);  ///< returns the largest displacement^2
  /// Throws ParticleDivergence for the first particle with a non-finite position.
  [[noreturn]] void report_divergence() const;
  template <int kDim>
  void kick(double h);
  /// 2D: zeroes the z velocity and the x, y angular velocities (and their predictions).
  void freeze_out_of_plane();
  void ensure_neighbors();
  /// Before a neighbour build: removes particles beyond an outlet face, throws for one
  /// beyond any other non-periodic face.
  void handle_domain_exits();
  void build_wall_candidates();
  contact::ContactGeometry pair_geometry(std::size_t i, std::size_t j, const Vec3& d,
                                         double dist) const;
  contact::ContactGeometry pair_geometry(std::size_t i, std::size_t j, const Vec3& d, double dist,
                                         const laws::PairMasses& pm) const;
  contact::ContactGeometry wall_geometry(std::size_t i, const Wall& w, const WallPoint& at) const;

  ParticleStore particles_;
  WallSet walls_;
  ContactLaws laws_;
  DemSettings settings_;
  NeighborList neighbors_;
  NeighborListSettings list_settings_;
  std::vector<PairForce> pair_force_;
  /// 1 where pair_force_[k] may be non-zero (overlap != 0) or the pair's history is
  /// active(); 0 guarantees a zero force and an inactive history.
  std::vector<std::uint8_t> pair_acting_;
  std::vector<PairForce> wall_force_;
  std::vector<Vec3> wall_load_;  ///< per wall, the sum of its wall_force_ [N]
  /// Per wall, the particles that can touch it before the next neighbour build.
  std::vector<std::vector<std::uint32_t>> wall_candidates_;
  double wall_range_ = 0;           ///< largest particle–wall gap at which the wall law acts [m]
  std::vector<Vec3> displacement_;  ///< drift since the last neighbour build [m]
  double max_displacement2_ = INFINITY;  ///< max |displacement|^2; inf forces a build
  std::vector<DomainExitEvent> outlet_exits_;
  ThreadBudget thread_budget_;
  /// Up to this many particle types the law constants come from a table (64^2 pairs
  /// stay in cache); a continuous size distribution computes them per contact.
  static constexpr std::size_t kMaxParticleTypes = 64;
  std::vector<std::uint32_t> particle_type_;        ///< per particle
  std::vector<std::uint32_t> type_representative_;  ///< a particle of each type; empty: no table
  std::uint64_t type_generation_ = 0;
  laws::RegisteredLaws::Map<PairTable> tables_;
  double time_ = 0;
  std::size_t steps_ = 0;
};

}  // namespace fbvv::dem
