// Plane walls and their per-particle contact history. A wall is an infinite plane
// with a unit normal pointing into the domain; it may translate rigidly.
#pragma once
#include <string>
#include <vector>

#include "solver/core/vec.hpp"
#include "solver/laws/pair_state.hpp"

namespace fbvv::dem {

struct Wall {
  std::string name;
  Vec3 point = Vec3::Zero();     ///< a point of the plane at t = 0 [m]
  Vec3 normal = Vec3::UnitY();   ///< unit normal into the domain
  Vec3 velocity = Vec3::Zero();  ///< rigid translation [m/s]

  /// Signed distance of x from the plane at time t [m].
  double distance(const Vec3& x, double t) const { return (x - point - velocity * t).dot(normal); }
};

/// Walls plus the history of every particle–wall pair, indexed [wall * N + particle].
struct WallSet {
  std::vector<Wall> walls;
  std::vector<PairState> state;

  void resize_history(std::size_t n_particles) {
    state.assign(walls.size() * n_particles, PairState{});
  }
  /// Keeps the history of particles order[k] (old indices, of n_old) as new index k.
  void keep_particles(const std::vector<std::uint32_t>& order, std::size_t n_old) {
    std::vector<PairState> kept(walls.size() * order.size());
    for (std::size_t w = 0; w < walls.size(); ++w)
      for (std::size_t k = 0; k < order.size(); ++k)
        kept[w * order.size() + k] = state[w * n_old + order[k]];
    state.swap(kept);
  }
};

}  // namespace fbvv::dem
