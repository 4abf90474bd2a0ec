// Linked-cell construction of the Verlet neighbour list and history transfer
// (see neighbor_list.hpp).
#include "solver/dem/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "solver/core/error.hpp"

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
    int c = static_cast<int>(std::floor((x[k] - box.min[k]) / cell_size[k]));
    return std::clamp(c, 0, nc[k] - 1);
  };
  auto cell_index = [&](int cx, int cy, int cz) { return (cz * nc[1] + cy) * nc[0] + cx; };
  const std::size_t n_cells = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];

  // Counting sort of particles into cells.
  std::vector<std::uint32_t> particle_cell(n);
  cell_start_.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    particle_cell[i] = cell_index(cell_coord(x, 0), cell_coord(x, 1), cell_coord(x, 2));
    ++cell_start_[particle_cell[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_particles_[fill[particle_cell[i]]++] = i;
  }

  // Candidate pairs from the neighbouring cells (deduplicated: with few cells in a
  // periodic direction several offsets map to the same cell).
  const bool had_rows = offset_.size() == n + 1;
  new_offset_.assign(n + 1, 0);
  new_partner_.clear();
  std::vector<std::uint32_t> row;
  std::vector<int> neighbour_cells;
  int last_cell = -1;  // consecutive particles often share a cell: reuse its stencil
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& xi = p.position[i];
    const int cx = cell_coord(xi, 0), cy = cell_coord(xi, 1), cz = cell_coord(xi, 2);
    const int own_cell = cell_index(cx, cy, cz);
    if (own_cell != last_cell) {
      last_cell = own_cell;
      neighbour_cells.clear();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            int c[3] = {cx + dx, cy + dy, cz + dz};
            bool inside = true;
            for (int k = 0; k < 3; ++k) {
              if (c[k] >= 0 && c[k] < nc[k]) continue;
              if (box.periodic[k] && nc[k] > 1)
                c[k] = (c[k] + nc[k]) % nc[k];
              else
                inside = false;
            }
            if (inside) neighbour_cells.push_back(cell_index(c[0], c[1], c[2]));
          }
      std::sort(neighbour_cells.begin(), neighbour_cells.end());
      neighbour_cells.erase(std::unique(neighbour_cells.begin(), neighbour_cells.end()),
                            neighbour_cells.end());
    }
    row.clear();
    for (int c : neighbour_cells)
      for (std::uint32_t t = cell_start_[c]; t < cell_start_[c + 1]; ++t) {
        const std::uint32_t j = cell_particles_[t];
        if (j <= i) continue;
        const double reach = p.radius[i] + p.radius[j] + s.interaction_range + s.skin;
        if (box.separation(xi, p.position[j]).squaredNorm() < reach * reach) row.push_back(j);
      }
    // Pairs whose history is active (touching, or held by a sintering neck at any
    // separation) stay in the list even beyond the search reach.
    if (had_rows)
      for (std::uint32_t a = offset_[i]; a < offset_[i + 1]; ++a)
        if (state_[a].active()) row.push_back(partner_[a]);
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    new_partner_.insert(new_partner_.end(), row.begin(), row.end());
    new_offset_[i + 1] = static_cast<std::uint32_t>(new_partner_.size());
  }

  // Carry history over: merge old and new rows (both sorted by partner).
  new_state_.assign(new_partner_.size(), PairState{});
  if (had_rows) {
    for (std::size_t i = 0; i < n; ++i) {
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
  for (std::size_t i = 0; i < n; ++i)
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
