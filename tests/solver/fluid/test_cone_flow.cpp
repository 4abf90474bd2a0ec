// Gas through a packed cone (cut cells): the flow through every horizontal level
// equals the inflow, a planar wedge keeps its mirror symmetry, and the bed pressure
// drop converges with the grid (a staircase wall would change the flux area, and so
// the drop, with every refinement).
#include <gtest/gtest.h>

#include <cmath>

#include "solver/fluid/simple_solver.hpp"

using namespace fbvv::fluid;

namespace {
constexpr double r_bottom = 0.03, r_top = 0.06, height = 0.06, us = 0.01;
constexpr double eps0 = 0.5, beta0 = 2e5;  // a dense bed: Darcy flow, Re_p << 1

struct ConeResult {
  double pressure_drop = 0;  ///< inlet-level mean pressure [Pa]
  double level_flux_error = 0;
  double asymmetry = 0;  ///< planar: max |p(x) - p(-x)| / max |p|
};

ConeResult packed_cone(bool axisymmetric, int nx, int ny) {
  const StaggeredGrid g({nx, ny, axisymmetric ? 0.0 : -0.062, 0.062, 0.0, height,
                         axisymmetric ? CoordinateSystem::axisymmetric : CoordinateSystem::planar});
  const auto prof = conical_profile(0.0, r_bottom, height, r_top, height);
  BoundaryConditions bc(g);
  bc.uniform_inlet(Side::south, us).pressure_outlet(Side::north, 0.0);
  if (axisymmetric) bc.wall(Side::west, BoundaryKind::free_slip_wall);
  GasPhysics ph;
  ph.gravity = false;
  SimpleSettings st;
  st.max_iterations = 2000;
  st.momentum_tolerance = st.mass_tolerance = 1e-11;
  GasSolver s(g, profile_mask(g, prof), cut_wall_shear(g, prof), bc, {1.177, 1.846e-5}, ph, st);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(g.cell_count());
  s.set_initial_voidage(Eigen::VectorXd::Constant(g.cell_count(), eps0));
  s.set_drag(Eigen::VectorXd::Constant(g.cell_count(), beta0), zero, zero);
  const auto rep = s.solve_steady();
  EXPECT_TRUE(rep.converged);
  ConeResult out;
  double inflow = 0;
  for (int i = 0; i < g.nx(); ++i) inflow += s.state().flux[1][g.y_face(i, 0)];
  for (int j = 0; j <= g.ny(); ++j) {
    double q = 0;
    for (int i = 0; i < g.nx(); ++i) q += s.state().flux[1][g.y_face(i, j)];
    out.level_flux_error = std::max(out.level_flux_error, std::abs(q / inflow - 1));
  }
  // Area-weighted pressure of the first row, carried down half a cell by the 1D
  // Darcy gradient beta U_s / eps^2 at the inlet.
  double num = 0, den = 0;
  for (int i = 0; i < g.nx(); ++i) {
    const double a = s.state().metrics.open_area[1][g.y_face(i, 0)];
    num += a * s.pressure()[g.cell(i, 0)];
    den += a;
  }
  out.pressure_drop = num / den + beta0 * us / (eps0 * eps0) * 0.5 * g.dy();
  if (!axisymmetric)
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i)
        out.asymmetry = std::max(out.asymmetry, std::abs(s.pressure()[g.cell(i, j)] -
                                                         s.pressure()[g.cell(g.nx() - 1 - i, j)]));
  out.asymmetry /= s.pressure().cwiseAbs().maxCoeff();
  return out;
}
}  // namespace

TEST(ConeFlow, AxisymmetricConeConservesMassLevelByLevelAndConverges) {
  const auto coarse = packed_cone(true, 31, 30), fine = packed_cone(true, 62, 60);
  EXPECT_LT(coarse.level_flux_error, 1e-12);
  EXPECT_LT(fine.level_flux_error, 1e-12);
  // Grid convergence of the bed pressure drop (0.04 % between the two grids).
  EXPECT_NEAR(coarse.pressure_drop / fine.pressure_drop, 1.0, 2e-3);
  // The one-dimensional estimate beta Q/eps^2 int dz/A(z) misses the radial
  // component of the flow (extra path and drag): the 2D drop is larger.
  const double q = us * r_bottom * r_bottom / 2;  // per radian
  const double slope = (r_top - r_bottom) / height;
  const double integral = (1 / r_bottom - 1 / r_top) / slope * 2;  // int dz / (R^2/2)
  EXPECT_GT(fine.pressure_drop, beta0 * q / (eps0 * eps0) * integral);
}

TEST(ConeFlow, PlanarWedgeKeepsItsMirrorSymmetry) {
  const auto r = packed_cone(false, 62, 30);
  EXPECT_LT(r.level_flux_error, 1e-12);
  EXPECT_LT(r.asymmetry, 1e-12);
}
