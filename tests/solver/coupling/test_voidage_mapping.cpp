// Voidage mapping: both kernels conserve the particle volume exactly, cell-centre puts
// each particle in its own cell, 2D conversions at their limits, bad settings.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/core/random.hpp"
#include "solver/coupling/voidage_mapping.hpp"

using namespace fbvv;
using namespace fbvv::coupling;

namespace {
fluid::StaggeredGrid grid() {
  return fluid::StaggeredGrid({5, 7, 0.0, 5e-3, 0.0, 7e-3});
}

void random_particles(std::vector<Vec3>& x, std::vector<double>& r, int n) {
  Random rng(3);
  for (int i = 0; i < n; ++i) {
    x.push_back({rng.uniform(0, 5e-3), rng.uniform(0, 7e-3), rng.uniform(0, 1e-3)});
    r.push_back(rng.uniform(50e-6, 150e-6));
  }
  x.push_back({0, 0, 0});  // corners and edges too
  r.push_back(100e-6);
  x.push_back({5e-3, 7e-3, 0});
  r.push_back(100e-6);
}
}  // namespace

TEST(VoidageMapping, BothKernelsConserveVolume) {
  const auto g = grid();
  const auto mask = fluid::open_mask(g);
  std::vector<Vec3> x;
  std::vector<double> r;
  random_particles(x, r, 300);
  double total = 0;
  for (double ri : r) total += sphere_volume(ri);
  const double depth = 1e-3;
  for (auto k : {MappingKernel::cell_centre, MappingKernel::cloud_in_cell}) {
    ParticleCellMap map(g, k);
    map.update(x);
    VoidageField f;
    map_voidage(g, mask, map, r, {3, depth, Voidage2DTo3D::hoomans, 0.01}, f);
    EXPECT_EQ(f.clamped_cells, 0);
    double solid = 0, from_eps = 0;
    for (int c = 0; c < g.cell_count(); ++c) {
      solid += f.solid_volume[c];
      from_eps += (1 - f.voidage[c]) * 1e-6;  // 1 mm^2 cells, per metre depth
    }
    EXPECT_NEAR(solid * depth, total, 1e-13 * total);
    EXPECT_NEAR(from_eps * depth, total, 1e-12 * total);
    for (std::size_t i = 0; i < x.size(); ++i) {
      double w = 0;
      for (int s = 0; s < max_cells_per_particle; ++s) w += map.weight(i, s);
      EXPECT_NEAR(w, 1.0, 1e-15);
    }
  }
}

TEST(VoidageMapping, CellCentreUsesTheContainingCell) {
  const auto g = grid();
  ParticleCellMap map(g, MappingKernel::cell_centre);
  map.update({{2.5e-3, 3.2e-3, 0}});
  EXPECT_EQ(map.cell(0, 0), g.cell(2, 3));
  EXPECT_EQ(map.weight(0, 0), 1.0);
  EXPECT_EQ(map.cell(0, 1), -1);
}

TEST(VoidageMapping, TwoDimensionalConversions) {
  const auto g = grid();
  const auto mask = fluid::open_mask(g);
  // Hexagonal packing in one cell: area fraction pi/(2 sqrt 3) from 1 particle of area
  // that fraction of the cell.
  const double a = 1e-6, frac = constants::pi / (2 * std::sqrt(3.0));
  const double r = std::sqrt(frac * a / constants::pi);
  ParticleCellMap map(g, MappingKernel::cell_centre);
  map.update({{0.5e-3, 0.5e-3, 0}});
  VoidageField f;
  map_voidage(g, mask, map, {r}, {2, 2 * r, Voidage2DTo3D::hoomans, 0.01}, f);
  EXPECT_NEAR(f.voidage[0], 1 - constants::pi / (3 * std::sqrt(2.0)), 1e-12);
  EXPECT_EQ(f.voidage[1], 1.0);
  map_voidage(g, mask, map, {r}, {2, 2 * r, Voidage2DTo3D::layer, 0.01}, f);
  EXPECT_NEAR(f.voidage[0], layer_voidage(1 - frac, 2 * r, 2 * r), 1e-12);
}

TEST(VoidageMapping, ClampAndBadSettings) {
  const auto g = grid();
  const auto mask = fluid::open_mask(g);
  ParticleCellMap map(g, MappingKernel::cell_centre);
  map.update({{0.5e-3, 0.5e-3, 0}});
  VoidageField f;
  map_voidage(g, mask, map, {0.9e-3}, {3, 1e-3, Voidage2DTo3D::hoomans, 0.2}, f);
  EXPECT_EQ(f.clamped_cells, 1);
  EXPECT_EQ(f.voidage[0], 0.2);
  EXPECT_THROW(validate(VoidageSettings{4, 1e-3, Voidage2DTo3D::hoomans, 0.1}), InputError);
  EXPECT_THROW(validate(VoidageSettings{3, 0.0, Voidage2DTo3D::hoomans, 0.1}), InputError);
  EXPECT_THROW(map.update({{6e-3, 0, 0}}), InputError);
  EXPECT_THROW(mapping_kernel_from_string("nearest", "coupling.kernel"), InputError);
}
