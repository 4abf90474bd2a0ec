// Height, voidage and bulk density of a bed of spheres in the cone (see the header).
#include "solver/analysis/cone_bed_packing.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::analysis {
namespace {

/// Volume of a sphere (centre yc, radius R) below the plane y = z [m^3].
double sphere_volume_below(double yc, double R, double z) {
  const double t = std::clamp(z - (yc - R), 0.0, 2.0 * R);
  return constants::pi * t * t * (3.0 * R - t) / 3.0;
}

}  // namespace

ConeBedPacking cone_bed_packing(const ConeGeometry& g, double sector_fraction,
                                const std::vector<Vec3>& position,
                                const std::vector<double>& radius, const std::vector<double>& mass,
                                double slab) {
  if (position.empty()) throw InputError("cone bed packing: the bed has no particles");
  if (radius.size() != position.size() || mass.size() != position.size())
    throw InputError("cone bed packing: one radius and one mass per particle are needed");
  if (!(slab > 0) || !(sector_fraction > 0 && sector_fraction <= 1))
    throw InputError("cone bed packing: slab > 0 and sector fraction in (0, 1] are needed");
  ConeBedPacking p;
  const double y0 = g.base_height;
  double top = 0, mean_d = 0;
  for (std::size_t i = 0; i < position.size(); ++i) {
    top = std::max(top, position[i].y() - y0 + radius[i]);
    mean_d += 2 * radius[i];
    p.mass += mass[i];
    p.solid_volume += 4.0 / 3.0 * constants::pi * std::pow(radius[i], 3);
  }
  mean_d /= static_cast<double>(position.size());
  // The bed's top for the core's bounds: the 98th percentile of the particle tops, so a
  // few particles thrown up (or left on the wall) do not move it.
  std::vector<double> tops;
  for (std::size_t i = 0; i < position.size(); ++i)
    tops.push_back(position[i].y() - y0 + radius[i]);
  const auto q = static_cast<std::size_t>(0.98 * static_cast<double>(tops.size() - 1));
  std::nth_element(tops.begin(), tops.begin() + q, tops.end());
  const double bed_top = tops[q];
  const auto n = static_cast<std::size_t>(std::ceil(top / slab));
  std::vector<double> solid(n, 0.0);
  for (std::size_t i = 0; i < position.size(); ++i) {
    const double yc = position[i].y() - y0, R = radius[i];
    const auto k0 = static_cast<std::size_t>(std::max(0.0, std::floor((yc - R) / slab)));
    const auto k1 = std::min(n - 1, static_cast<std::size_t>(std::floor((yc + R) / slab)));
    for (std::size_t k = k0; k <= k1; ++k)
      solid[k] += sphere_volume_below(yc, R, (k + 1) * slab) - sphere_volume_below(yc, R, k * slab);
  }
  std::vector<double> core;
  for (std::size_t k = 0; k < n; ++k) {
    const double vessel =
        sector_fraction * (g.volume_to_height((k + 1) * slab) - g.volume_to_height(k * slab));
    const double yk = (k + 0.5) * slab;
    p.slab_height.push_back(yk);
    p.slab_solid_fraction.push_back(solid[k] / vessel);
    if (yk > 2 * mean_d && yk < 0.5 * bed_top) core.push_back(solid[k] / vessel);
  }
  if (core.empty())  // a bed of a few layers: every slab below half the top
    for (std::size_t k = 0; k < n && p.slab_height[k] < 0.5 * bed_top; ++k)
      core.push_back(p.slab_solid_fraction[k]);
  if (core.empty()) core = p.slab_solid_fraction;
  std::nth_element(core.begin(), core.begin() + core.size() / 2, core.end());
  p.core_solid_fraction = core[core.size() / 2];
  // The free surface: from two mean diameters up, the first fall below phi_core / 2.
  const double half = 0.5 * p.core_solid_fraction;
  p.height = top;
  std::size_t k = 0;
  while (k + 1 < n && p.slab_height[k] < std::min(2 * mean_d, 0.5 * bed_top)) ++k;
  for (; k < n; ++k) {
    if (p.slab_solid_fraction[k] < half) {
      if (k == 0) {
        p.height = p.slab_height[0];
      } else {
        const double fa = p.slab_solid_fraction[k - 1], fb = p.slab_solid_fraction[k];
        const double s = fa > fb ? (fa - half) / (fa - fb) : 0.0;
        p.height = p.slab_height[k - 1] + s * slab;
      }
      break;
    }
  }
  const double vessel = sector_fraction * g.volume_to_height(p.height);
  p.voidage = 1.0 - p.solid_volume / vessel;
  p.bulk_density = p.mass / vessel;
  return p;
}

}  // namespace fbvv::analysis
