// Walls and their per-particle contact history. A wall is an infinite plane with a unit
// normal pointing into the domain, or the inside of a cone frustum / cylinder
// (solver/core/frustum_surface.hpp: the exact nearest point, the normal varying from
// particle to particle); either may translate rigidly.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "solver/core/frustum_surface.hpp"
#include "solver/core/vec.hpp"
#include "solver/laws/pair_state.hpp"

namespace fbvv::dem {

struct Wall {
  std::string name;
  Vec3 point = Vec3::Zero();     ///< a point of the plane at t = 0 [m]
  Vec3 normal = Vec3::UnitY();   ///< unit normal into the domain
  Vec3 velocity = Vec3::Zero();  ///< rigid translation [m/s]
  /// Set: the wall is the inside of this frustum or cylinder (point and normal unused).
  std::optional<FrustumSurface> frustum = std::nullopt;

  /// Signed distance of x from the wall at time t [m] (> 0 on the particles' side).
  double distance(const Vec3& x, double t) const {
    if (frustum) return frustum->nearest(x, velocity * t).distance;
    return (x - point - velocity * t).dot(normal);
  }
  /// Signed distance and the normal into the domain at the nearest point of the wall.
  WallPoint nearest(const Vec3& x, double t) const {
    if (frustum) return frustum->nearest(x, velocity * t);
    return {(x - point - velocity * t).dot(normal), normal};
  }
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
