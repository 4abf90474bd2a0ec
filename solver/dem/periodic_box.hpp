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
        d[k] -= l * nearest_image_shift(d[k] / l);
      }
    return d;
  }

  /// nearbyint(q) (round half to even) without the library call for |q| < 1.5, where
  /// every separation of two particles in the box lies: 0 for |q| <= 0.5, +-1 for
  /// 0.5 < |q| < 1.5. Exactly the same value, so the same separation to the bit.
  static double nearest_image_shift(double q) {
    const double m = std::abs(q);
    if (m <= 0.5) return 0.0 * q;  // nearbyint keeps the sign of zero
    if (m < 1.5) return q > 0 ? 1.0 : -1.0;
    return std::nearbyint(q);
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
