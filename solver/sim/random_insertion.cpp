// Seeded random insertion (see random_insertion.hpp).
#include "solver/sim/random_insertion.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/error.hpp"
#include "solver/core/random.hpp"

namespace fbvv::sim {
namespace {
/// The class whose cumulative share (of `total`) first exceeds u * total; the last
/// class with a non-zero share when rounding leaves u at the top.
double draw_class(const std::vector<double>& diameters, const std::vector<double>& share,
                  double total, double u) {
  const double target = u * total;
  double acc = 0;
  std::size_t last = 0;
  for (std::size_t k = 0; k < share.size(); ++k) {
    if (share[k] <= 0) continue;
    acc += share[k];
    last = k;
    if (target < acc) return diameters[k];
  }
  return diameters[last];
}
}  // namespace

double draw_diameter(const io::RandomInsertion& s, Random& rng) {
  switch (s.distribution) {
    case io::SizeDistribution::constant:
      return s.diameter;
    case io::SizeDistribution::uniform:
      return rng.uniform(s.diameter_min, s.diameter_max);
    case io::SizeDistribution::gaussian: {
      const double lo = s.diameter_min > 0 ? s.diameter_min : 0.0;
      const double hi = s.diameter_max > 0 ? s.diameter_max : INFINITY;
      for (int attempt = 0; attempt < 10000; ++attempt) {
        const double d = s.diameter + s.diameter_std * rng.normal();
        if (d > lo && d < hi && d > 0) return d;
      }
      throw InputError(
          "particles.random: the Gaussian size distribution puts almost no "
          "probability inside [diameter_min, diameter_max]");
    }
    case io::SizeDistribution::discrete:
      return draw_class(s.class_diameters, s.class_fractions, 1.0, rng.uniform());
    case io::SizeDistribution::weight_fractions: {
      // By number: class k with probability (w_k/d_k^3) / sum_j (w_j/d_j^3).
      std::vector<double> weight(s.class_diameters.size());
      double sum = 0;
      for (std::size_t k = 0; k < weight.size(); ++k) {
        weight[k] = s.class_weight_fractions[k] / std::pow(s.class_diameters[k], 3);
        sum += weight[k];
      }
      return draw_class(s.class_diameters, weight, sum, rng.uniform());
    }
  }
  return s.diameter;
}

namespace {
/// Hash grid of placed spheres for overlap tests during insertion only.
class PlacementGrid {
 public:
  PlacementGrid(double cell, const dem::PeriodicBox& box) : box_(box) {
    // In periodic directions the cell width divides the period, so cell
    // coordinates wrap and spheres across the periodic face are found too.
    for (int k = 0; k < 3; ++k) {
      cell_[k] = cell;
      if (box.periodic[k]) {
        const double l = box.max[k] - box.min[k];
        wrap_[k] = std::max(1L, static_cast<long>(std::floor(l / cell)));
        cell_[k] = l / wrap_[k];
      }
    }
  }
  void add(const Vec3& x, double r) {
    spheres_.push_back({x, r});
    cells_[key(coord(x))].push_back(spheres_.size() - 1);
  }
  bool overlaps(const Vec3& x, double r) const {
    const auto c = coord(x);
    for (long dz = -2; dz <= 2; ++dz)
      for (long dy = -2; dy <= 2; ++dy)
        for (long dx = -2; dx <= 2; ++dx) {
          auto it = cells_.find(key(wrapped({c[0] + dx, c[1] + dy, c[2] + dz})));
          if (it == cells_.end()) continue;
          for (std::size_t s : it->second) {
            const double reach = r + spheres_[s].r;
            if (box_.separation(x, spheres_[s].x).squaredNorm() < reach * reach) return true;
          }
        }
    return false;
  }

 private:
  struct Sphere {
    Vec3 x;
    double r;
  };
  std::array<long, 3> coord(const Vec3& x) const {
    std::array<long, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = static_cast<long>(std::floor((x[k] - box_.min[k]) / cell_[k]));
    return wrapped(c);
  }
  std::array<long, 3> wrapped(std::array<long, 3> c) const {
    for (int k = 0; k < 3; ++k)
      if (wrap_[k] > 0) c[k] = ((c[k] % wrap_[k]) + wrap_[k]) % wrap_[k];
    return c;
  }
  static long long key(const std::array<long, 3>& c) {
    return (static_cast<long long>(c[0]) * 73856093LL) ^
           (static_cast<long long>(c[1]) * 19349663LL) ^
           (static_cast<long long>(c[2]) * 83492791LL);
  }
  dem::PeriodicBox box_;
  std::array<double, 3> cell_{};
  std::array<long, 3> wrap_{0, 0, 0};
  std::vector<Sphere> spheres_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

double largest_diameter(const io::RandomInsertion& s) {
  switch (s.distribution) {
    case io::SizeDistribution::constant:
      return s.diameter;
    case io::SizeDistribution::uniform:
      return s.diameter_max;
    case io::SizeDistribution::gaussian:
      return s.diameter_max > 0 ? s.diameter_max : s.diameter + 6 * s.diameter_std;
    case io::SizeDistribution::discrete:
    case io::SizeDistribution::weight_fractions:
      return *std::max_element(s.class_diameters.begin(), s.class_diameters.end());
  }
  return s.diameter;
}
}  // namespace

void insert_random_particles(const io::RandomInsertion& s, int dimension, double density,
                             std::uint64_t seed, const dem::PeriodicBox& box,
                             dem::ParticleStore& store, const std::vector<io::WallSpec>& walls) {
  auto inside_walls = [&walls](const Vec3& x, double r) {
    for (const auto& w : walls)
      if (w.distance(x) < r) return false;
    return true;
  };
  Random rng(seed);
  double d_max = largest_diameter(s);
  for (double r : store.radius) d_max = std::max(d_max, 2 * r);
  // Cells of half the largest diameter, searched +-2: every sphere that can touch
  // is within two cells.
  PlacementGrid grid(0.5 * d_max, box);
  for (std::size_t i = 0; i < store.size(); ++i) grid.add(store.position[i], store.radius[i]);
  for (std::size_t n = 0; n < s.count; ++n) {
    const double r = 0.5 * draw_diameter(s, rng);
    bool placed = false;
    for (std::size_t attempt = 0; attempt < s.max_attempts && !placed; ++attempt) {
      Vec3 x;
      for (int k = 0; k < 3; ++k) {
        const double lo = s.region_min[k] + (box.periodic[k] ? 0.0 : r);
        const double hi = s.region_max[k] - (box.periodic[k] ? 0.0 : r);
        x[k] = (k == 2 && dimension == 2) ? 0.5 * (s.region_min[k] + s.region_max[k])
                                          : rng.uniform(lo, std::max(lo, hi));
      }
      if (!inside_walls(x, r) || grid.overlaps(x, r)) continue;
      Vec3 v = s.velocity;
      for (int k = 0; k < dimension; ++k) v[k] += s.velocity_spread * rng.uniform(-1.0, 1.0);
      store.add(x, v, Vec3::Zero(), r, density, false);
      grid.add(x, r);
      placed = true;
    }
    if (!placed)
      throw InputError("particles.random.count: could place only " + std::to_string(n) + " of " +
                       std::to_string(s.count) + " particles without overlap in " +
                       std::to_string(s.max_attempts) +
                       " attempts each; enlarge region_min/region_max, lower count, or raise "
                       "max_attempts");
  }
}

}  // namespace fbvv::sim
