// Metric terms of the r–z equations: the finite-volume divergence with r-weighted
// areas, and the hoop stress of the radial momentum equation (a radial source flow
// u_r = C/r is irrotational and divergence-free, so the viscous force vanishes and the
// pressure is uniform only if -2 mu u_r/r^2 balances the r-weighted normal stress).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "solver/fluid/face_fields.hpp"
#include "solver/fluid/simple_solver.hpp"

using namespace fbvv::fluid;

TEST(AxisymmetricMetrics, DivergenceOfALinearFieldIsExact) {
  const StaggeredGrid g({7, 5, 0.0, 1.0, 0.0, 2.0, CoordinateSystem::axisymmetric});
  BoundaryConditions bc(g);
  bc.wall(Side::west, BoundaryKind::free_slip_wall);
  GasState s(g, open_mask(g), no_cut_wall_shear(g), bc, {1.0, 1.0}, {});
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i <= g.nx(); ++i) s.velocity[0][g.x_face(i, j)] = 3.0 * g.x_face_position(i);
  for (int j = 0; j <= g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) s.velocity[1][g.y_face(i, j)] = -0.5 * g.y_face_position(j);
  update_divergence(s);
  // div(3 r e_r - 0.5 z e_z) = (1/r) d(3 r^2)/dr - 0.5 = 5.5, exactly also discretely.
  for (int c = 0; c < g.cell_count(); ++c) EXPECT_NEAR(s.divergence[c], 5.5, 1e-13);
}

namespace {
/// Pressure variation of Stokes radial source flow u_r = C/r between r0 and r1 on n
/// radial cells (velocity given at both radii, the pressure level pinned).
double source_flow_pressure_variation(int n, double r0, double r1, double C, double mu) {
  const StaggeredGrid g({n, 2, r0, r1, 0.0, 0.05, CoordinateSystem::axisymmetric});
  BoundaryConditions bc(g);
  // An outlet with zero normal gradient would not match u_r = C/r, whose normal
  // stress 2 mu du/dr is not zero: given velocity on both radii.
  bc.uniform_inlet(Side::west, C / r0);
  bc.nozzle_inlet(Side::east, std::vector<int>{0, 1}, -C / r1);  // outflow along +r
  bc.wall(Side::south, BoundaryKind::free_slip_wall)
      .wall(Side::north, BoundaryKind::free_slip_wall);
  GasPhysics ph;
  ph.gravity = false;
  ph.convection = false;  // Stokes: the exact pressure is uniform
  SimpleSettings st;
  st.max_iterations = 5000;
  st.momentum_tolerance = st.mass_tolerance = 1e-12;
  GasSolver s(g, {}, {}, bc, {1.0, mu}, ph, st);
  const auto rep = s.solve_steady();
  EXPECT_TRUE(rep.converged) << n;
  // u_r A is conserved exactly, so u_r = C / r on every face.
  for (int i = 0; i <= g.nx(); ++i)
    EXPECT_NEAR(s.velocity(0)[g.x_face(i, 1)], C / g.x_face_position(i), 1e-10);
  return s.pressure().maxCoeff() - s.pressure().minCoeff();
}
}  // namespace

TEST(AxisymmetricMetrics, HoopStressBalancesRadialSourceFlow) {
  const double r0 = 0.1, r1 = 0.5, C = 0.02, mu = 1.0;
  // Without the hoop term the radial viscous force 2 mu C / r^3 would need a pressure
  // rise of mu C (1/r0^2 - 1/r1^2) across the gap. With it, the discrete normal
  // stress and hoop stress leave 2 mu C h^2 / r^5 per volume (Taylor expansion of the
  // r-weighted differences of C/r), i.e. a variation ~ mu C h^2 / (2 r0^4): 1 % of the
  // scale at h = r0/10, and a factor 4 less on a grid twice as fine.
  const double scale = mu * C * (1 / (r0 * r0) - 1 / (r1 * r1));
  const double coarse = source_flow_pressure_variation(40, r0, r1, C, mu);
  const double fine = source_flow_pressure_variation(80, r0, r1, C, mu);
  EXPECT_LT(coarse, 0.01 * scale);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.2);  // second order
}
