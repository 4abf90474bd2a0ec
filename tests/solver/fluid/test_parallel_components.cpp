// The gas solver predicts its two momentum components on two threads when they are
// independent (no viscous stress): the fields after coupled-bed-like steps are
// bit-identical to one thread's; with viscous stress the serial order is kept.
#include <gtest/gtest.h>

#include <omp.h>

#include "solver/core/random.hpp"
#include "solver/fluid/boundary_conditions.hpp"
#include "solver/fluid/cut_wall_shear.hpp"
#include "solver/fluid/geometry_mask.hpp"
#include "solver/fluid/simple_solver.hpp"

using namespace fbvv::fluid;

namespace {

struct Fields {
  Eigen::VectorXd u, v, p;
  int iterations = 0;
};

/// A narrow nozzle-fed column with a dense, dragging bed in its lower third (the shape
/// of the coupled Kuwagi bed), stepped with fresh random voidage each step.
Fields run_bed(int threads, bool viscous) {
  StaggeredGrid grid(GridSpec{7, 27, 0, 5.1e-3, 0, 20e-3});
  BoundaryConditions bc(grid);
  bc.wall(Side::west, BoundaryKind::free_slip_wall).wall(Side::east, BoundaryKind::free_slip_wall);
  bc.pressure_outlet(Side::north, 0.0);
  const std::vector<int> nozzles{3};
  bc.wall(Side::south, BoundaryKind::no_slip_wall);
  bc.nozzle_inlet(Side::south, nozzles, nozzle_jet_speed(grid, Side::south, nozzles, 0.26));
  GasPhysics physics;
  physics.convection = true;
  physics.viscous_stress = viscous;
  physics.gravity = false;
  SimpleSettings simple;
  simple.consistent = true;
  simple.pressure_relaxation = 1.0;
  simple.velocity_relaxation = 0.9;
  simple.max_iterations = 50;
  simple.momentum_tolerance = simple.mass_tolerance = 1e-6;
  GasSolver gas(grid, open_mask(grid), no_cut_wall_shear(grid), bc, GasProperties{9.67e-2, 2.29e-5},
                physics, simple);
  const int n = grid.cell_count();
  Eigen::VectorXd eps(n), beta(n), pu = Eigen::VectorXd::Zero(n), pv(n);
  fbvv::Random rng(7);
  auto bed = [&] {
    for (int j = 0; j < grid.ny(); ++j)
      for (int i = 0; i < grid.nx(); ++i) {
        const int c = grid.cell(i, j);
        eps[c] = j < 9 ? 0.45 + 0.1 * rng.uniform() : 1.0;
        beta[c] = eps[c] < 1 ? 2e5 * (1 - eps[c]) : 0.0;
        pv[c] = eps[c] < 1 ? 0.01 * rng.uniform(-1, 1) : 0.0;
      }
  };
  bed();
  gas.set_initial_voidage(eps);
  omp_set_num_threads(threads);
  Fields out;
  for (int step = 0; step < 20; ++step) {
    bed();
    gas.set_voidage(eps);
    gas.set_drag(beta, pu, pv);
    out.iterations += gas.advance(1e-5).iterations;
  }
  omp_set_num_threads(1);
  out.u = gas.velocity(0);
  out.v = gas.velocity(1);
  out.p = gas.pressure();
  return out;
}

}  // namespace

TEST(ParallelComponents, TwoThreadsGiveTheOneThreadFields) {
  for (bool viscous : {false, true}) {
    const Fields one = run_bed(1, viscous), two = run_bed(2, viscous);
    EXPECT_GT(one.iterations, 20);
    EXPECT_EQ(one.iterations, two.iterations);
    EXPECT_TRUE(one.u == two.u) << "viscous " << viscous;
    EXPECT_TRUE(one.v == two.v) << "viscous " << viscous;
    EXPECT_TRUE(one.p == two.p) << "viscous " << viscous;
    EXPECT_TRUE(one.p.allFinite());
  }
}
