// contact-frep: Kuwagi's rebound approximation (Eq. 25-28: t*_1, t*_2, t_m, F_rep)
// against the exact solution of K21 (Eq. 22-24), over a sweep of restitution e,
// overlap x_0, approach velocity v_0 and load sum F_0 (physics.md §1.6).
//
// References:
//  - the exact K22 solution: zero crossings by GSL Brent, the maximum in closed form
//    (rebound_exact);
//  - SUNDIALS CVODE on K21 in scaled variables (tau = t sqrt(k/m), xi = x/X) at rtol
//    1e-12, integrated forward and backward in time with root finding on x = 0 and
//    x' = 0: it must agree with the exact solution to 1e-8 (times relative to the
//    contact time pi/omega, forces relative to F_rep);
//  - an analytic property of the approximation: t_m sits at omega t + beta = pi/2, the
//    exact maximum at atan2(omega, lambda), so in the same oscillation
//      (F_paper - sum F_0) / (F_exact - sum F_0) = exp(-g asin(g)/sqrt(1-g^2)) / sqrt(1-g^2)
//    with g the damping ratio: the approximation always underestimates, by a factor
//    that depends on e only. This gives an a-priori error bound
//      b = (1/rho - 1) |F_paper - sum F_0|
//    computable from the approximation alone; the criterion F_rep < F_c must never flip
//    between the two methods where both F_rep are farther than b from F_c.
// At eta = 0 (e = 1) the approximation is exact: all errors <= 1e-10.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solver/analysis/rebound_criterion.hpp"
#include "solver/contact/damping.hpp"
#include "solver/core/constants.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/cvode_integrator.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using analysis::ReboundInput;
constexpr double pi = constants::pi;

// Kuwagi pair: two 200 um steel shots, m* = m/2, k = 800 N/m.
const double kMStar = 7800 * pi * std::pow(200e-6, 3) / 12;
const double kK = 800;

ReboundInput make_input(double e, double x0, double v0, double f0) {
  const double g = contact::damping_ratio_from_restitution(e);
  return {kMStar, kK, 2 * g * std::sqrt(kK * kMStar), x0, v0, f0};
}

double rho_of(double g) {
  return std::exp(-g * std::asin(g) / std::sqrt(1 - g * g)) / std::sqrt(1 - g * g);
}

struct CvodeRebound {
  double t1, t2, t_max, x_max;
};

/// K21 by CVODE: backward to the previous zero (t1), forward to the next zero (t2),
/// and towards the maximum (forward if x is rising at 0, backward otherwise).
CvodeRebound cvode_rebound(const ReboundInput& in, const analysis::ReboundAnalysis& ex) {
  const double w0 = std::sqrt(in.stiffness / in.mass);
  const double g = in.damping / (2 * std::sqrt(in.stiffness * in.mass));
  const double scale = std::abs(in.overlap) + std::abs(in.approach_velocity) / w0 +
                       std::abs(in.compressive_force) / in.stiffness;
  const double load = in.compressive_force / (in.stiffness * scale);
  const OdeRhs rhs = [=](double, const double* y, double* dy) {
    dy[0] = y[1];
    dy[1] = load - 2 * g * y[1] - y[0];
  };
  const std::vector<double> y0{in.overlap / scale, in.approach_velocity / (w0 * scale)};
  CvodeOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-15;
  opt.max_step = 0.05;
  auto run = [&](double tau_end, OdeEvent ev) {
    CvodeIntegrator ode(rhs, y0, 0.0, opt, std::move(ev));
    ode.advance_to(tau_end);
    if (!ode.event_reached()) throw NumericalError("contact-frep: CVODE event not reached");
    return std::make_pair(ode.time() / w0, ode.state()[0] * scale);
  };
  const auto x_event = [](double, const double* y) { return y[0]; };
  const auto v_event = [](double, const double* y) { return y[1]; };
  CvodeRebound r{ex.t1, ex.t2, 0, 0};  // a zero the exact solution lacks is not searched
  if (std::isfinite(ex.t1)) r.t1 = run(-4 * pi, x_event).first;
  if (std::isfinite(ex.t2)) r.t2 = run(4 * pi, x_event).first;
  const auto mx = run(ex.t_m >= 0 ? 4 * pi : -4 * pi, v_event);
  r.t_max = mx.first;
  r.x_max = mx.second;
  return r;
}

results::CaseResult run(const Context&) {
  results::CaseResult out;
  out.title = "Kuwagi rebound approximation (K25-K28) vs the exact solution";
  out.description =
      "Sweep over e (0.1-1), x0 (1e-8-4e-7 m), v0 (-0.1-0.1 m/s) and sum F0 (-1e-4-3e-4 N) for "
      "a pair of Kuwagi steel shots (m* = 1.63e-8 kg, k = 800 N/m): t*_1, t*_2, t_m and F_rep of "
      "the approximation vs the exact K22 solution (GSL roots, closed-form maximum), CVODE as a "
      "second reference, the analytic underestimation factor, and criterion flips.";
  const std::vector<double> es{0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 0.99, 1.0};
  const std::vector<double> x0s{1e-8, 1e-7, 4e-7};
  const std::vector<double> v0s{-0.1, -0.02, 0.0, 0.02, 0.1};
  const std::vector<double> f0s{-1e-4, 0.0, 3.2e-7, 1e-4, 3e-4};
  const std::vector<double> fc_factors{0.5,   0.8,   0.9,  0.95, 0.98, 0.99, 0.995, 0.999,
                                       1.001, 1.005, 1.01, 1.02, 1.05, 1.1,  1.2,   2.0};
  results::Series err{"frep_error_vs_e",
                      {"e [1]", "frep_max_rel_error [1]", "t_m_max_error [1]", "t2_max_error [1]",
                       "analytic_dynamic_error [1]"},
                      {}};
  double undamped_worst = 0, rho_worst = 0, cvode_worst = 0;
  double worst_f = 0, worst_e = 0, worst_x0 = 0, worst_v0 = 0, worst_f0 = 0;
  long points = 0, cycle_mismatch = 0, flips_outside = 0, flips_inside = 0;
  long decisions = 0, mismatch_flips = 0;
  double mismatch_worst = 0;
  for (double e : es) {
    const double g = contact::damping_ratio_from_restitution(e);
    const double rho = rho_of(g);
    double e_f = 0, e_tm = 0, e_t2 = 0;
    for (double x0 : x0s)
      for (double v0 : v0s)
        for (double f0 : f0s) {
          const auto in = make_input(e, x0, v0, f0);
          const auto ap = analysis::rebound_paper(in);
          const auto ex = analysis::rebound_exact(in);
          const analysis::DampedOverlap x(in);
          const double td = pi / x.omega();
          ++points;
          const double ef = rel_error(ap.repulsion_force, ex.repulsion_force);
          const double etm = std::abs(ap.t_m - ex.t_m) / td;
          const double et2 = std::isfinite(ap.t2) && std::isfinite(ex.t2)
                                 ? std::abs(ap.t2 - ex.t2) / td
                                 : (std::isinf(ap.t2) == std::isinf(ex.t2) ? 0.0 : NAN);
          const double et1 = std::isfinite(ap.t1) && std::isfinite(ex.t1)
                                 ? std::abs(ap.t1 - ex.t1) / td
                                 : (std::isinf(ap.t1) == std::isinf(ex.t1) ? 0.0 : NAN);
          // Same oscillation analysed: the two maxima are less than half a period apart
          // (same cycle: asin(g)/omega < td/2; neighbouring cycles: > 1.5 td).
          const bool same_cycle = std::abs(ap.t_m - ex.t_m) < td;
          if (e == 1.0) {
            for (double v : {ef, etm, et1, et2})
              undamped_worst = std::max(undamped_worst, std::isnan(v) ? INFINITY : v);
          }
          const double bound = (1 / rho - 1) * std::abs(ap.repulsion_force - f0);
          long flips_out = 0, flips_in = 0;
          for (double q : fc_factors) {  // the criterion at F_c around F_rep
            const double fc = q * ex.repulsion_force;
            if (!(fc > 0)) continue;
            const bool a_ok = analysis::neck_survives_rebound(ap, fc);
            const bool e_ok = analysis::neck_survives_rebound(ex, fc);
            ++decisions;
            if (a_ok == e_ok) continue;
            const bool outside = std::abs(ex.repulsion_force - fc) > bound &&
                                 std::abs(ap.repulsion_force - fc) > bound;
            (outside ? flips_out : flips_in) += 1;
          }
          if (!same_cycle) {
            ++cycle_mismatch;
            mismatch_flips += flips_out + flips_in;
            mismatch_worst = std::max(mismatch_worst, ef);
            continue;
          }
          flips_outside += flips_out;
          flips_inside += flips_in;
          if (std::abs(ex.repulsion_force - f0) > 0) {
            rho_worst = std::max(
                rho_worst, std::abs((ap.repulsion_force - f0) / (ex.repulsion_force - f0) - rho));
          }
          e_f = std::max(e_f, ef);
          e_tm = std::max(e_tm, etm);
          if (!std::isnan(et2)) e_t2 = std::max(e_t2, et2);
          if (ef > worst_f) {
            worst_f = ef;
            worst_e = e;
            worst_x0 = x0;
            worst_v0 = v0;
            worst_f0 = f0;
          }
          // CVODE on a subset.
          if (x0 == 1e-7 && (v0 == 0.1 || v0 == -0.1) && (f0 == 0.0 || f0 == 1e-4)) {
            const auto cv = cvode_rebound(in, ex);
            auto dt_err = [&](double a, double b) { return a == b ? 0.0 : std::abs(a - b) / td; };
            for (double d :
                 {dt_err(cv.t1, ex.t1), dt_err(cv.t2, ex.t2), std::abs(cv.t_max - ex.t_m) / td,
                  rel_error(in.stiffness * cv.x_max, ex.repulsion_force)})
              cvode_worst = std::max(cvode_worst, d);
          }
        }
    if (e < 1.0) err.rows.push_back({e, e_f, e_tm, e_t2, 1 - rho});
    if (e == 0.9) {  // Kuwagi's restitution
      out.metrics.push_back(
          info("frep_max_rel_error_e0.9", e_f, "1",
               "largest F_rep relative error at e = 0.9 (same-oscillation points)"));
      out.metrics.push_back(
          info("t2_max_error_e0.9", e_t2, "1", "largest t*_2 error / contact time at e = 0.9"));
    }
  }
  out.metrics.push_back(at_most("undamped_approximation_error", undamped_worst, 1e-10, "1",
                                "eta = 0: max error of t*_1, t*_2, t_m (/ contact time) and F_rep "
                                "(relative) of K25-K28 vs exact"));
  out.metrics.push_back(at_most("cvode_vs_exact", cvode_worst, 1e-8, "1",
                                "CVODE (rtol 1e-12) vs the exact solution: t*_1, t*_2, t_max "
                                "(/ contact time), F_rep (relative), 40 sweep points"));
  out.metrics.push_back(
      at_most("underestimation_factor_error", rho_worst, 1e-10, "1",
              "|(F_paper - F0)/(F_exact - F0) - rho(gamma)| over the sweep points "
              "that analyse the same oscillation"));
  out.metrics.push_back(within_abs("criterion_flips_outside_bound",
                                   static_cast<double>(flips_outside), 0.0, 0.0, "1",
                                   "paper vs exact criterion disagreements with both F_rep farther "
                                   "than the a-priori bound from F_c (same-oscillation points)"));
  out.metrics.push_back(info("criterion_flips_inside_bound", static_cast<double>(flips_inside), "1",
                             "disagreements inside the bound band (of " +
                                 std::to_string(decisions) + " decisions at all points)"));
  out.metrics.push_back(
      info("sweep_points", static_cast<double>(points), "1", "parameter combinations"));
  out.metrics.push_back(
      info("cycle_mismatch_points", static_cast<double>(cycle_mismatch), "1",
           "points where the approximation analyses another oscillation than the "
           "exact solution (turning points of loaded or strongly damped contacts)"));
  out.metrics.push_back(info("cycle_mismatch_criterion_flips", static_cast<double>(mismatch_flips),
                             "1", "criterion disagreements at those points (no bound applies)"));
  out.metrics.push_back(info("cycle_mismatch_max_frep_rel_error", mismatch_worst, "1",
                             "largest F_rep relative difference at those points"));
  out.metrics.push_back(info("frep_max_rel_error", worst_f, "1",
                             "largest relative error of the approximate F_rep over the "
                             "same-oscillation points"));
  out.metrics.push_back(info("frep_max_rel_error_at_e", worst_e, "1", "e of the largest error"));
  out.metrics.push_back(info("frep_max_rel_error_at_x0", worst_x0, "m", "x0 of the largest error"));
  out.metrics.push_back(
      info("frep_max_rel_error_at_v0", worst_v0, "m/s", "v0 of the largest error"));
  out.metrics.push_back(
      info("frep_max_rel_error_at_f0", worst_f0, "N", "sum F0 of the largest error"));
  for (double e : {0.9, 0.5})
    out.metrics.push_back(
        info("analytic_dynamic_error_e" + std::to_string(static_cast<int>(e * 10)),
             1 - rho_of(contact::damping_ratio_from_restitution(e)), "1",
             "1 - rho: relative underestimate of F_rep - sum F0 at this e"));
  // What the particle-mass reading of K21's m would change (K collision at 0.1 m/s, e = 0.9).
  {
    const auto in = make_input(0.9, 1e-9, 0.1, 0.0);
    ReboundInput alt = in;
    alt.mass = 2 * in.mass;  // m = particle mass, eta unchanged (the DEM's damping)
    out.metrics.push_back(info(
        "frep_particle_mass_reading_ratio",
        analysis::rebound_exact(alt).repulsion_force / analysis::rebound_exact(in).repulsion_force,
        "1", "F_rep with m = particle mass / with m = m* (exact solution)"));
  }
  out.series.push_back(std::move(err));
  out.plots.push_back(
      {"frep_error_vs_e",
       "Error of the K25-K28 approximation over the sweep",
       "restitution coefficient e",
       "largest relative error",
       false,
       true,
       {{"frep_error_vs_e", "e [1]", "frep_max_rel_error [1]", "F_rep", "linespoints"},
        {"frep_error_vs_e", "e [1]", "t_m_max_error [1]", "t_m / contact time", "linespoints"},
        {"frep_error_vs_e", "e [1]", "t2_max_error [1]", "t*_2 / contact time", "linespoints"},
        {"frep_error_vs_e", "e [1]", "analytic_dynamic_error [1]", "1 - rho(gamma) (analytic)",
         "lines"}}});
  // One trajectory: exact x(t) and the undamped-envelope approximation, e = 0.5.
  {
    const auto in = make_input(0.5, 1e-7, 0.05, 3e-5);
    const analysis::DampedOverlap x(in);
    const auto ap = analysis::rebound_paper(in);
    const auto ex = analysis::rebound_exact(in);
    results::Series tr{"rebound_trajectory", {"t [s]", "x_exact [m]", "x_no_decay [m]"}, {}};
    // Range from the finite zeros and maxima (a zero may be missing: +-inf).
    double lo = std::min(ap.t_m, ex.t_m), hi = std::max(ap.t_m, ex.t_m);
    for (double t : {ap.t1, ap.t2, ex.t1, ex.t2})
      if (std::isfinite(t)) {
        lo = std::min(lo, t);
        hi = std::max(hi, t);
      }
    const double pad = 0.2 * (hi - lo);
    lo -= pad;
    hi += pad;
    for (int q = 0; q <= 300; ++q) {
      const double t = lo + (hi - lo) * q / 300;
      tr.rows.push_back(
          {t, x.overlap(t), x.amplitude() * std::sin(x.omega() * t + x.phase()) + x.offset()});
    }
    results::Series marks{"rebound_marks", {"t [s]", "x_paper_marks [m]", "x_exact_marks [m]"}, {}};
    auto mark = [&](double t, double xp, double xe) {
      if (std::isfinite(t)) marks.rows.push_back({t, xp, xe});
    };
    mark(ap.t1, 0.0, NAN);
    mark(ap.t2, 0.0, NAN);
    mark(ap.t_m, ap.max_overlap, NAN);
    mark(ex.t1, NAN, 0.0);
    mark(ex.t2, NAN, 0.0);
    mark(ex.t_m, NAN, ex.max_overlap);
    out.series.push_back(std::move(tr));
    out.series.push_back(std::move(marks));
    out.plots.push_back(
        {"rebound_trajectory",
         "Overlap of a sampled contact (e = 0.5, x0 = 0.1 um, v0 = 0.05 m/s, F0 = 30 uN)",
         "t_c [s]",
         "overlap x [m]",
         false,
         false,
         {{"rebound_trajectory", "t [s]", "x_exact [m]", "exact (K22)", "lines"},
          {"rebound_trajectory", "t [s]", "x_no_decay [m]", "without the decay (K25)", "lines"},
          {"rebound_marks", "t [s]", "x_paper_marks [m]", "t*_1, t*_2, t_m (paper)", "points"},
          {"rebound_marks", "t [s]", "x_exact_marks [m]", "exact zeros and maximum", "points"}}});
  }
  return out;
}

FBVV_VERIFICATION_CASE("contact-frep", "Kuwagi rebound approximation (K25-K28) vs exact", run);

}  // namespace
}  // namespace fbvv::verification
