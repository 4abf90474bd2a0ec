// Backward-Euler time stepping: start-up of pressure-driven channel flow through a
// bed of uniform voidage and drag, against an independent tridiagonal solution of the
// same one-dimensional finite-volume equations
//   rho eps (v - v^n)/dt = eps G + eps mu d2v/dx2 - beta v,   v = 0 at the walls,
// and the steady limit against its closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "solver/fluid/simple_solver.hpp"

using namespace fbvv::fluid;

namespace {
constexpr double W = 0.01, H = 0.004, rho = 1.2, mu = 1.8e-5, eps0 = 0.7, beta0 = 3.0;
constexpr double dP = 5e-4;  // p_south - p_north [Pa]: v ~ 3 cm/s, Re ~ 20
constexpr int nx = 32;

/// Thomas algorithm for the 1D backward-Euler step.
std::vector<double> reference_step(const std::vector<double>& vn, double dt) {
  const double h = W / nx, G = dP / H;
  std::vector<double> a(nx), b(nx), c(nx), d(nx);
  for (int i = 0; i < nx; ++i) {
    const double dw = eps0 * mu / (h * (i == 0 ? 0.5 * h : h));
    const double de = eps0 * mu / (h * (i == nx - 1 ? 0.5 * h : h));
    a[i] = i > 0 ? -dw : 0.0;
    c[i] = i < nx - 1 ? -de : 0.0;
    b[i] = rho * eps0 / dt + dw + de + beta0;
    d[i] = rho * eps0 / dt * vn[i] + eps0 * G;
  }
  for (int i = 1; i < nx; ++i) {
    const double m = a[i] / b[i - 1];
    b[i] -= m * c[i - 1];
    d[i] -= m * d[i - 1];
  }
  std::vector<double> v(nx);
  v[nx - 1] = d[nx - 1] / b[nx - 1];
  for (int i = nx - 2; i >= 0; --i) v[i] = (d[i] - c[i] * v[i + 1]) / b[i];
  return v;
}

std::unique_ptr<GasSolver> channel(bool simplec = false) {
  const StaggeredGrid g({nx, 4, 0.0, W, 0.0, H, CoordinateSystem::planar});
  BoundaryConditions bc(g);
  bc.pressure_outlet(Side::south, dP).pressure_outlet(Side::north, 0.0);
  GasPhysics ph;
  ph.gravity = false;
  SimpleSettings st;
  st.max_iterations = 1000;
  st.momentum_tolerance = st.mass_tolerance = 1e-13;
  if (simplec) {
    st.consistent = true;
    st.pressure_relaxation = 1.0;
  }
  auto s = std::make_unique<GasSolver>(g, GeometryMask{}, CutWallShear{}, bc,
                                       GasProperties{rho, mu}, ph, st);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(g.cell_count());
  s->set_initial_voidage(Eigen::VectorXd::Constant(g.cell_count(), eps0));
  s->set_drag(Eigen::VectorXd::Constant(g.cell_count(), beta0), zero, zero);
  return s;
}
}  // namespace

class Transient : public ::testing::TestWithParam<bool> {};

TEST_P(Transient, StartupMatchesTheOneDimensionalBackwardEuler) {
  // SIMPLE and SIMPLEC converge to the same discrete equations.
  auto sp = channel(GetParam());
  GasSolver& s = *sp;
  const auto& g = s.grid();
  const double dt = 2e-3;
  std::vector<double> ref(nx, 0.0);
  for (int step = 0; step < 10; ++step) {
    const auto rep = s.advance(dt);
    ASSERT_TRUE(rep.converged) << "step " << step;
    ref = reference_step(ref, dt);
    for (int j = 0; j <= g.ny(); ++j)
      for (int i = 0; i < nx; ++i)
        // SIMPLE converged to 1e-13: agreement to ~1e-10 of the velocity scale.
        EXPECT_NEAR(s.velocity(1)[g.y_face(i, j)], ref[i], 1e-10 * ref[nx / 2])
            << "step " << step << " i " << i << " j " << j;
  }
  for (double u : s.velocity(0)) EXPECT_NEAR(u, 0.0, 1e-14);
}

TEST_P(Transient, SteadyLimitOfTheStartup) {
  auto sp = channel(GetParam());
  GasSolver& s = *sp;
  const auto rep = s.solve_steady();
  ASSERT_TRUE(rep.converged);
  // Steady 1D problem eps mu v'' - beta v = -eps G, v(0) = v(W) = 0:
  // v = (eps G / beta) (1 - cosh(k (x - W/2)) / cosh(k W/2)), k = sqrt(beta/(eps mu)).
  const auto& g = s.grid();
  const double G = dP / H, k = std::sqrt(beta0 / (eps0 * mu));
  double worst = 0, vmax = 0;
  for (int i = 0; i < nx; ++i) {
    const double x = g.x_center(i);
    const double exact = eps0 * G / beta0 * (1 - std::cosh(k * (x - W / 2)) / std::cosh(k * W / 2));
    worst = std::max(worst, std::abs(s.velocity(1)[g.y_face(i, 2)] - exact));
    vmax = std::max(vmax, exact);
  }
  // Second-order discretisation, k h = 0.15: the error is a few (k h)^2 / 12 of v.
  EXPECT_LT(worst / vmax, 0.01);
}

INSTANTIATE_TEST_SUITE_P(SimpleAndSimplec, Transient, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "simplec" : "simple"; });
