// Finds overlapping spheres among the explicit particles of a case, in O(N) with a
// cell list (cells at least one largest diameter wide, so every touching pair is in
// neighbouring cells), honouring periodic directions by the minimum image.
#pragma once
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "solver/core/vec.hpp"

namespace fbvv::io {

struct OverlapQuery {
  std::vector<Vec3> position;  ///< centres, inside [box_min, box_max] [m]
  std::vector<double> radius;  ///< [m] > 0
  Vec3 box_min = Vec3::Zero();
  Vec3 box_max = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};
  /// Pairs closer than (1 - relative_tolerance)(r_i + r_j) overlap; touching
  /// spheres (a lattice written in decimal) do not.
  double relative_tolerance = 1e-9;
};

/// The overlapping pair (i, j), i < j, with the smallest i and then the smallest j;
/// nullopt if none overlap.
std::optional<std::pair<std::size_t, std::size_t>> find_overlapping_pair(const OverlapQuery& q);

}  // namespace fbvv::io
