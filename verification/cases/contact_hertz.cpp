// contact-hertz: head-on Hertz and damped Hertz–Mindlin collisions (S2 Table 4;
// physics.md §1.2; Kuwagi 2000 Eq. 11, 13).
//
// References:
//  - closed form of the undamped collision: delta_max = (5 m* v^2 / (4 K))^{2/5},
//    t_H = 2 I delta_max / v with I = Gamma(7/5) sqrt(pi)/Gamma(9/10), i.e.
//    3.218065 (m*^2/(K^2 v))^{1/5};
//  - SUNDIALS CVODE on m* x'' = -K x^{3/2} (- eta(x) x' for the damped law) at
//    rtol 1e-12 with root finding at x = 0: agrees with the closed form to 1e-6
//    (acceptance), and is the reference for the damped law, which has no closed form;
//  - the DEM integrator at dt = t_H/50: duration within 1 %.
// Kuwagi's K11 coefficient (2.44, with the particle mass m of one of two equal
// spheres) is shown beside the exact value.
#include <fmt/core.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/contact/hertz_mindlin.hpp"
#include "solver/core/constants.hpp"
#include "verification/common/binary_impact.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/cvode_integrator.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

struct Body {
  std::string name;
  double radius, density, youngs, poisson, speed;  // m, kg/m3, Pa, 1, m/s
};

struct Ode {
  double m_star, k, damping;  // damping: eta = damping * sqrt(2 E* sqrt(R* x) m*) factor
  double e_star, r_star;
};

struct CvodeImpact {
  double duration, restitution, max_overlap;
};

CvodeImpact cvode_impact(const Ode& o, double v0, double t_guess) {
  CvodeOptions opt;
  opt.rtol = 1e-12;
  const double x_scale = v0 * t_guess;  // overlap scale [m]
  opt.atol_per_component = {1e-14 * x_scale, 1e-14 * v0};
  opt.max_step = t_guess / 400;
  // One event function, x v: zero at the start, at maximum overlap (v = 0) and at
  // separation (x = 0).
  CvodeIntegrator ode(
      [o](double, const double* y, double* dy) {
        const double x = std::max(y[0], 0.0);
        const double s_n = 2 * o.e_star * std::sqrt(o.r_star * x);
        const double eta = o.damping * std::sqrt(s_n * o.m_star);
        dy[0] = y[1];
        dy[1] = -(o.k * std::pow(x, 1.5) + eta * y[1]) / o.m_star;
      },
      {0.0, v0}, 0.0, opt, [](double, const double* y) { return y[0] * y[1]; });
  ode.advance_to(4 * t_guess);
  if (!ode.event_reached()) throw NumericalError("CVODE: no maximum overlap found");
  const double x_max = ode.state()[0];
  const auto& y = ode.advance_to(8 * t_guess);
  if (!ode.event_reached()) throw NumericalError("CVODE: no separation found");
  return {ode.time(), -y[1] / v0, x_max};
}

io::ContactSettings hertz_contact(double e) {
  io::ContactSettings s;
  s.model = "hertz_mindlin";
  s.restitution = e;
  s.friction = 0.0;
  return s;
}

ImpactMeasurement dem_impact(const Body& b, bool wall, double e, double dt) {
  io::Material mat{b.density, b.youngs, b.poisson};
  io::Case c = impact_case(hertz_contact(e), mat, dt);
  const double gap = b.speed * 20.37 * dt;
  const double r = b.radius;
  c.domain.min = Vec3(-10 * r, -10 * r, -10 * r);
  c.domain.max = Vec3(10 * r, 10 * r, 10 * r);
  if (wall) {
    c.walls.push_back({"floor", Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3::Zero()});
    c.particles.list.push_back({Vec3(0, r + gap, 0), Vec3(0, -b.speed, 0), Vec3::Zero(), r, false});
  } else {
    c.particles.list.push_back(
        {Vec3(-r - gap / 2, 0, 0), Vec3(b.speed / 2, 0, 0), Vec3::Zero(), r, false});
    c.particles.list.push_back(
        {Vec3(r + gap / 2, 0, 0), Vec3(-b.speed / 2, 0, 0), Vec3::Zero(), r, false});
  }
  return run_binary_impact(c, 1.0);
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Head-on Hertz and Hertz-Mindlin collisions (S2 Table 4, Kuwagi K11/K13)";
  r.description =
      "Kuwagi steel shot (R = 100 um, E = 80 GPa, nu = 0.28) particle-particle and particle-wall "
      "at 0.5 m/s, and an alumina sphere (R = 2.5 mm, E = 380 GPa, nu = 0.23, rho = 4000) on a "
      "rigid wall at 3.9 m/s (the single-impact benchmark set). Undamped: closed form vs CVODE "
      "vs DEM; damped (e = 0.9, EDEM damping): CVODE vs DEM.";
  const std::vector<Body> bodies = {{"steel", 100e-6, 7800, 8e10, 0.28, 0.5},
                                    {"alumina", 2.5e-3, 4000, 3.8e11, 0.23, 3.9}};
  const double coef = contact::hertz_duration_coefficient();
  results::Series conv{"dt_sweep", {"dt [s]", "duration_error [1]", "max_overlap_error [1]"}, {}};
  for (const auto& b : bodies)
    for (bool wall : {false, true}) {
      if (b.name == "alumina" && !wall) continue;
      const std::string tag = b.name + (wall ? "_pw" : "_pp");
      const double m = 4.0 / 3.0 * constants::pi * std::pow(b.radius, 3) * b.density;
      const double m_star = wall ? m : m / 2;
      const double r_star = wall ? b.radius : b.radius / 2;
      const double e_star =
          wall ? contact::effective_youngs_modulus(b.youngs, b.poisson, INFINITY, 0)
               : contact::effective_youngs_modulus(b.youngs, b.poisson, b.youngs, b.poisson);
      const double k = contact::hertz_constant(e_star, r_star);
      const double t_h = contact::hertz_contact_duration(m_star, k, b.speed);
      const double x_max = contact::hertz_max_overlap(m_star, k, b.speed);
      // Undamped: CVODE vs closed form.
      const CvodeImpact cv = cvode_impact({m_star, k, 0.0, e_star, r_star}, b.speed, t_h);
      r.metrics.push_back(within_rel("cvode_duration_" + tag, cv.duration, t_h, 1e-6, "s",
                                     "CVODE undamped Hertz duration vs closed form"));
      r.metrics.push_back(within_rel("cvode_max_overlap_" + tag, cv.max_overlap, x_max, 1e-6, "m",
                                     "CVODE max overlap vs (5 m* v^2/(4K))^(2/5)"));
      r.metrics.push_back(within_rel("cvode_restitution_undamped_" + tag, cv.restitution, 1.0, 1e-6,
                                     "1", "CVODE undamped rebound speed / approach speed"));
      // Undamped: DEM vs closed form at dt = t_H / 50.
      const auto dm = dem_impact(b, wall, 1.0, t_h / 50);
      r.metrics.push_back(within_rel("dem_duration_" + tag, dm.duration(), t_h, 1e-2, "s",
                                     "DEM undamped duration at dt = t_H/50 vs closed form (1 %)"));
      r.metrics.push_back(within_rel("dem_max_overlap_" + tag, dm.max_overlap, x_max, 1e-2, "m",
                                     "DEM max overlap at dt = t_H/50 vs closed form"));
      const double v_after =
          wall ? dm.velocity_after[0].y() : dm.velocity_after[1].x() - dm.velocity_after[0].x();
      r.metrics.push_back(within_rel("dem_restitution_undamped_" + tag, v_after / b.speed, 1.0,
                                     5e-3, "1", "DEM undamped restitution at dt = t_H/50 (0.5 %)"));
      // Damped Hertz–Mindlin, e = 0.9: CVODE reference vs DEM.
      const double damping = -2 * std::sqrt(5.0 / 6.0) * contact::hertz_beta_from_restitution(0.9);
      const CvodeImpact cd = cvode_impact({m_star, k, damping, e_star, r_star}, b.speed, t_h);
      const auto dd = dem_impact(b, wall, 0.9, t_h / 50);
      const double vd =
          wall ? dd.velocity_after[0].y() : dd.velocity_after[1].x() - dd.velocity_after[0].x();
      r.metrics.push_back(within_rel("dem_duration_damped_" + tag, dd.duration(), cd.duration, 1e-2,
                                     "s", "DEM damped (e = 0.9) duration vs CVODE (1 %)"));
      r.metrics.push_back(within_rel("dem_restitution_damped_" + tag, vd / b.speed, cd.restitution,
                                     5e-3, "1", "DEM damped restitution vs CVODE (0.5 %)"));
      r.metrics.push_back(info("hertz_mindlin_restitution_achieved_" + tag, cd.restitution, "1",
                               "restitution the EDEM damping actually gives for nominal e = 0.9"));
      if (b.name == "steel" && !wall) {
        // Kuwagi K11 with K13's alpha and the particle mass m.
        const double alpha = b.youngs * std::sqrt(2 * b.radius) / (3 * (1 - b.poisson * b.poisson));
        const double t_k11 = 2.44 * std::pow(m * m / (alpha * alpha * b.speed), 0.2);
        r.metrics.push_back(
            within_rel("k11_paper_vs_exact", t_k11, t_h, 1e-3, "s",
                       "Kuwagi K11 (2.44 (m^2/(alpha^2 v))^(1/5)) vs exact t_H: "
                       "2.44 is the exact constant rounded, written with m = 2 m*"));
        r.metrics.push_back(info("exact_coefficient_with_particle_mass", coef * std::pow(4.0, -0.2),
                                 "1", "exact K11 coefficient when written with the particle mass"));
        results::Series s{"overlap_steel_pp", {"t [s]", "overlap_dem [m]", "force_dem [N]"}, {}};
        for (const auto& row : dm.samples) s.rows.push_back(row);
        r.series.push_back(std::move(s));
        results::Series ref{
            "overlap_steel_pp_ref", {"t [s]", "overlap_cvode [m]", "force_cvode [N]"}, {}};
        CvodeOptions opt;
        opt.rtol = 1e-12;
        opt.atol_per_component = {1e-14 * b.speed * t_h, 1e-14 * b.speed};
        CvodeIntegrator ode(
            [=](double, const double* y, double* dy) {
              dy[0] = y[1];
              dy[1] = -k * std::pow(std::max(y[0], 0.0), 1.5) / m_star;
            },
            {0.0, b.speed}, 0.0, opt);
        for (int q = 0; q <= 200; ++q) {
          const double t = t_h * q / 200;
          const auto& y = q == 0 ? ode.state() : ode.advance_to(t);
          ref.rows.push_back({t, std::max(y[0], 0.0), k * std::pow(std::max(y[0], 0.0), 1.5)});
        }
        r.series.push_back(std::move(ref));
        r.plots.push_back(
            {"overlap_steel_pp",
             "Hertz overlap, steel shots head-on at 0.5 m/s",
             "t - t_start [s]",
             "overlap [m]",
             false,
             false,
             {{"overlap_steel_pp_ref", "t [s]", "overlap_cvode [m]", "CVODE reference", "lines"},
              {"overlap_steel_pp", "t [s]", "overlap_dem [m]", "DEM, dt = t_H/50", "points"}}});
        r.plots.push_back(
            {"force_steel_pp",
             "Hertz normal force, steel shots head-on at 0.5 m/s",
             "t - t_start [s]",
             "normal force [N]",
             false,
             false,
             {{"overlap_steel_pp_ref", "t [s]", "force_cvode [N]", "CVODE reference", "lines"},
              {"overlap_steel_pp", "t [s]", "force_dem [N]", "DEM, dt = t_H/50", "points"}}});
        std::vector<double> hs, errs;
        for (int div : {25, 50, 100, 200}) {
          const auto d = dem_impact(b, wall, 1.0, t_h / div);
          hs.push_back(t_h / div);
          errs.push_back(rel_error(d.duration(), t_h));
          conv.rows.push_back({t_h / div, errs.back(), rel_error(d.max_overlap, x_max)});
        }
        r.metrics.push_back(info("observed_order_duration_steel_pp", observed_order(hs, errs), "1",
                                 "observed order of the DEM duration error (Hertz force is not "
                                 "C2 at onset; reported, not judged)"));
      }
    }
  r.series.push_back(std::move(conv));
  r.plots.push_back(
      {"dt_sweep",
       "Hertz: DEM error vs time step (steel, head-on)",
       "dt [s]",
       "relative error",
       true,
       true,
       {{"dt_sweep", "dt [s]", "duration_error [1]", "duration", "linespoints"},
        {"dt_sweep", "dt [s]", "max_overlap_error [1]", "max overlap", "linespoints"}}});
  return r;
}

FBVV_VERIFICATION_CASE("contact-hertz", "Head-on Hertz and Hertz-Mindlin collisions", run);

}  // namespace
}  // namespace fbvv::verification
