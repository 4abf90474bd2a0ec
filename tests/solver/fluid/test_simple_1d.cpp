// SIMPLE on one-dimensional flows whose discrete solution is known in closed form:
//  - a fixed bed: uniform inlet through layers of different voidage and drag, with
//    gas gravity; continuity gives eps_f v_f = U_s on every face and the momentum of
//    each face then fixes the pressure step exactly;
//  - an expanding bed: eps falls uniformly in time in a closed-bottom column, so the
//    gas must leave through the top at the rate the particles free volume.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/fluid/simple_solver.hpp"

using namespace fbvv::fluid;

namespace {
StaggeredGrid column() {
  return StaggeredGrid({3, 40, 0.0, 0.01, 0.0, 0.1, CoordinateSystem::planar});
}

BoundaryConditions column_bc(const StaggeredGrid& g, double us) {
  BoundaryConditions bc(g);
  bc.wall(Side::west, BoundaryKind::free_slip_wall).wall(Side::east, BoundaryKind::free_slip_wall);
  if (us != 0) bc.uniform_inlet(Side::south, us);
  bc.pressure_outlet(Side::north, 1000.0);
  return bc;
}
}  // namespace

TEST(Simple1D, FixedBedPressureStepsAreExact) {
  const auto g = column();
  const double us = 0.05, rho = 1.2, mu = 1.8e-5, gy = -9.81;
  GasPhysics ph;  // everything on: convection, viscous stress, gravity, central
  ph.gravity_y = gy;
  SimpleSettings st;
  st.max_iterations = 2000;
  // The pressure reaches 1.4e4 Pa over steps of ~60 Pa: round-off limits the
  // residuals at about 1e-11.
  st.momentum_tolerance = st.mass_tolerance = 1e-10;
  GasSolver s(g, {}, {}, column_bc(g, us), {rho, mu}, ph, st);
  Eigen::VectorXd eps(g.cell_count()), beta(g.cell_count()),
      zero = Eigen::VectorXd::Zero(g.cell_count());
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const bool bed = j < 25;
      eps[g.cell(i, j)] = bed ? 0.4 + 0.01 * (j % 5) : 1.0;
      beta[g.cell(i, j)] = bed ? 5.0e4 * (1 + 0.1 * (j % 3)) : 0.0;
    }
  s.set_voidage(eps);
  s.set_drag(beta, zero, zero);
  const auto rep = s.solve_steady();
  ASSERT_TRUE(rep.converged) << rep.iterations;
  EXPECT_LT(rep.final_mass_residual, 1e-12);
  const auto& v = s.velocity(1);
  const auto& p = s.pressure();
  for (int j = 1; j < g.ny(); ++j) {
    const double ef = 0.5 * (eps[g.cell(1, j - 1)] + eps[g.cell(1, j)]);  // equal volumes
    // eps_f v_f = U_s, to the accumulated continuity residual (1e-12 per cell).
    EXPECT_NEAR(v[g.y_face(1, j)], us / ef, 1e-9 * us / ef) << j;
  }
  // Each face's momentum balance with v uniform across the column: central convection
  // and the normal viscous stress (2 - 2/3) mu eps dv/dy through the control volume's
  // faces at the cell centres, drag -beta_f v_f V, weight eps_f rho g V, and the
  // pressure force -eps_f V (p_hi - p_lo)/dy; solve it for the pressure step.
  const double a_face = g.dx() * g.dy();
  for (int j = 2; j < 24; ++j) {
    const int lo = g.cell(1, j - 1), hi = g.cell(1, j);
    const double ef = 0.5 * (eps[lo] + eps[hi]);
    const double bf = 0.5 * (beta[lo] + beta[hi]);
    const double vf = us / ef;
    // Convective and viscous fluxes through the CV's y-faces (at the cell centres):
    // central interpolation, F = rho U_s A at every face.
    auto vface = [&](int jj) { return us / (0.5 * (eps[g.cell(1, jj - 1)] + eps[g.cell(1, jj)])); };
    const double f = rho * us * g.dx();
    const double conv = f * (0.5 * (vf + vface(j + 1)) - 0.5 * (vface(j - 1) + vf));
    const double divp = (vface(j + 1) - vf) / g.dy(), divm = (vf - vface(j - 1)) / g.dy();
    const double visc =
        mu * g.dx() *
        (eps[hi] * (2 * divp - 2.0 / 3.0 * divp) - eps[lo] * (2 * divm - 2.0 / 3.0 * divm));
    const double step =
        (-conv + visc - bf * vf * a_face + ef * rho * gy * a_face) / (ef * a_face / g.dy());
    EXPECT_NEAR(p[hi] - p[lo], step, 1e-9 * std::abs(step)) << "face " << j;
  }
  // The freeboard carries only the gas weight: p steps by rho g dy.
  EXPECT_NEAR(p[g.cell(1, 35)] - p[g.cell(1, 34)], rho * gy * g.dy(), 1e-9);
}

TEST(Simple1D, ExpandingBedPushesTheGasOut) {
  const auto g = column();
  const double rho = 1.2, dt = 1e-3, deps = 2e-3;
  GasPhysics ph;
  ph.gravity = false;
  SimpleSettings st;
  st.max_iterations = 500;
  st.momentum_tolerance = st.mass_tolerance = 1e-12;
  GasSolver s(g, {}, {}, column_bc(g, 0.0), {rho, 1.8e-5}, ph, st);
  Eigen::VectorXd eps = Eigen::VectorXd::Constant(g.cell_count(), 0.5);
  s.set_initial_voidage(eps);
  s.advance(dt);  // eps steady: nothing moves
  EXPECT_LT(s.velocity(1).cwiseAbs().maxCoeff(), 1e-14);
  // The particles take up more volume (eps falls): the gas leaves through the outlet.
  eps.array() -= deps;
  s.set_voidage(eps);
  const auto rep = s.advance(dt);
  ASSERT_TRUE(rep.converged);
  // Face j carries the gas displaced below it: eps_f v_f A = (deps/dt) j dy A.
  for (int j = 1; j <= g.ny(); ++j)
    EXPECT_NEAR(s.velocity(1)[g.y_face(1, j)] * eps[0], deps / dt * j * g.dy(), 1e-11) << j;
}

TEST(Simple1D, InputsAreValidated) {
  const auto g = column();
  GasSolver s(g, {}, {}, column_bc(g, 0.1), {1.2, 1.8e-5}, {}, {});
  EXPECT_THROW(s.set_voidage(Eigen::VectorXd::Zero(g.cell_count())), fbvv::InputError);
  EXPECT_THROW(s.set_voidage(Eigen::VectorXd::Ones(3)), fbvv::InputError);
  Eigen::VectorXd neg = -Eigen::VectorXd::Ones(g.cell_count()),
                  z = Eigen::VectorXd::Zero(g.cell_count());
  EXPECT_THROW(s.set_drag(neg, z, z), fbvv::InputError);
  EXPECT_THROW(s.advance(0.0), fbvv::InputError);
  EXPECT_THROW(GasSolver(g, {}, {}, column_bc(g, 0.1), {0.0, 1.8e-5}, {}, {}), fbvv::InputError);
  EXPECT_THROW(GasSolver(g, {}, {}, column_bc(g, 0.1), {1.2, -1.0}, {}, {}), fbvv::InputError);
  SimpleSettings bad;
  bad.velocity_relaxation = 1.5;
  EXPECT_THROW(GasSolver(g, {}, {}, column_bc(g, 0.1), {1.2, 1.8e-5}, {}, bad), fbvv::InputError);
  BoundaryConditions other = column_bc(g, 0.1);
  other.wall(Side::north, BoundaryKind::no_slip_wall);
  EXPECT_THROW(s.set_boundary_values(other), fbvv::InputError);  // kinds may not change
}
