// Momentum exchange: for random particles, velocities and gas fields, the drag on the
// particles sums to minus the drag source the gas is given, to round-off, for both
// laws and both kernels; the Kuwagi dense share adds up to the cell's Ergun force.
#include <gtest/gtest.h>

#include "solver/core/random.hpp"
#include "solver/coupling/gidaspow_particle_force.hpp"
#include "solver/coupling/kuwagi_particle_force.hpp"
#include "solver/coupling/momentum_exchange.hpp"

using namespace fbvv;
using namespace fbvv::coupling;

namespace {
struct RandomBed {
  fluid::StaggeredGrid g{{5, 6, 0.0, 5e-3, 0.0, 6e-3}};
  fluid::GeometryMask mask = fluid::open_mask(g);
  std::vector<Vec3> x, v;
  std::vector<double> r;
  GasAtCells gas;
  std::vector<double> volume;
  RandomBed(int n) {
    Random rng(5);
    for (int i = 0; i < n; ++i) {
      x.push_back({rng.uniform(0, 5e-3), rng.uniform(0, 3e-3), rng.uniform(0, 1e-3)});
      v.push_back({rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)});
      r.push_back(100e-6);
    }
    for (int a = 0; a < 2; ++a) {
      gas.velocity[a].resize(g.cell_count());
      gas.pressure_gradient[a].setZero(g.cell_count());
      for (int c = 0; c < g.cell_count(); ++c) gas.velocity[a][c] = rng.uniform(-0.5, 0.5);
    }
    for (int c = 0; c < g.cell_count(); ++c) volume.push_back(1e-6);
  }
};
}  // namespace

TEST(MomentumExchange, EqualAndOppositeBothLawsBothKernels) {
  RandomBed s(400);  // dense at the bottom, dilute cells above: both Kuwagi branches
  const double depth = 1e-3;
  for (auto k : {MappingKernel::cell_centre, MappingKernel::cloud_in_cell})
    for (int law = 0; law < 2; ++law) {
      ParticleCellMap map(s.g, k);
      map.update(s.x);
      VoidageField f;
      map_voidage(s.g, s.mask, map, s.r, {3, depth, Voidage2DTo3D::hoomans, 0.1}, f);
      DragEntries e;
      if (law == 0) {
        kuwagi_particle_coefficients(map, f, s.volume, s.gas, s.v, s.r, depth,
                                     {2.29e-5, 9.67e-2, 0.8}, true, e);
      } else {
        GidaspowParams p;
        p.viscosity = 1.8e-5;
        p.density = 1.2;
        p.shape_factor = 0.82;
        p.drag_scale = 0.3;
        gidaspow_particle_coefficients(map, f, s.volume, s.gas, s.v, s.r, p, e);
      }
      GasDragInput drag;
      assemble_gas_drag(map, e, s.volume, depth, drag);
      Vec3 sum = Vec3::Zero();
      double scale = 0;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        const Vec3 fi = particle_drag_force(map, i, e, s.gas);
        sum += fi;
        scale += fi.norm();
      }
      const Vec3 gas = total_gas_drag_source(drag, s.volume, s.gas) * depth;
      EXPECT_NEAR(sum.x() + gas.x(), 0.0, 1e-13 * scale);
      EXPECT_NEAR(sum.y() + gas.y(), 0.0, 1e-13 * scale);
      EXPECT_GT(scale, 0);
    }
}

TEST(MomentumExchange, KuwagiDenseShareIsTheCellErgunForceOverEps) {
  // All particles at rest in one dense cell: sum of drag + K30 buoyancy = f V / eps.
  RandomBed s(0);
  for (int i = 0; i < 20; ++i) {
    s.x.push_back({0.5e-3, 0.5e-3, 0});
    s.v.push_back(Vec3::Zero());
    s.r.push_back(100e-6);
  }
  const double depth = 0.2e-3;
  ParticleCellMap map(s.g, MappingKernel::cell_centre);
  map.update(s.x);
  VoidageField f;
  map_voidage(s.g, s.mask, map, s.r, {3, depth, Voidage2DTo3D::hoomans, 0.1}, f);
  const double eps = f.voidage[0];
  ASSERT_LT(eps, 0.8);
  DragEntries e;
  const KuwagiDragParams kp{2.29e-5, 9.67e-2, 0.8};
  kuwagi_particle_coefficients(map, f, s.volume, s.gas, s.v, s.r, depth, kp, true, e);
  Vec3 total = Vec3::Zero();
  for (std::size_t i = 0; i < s.x.size(); ++i)
    total += particle_drag_force(map, i, e, s.gas) + particle_effective_buoyancy(map, i, e, s.gas);
  const Vec3 u(s.gas.velocity[0][0], s.gas.velocity[1][0], 0);
  const double beta = kuwagi_dense_gas_beta(eps, 200e-6, u.norm(), kp);
  const Vec3 expect = beta * u * 1e-6 * depth / eps;  // f V_cell / eps over the slab
  EXPECT_NEAR(total.x(), expect.x(), 1e-12 * expect.norm());
  EXPECT_NEAR(total.y(), expect.y(), 1e-12 * expect.norm());
}
