// fluid-mms: method of manufactured solutions for the locally averaged gas equations
// (physics notes §2, S2 form with every term: convection, -eps grad p, drag
// -beta (u - v_p), eps rho g and the full viscous stress div(eps tau)).
//
// The manufactured fields (verification/reference/generate_fluid_mms.py, sympy) have
// a voidage eps(x, y) between 0.5 and 0.9, a drag coefficient beta(x, y) and a
// particle velocity v_p(x, y); the velocity comes from a stream function of eps u,
// so continuity holds exactly, and the exact momentum source is added at every
// velocity node. Boundaries carry the exact velocity (normal: the exact face flux
// from psi differences, so the discrete boundary fluxes balance to round-off;
// tangential: the exact value), the axis r = 0 is a symmetry line, and the pressure
// level is pinned (compared after removing the mean difference).
// Four runs on 16^2, 32^2, 64^2 cells: planar and axisymmetric, central convection
// (formal order 2) and upwind (formal order 1). Acceptance: the observed order of the
// volume-weighted RMS errors of u, v and p from the two finest grids within +-0.2 of
// the formal order; SIMPLE converged to 1e-10 (iteration error far below the 1e-4
// discretisation error of the finest grid); the cell mass imbalance of the returned
// fields at the linear solver's tolerance (direct LDL^T: round-off).
// Figure: error against h, log-log, with slopes 1 and 2.
#include <cmath>
#include <string>
#include <vector>

#include "solver/fluid/simple_solver.hpp"
#include "verification/common/binary_impact.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/fluid_mms_fields.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using namespace fbvv::fluid;

constexpr double rho = 1.0, mu = 0.02, gx = 0.0, gy = -1.0;  // Re ~ 100 on the unit square
const int grids[] = {16, 32, 64};

struct MmsRun {
  double h = 0;
  double err[3] = {0, 0, 0};  ///< u, v, p
  double final_mass = 0;
  int iterations = 0;
  bool converged = false;
};

template <class F>
BoundaryConditions exact_boundaries(const StaggeredGrid& g) {
  const bool axi = g.axisymmetric();
  BoundaryConditions bc(g);
  for (int k = 0; k < 4; ++k) {
    const Side side = static_cast<Side>(k);
    auto& c = bc.side(side);
    const int axis = normal_axis(side);
    const double pos = outward_sign(side) > 0 ? 1.0 : 0.0;
    const int n = static_cast<int>(c.kind.size());
    for (int f = 0; f < n; ++f) {
      if (axi && side == Side::west) {
        c.kind[f] = BoundaryKind::free_slip_wall;  // the axis
        continue;
      }
      c.kind[f] = BoundaryKind::velocity_inlet;
      // Superficial normal velocity = exact flux through the face / its area:
      // planar eps u = dpsi/dy, eps v = -dpsi/dx; axisymmetric r eps u_r = -dpsi/dz,
      // r eps u_z = dpsi/dr.
      if (axis == 0) {
        const double dpsi =
            F::psi(pos, g.y_face_position(f + 1)) - F::psi(pos, g.y_face_position(f));
        c.normal_velocity[f] = axi ? -dpsi / (pos * g.dy()) : dpsi / g.dy();
      } else {
        const double dpsi =
            F::psi(g.x_face_position(f + 1), pos) - F::psi(g.x_face_position(f), pos);
        c.normal_velocity[f] = axi ? dpsi / (g.x_center(f) * g.dx()) : -dpsi / g.dx();
      }
    }
    for (int t = 0; t <= n; ++t)
      c.tangential_velocity[t] =
          axis == 0 ? F::v(pos, g.y_face_position(t)) : F::u(g.x_face_position(t), pos);
  }
  return bc;
}

template <class F>
MmsRun run_mms(int n, bool axi, ConvectionScheme scheme) {
  const StaggeredGrid g(
      {n, n, 0.0, 1.0, 0.0, 1.0, axi ? CoordinateSystem::axisymmetric : CoordinateSystem::planar});
  GasPhysics ph;
  ph.gravity_x = gx;
  ph.gravity_y = gy;
  ph.scheme = scheme;
  SimpleSettings st;
  st.max_iterations = 20000;
  st.momentum_tolerance = st.mass_tolerance = 1e-10;
  GasSolver s(g, {}, {}, exact_boundaries<F>(g), {rho, mu}, ph, st);
  const int nc = g.cell_count();
  Eigen::VectorXd eps(nc), beta(nc), vpx(nc), vpy(nc);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = g.x_center(i), y = g.y_center(j);
      const int c = g.cell(i, j);
      eps[c] = F::eps(x, y);
      beta[c] = F::beta(x, y);
      vpx[c] = F::vpx(x, y);
      vpy[c] = F::vpy(x, y);
    }
  s.set_initial_voidage(eps);
  s.set_drag(beta, vpx, vpy);
  Eigen::VectorXd su = Eigen::VectorXd::Zero(g.x_face_count());
  Eigen::VectorXd sv = Eigen::VectorXd::Zero(g.y_face_count());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = g.x_face_position(i);
      if (!(axi && i == 0)) su[g.x_face(i, j)] = F::sx(x, g.y_center(j), rho, mu, gx, gy);
    }
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i < n; ++i)
      sv[g.y_face(i, j)] = F::sy(g.x_center(i), g.y_face_position(j), rho, mu, gx, gy);
  s.set_face_momentum_source(su, sv);
  const auto rep = s.solve_steady();

  MmsRun out;
  out.h = 1.0 / n;
  out.iterations = rep.iterations;
  out.converged = rep.converged;
  out.final_mass = rep.final_mass_residual;
  // Volume-weighted RMS errors (per radian in r-z): pressure after removing the mean
  // difference (its level is free), velocities on their own control volumes.
  auto weight = [&](double r) { return axi ? r : 1.0; };
  double vol = 0, pn = 0, pe = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double w = weight(g.x_center(i));
      vol += w;
      pn += w * s.pressure()[g.cell(i, j)];
      pe += w * F::p(g.x_center(i), g.y_center(j));
    }
  const double shift = (pe - pn) / vol;
  double ep = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double d = s.pressure()[g.cell(i, j)] + shift - F::p(g.x_center(i), g.y_center(j));
      ep += weight(g.x_center(i)) * d * d;
    }
  double eu = 0, wu = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = g.x_face_position(i), w = weight(x) * (i == 0 || i == n ? 0.5 : 1.0);
      const double exact = axi && i == 0 ? 0.0 : F::u(x, g.y_center(j));
      eu += w * std::pow(s.velocity(0)[g.x_face(i, j)] - exact, 2);
      wu += w;
    }
  double ev = 0, wv = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i < n; ++i) {
      const double w = weight(g.x_center(i)) * (j == 0 || j == n ? 0.5 : 1.0);
      ev += w *
            std::pow(s.velocity(1)[g.y_face(i, j)] - F::v(g.x_center(i), g.y_face_position(j)), 2);
      wv += w;
    }
  out.err[0] = std::sqrt(eu / wu);
  out.err[1] = std::sqrt(ev / wv);
  out.err[2] = std::sqrt(ep / vol);
  return out;
}

void study(results::CaseResult& out, bool axi, ConvectionScheme scheme) {
  const std::string tag = std::string(axi ? "axisymmetric" : "planar") +
                          (scheme == ConvectionScheme::central ? "_central" : "_upwind");
  const double formal = scheme == ConvectionScheme::central ? 2.0 : 1.0;
  std::vector<MmsRun> runs;
  for (int n : grids)
    runs.push_back(axi ? run_mms<mms::AxisymmetricField>(n, true, scheme)
                       : run_mms<mms::PlanarField>(n, false, scheme));
  results::Series s{"mms_" + tag, {"h [1]", "err_u [m/s]", "err_v [m/s]", "err_p [Pa]"}, {}};
  bool converged = true;
  double worst_mass = 0;
  int iterations = 0;
  for (const auto& r : runs) {
    s.rows.push_back({r.h, r.err[0], r.err[1], r.err[2]});
    converged = converged && r.converged;
    worst_mass = std::max(worst_mass, r.final_mass);
    iterations += r.iterations;
  }
  const char* names[3] = {"u", "v", "p"};
  const std::size_t last = runs.size() - 1;
  for (int q = 0; q < 3; ++q) {
    const double order = std::log(runs[last - 1].err[q] / runs[last].err[q]) /
                         std::log(runs[last - 1].h / runs[last].h);
    out.metrics.push_back(
        within_abs("order_" + std::string(names[q]) + "_" + tag, order, formal, 0.2, "1",
                   std::string("observed order of the RMS error of ") + names[q] +
                       " from the two finest grids (32^2, 64^2) vs the formal order"));
    std::vector<double> h, e;
    for (const auto& r : runs) h.push_back(r.h), e.push_back(r.err[q]);
    out.metrics.push_back(info("order_lsq_" + std::string(names[q]) + "_" + tag,
                               observed_order(h, e), "1",
                               "least-squares order over the three grids"));
    out.metrics.push_back(info("error_" + std::string(names[q]) + "_" + tag + "_finest",
                               runs[last].err[q], q == 2 ? "Pa" : "m/s", "RMS error on 64^2"));
  }
  out.metrics.push_back(within_abs("simple_converged_" + tag, converged ? 1.0 : 0.0, 1.0, 0.0, "1",
                                   "1 if SIMPLE reached 1e-10 on every grid"));
  out.metrics.push_back(at_most("mass_residual_" + tag, worst_mass, 1e-12, "1",
                                "largest cell mass imbalance / throughput of the returned fields "
                                "(direct pressure-correction solve: round-off)"));
  out.metrics.push_back(
      info("simple_iterations_" + tag, iterations, "1", "SIMPLE iterations, three grids"));
  // Reference slopes through the finest error of u.
  const double e0 = runs[last].err[0], h0 = runs[last].h;
  for (auto& row : s.rows) {
    row.push_back(e0 * std::pow(row[0] / h0, formal));
  }
  s.columns.push_back("slope_" + std::to_string(static_cast<int>(formal)) + " [m/s]");
  out.plots.push_back({"mms_" + tag,
                       "MMS convergence, " + tag,
                       "h (domain 1 x 1)",
                       "RMS error",
                       true,
                       true,
                       {{s.name, "h [1]", "err_u [m/s]", "u", "linespoints"},
                        {s.name, "h [1]", "err_v [m/s]", "v", "linespoints"},
                        {s.name, "h [1]", "err_p [Pa]", "p", "linespoints"},
                        {s.name, "h [1]", s.columns.back(),
                         "slope " + std::to_string(static_cast<int>(formal)), "lines"}}});
  out.series.push_back(std::move(s));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Gas phase: manufactured solution with a prescribed voidage field";
  r.description =
      "Locally averaged gas equations (S2 form, full viscous stress, gravity, implicit drag "
      "with a particle velocity field) with a manufactured solution on 16^2, 32^2, 64^2 grids; "
      "planar and axisymmetric, central (order 2) and upwind (order 1) convection.";
  for (bool axi : {false, true})
    for (auto scheme : {ConvectionScheme::central, ConvectionScheme::upwind}) study(r, axi, scheme);
  return r;
}

FBVV_VERIFICATION_CASE("fluid-mms", "Gas phase: manufactured solution, observed order", run);

}  // namespace
}  // namespace fbvv::verification
