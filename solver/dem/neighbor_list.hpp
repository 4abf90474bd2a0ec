// Verlet neighbour list built with a linked-cell grid, and the contact table that
// lives alongside it.
//
// The list is a half list in CSR form: for particle i, partners j > i with
// |x_j - x_i| < R_i + R_j + range + skin, plus the pairs whose history is active()
// (e.g. bonded by a sintering neck, at any separation), sorted by j. Per-pair history
// (PairState) is stored at the same index as the list entry, so the force loop
// reads it without any look-up; on rebuild the history of pairs present in both
// lists is carried over by a merge of the two sorted rows (no hashing).
// A transposed index (for each j, the entries k with partner j, ascending) lets the
// forces be gathered per particle in a fixed order: results do not depend on the
// thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/dem/particle_store.hpp"
#include "solver/dem/periodic_box.hpp"
#include "solver/laws/pair_state.hpp"

namespace fbvv::dem {

struct NeighborListSettings {
  double skin = 0;  ///< extra search distance [m]; rebuild when any particle moved skin/2
  double interaction_range = 0;  ///< largest surface gap at which a law acts [m] (0: contact only)
  int dimension = 3;
  std::size_t parallel_threshold = 2000;  ///< particles from which the build uses threads
};

class NeighborList {
 public:
  /// Rebuilds the list from current positions, carrying history over.
  void build(const ParticleStore& p, const PeriodicBox& box, const NeighborListSettings& s);

  /// Records the positions of the last build; true once some particle has moved
  /// more than skin/2 since then (the Verlet skin criterion).
  bool needs_rebuild(const ParticleStore& p, const PeriodicBox& box) const;

  std::size_t pair_count() const { return partner_.size(); }
  std::size_t rebuild_count() const { return rebuilds_; }

  /// Row of particle i: entries [row_begin(i), row_begin(i+1)).
  std::uint32_t row_begin(std::size_t i) const { return offset_[i]; }
  std::uint32_t partner(std::size_t k) const { return partner_[k]; }
  PairState& state(std::size_t k) { return state_[k]; }
  const PairState& state(std::size_t k) const { return state_[k]; }

  /// Entries k whose partner is particle j: transposed_[t_offset_[j] .. t_offset_[j+1]).
  std::uint32_t transposed_begin(std::size_t j) const { return t_offset_[j]; }
  std::uint32_t transposed_entry(std::size_t t) const { return transposed_[t]; }

  /// Particle index of the row owning entry k (the "i" of the pair).
  std::uint32_t owner(std::size_t k) const { return owner_[k]; }

  /// Drops all history (after particles were reordered the rows no longer match).
  void clear();

  /// Drops the particles with keep[i] == 0 and their pairs; the others are renumbered
  /// in order (as ParticleStore::select with the kept indices) and keep their rows and
  /// history. Only the rows and history survive: call build() next.
  void remove_particles(const std::vector<std::uint8_t>& keep);

 private:
  std::vector<std::uint32_t> offset_;   // N + 1
  std::vector<std::uint32_t> partner_;  // pairs
  std::vector<std::uint32_t> owner_;    // pairs
  std::vector<PairState> state_;        // pairs
  std::vector<std::uint32_t> t_offset_;
  std::vector<std::uint32_t> transposed_;
  std::vector<Vec3> build_position_;
  double skin_ = 0;
  std::size_t rebuilds_ = 0;

  // Linked-cell scratch (kept to avoid reallocation).
  std::vector<std::uint32_t> cell_of_;  // cell of each particle
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_particles_;
  std::vector<std::uint32_t> row_start_, row_length_;        // rows in scratch_partner_
  std::vector<std::uint16_t> row_buffer_;                    // which thread's buffer holds the row
  std::vector<std::vector<std::uint32_t>> scratch_partner_;  // per thread, rows in cell order
  std::vector<std::uint32_t> new_offset_, new_partner_;
  std::vector<PairState> new_state_;
};

}  // namespace fbvv::dem
