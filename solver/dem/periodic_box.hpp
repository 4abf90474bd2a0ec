// The simulation box: bounds and periodic directions; minimum-image separation.
#pragma once
#include <array>
#include <cmath>

#include "solver/core/vec.hpp"

namespace fbvv::dem {

struct PeriodicBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};

  Vec3 length() const { return max - min; }
  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }

  /// Separation b - a, shortest image in periodic directions.
  Vec3 separation(const Vec3& a, const Vec3& b) const {
    Vec3 d = b - a;
    for (int k = 0; k < 3; ++k)
      if (periodic[k]) {
        const double l = max[k] - min[k];
        d[k] -= l * std::nearbyint(d[k] / l);
      }
    return d;
  }

  /// Maps a position back into the box in periodic directions.
  void wrap(Vec3& x) const {
    for (int k = 0; k < 3; ++k)
      if (periodic[k]) {
        const double l = max[k] - min[k];
        if (x[k] < min[k] || x[k] >= max[k]) x[k] -= l * std::floor((x[k] - min[k]) / l);
      }
  }
};

}  // namespace fbvv::dem
