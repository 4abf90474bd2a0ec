// fluid-channel: laminar flow through a plane channel and a round pipe on the Kuwagi
// grid (physics notes §2, §4.1: 21 cells across 15.3 mm, 82 along 60 mm), the Kuwagi
// gas (H2/N2 at 1273 K), uniform inlet at u0 = 0.26 m/s, fixed-pressure outlet,
// no-slip walls, eps = 1.
//
// References: plane Poiseuille u = 6 U x (W - x) / W^2, -dp/dy = 12 mu U / W^2, and
// Hagen–Poiseuille u = 2 U (1 - r^2/R^2), -dp/dz = 8 mu U / R^2 (R = 7.65 mm on 21
// radial cells, axis r = 0 a symmetry line). Re = rho U W / mu = 17, so the profile has
// developed (entrance length ~ 0.05 Re W = 13 mm) at the station y = 45 mm.
// Acceptance (the plan): profile within 1 % of the peak velocity at the paper's grid;
// also the pressure gradient within 1 %. The staggered scheme's own bias on this grid
// is known: the half-cell wall treatment offsets the profile by (h/W)^2 of the peak
// (0.23 %) and the midpoint mass balance shifts the gradient by 2 (h/W)^2 (0.45 %).
// Figure: the developed profiles against the exact ones.
#include <cmath>
#include <string>

#include "solver/fluid/simple_solver.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using namespace fbvv::fluid;

constexpr double W = 0.0153, H = 0.06, U = 0.26, mu = 2.29e-5, rho = 9.67e-2;

void channel(results::CaseResult& out, bool pipe) {
  const std::string tag = pipe ? "pipe" : "channel";
  const double half = pipe ? W / 2 : W;  // radius or width
  const StaggeredGrid g({21, 82, 0.0, half, 0.0, H,
                         pipe ? CoordinateSystem::axisymmetric : CoordinateSystem::planar});
  BoundaryConditions bc(g);
  bc.uniform_inlet(Side::south, U).pressure_outlet(Side::north, 0.0);
  if (pipe) bc.wall(Side::west, BoundaryKind::free_slip_wall);  // the axis
  GasPhysics ph;
  ph.gravity = false;  // the gradient is then the viscous one alone
  SimpleSettings st;
  st.max_iterations = 5000;
  st.momentum_tolerance = st.mass_tolerance = 1e-10;
  GasSolver s(g, {}, {}, bc, {rho, mu}, ph, st);
  const auto rep = s.solve_steady();
  const int j = 61;  // y_c = 45.0 mm
  auto exact = [&](double x) {
    return pipe ? 2 * U * (1 - x * x / (half * half)) : 6 * U * x * (W - x) / (W * W);
  };
  const double peak = pipe ? 2 * U : 1.5 * U;
  results::Series prof{"profile_" + tag, {"x [m]", "v [m/s]", "v_exact [m/s]"}, {}};
  double worst = 0;
  for (int i = 0; i < g.nx(); ++i) {
    const double x = g.x_center(i);
    const double v = 0.5 * (s.velocity(1)[g.y_face(i, j)] + s.velocity(1)[g.y_face(i, j + 1)]);
    worst = std::max(worst, std::abs(v - exact(x)) / peak);
    prof.rows.push_back({x, v, exact(x)});
  }
  const int ic = pipe ? 0 : g.nx() / 2;
  const double dpdy =
      (s.pressure()[g.cell(ic, j + 1)] - s.pressure()[g.cell(ic, j - 1)]) / (2 * g.dy());
  const double dpdy_exact = pipe ? -8 * mu * U / (half * half) : -12 * mu * U / (W * W);
  const std::string name = pipe ? "Hagen-Poiseuille pipe" : "plane Poiseuille";
  out.metrics.push_back(
      at_most(tag + "_profile_error", worst, 0.01, "1",
              name + ": max |v - v_exact| / v_peak at y = 45 mm, 21 cells across"));
  out.metrics.push_back(
      within_rel(tag + "_pressure_gradient", dpdy, dpdy_exact, 0.01, "Pa/m",
                 name + ": dp/dy at y = 45 mm vs " + (pipe ? "-8 mu U / R^2" : "-12 mu U / W^2")));
  out.metrics.push_back(info(tag + "_pressure_gradient_rel_error", dpdy / dpdy_exact - 1, "1",
                             name + ": relative error of the gradient"));
  out.metrics.push_back(within_abs(tag + "_converged", rep.converged ? 1.0 : 0.0, 1.0, 0.0, "1",
                                   name + ": SIMPLE converged to 1e-10"));
  out.metrics.push_back(at_most(tag + "_mass_residual", rep.final_mass_residual, 1e-12, "1",
                                name + ": largest cell mass imbalance / throughput"));
  out.metrics.push_back(
      info(tag + "_iterations", rep.iterations, "1", name + ": SIMPLE iterations"));
  out.plots.push_back({"profile_" + tag,
                       name + " on the Kuwagi grid (y = 45 mm)",
                       pipe ? "r [m]" : "x [m]",
                       "v [m/s]",
                       false,
                       false,
                       {{prof.name, "x [m]", "v [m/s]", "SIMPLE, 21 cells", "points"},
                        {prof.name, "x [m]", "v_exact [m/s]", "exact", "lines"}}});
  out.series.push_back(std::move(prof));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Gas phase: plane Poiseuille and Hagen-Poiseuille flow on the Kuwagi grid";
  r.description =
      "Developing laminar flow of the Kuwagi gas (u0 = 0.26 m/s, Re = 17) through a 15.3 mm "
      "channel and a 15.3 mm pipe, 21 cells across, 82 along 60 mm; the developed profile and "
      "pressure gradient against the exact solutions.";
  channel(r, false);
  channel(r, true);
  return r;
}

FBVV_VERIFICATION_CASE("fluid-channel", "Gas phase: Poiseuille flow at the Kuwagi grid", run);

}  // namespace
}  // namespace fbvv::verification
