// Linked-cell construction of the Verlet neighbour list and history transfer
// (see neighbor_list.hpp).
#include "solver/dem/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <omp.h>

#include "common/error.hpp"

namespace fbvv::dem {

void NeighborList::clear() {
  offset_.clear();
  partner_.clear();
  owner_.clear();
  state_.clear();
  t_offset_.clear();
  transposed_.clear();
  build_position_.clear();
}

void NeighborList::remove_particles(const std::vector<std::uint8_t>& keep) {
  const std::size_t n = keep.size();
  if (offset_.size() != n + 1) {  // no rows yet (or stale): nothing to carry over
    clear();
    return;
  }
  std::vector<std::uint32_t> new_index(n, 0);
  std::uint32_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) new_index[i] = keep[i] ? kept++ : kept;
  std::vector<std::uint32_t> offset(kept + 1, 0), partner;
  std::vector<PairState> state;
  std::vector<Vec3> position;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    for (std::uint32_t a = offset_[i]; a < offset_[i + 1]; ++a)
      if (keep[partner_[a]]) {  // renumbering is monotone: the row stays sorted
        partner.push_back(new_index[partner_[a]]);
        state.push_back(state_[a]);
      }
    offset[new_index[i] + 1] = static_cast<std::uint32_t>(partner.size());
    position.push_back(build_position_[i]);
  }
  offset_.swap(offset);
  partner_.swap(partner);
  state_.swap(state);
  build_position_.swap(position);
  owner_.clear();
  t_offset_.clear();
  transposed_.clear();
}

bool NeighborList::needs_rebuild(const ParticleStore& p, const PeriodicBox& box) const {
  if (build_position_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (box.separation(build_position_[i], p.position[i]).squaredNorm() > limit2) return true;
  return false;
}

void NeighborList::build(const ParticleStore& p, const PeriodicBox& box,
                         const NeighborListSettings& s) {
  const std::size_t n = p.size();
  skin_ = s.skin;
  ++rebuilds_;
  double r_max = 0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double cutoff = 2 * r_max + s.interaction_range + s.skin;

  // Grid: cells at least `cutoff` wide, clamped at non-periodic edges.
  std::array<int, 3> nc{1, 1, 1};
  const Vec3 len = box.length();
  for (int k = 0; k < 3; ++k) {
    if (k == 2 && s.dimension == 2) break;
    if (box.periodic[k] && len[k] < 2 * cutoff)
      throw InputError("domain: periodic length in direction " + std::to_string(k) + " (" +
                       std::to_string(len[k]) +
                       " m) must be at least twice the interaction "
                       "cut-off (" +
                       std::to_string(cutoff) + " m)");
    nc[k] = std::max(1, static_cast<int>(std::floor(len[k] / cutoff)));
  }
  // A sparse system in a large box must not allocate a huge empty grid: coarsen
  // until there are at most a few cells per particle (cells only get wider, so the
  // search stays correct).
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  while (static_cast<double>(nc[0]) * nc[1] * nc[2] > max_cells) {
    const int k = nc[0] >= nc[1] && nc[0] >= nc[2] ? 0 : (nc[1] >= nc[2] ? 1 : 2);
    nc[k] = std::max(1, nc[k] / 2);
  }
  const Vec3 cell_size(len[0] / nc[0], len[1] / nc[1], s.dimension == 2 ? 1.0 : len[2] / nc[2]);
  auto cell_coord = [&](const Vec3& x, int k) {
    if (nc[k] == 1) return 0;
    // Clamped as a double: a particle far outside the box must not overflow the int.
    const double c = std::floor((x[k] - box.min[k]) / cell_size[k]);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nc[k] - 1)));
  };
  auto cell_index = [&](int cx, int cy, int cz) { return (cz * nc[1] + cy) * nc[0] + cx; };
  const std::size_t n_cells = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];

  // Counting sort of particles into cells (ascending particle index within a cell).
  cell_of_.resize(n);
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    cell_of_[i] = cell_index(cell_coord(x, 0), cell_coord(x, 1), cell_coord(x, 2));
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_particles_[fill[cell_of_[i]]++] = i;
  }

  // Rows are searched cell by cell, so each cell's stencil is set up once and the
  // particles searched one after the other are neighbours in space. Cells are shared
  // out among the threads; each thread writes its rows into its own scratch buffer,
  // and the rows are then copied into CSR order by particle index, so the list is
  // the same for any number of threads.
  const bool had_rows = offset_.size() == n + 1;
  row_start_.resize(n);
  row_length_.resize(n);
  row_buffer_.resize(n);
  const bool parallel = n >= s.parallel_threshold;
  const int n_buffers = parallel ? omp_get_max_threads() : 1;
  if (static_cast<int>(scratch_partner_.size()) < n_buffers) scratch_partner_.resize(n_buffers);
  const auto n_cells_signed = static_cast<std::ptrdiff_t>(n_cells);
#pragma omp parallel num_threads(n_buffers) if (parallel)
  {
    const int buffer = omp_get_thread_num();
    std::vector<std::uint32_t>& scratch = scratch_partner_[buffer];
    scratch.clear();
    std::vector<int> stencil;
#pragma omp for schedule(static)
    for (std::ptrdiff_t own = 0; own < n_cells_signed; ++own) {
      const int own_cell = static_cast<int>(own);
      if (cell_start_[own_cell] == cell_start_[own_cell + 1]) continue;
      const int own_coord[3] = {own_cell % nc[0], (own_cell / nc[0]) % nc[1],
                                own_cell / (nc[0] * nc[1])};
      // Neighbouring cells: per direction the coordinates -1, 0, +1 away, wrapped
      // where periodic and deduplicated (with two cells in a periodic direction
      // -1 and +1 are the same cell); the stencil is their product.
      std::array<std::array<int, 3>, 3> near{};
      std::array<int, 3> n_near{};
      for (int k = 0; k < 3; ++k)
        for (int d = -1; d <= 1; ++d) {
          int c = own_coord[k] + d;
          if (c < 0 || c >= nc[k]) {
            if (!box.periodic[k] || nc[k] == 1) continue;
            c = (c + nc[k]) % nc[k];
          }
          if (std::find(near[k].begin(), near[k].begin() + n_near[k], c) ==
              near[k].begin() + n_near[k])
            near[k][n_near[k]++] = c;
        }
      stencil.clear();
      for (int a = 0; a < n_near[2]; ++a)
        for (int b = 0; b < n_near[1]; ++b)
          for (int c = 0; c < n_near[0]; ++c)
            stencil.push_back(cell_index(near[0][c], near[1][b], near[2][a]));

      for (std::uint32_t t = cell_start_[own_cell]; t < cell_start_[own_cell + 1]; ++t) {
        const std::uint32_t i = cell_particles_[t];
        const Vec3& xi = p.position[i];
        const std::size_t begin = scratch.size();
        for (int c : stencil)
          for (std::uint32_t u = cell_start_[c]; u < cell_start_[c + 1]; ++u) {
            const std::uint32_t j = cell_particles_[u];
            if (j <= i) continue;
            const double reach = p.radius[i] + p.radius[j] + s.interaction_range + s.skin;
            if (box.separation(xi, p.position[j]).squaredNorm() < reach * reach)
              scratch.push_back(j);
          }
        // Pairs whose history is active (touching, or held by a sintering neck at
        // any separation) stay in the list even beyond the search reach.
        if (had_rows)
          for (std::uint32_t a = offset_[i]; a < offset_[i + 1]; ++a)
            if (state_[a].active()) scratch.push_back(partner_[a]);
        const auto row = scratch.begin() + static_cast<std::ptrdiff_t>(begin);
        std::sort(row, scratch.end());
        scratch.erase(std::unique(row, scratch.end()), scratch.end());
        row_start_[i] = static_cast<std::uint32_t>(begin);
        row_length_[i] = static_cast<std::uint32_t>(scratch.size() - begin);
        row_buffer_[i] = static_cast<std::uint16_t>(buffer);
      }
    }
  }
  new_offset_.resize(n + 1);
  new_offset_[0] = 0;
  for (std::size_t i = 0; i < n; ++i) new_offset_[i + 1] = new_offset_[i] + row_length_[i];
  new_partner_.resize(new_offset_[n]);
  const auto n_signed = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::ptrdiff_t i = 0; i < n_signed; ++i)
    std::copy_n(scratch_partner_[row_buffer_[i]].begin() + row_start_[i], row_length_[i],
                new_partner_.begin() + new_offset_[i]);

  // Carry history over: merge old and new rows (both sorted by partner).
  new_state_.assign(new_partner_.size(), PairState{});
  if (had_rows) {
#pragma omp parallel for schedule(static) if (parallel)
    for (std::ptrdiff_t i = 0; i < n_signed; ++i) {
      std::uint32_t a = offset_[i], a_end = offset_[i + 1];
      std::uint32_t b = new_offset_[i], b_end = new_offset_[i + 1];
      while (a < a_end && b < b_end) {
        if (partner_[a] < new_partner_[b]) {
          ++a;
        } else if (partner_[a] > new_partner_[b]) {
          ++b;
        } else {
          new_state_[b++] = state_[a++];
        }
      }
    }
  }
  offset_.swap(new_offset_);
  partner_.swap(new_partner_);
  state_.swap(new_state_);

  owner_.resize(partner_.size());
#pragma omp parallel for schedule(static) if (parallel)
  for (std::ptrdiff_t i = 0; i < n_signed; ++i)
    for (std::uint32_t k = offset_[i]; k < offset_[i + 1]; ++k) owner_[k] = i;

  // Transposed index: entries grouped by partner, ascending k within each group.
  t_offset_.assign(n + 1, 0);
  for (std::uint32_t j : partner_) ++t_offset_[j + 1];
  for (std::size_t j = 0; j < n; ++j) t_offset_[j + 1] += t_offset_[j];
  transposed_.resize(partner_.size());
  {
    std::vector<std::uint32_t> fill(t_offset_.begin(), t_offset_.end() - 1);
    for (std::size_t k = 0; k < partner_.size(); ++k) transposed_[fill[partner_[k]]++] = k;
  }
  build_position_ = p.position;
}

}  // namespace fbvv::dem
