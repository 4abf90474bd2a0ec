// contact-tangential: oblique sphere–wall impacts with rotation, in the sticking and
// the gross-sliding regime, and a sphere sliding to pure rolling (the classic
// single-particle DEM benchmarks: Maw–Barber–Fawcett / Thornton-type oblique impacts,
// Chung & Ooi-style test set; Kuwagi K4 lever arm R).
//
// Closed forms (solid sphere, I = 2/5 m R^2, elastic normal contact e = 1):
//  - sticking (mu = inf) with linear springs: the contact-point tangential velocity
//    oscillates at w_t = sqrt(k_t (1/m + R^2/I)) = sqrt(3.5 k_t/m) while the normal
//    contact lasts pi/w_n, so v_c' = v_c cos(pi w_t/w_n); k_t = 2/7 k_n reverses it.
//    The impulse J = m (v_c' - v_c)/3.5 gives v_x' = v_x + J/m, w' = w + R J/I.
//  - gross sliding throughout (v_c > 3.5 mu (1+e) v_n): J = -mu (1+e) m v_n sign(v_c).
//  - sliding to rolling on a floor: t_roll = 2 v0/(7 mu g), v_roll = 5/7 v0.
// Acceptance: rebound tangential velocity, spin and rebound angle within 1 %.
#include <fmt/core.h>

#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/sim/build_system.hpp"
#include "verification/common/binary_impact.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

constexpr double kR = 100e-6, kRho = 7800, kKn = 800;  // Kuwagi steel shot

io::Material steel() {
  return {kRho, 8e10, 0.28};
}

struct Rebound {
  double vx, vy, w;
};

Rebound dem_oblique(const io::ContactSettings& cs, double vx, double vy, double dt) {
  io::Case c = impact_case(cs, steel(), dt);
  const double gap = vy * 20.41 * dt;
  c.walls.push_back({"floor", Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3::Zero()});
  c.particles.list.push_back({Vec3(0, kR + gap, 0), Vec3(vx, -vy, 0), Vec3::Zero(), kR, false});
  const auto m = run_binary_impact(c, 1.0);
  return {m.velocity_after[0].x(), m.velocity_after[0].y(), m.angular_velocity_after[0].z()};
}

io::ContactSettings linear(double kt_over_kn, double mu, double e = 1.0) {
  io::ContactSettings s;
  s.normal_stiffness = kKn;
  s.tangential_stiffness = kt_over_kn * kKn;
  s.restitution = e;
  s.tangential_restitution = 1.0;
  s.friction = mu;
  return s;
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Oblique impacts (sticking, sliding) and sliding-to-rolling";
  r.description =
      "Kuwagi steel shot on a rigid wall, linear springs k_n = 800 N/m, e = 1, normal speed "
      "0.2 m/s, lever arm R (K4). Sticking (mu = inf) with k_t/k_n = 2/7 and 1; gross sliding "
      "with mu = 0.1 at several incidence angles; Hertz-Mindlin oblique impacts of the same shot "
      "in gross sliding; a shot sliding on a floor until it rolls (mu = 0.3).";
  const double m = 4.0 / 3.0 * constants::pi * kR * kR * kR * kRho;
  const double t_n = constants::pi * std::sqrt(m / kKn);  // wall contact duration
  const double dt = t_n / 200;
  const double vy = 0.2;
  results::Series angles{"oblique",
                         {"tan_incidence [1]", "vc_ratio_dem [1]", "vc_ratio_exact [1]",
                          "spin_dem [rad/s]", "spin_exact [rad/s]"},
                         {}};
  auto add_case = [&](const std::string& tag, const io::ContactSettings& cs, double vx,
                      double vc_after_exact, bool record) {
    const double vc = vx;  // no initial spin
    const double j = m * (vc_after_exact - vc) / 3.5;
    const double vx_exact = vx + j / m;
    const double w_exact = kR * j / (0.4 * m * kR * kR);
    const Rebound d = dem_oblique(cs, vx, vy, dt);
    const double angle_exact = std::atan2(vx_exact, vy), angle_dem = std::atan2(d.vx, d.vy);
    r.metrics.push_back(within_rel("rebound_vx_" + tag, d.vx, vx_exact, 1e-2, "m/s",
                                   "tangential rebound velocity vs closed form (1 %)"));
    r.metrics.push_back(within_rel("rebound_spin_" + tag, d.w, w_exact, 1e-2, "rad/s",
                                   "rebound angular velocity vs closed form (1 %)"));
    r.metrics.push_back(within_rel("rebound_angle_" + tag, angle_dem, angle_exact, 1e-2, "rad",
                                   "rebound angle atan(v_x'/v_y') vs closed form (1 %)"));
    if (record)
      angles.rows.push_back({vx / vy, (d.vx + kR * d.w) / vc, vc_after_exact / vc, d.w, w_exact});
  };
  // Sticking: v_c' = v_c cos(pi w_t / w_n).
  for (double ratio : {2.0 / 7.0, 1.0}) {
    const double vx = 0.1;
    const double factor = std::cos(constants::pi * std::sqrt(3.5 * ratio));
    add_case(fmt::format("stick_kt{:.3f}", ratio), linear(ratio, INFINITY), vx, factor * vx, false);
  }
  // Gross sliding, mu = 0.1: needs v_c > 3.5 mu (1 + e) v_n = 0.14 m/s.
  const double mu = 0.1;
  for (double tan_in : {1.0, 1.5, 2.5, 4.0}) {
    const double vx = tan_in * vy;
    const double vc_after = vx - 3.5 * mu * 2.0 * vy;
    add_case(fmt::format("slide_tan{:.1f}", tan_in), linear(2.0 / 7.0, mu), vx, vc_after, true);
  }
  r.series.push_back(std::move(angles));
  r.plots.push_back(
      {"oblique",
       "Oblique impacts, gross sliding (mu = 0.1): contact-point velocity ratio",
       "tan(incidence angle)",
       "v_c' / v_c",
       false,
       false,
       {{"oblique", "tan_incidence [1]", "vc_ratio_exact [1]", "closed form", "lines"},
        {"oblique", "tan_incidence [1]", "vc_ratio_dem [1]", "DEM", "points"}}});

  // Hertz–Mindlin in gross sliding: same closed form (the impulse ratio is mu).
  {
    io::ContactSettings cs;
    cs.model = "hertz_mindlin";
    cs.restitution = 1.0;
    cs.friction = mu;
    const double vx = 3.0 * vy;
    const double vc_after = vx - 3.5 * mu * 2.0 * vy;
    const double j = m * (vc_after - vx) / 3.5;
    const Rebound d = dem_oblique(cs, vx, vy, 2e-9);
    r.metrics.push_back(
        within_rel("hertz_mindlin_rebound_vx_slide", d.vx, vx + j / m, 1e-2, "m/s",
                   "Hertz-Mindlin gross sliding: tangential rebound vs closed form"));
    r.metrics.push_back(within_rel("hertz_mindlin_rebound_spin_slide", d.w, j / (0.4 * m * kR),
                                   1e-2, "rad/s",
                                   "Hertz-Mindlin gross sliding: spin vs closed form"));
  }

  // Sliding to rolling on a floor (gravity, mu = 0.3, e = 0.9).
  {
    const double mu_r = 0.3, v0 = 0.1, g = 9.81;
    io::Case c = impact_case(linear(2.0 / 7.0, mu_r, 0.9), steel(), 1e-6);
    c.simulation.gravity = Vec3(0, -g, 0);
    c.walls.push_back({"floor", Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3::Zero()});
    const double delta0 = m * g / kKn;  // static overlap
    c.particles.list.push_back({Vec3(0, kR - delta0, 0), Vec3(v0, 0, 0), Vec3::Zero(), kR, false});
    dem::DemSystem sys = sim::build_dem_system(c);
    const auto& p = sys.particles();
    results::Series roll{
        "rolling", {"t [s]", "v_dem [m/s]", "Rw_dem [m/s]", "v_exact [m/s]", "Rw_exact [m/s]"}, {}};
    const double t_roll = 2 * v0 / (7 * mu_r * g), v_roll = 5.0 / 7.0 * v0;
    double prev_slip = v0, prev_t = 0, prev_v = v0, t_found = NAN, v_found = NAN;
    while (sys.time() < 2 * t_roll) {
      sys.step();
      const double v = p.velocity[0].x(), rw = -kR * p.angular_velocity[0].z();
      const double slip = v - rw;
      if (std::isnan(t_found) && slip <= 0 && prev_slip > 0) {
        const double f = prev_slip / (prev_slip - slip);
        t_found = prev_t + f * (sys.time() - prev_t);
        v_found = prev_v + f * (v - prev_v);
      }
      if (sys.step_count() % 400 == 0) {
        const double t = sys.time();
        const double ve = t < t_roll ? v0 - mu_r * g * t : v_roll;
        const double rwe = t < t_roll ? 2.5 * mu_r * g * t : v_roll;
        roll.rows.push_back({t, v, rw, ve, rwe});
      }
      prev_slip = slip;
      prev_t = sys.time();
      prev_v = v;
    }
    r.metrics.push_back(within_rel("rolling_onset_time", t_found, t_roll, 1e-2, "s",
                                   "time to pure rolling vs 2 v0/(7 mu g)"));
    r.metrics.push_back(within_rel("rolling_velocity", v_found, v_roll, 1e-2, "m/s",
                                   "velocity at pure rolling vs 5/7 v0"));
    r.metrics.push_back(
        within_rel("rolling_velocity_final", p.velocity[0].x(), v_roll, 1e-2, "m/s",
                   "velocity after rolling for t_roll more (no rolling resistance)"));
    r.series.push_back(std::move(roll));
    r.plots.push_back({"rolling",
                       "Sphere sliding to pure rolling (mu = 0.3)",
                       "t [s]",
                       "velocity [m/s]",
                       false,
                       false,
                       {{"rolling", "t [s]", "v_exact [m/s]", "v, closed form", "lines"},
                        {"rolling", "t [s]", "Rw_exact [m/s]", "R w, closed form", "lines"},
                        {"rolling", "t [s]", "v_dem [m/s]", "v, DEM", "points"},
                        {"rolling", "t [s]", "Rw_dem [m/s]", "R w, DEM", "points"}}});
  }
  return r;
}

FBVV_VERIFICATION_CASE("contact-tangential", "Oblique impacts, sliding and rolling", run);

}  // namespace
}  // namespace fbvv::verification
