// neck-hertz-time: the collision-time correction of the neck clock (Kuwagi 2000 Eq. 9-15;
// physics.md §1.5): the neck at the end of a softened (k = 800 N/m) collision must equal
// the neck at the end of the real Hertzian collision.
//
// References:
//  - the Hertzian collision: SUNDIALS CVODE on m* x'' = -K x^{3/2} (scaled: xi'' =
//    -(5/4) xi^{3/2}, xi'(0) = 1, rtol 1e-12) with root finding for the maximum and the
//    separation, giving t_H; the reference neck is the Kuczynski closed form at
//    t_neck,0 + t_H (K5);
//  - the softened collision: the solid-bridge law stepped at Kuwagi's dt = 1e-6 s (and
//    1e-7 s) along the exact damped linear trajectory (K22 with sum F_0 = 0, e = 0.9),
//    starting at a random sub-step phase; the neck when the overlap first returns to
//    zero must match the reference within 0.5 % (vv-plan);
//  - the same with the law's own force integrated by leapfrog (a DEM-like run), reported.
// Both clock modes are run: "exact" (3.218 (m*^2/(K^2 v))^{1/5}, damped linear
// duration) and "paper" (K11's 2.44 with the particle mass, K12 with m*). The effect of
// other readings of K11 (2.44 with m*, 2.9432 with m*) and of the K15 catch-up is
// reported. Rupture is disabled (sigma = tau = 1e30 Pa) so the end-of-collision neck
// can be observed; the clock does not depend on the strengths.
#include <cmath>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solver/contact/damping.hpp"
#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/solid_bridge.hpp"
#include "solver/core/constants.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/cvode_integrator.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

constexpr double pi = constants::pi;
const double kE = 8.0e10, kNu = 0.28, kRadius = 100e-6, kRho = 7800, kK = 800, kRestitution = 0.9;
const double kMass = kRho * 4.0 / 3.0 * pi * std::pow(kRadius, 3);
const double kMStar = kMass / 2;

/// Dimensionless undamped Hertz duration tau_H = t_H v / delta_max by CVODE.
double cvode_hertz_tau() {
  CvodeOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-15;
  opt.max_step = 1e-2;
  const OdeRhs rhs = [](double, const double* y, double* dy) {
    dy[0] = y[1];
    dy[1] = -1.25 * std::pow(std::max(y[0], 0.0), 1.5);
  };
  CvodeIntegrator up(rhs, {0.0, 1.0}, 0.0, opt, [](double, const double* y) { return y[1]; });
  up.advance_to(10.0);
  if (!up.event_reached()) throw NumericalError("neck-hertz-time: no maximum overlap");
  CvodeIntegrator down(rhs, up.state(), up.time(), opt,
                       [](double, const double* y) { return y[0]; });
  down.advance_to(10.0);
  if (!down.event_reached()) throw NumericalError("neck-hertz-time: no separation");
  return down.time();
}

contact::LinearSpringDashpotParams spring() {
  contact::LinearSpringDashpotParams s;
  s.normal_stiffness = s.tangential_stiffness = kK;
  s.restitution = s.tangential_restitution = kRestitution;
  return s;
}

contact::SolidBridgeParams bridge_params(contact::HertzTimeCoefficient mode, bool catch_up) {
  contact::SolidBridgeParams p;
  p.sintering_start_time = 0.0;
  p.tensile_strength = p.shear_strength = 1e30;  // no rupture: observe the neck
  p.clock.coefficient = mode;
  p.clock.catch_up = catch_up;
  p.youngs_modulus = kE;
  p.poisson_ratio = kNu;
  return p;
}

contact::ContactGeometry geometry(double overlap, double vn) {
  contact::ContactGeometry g;
  g.normal = Vec3::UnitX();
  g.overlap = overlap;
  g.relative_velocity = g.relative_velocity_half = vn * Vec3::UnitX();
  g.reduced_mass = kMStar;
  g.particle_mass = kMass;
  g.reduced_radius = kRadius / 2;
  return g;
}

contact::NeckState initial_state(double t0) {
  contact::NeckState s;
  if (t0 > 0) {  // a bond stretched apart that is compressed again
    s.bonded = true;
    s.neck_time = s.real_neck_time = t0;
  }
  return s;
}

struct SoftResult {
  double neck_radius = 0;
  double after = 0;      // time from the overlap's return to zero to the last sample [s]
  double real_time = 0;  // contact time from the onset to the last sample [s]
  double neck_time = 0;
  std::vector<std::vector<double>> path;  // contact time [s], neck radius [m]
};

/// Steps the law along the exact damped linear collision x = e^{-lt} (v/w) sin(w t),
/// the first sample `phase` steps after the onset; stops at the first x <= 0.
SoftResult soft_exact(const contact::SolidBridge& b, double v, double dt, double phase, double t0) {
  const double eta = b.spring().normal_damping(geometry(0, 0));
  const double lam = eta / (2 * kMStar);
  const double w = std::sqrt(kK / kMStar - lam * lam);
  contact::NeckState s = initial_state(t0);
  Vec3 ts = Vec3::Zero();
  SoftResult out;
  for (int n = 0; n < 1000000; ++n) {
    const double t = (n + phase) * dt;
    const double x = std::exp(-lam * t) * v / w * std::sin(w * t);
    const double xd = std::exp(-lam * t) * v / w * (w * std::cos(w * t) - lam * std::sin(w * t));
    b.evaluate(geometry(x, xd), ts, s, 1.0 + t, dt);
    out.path.push_back({t, s.neck_radius});
    if (x <= 0) {
      out.after = t - pi / w;  // the damped linear collision ends at pi/w
      out.real_time = t;
      break;
    }
  }
  out.neck_radius = s.neck_radius;
  out.neck_time = s.neck_time;
  return out;
}

/// The law's own force integrated by leapfrog on the relative coordinate; returns the
/// neck radius and the time since the (interpolated) end of the collision.
std::pair<double, double> soft_leapfrog(const contact::SolidBridge& b, double v, double dt,
                                        double t0) {
  contact::NeckState s = initial_state(t0);
  Vec3 ts = Vec3::Zero();
  double x = -0.3 * v * dt, u = v;  // gap 0.3 step before contact, approaching at v
  double t = 1.0;
  double a = 0;
  for (int n = 0; n < 1000000; ++n) {
    u += a * dt;  // u at t_{n+1/2}
    const double x_next = x + u * dt;
    t += dt;
    const auto f = b.evaluate(geometry(x_next, u), ts, s, t, dt);
    a = -f.contact.normal_force / kMStar;
    if (x > 0 && x_next <= 0) return {s.neck_radius, dt * -x_next / (x - x_next)};
    x = x_next;
  }
  throw NumericalError("neck-hertz-time: the leapfrog collision did not end");
}

results::CaseResult run(const Context&) {
  results::CaseResult out;
  out.title = "Neck clock: softened vs Hertzian collision (Kuwagi K9-K15)";
  out.description =
      "Two 200 um steel shots (E = 80 GPa, nu = 0.28, rho = 7800), k = 800 N/m, e = 0.9, 1273 K, "
      "smooth surface. The solid-bridge law's corrected clock over a softened collision vs the "
      "Kuczynski neck after the real Hertzian collision time (CVODE), v_r = 0.01-1 m/s, new necks "
      "and re-compressed 1 ms necks, both K11 modes.";
  const double tau_h = cvode_hertz_tau();
  out.metrics.push_back(within_rel(
      "cvode_hertz_tau", tau_h, contact::hertz_duration_coefficient() * std::pow(1.25, -0.4), 1e-9,
      "1", "CVODE t_H v / delta_max (rtol 1e-12) vs 2 Gamma(7/5) sqrt(pi)/Gamma(9/10)"));
  const double e_star = contact::effective_youngs_modulus(kE, kNu, kE, kNu);
  const double k_h = contact::hertz_constant(e_star, kRadius / 2);
  const contact::KuczynskiParams kp =
      contact::kuczynski_params(bridge_params(contact::HertzTimeCoefficient::exact, false));
  const std::vector<double> speeds{0.01, 0.05, 0.1, 0.3, 1.0};
  results::Series errs{"neck_error_vs_speed",
                       {"v_r [m/s]", "exact_mode [1]", "paper_mode [1]", "exact_mode_leapfrog [1]",
                        "k11_with_m_star [1]", "k11_2.9432_m_star [1]"},
                       {}};
  for (const auto mode :
       {contact::HertzTimeCoefficient::exact, contact::HertzTimeCoefficient::paper}) {
    const std::string tag = mode == contact::HertzTimeCoefficient::exact ? "exact" : "paper";
    const contact::SolidBridge bridge(bridge_params(mode, false), spring());
    for (double dt : {1e-6, 1e-7}) {
      double worst = 0;
      for (double v : speeds)
        for (double t0 : {0.0, 1e-3})
          for (double phase : {0.137, 0.731}) {
            const double x_max = std::pow(5 * kMStar * v * v / (4 * k_h), 0.4);
            const double t_h = tau_h * x_max / v;
            // After the overlap returns to zero the neck keeps growing in real time.
            const auto soft = soft_exact(bridge, v, dt, phase, t0);
            const double x_ref = contact::kuczynski_surface_radius(kp, t0 + t_h + soft.after);
            worst = std::max(worst, rel_error(soft.neck_radius, x_ref));
          }
      const std::string dtag = dt == 1e-6 ? "dt1e-6" : "dt1e-7";
      out.metrics.push_back(at_most("neck_end_error_" + tag + "_" + dtag, worst, 5e-3, "1",
                                    "max |x_soft/x_Hertz - 1| over v_r, t_neck,0 in {0, 1 ms}, "
                                    "onset phase; exact linear trajectory, " +
                                        tag + " clock"));
    }
  }
  // Per-speed table (new necks, dt = 1e-6), leapfrog DEM-like run, other K11 readings.
  const contact::SolidBridge exact(bridge_params(contact::HertzTimeCoefficient::exact, false),
                                   spring());
  const contact::SolidBridge paper(bridge_params(contact::HertzTimeCoefficient::paper, false),
                                   spring());
  double worst_leap = 0;
  for (double v : speeds) {
    const double x_max = std::pow(5 * kMStar * v * v / (4 * k_h), 0.4);
    const double t_h = tau_h * x_max / v;
    auto x_ref = [&](double after) { return contact::kuczynski_surface_radius(kp, t_h + after); };
    const auto s_ex = soft_exact(exact, v, 1e-6, 0.37, 0);
    const auto s_pa = soft_exact(paper, v, 1e-6, 0.37, 0);
    const auto s_lf = soft_leapfrog(exact, v, 1e-6, 0);
    const double e_ex = s_ex.neck_radius / x_ref(s_ex.after) - 1;
    const double e_pa = s_pa.neck_radius / x_ref(s_pa.after) - 1;
    const double e_lf = s_lf.first / x_ref(s_lf.second) - 1;
    worst_leap = std::max(worst_leap, std::abs(e_lf));
    const double t_k11_mstar = contact::kuwagi_hertz_duration(kMStar, k_h, v);
    const double t_29432 = 2.9432 * std::pow(kMStar * kMStar / (k_h * k_h * v), 0.2);
    errs.rows.push_back({v, e_ex, e_pa, e_lf, std::pow(t_k11_mstar / t_h, 1.0 / 7) - 1,
                         std::pow(t_29432 / t_h, 1.0 / 7) - 1});
  }
  out.metrics.push_back(
      info("neck_end_error_exact_leapfrog_dt1e-6", worst_leap, "1",
           "max |x/x_Hertz - 1| when the law's own force is integrated (leapfrog, "
           "14 steps per collision): includes the integrator's duration error"));
  const auto& row = errs.rows[2];  // v = 0.1 m/s
  out.metrics.push_back(info("neck_error_k11_read_with_m_star", row[4], "1",
                             "x error at 0.1 m/s if K11's 2.44 were used with m* (new neck)"));
  out.metrics.push_back(info("neck_error_coefficient_2.9432_m_star", row[5], "1",
                             "x error at 0.1 m/s with physics.md's 2.9432 (m*^2/(K^2 v))^(1/5)"));
  out.series.push_back(std::move(errs));
  out.plots.push_back(
      {"neck_error_vs_speed",
       "Neck at the end of a softened collision vs Hertzian (new neck, dt = 1 us)",
       "approach speed v_r [m/s]",
       "x_soft / x_Hertz - 1",
       true,
       false,
       {{"neck_error_vs_speed", "v_r [m/s]", "exact_mode [1]", "exact clock", "linespoints"},
        {"neck_error_vs_speed", "v_r [m/s]", "paper_mode [1]", "paper clock (K11 2.44, m)",
         "linespoints"},
        {"neck_error_vs_speed", "v_r [m/s]", "exact_mode_leapfrog [1]", "exact clock, leapfrog run",
         "linespoints"},
        {"neck_error_vs_speed", "v_r [m/s]", "k11_with_m_star [1]", "2.44 with m* (not used)",
         "lines"},
        {"neck_error_vs_speed", "v_r [m/s]", "k11_2.9432_m_star [1]", "2.9432 with m* (not used)",
         "lines"}}});

  // K15: catch-up at the end of the deformation vs the uncorrected clock (v = 0.1 m/s).
  {
    const double v = 0.1;
    const contact::SolidBridge with(bridge_params(contact::HertzTimeCoefficient::paper, true),
                                    spring());
    const auto with_k15 = soft_exact(with, v, 1e-7, 0.5, 0);
    const auto without = soft_exact(paper, v, 1e-7, 0.5, 0);
    out.metrics.push_back(
        within_rel("k15_neck_time_is_real_time", with_k15.neck_time, with_k15.real_time, 1e-5, "s",
                   "with K15, t_neck after the collision equals the real contact "
                   "time t_neck,0 + t_c1 (Eq. 15); the law estimates the onset as "
                   "overlap/v_n, first order: ~2e-6 relative at dt = 1e-7 s"));
    const double ratio = with_k15.neck_radius / without.neck_radius;
    out.metrics.push_back(info("k15_neck_ratio", ratio, "1",
                               "neck with / without K15 just after a 0.1 m/s collision (the paper: "
                               "'1.4 times at most')"));
    out.metrics.push_back(
        info("k15_rupture_force_ratio", ratio * ratio, "1",
             "bridge-strength ratio with / without K15 (the paper: 'two times')"));
  }
  // Figure: neck radius during the collision on a normalised time axis (v = 0.1 m/s).
  {
    const double v = 0.1;
    const double x_max = std::pow(5 * kMStar * v * v / (4 * k_h), 0.4);
    const double t_h = tau_h * x_max / v;
    const auto soft = soft_exact(exact, v, 1e-7, 0.5, 0);
    const double t_soft = soft.path.back()[0];
    const contact::KuczynskiNeckGrowth growth(kp, contact::NeckGrowthMechanism::surface_diffusion);
    results::Series s{
        "neck_during_collision",
        {"t/t_d [1]", "hertz_real_clock [m]", "softened_corrected [m]", "softened_uncorrected [m]"},
        {}};
    for (std::size_t q = 0; q < soft.path.size(); q += 2) {
      const double tn = soft.path[q][0] / t_soft;
      s.rows.push_back(
          {tn, growth.radius(tn * t_h), soft.path[q][1], growth.radius(soft.path[q][0])});
    }
    out.series.push_back(std::move(s));
    out.plots.push_back({"neck_during_collision",
                         "Neck radius during a 0.1 m/s collision (t_d: each collision's duration)",
                         "t / t_d",
                         "neck radius [m]",
                         false,
                         false,
                         {{"neck_during_collision", "t/t_d [1]", "hertz_real_clock [m]",
                           "Hertzian, real clock", "lines"},
                          {"neck_during_collision", "t/t_d [1]", "softened_corrected [m]",
                           "softened, corrected clock (K9-K10)", "lines"},
                          {"neck_during_collision", "t/t_d [1]", "softened_uncorrected [m]",
                           "softened, uncorrected clock", "lines"}}});
  }
  return out;
}

FBVV_VERIFICATION_CASE("neck-hertz-time", "Neck clock: softened vs Hertzian collision (K9-K15)",
                       run);

}  // namespace
}  // namespace fbvv::verification
