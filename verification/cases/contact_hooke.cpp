// contact-hooke: head-on linear spring–dashpot collisions (Kuwagi 2000 Eq. 21–23,
// 34–37; Tsuji et al. 1992), particle–particle and particle–wall, several e.
//
// References:
//  1. closed form of m* x'' + eta x' + k x = 0 (K22–K23): duration pi/w_d and
//     restitution exp(-zeta pi / sqrt(1 - zeta^2)) = e (K37 inverted);
//  2. SUNDIALS CVODE on the same ODE at rtol 1e-12 with root finding at x = 0,
//     checked against (1) to 1e-8 relative (the closed form is exact, so the gap is
//     CVODE's error, ~1e-10 at this tolerance);
//  3. the DEM integrator: at dt = t_d/50 restitution within 0.5 % and duration
//     within 1 %; observed order of accuracy from four step sizes (t_d/50 ... t_d/400).
// Order: velocity Verlet is second order for smooth forces. The dashpot force jumps
// from 0 to eta v at contact onset; inside one step that jump is integrated with an
// error of eta v (dt/2 - tau) (tau: time from onset to the next step), i.e. first
// order unless the onset falls mid-step. The case measures both: onset phase 1/2
// (second order expected) and onset phase 0.05, just after a step (first order expected), and e =
// 1, where the force is continuous (second order).
#include <fmt/core.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/contact/linear_spring_dashpot.hpp"
#include "solver/core/constants.hpp"
#include "verification/common/binary_impact.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/cvode_integrator.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

// Kuwagi 2000 Table 1 steel shot.
constexpr double kRadius = 100e-6;  // m
constexpr double kDensity = 7800;   // kg/m^3
constexpr double kStiffness = 800;  // N/m
constexpr double kApproach = 0.5;   // relative approach speed, m/s

double sphere_mass() {
  return 4.0 / 3.0 * constants::pi * std::pow(kRadius, 3) * kDensity;
}

struct ClosedForm {
  double duration, restitution, omega_d, zeta, omega_n;
};
ClosedForm closed_form(double k, double m_star, double eta) {
  ClosedForm c;
  c.omega_n = std::sqrt(k / m_star);
  c.zeta = eta / (2 * std::sqrt(k * m_star));
  c.omega_d = c.omega_n * std::sqrt(1 - c.zeta * c.zeta);
  c.duration = constants::pi / c.omega_d;
  c.restitution = std::exp(-c.zeta * constants::pi / std::sqrt(1 - c.zeta * c.zeta));
  return c;
}
/// Closed-form overlap x(t) = (v0/w_d) exp(-zeta w_n t) sin(w_d t).
double closed_overlap(const ClosedForm& c, double v0, double t) {
  return v0 / c.omega_d * std::exp(-c.zeta * c.omega_n * t) * std::sin(c.omega_d * t);
}

struct CvodeCollision {
  double duration, restitution, max_rel_error_x;
};
CvodeCollision cvode_collision(double k, double m_star, double eta, double v0,
                               const ClosedForm& cf) {
  CvodeOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-22;
  CvodeIntegrator ode(
      [=](double, const double* y, double* dy) {
        dy[0] = y[1];
        dy[1] = -(k * y[0] + eta * y[1]) / m_star;
      },
      {0.0, v0}, 0.0, o, [](double, const double* y) { return y[0]; });
  double max_err = 0;
  const double x_scale = v0 / cf.omega_d;
  for (int s = 1; s <= 200; ++s) {  // sample inside the contact, then find the root
    const double t = 0.99 * cf.duration * s / 200.0;
    const auto& y = ode.advance_to(t);
    max_err = std::max(max_err, std::abs(y[0] - closed_overlap(cf, v0, t)) / x_scale);
  }
  const auto& y = ode.advance_to(2 * cf.duration);
  if (!ode.event_reached()) throw NumericalError("CVODE reference: no separation found");
  return {ode.time(), -y[1] / v0, max_err};
}

io::ContactSettings linear_contact(double e, io::DampingMass mass) {
  io::ContactSettings s;
  s.model = "linear";
  s.normal_stiffness = kStiffness;
  s.tangential_stiffness = 2.0 / 7.0 * kStiffness;
  s.restitution = e;
  s.friction = 0.0;  // head-on: no tangential motion anyway
  s.damping_mass = mass;
  return s;
}

io::Material steel() {
  io::Material m;
  m.density = kDensity;
  m.youngs_modulus = 8e10;
  m.poisson_ratio = 0.28;
  return m;
}

/// DEM head-on collision; onset_phase in [0,1): fraction of a step between the
/// contact onset and the next step.
ImpactMeasurement dem_collision(bool wall, double e, double dt, double onset_phase,
                                io::DampingMass mass = io::DampingMass::reduced) {
  io::Case c = impact_case(linear_contact(e, mass), steel(), dt);
  const double gap_steps = 20.0 + (1.0 - onset_phase);  // onset after 20 + (1-phase) steps
  if (wall) {
    const double gap = kApproach * gap_steps * dt;
    c.walls.push_back({"floor", Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3::Zero()});
    c.particles.list.push_back(
        {Vec3(0, kRadius + gap, 0), Vec3(0, -kApproach, 0), Vec3::Zero(), kRadius, false});
  } else {
    const double gap = kApproach * gap_steps * dt;  // closing speed kApproach
    c.particles.list.push_back(
        {Vec3(-kRadius - gap / 2, 0, 0), Vec3(kApproach / 2, 0, 0), Vec3::Zero(), kRadius, false});
    c.particles.list.push_back(
        {Vec3(kRadius + gap / 2, 0, 0), Vec3(-kApproach / 2, 0, 0), Vec3::Zero(), kRadius, false});
  }
  return run_binary_impact(c, 1e-2);
}

double dem_restitution(const ImpactMeasurement& m, bool wall) {
  if (wall) return m.velocity_after[0].y() / kApproach;
  return (m.velocity_after[1].x() - m.velocity_after[0].x()) / kApproach;
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Head-on linear spring-dashpot collisions (Kuwagi K21-K23, K34-K37)";
  r.description =
      "Kuwagi steel shot (R = 100 um, rho = 7800 kg/m3, k = 800 N/m), approach 0.5 m/s. "
      "Closed form vs CVODE (rtol 1e-12); DEM at dt = t_d/50 vs closed form; observed order of "
      "the DEM integrator from dt = t_d/50 ... t_d/400.";
  const double m = sphere_mass();

  results::Series order{"order",
                        {"dt [s]", "restitution_error_pp [1]", "duration_error_pp [1]",
                         "restitution_error_pw [1]", "restitution_error_e1 [1]"},
                        {}};
  double worst_cvode = 0;
  for (bool wall : {false, true}) {
    const std::string tag = wall ? "pw" : "pp";
    const double m_star = wall ? m : m / 2;
    for (double e : {0.5, 0.7, 0.9, 1.0}) {
      const double eta =
          2 * contact::damping_ratio_from_restitution(e) * std::sqrt(kStiffness * m_star);
      const ClosedForm cf = closed_form(kStiffness, m_star, eta);
      const std::string et = fmt::format("{}_e{:.1f}", tag, e);
      // Closed form reproduces the requested e (K37 inverted): exact to round-off.
      r.metrics.push_back(within_rel("closed_form_restitution_" + et, cf.restitution, e, 1e-12, "1",
                                     "closed-form restitution of K22-K23 with K37 damping vs e"));
      const CvodeCollision cv = cvode_collision(kStiffness, m_star, eta, kApproach, cf);
      worst_cvode = std::max({worst_cvode, rel_error(cv.duration, cf.duration),
                              rel_error(cv.restitution, cf.restitution), cv.max_rel_error_x});
      r.metrics.push_back(within_rel("cvode_duration_" + et, cv.duration, cf.duration, 1e-8, "s",
                                     "CVODE (rtol 1e-12) contact duration vs closed form pi/w_d"));
      r.metrics.push_back(within_rel("cvode_restitution_" + et, cv.restitution, cf.restitution,
                                     1e-8, "1", "CVODE rebound/approach speed vs closed form"));
      r.metrics.push_back(at_most("cvode_overlap_max_error_" + et, cv.max_rel_error_x, 1e-8, "1",
                                  "max |x_cvode - x_closed| / (v0/w_d) over 200 samples"));
      // DEM at dt = t_d/50, onset phase 0.37 (a generic phase).
      const ImpactMeasurement dm = dem_collision(wall, e, cf.duration / 50, 0.37);
      r.metrics.push_back(within_rel("dem_restitution_" + et, dem_restitution(dm, wall),
                                     cf.restitution, 5e-3, "1",
                                     "DEM restitution at dt = t_d/50 vs closed form (0.5 %)"));
      r.metrics.push_back(within_rel("dem_duration_" + et, dm.duration(), cf.duration, 1e-2, "s",
                                     "DEM contact duration at dt = t_d/50 vs closed form (1 %)"));
      if (e == 0.9) {
        results::Series s{
            "overlap_" + tag,
            {"t [s]", "overlap_dem [m]", "overlap_exact [m]", "force_dem [N]", "force_exact [N]"},
            {}};
        for (const auto& row : dm.samples) {
          const double t = row[0];
          const double x = t < cf.duration ? closed_overlap(cf, kApproach, t) : 0.0;
          const double xd = t < cf.duration
                                ? kApproach * std::exp(-cf.zeta * cf.omega_n * t) *
                                      (std::cos(cf.omega_d * t) -
                                       cf.zeta * cf.omega_n / cf.omega_d * std::sin(cf.omega_d * t))
                                : 0.0;
          s.rows.push_back({t, row[1], x, row[2], kStiffness * x + eta * xd});
        }
        r.series.push_back(std::move(s));
        r.plots.push_back(
            {"overlap_" + tag,
             fmt::format("Overlap, e = 0.9, {} (dt = t_d/50)",
                         wall ? "particle-wall" : "particle-particle"),
             "t - t_start [s]",
             "overlap [m]",
             false,
             false,
             {{"overlap_" + tag, "t [s]", "overlap_exact [m]", "closed form (K22)", "lines"},
              {"overlap_" + tag, "t [s]", "overlap_dem [m]", "DEM", "points"}}});
        r.plots.push_back({"force_" + tag,
                           fmt::format("Normal force, e = 0.9, {} (dt = t_d/50)",
                                       wall ? "particle-wall" : "particle-particle"),
                           "t - t_start [s]",
                           "normal force [N]",
                           false,
                           false,
                           {{"overlap_" + tag, "t [s]", "force_exact [N]", "closed form", "lines"},
                            {"overlap_" + tag, "t [s]", "force_dem [N]", "DEM", "points"}}});
      }
    }
  }
  r.metrics.push_back(info("cvode_worst_relative_error", worst_cvode, "1",
                           "largest CVODE-vs-closed-form relative error over all checks"));

  // Observed order of accuracy, particle–particle e = 0.9 (and pw, phase 0, e = 1).
  const double e = 0.9;
  auto ref_for = [&](bool wall, double ee) {
    const double m_star = wall ? m : m / 2;
    const double eta =
        2 * contact::damping_ratio_from_restitution(ee) * std::sqrt(kStiffness * m_star);
    return closed_form(kStiffness, m_star, eta);
  };
  const ClosedForm cf_pp = ref_for(false, e), cf_pw = ref_for(true, e), cf_e1 = ref_for(false, 1.0);
  std::vector<double> hs, err_e, err_t, err_w, err_1;
  for (int divisions : {50, 100, 200, 400}) {
    const double dt = cf_pp.duration / divisions;
    const auto a = dem_collision(false, e, dt, 0.5);
    const auto b = dem_collision(true, e, cf_pw.duration / divisions, 0.5);
    const auto c1 = dem_collision(false, 1.0, cf_e1.duration / divisions, 0.37);
    hs.push_back(dt);
    err_e.push_back(rel_error(dem_restitution(a, false), cf_pp.restitution));
    err_t.push_back(rel_error(a.duration(), cf_pp.duration));
    err_w.push_back(rel_error(dem_restitution(b, true), cf_pw.restitution));
    err_1.push_back(rel_error(dem_restitution(c1, false), cf_e1.restitution) + 1e-300);
    order.rows.push_back({dt, err_e.back(), err_t.back(), err_w.back(), err_1.back()});
  }
  // Onset just after a step: the first-order term eta v dt (1/2 - phase) has the
  // opposite sign of the second-order one, so it is measured where it dominates
  // (dt = t_d/400 ... t_d/3200; at t_d/400 the second-order part is ~6 % of it).
  std::vector<double> hs0, err_0;
  results::Series onset{"order_onset", {"dt [s]", "restitution_error_phase0 [1]"}, {}};
  for (int divisions : {400, 800, 1600, 3200}) {
    const double dt = cf_pp.duration / divisions;
    hs0.push_back(dt);
    err_0.push_back(
        rel_error(dem_restitution(dem_collision(false, e, dt, 0.05), false), cf_pp.restitution));
    onset.rows.push_back({dt, err_0.back()});
  }
  r.metrics.push_back(within_abs("order_restitution_pp", observed_order(hs, err_e), 2.0, 0.2, "1",
                                 "observed order, restitution error, pp e = 0.9, onset mid-step"));
  r.metrics.push_back(within_abs("order_duration_pp", observed_order(hs, err_t), 2.0, 0.2, "1",
                                 "observed order, duration error, pp e = 0.9, onset mid-step"));
  r.metrics.push_back(within_abs("order_restitution_pw", observed_order(hs, err_w), 2.0, 0.2, "1",
                                 "observed order, restitution error, particle-wall e = 0.9"));
  r.metrics.push_back(within_abs("order_restitution_onset_phase0", observed_order(hs0, err_0), 1.0,
                                 0.2, "1",
                                 "observed order when the onset falls just after a step (phase "
                                 "0.05: dashpot jump unresolved, first order expected)"));
  r.metrics.push_back(within_abs("order_restitution_e1", observed_order(hs, err_1), 2.0, 0.2, "1",
                                 "observed order, e = 1 (continuous force)"));
  r.series.push_back(std::move(order));
  r.series.push_back(std::move(onset));
  r.plots.push_back(
      {"order",
       "Observed order of accuracy (linear spring-dashpot)",
       "dt [s]",
       "relative error",
       true,
       true,
       {{"order", "dt [s]", "restitution_error_pp [1]", "restitution, pp, onset mid-step",
         "linespoints"},
        {"order", "dt [s]", "duration_error_pp [1]", "duration, pp", "linespoints"},
        {"order", "dt [s]", "restitution_error_pw [1]", "restitution, particle-wall",
         "linespoints"},
        {"order_onset", "dt [s]", "restitution_error_phase0 [1]",
         "restitution, onset just after a step", "linespoints"},
        {"order", "dt [s]", "restitution_error_e1 [1]", "restitution, e = 1", "linespoints"}}});

  // The other reading of K37's "m": damping with the particle mass.
  const double gamma = contact::damping_ratio_from_restitution(e);
  const double zeta_particle = gamma * std::sqrt(2.0);  // eta = 2 gamma sqrt(k m), m = 2 m*
  const double e_particle = contact::restitution_from_damping_ratio(zeta_particle);
  const auto mp = dem_collision(false, e, cf_pp.duration / 100, 0.5, io::DampingMass::particle);
  r.metrics.push_back(within_rel("restitution_particle_mass_reading", dem_restitution(mp, false),
                                 e_particle, 5e-3, "1",
                                 "pp e = 0.9 damped with the particle mass (K37 'm' = m_i): DEM vs "
                                 "closed form exp(-zeta pi/sqrt(1-zeta^2)), zeta = sqrt(2) gamma"));
  r.metrics.push_back(info("restitution_change_particle_mass_reading", e_particle - e, "1",
                           "what reading K37's m as the particle mass does to e = 0.9 between "
                           "equal spheres"));
  return r;
}

FBVV_VERIFICATION_CASE("contact-hooke", "Head-on linear spring-dashpot collisions", run);

}  // namespace
}  // namespace fbvv::verification
