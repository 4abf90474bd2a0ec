// The cone bed's height, voidage and bulk density (solver/analysis/cone_bed_packing).
#include "solver/analysis/cone_bed_packing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::analysis {
namespace {

using constants::pi;

// A near-cylinder (0.001 deg cone) of radius 10 mm: over a 12 mm bed its radius grows by
// 1e-7 m, its slab volumes by up to 2e-5 relative, which bounds the tolerances below
// (1e-4 d on heights, 1e-4 relative on solid fractions).
ConeGeometry cylinder() {
  ConeGeometry g;
  g.inlet_radius = 0.010;
  g.top_radius = 0.0100001;
  g.included_angle_deg = 0.001;
  g.column_height = 10.0;
  return g;
}

struct Bed {
  std::vector<Vec3> x;
  std::vector<double> r, m;
};

// n layers of a simple cubic lattice of spacing d inside radius R_i - d/2.
Bed lattice(const ConeGeometry& g, double d, int layers, double density) {
  Bed b;
  const int half = static_cast<int>(g.inlet_radius / d) + 1;
  for (int k = 0; k < layers; ++k)
    for (int i = -half; i <= half; ++i)
      for (int j = -half; j <= half; ++j) {
        const double x = (i + 0.5) * d, z = (j + 0.5) * d;
        if (std::hypot(x, z) > g.inlet_radius - 0.5 * d) continue;
        b.x.push_back(Vec3(x, (k + 0.5) * d, z));
        b.r.push_back(0.5 * d);
        b.m.push_back(density * pi / 6 * d * d * d);
      }
  return b;
}

TEST(ConeBedPacking, ALatticeBedIsAsHighAsItsLayersWithItsOwnVoidage) {
  const ConeGeometry g = cylinder();
  const double d = 1e-3;
  const Bed b = lattice(g, d, 12, 2500);
  const auto p = cone_bed_packing(g, 1.0, b.x, b.r, b.m, 0.5 * d);
  // Slabs of d/2 on the lattice's planes each hold half of every sphere of a layer: the
  // profile is flat up to 12 d and zero above, so its half-crossing is at 12 d.
  EXPECT_NEAR(p.height, 12 * d, 1e-4 * d);
  const double vs = b.x.size() * pi / 6 * d * d * d;
  EXPECT_NEAR(p.voidage, 1 - vs / g.volume_to_height(12 * d), 1e-12);
  EXPECT_NEAR(p.bulk_density, 2500 * vs / g.volume_to_height(12 * d), 1e-9);
  EXPECT_NEAR(p.solid_volume, vs, 1e-18);
  // Every slab of the core holds the lattice's mean solid fraction.
  EXPECT_NEAR(p.core_solid_fraction, vs / g.volume_to_height(12 * d), 1e-4);
  double sum = 0;
  for (std::size_t k = 0; k < p.slab_height.size(); ++k)
    sum += p.slab_solid_fraction[k] *
           (g.volume_to_height((k + 1) * 0.5 * d) - g.volume_to_height(k * 0.5 * d));
  EXPECT_NEAR(sum, vs, 1e-12 * vs);  // the caps split each sphere's volume exactly
}

TEST(ConeBedPacking, AFewParticlesThrownUpDoNotRaiseTheBed) {
  const ConeGeometry g = cylinder();
  const double d = 1e-3;
  Bed b = lattice(g, d, 12, 2500);
  for (int i = 0; i < 5; ++i) {  // 5 of ~3700 particles far above the bed
    b.x.push_back(Vec3(0, 0.05 + 0.01 * i, 0));
    b.r.push_back(0.5 * d);
    b.m.push_back(b.m[0]);
  }
  const auto p = cone_bed_packing(g, 1.0, b.x, b.r, b.m, 0.5 * d);
  EXPECT_NEAR(p.height, 12 * d, 1e-4 * d);
  // Their volume still counts: the voidage is of every particle over the bed's height.
  EXPECT_LT(p.voidage, 1 - (b.x.size() - 5) * pi / 6 * d * d * d / g.volume_to_height(12 * d));
}

TEST(ConeBedPacking, ASectorOfTheConeHoldsItsFractionOfTheVessel) {
  ConeGeometry g;  // the project's vessel: 6 cm inlet, 30 deg
  const double d = 2e-3;
  Bed full = lattice(g, d, 6, 1730), quarter;
  for (std::size_t i = 0; i < full.x.size(); ++i)
    if (full.x[i].x() > 0 && full.x[i].z() > 0) {
      quarter.x.push_back(full.x[i]);
      quarter.r.push_back(full.r[i]);
      quarter.m.push_back(full.m[i]);
    }
  const auto pf = cone_bed_packing(g, 1.0, full.x, full.r, full.m, 0.5 * d);
  const auto pq = cone_bed_packing(g, 0.25, quarter.x, quarter.r, quarter.m, 0.5 * d);
  EXPECT_NEAR(pq.height, pf.height, 1e-12);
  EXPECT_NEAR(pq.voidage, pf.voidage, 1e-12);  // the lattice is symmetric in the quadrants
  EXPECT_NEAR(pq.bulk_density, pf.bulk_density, 1e-9);
}

TEST(ConeBedPacking, RefusesAnEmptyBedAndBadArguments) {
  const ConeGeometry g = cylinder();
  EXPECT_THROW(cone_bed_packing(g, 1.0, {}, {}, {}, 1e-3), InputError);
  const std::vector<Vec3> x = {Vec3(0, 1e-3, 0)};
  EXPECT_THROW(cone_bed_packing(g, 1.0, x, {}, {1.0}, 1e-3), InputError);
  EXPECT_THROW(cone_bed_packing(g, 1.0, x, {1e-3}, {1.0}, 0.0), InputError);
  EXPECT_THROW(cone_bed_packing(g, 1.5, x, {1e-3}, {1.0}, 1e-3), InputError);
}

}  // namespace
}  // namespace fbvv::analysis
