// dem-benchmarks: the published DEM benchmarks run as case files a user can read
// (verification/benchmarks/*.toml, each with its source, its analytic reference and
// its tolerances in comments), through `fbvv run`'s own path (sim::run_case) and read
// from its outputs: the per-contact statistics (series `contacts`), the wall-force
// series and the energy series.
//  - Chung & Ooi (2011) Tests 1-3 (elastic normal impacts of two spheres and of a
//    sphere on a plate, rigid and of the sphere's material; restitution below 1) and
//    Tests 4-6 in the gross-sliding regime, against Hertz's closed form, the linear
//    law's closed form and the Coulomb impulse;
//  - MFiX DEM01 (free fall and bounce), DEM02 (bouncing with restitution: apex
//    heights) and DEM03 (two stacked spheres at rest on a floor) against their
//    analytic solutions.
// The closed forms are computed here from the case files' inputs; no number is
// copied from the papers' tables (see each file's header).
#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "common/error.hpp"
#include "solver/contact/damping.hpp"
#include "solver/contact/hertz_mindlin.hpp"
#include "solver/core/constants.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/run_case.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

#ifndef FBVV_SOURCE_DIR
#error "FBVV_SOURCE_DIR must name the source tree (the benchmark case files)"
#endif

namespace fbvv::verification {
namespace {

namespace fs = std::filesystem;
using constants::pi;

fs::path benchmark_dir() {
  return fs::path(FBVV_SOURCE_DIR) / "verification" / "benchmarks";
}

/// A benchmark run: the case as loaded, and what `fbvv run` produced for it.
struct Run {
  io::Case c;
  results::CaseResult result;
  double mass0 = 0;  ///< mass of the first particle [kg]

  const results::Series& series(const std::string& name) const {
    for (const auto& s : result.series)
      if (s.name == name) return s;
    throw NumericalError(fmt::format("benchmark {}: no series '{}'", c.name, name));
  }
  /// Column `column` of row `row` of a series.
  double at(const std::string& name, std::size_t row, const std::string& column) const {
    const auto& s = series(name);
    for (std::size_t k = 0; k < s.columns.size(); ++k)
      if (s.columns[k] == column) {
        if (row >= s.rows.size())
          throw NumericalError(fmt::format("benchmark {}: series '{}' has {} rows, not {}", c.name,
                                           name, s.rows.size(), row + 1));
        return s.rows[row][k];
      }
    throw NumericalError(fmt::format("benchmark {}: no column '{}' in '{}'", c.name, column, name));
  }
  double contact(std::size_t row, const std::string& column) const {
    return at("contacts", row, column);
  }
};

Run run_benchmark(const std::string& file) {
  Run r;
  r.c = io::load_case_file(benchmark_dir() / file);
  const fs::path out =
      fs::temp_directory_path() /
      fmt::format("fbvv-dem-benchmarks-{}-{}", static_cast<long>(getpid()), r.c.name);
  fs::remove_all(out);
  sim::RunOptions options;
  options.progress = false;
  options.suite = "verification/dem-benchmarks";
  try {
    r.result = sim::run_case(r.c, out, options);
  } catch (...) {
    fs::remove_all(out);
    throw;
  }
  fs::remove_all(out);
  const double radius = r.c.particles.list.at(0).radius;
  r.mass0 = 4.0 / 3.0 * pi * radius * radius * radius * r.c.material.density;
  return r;
}

/// Hertz: peak overlap, peak force and duration of an undamped head-on impact.
struct HertzImpact {
  double overlap, force, duration;
};
HertzImpact hertz(double m_star, double e_star, double r_star, double v) {
  const double k = contact::hertz_constant(e_star, r_star);
  const double x = contact::hertz_max_overlap(m_star, k, v);
  return {x, k * std::pow(x, 1.5), contact::hertz_contact_duration(m_star, k, v)};
}

void add_hertz_checks(results::CaseResult& out, const Run& run, const std::string& tag,
                      const HertzImpact& ref, double v) {
  out.metrics.push_back(within_rel(tag + "_duration", run.contact(0, "duration [s]"), ref.duration,
                                   5e-3, "s", "contact duration vs Hertz t_H (0.5 %)"));
  out.metrics.push_back(within_rel(tag + "_peak_overlap", run.contact(0, "peak_overlap [m]"),
                                   ref.overlap, 5e-3, "m",
                                   "peak overlap vs (5 m* v^2/(4K))^(2/5) (0.5 %)"));
  out.metrics.push_back(within_rel(tag + "_peak_force", run.contact(0, "peak_normal_force [N]"),
                                   ref.force, 1e-2, "N",
                                   "largest sampled normal force vs K delta_max^(3/2) (1 %)"));
  out.metrics.push_back(within_rel(tag + "_restitution", run.contact(0, "restitution [1]"), 1.0,
                                   5e-3, "1",
                                   "rebound / impact normal velocity, undamped (0.5 %)"));
  out.metrics.push_back(within_rel(tag + "_impact_velocity",
                                   run.contact(0, "impact_normal_velocity [m/s]"), v, 1e-9, "m/s",
                                   "approach speed the contact statistics report vs the input"));
}

/// Chung & Ooi Tests 1 and 2 (rigid plate and a plate of the sphere's material).
void chung_ooi_normal(results::CaseResult& out) {
  {
    const Run run = run_benchmark("chung_ooi_1_sphere_pair.toml");
    const auto& m = run.c.material;
    const double v = (run.c.particles.list[0].velocity - run.c.particles.list[1].velocity).norm();
    const double e_star = contact::effective_youngs_modulus(m.youngs_modulus, m.poisson_ratio,
                                                            m.youngs_modulus, m.poisson_ratio);
    const double r = run.c.particles.list[0].radius;
    add_hertz_checks(out, run, "chung_ooi_1", hertz(run.mass0 / 2, e_star, r / 2, v), v);
  }
  for (const bool same_material : {false, true}) {
    const Run run = run_benchmark(same_material ? "chung_ooi_2_same_material_plate.toml"
                                                : "chung_ooi_2_sphere_plate.toml");
    const auto& m = run.c.material;
    const double v = run.c.particles.list[0].velocity.norm();
    const double e_star = contact::effective_youngs_modulus(
        m.youngs_modulus, m.poisson_ratio, same_material ? m.youngs_modulus : INFINITY,
        same_material ? m.poisson_ratio : 0.0);
    const double r = run.c.particles.list[0].radius;
    add_hertz_checks(out, run, same_material ? "chung_ooi_2_same_material" : "chung_ooi_2_rigid",
                     hertz(run.mass0, e_star, r, v), v);
    out.metrics.push_back(
        info(std::string(same_material ? "chung_ooi_2_same_material" : "chung_ooi_2_rigid") +
                 "_contacts_completed",
             static_cast<double>(run.series("contacts").rows.size()), "1",
             "contacts recorded (one impact expected)"));
  }
}

/// The linear spring–dashpot contact of a particle on a wall under gravity g (0: none),
/// x = overlap, m x'' = m g - k x - eta x', x(0) = 0, x'(0) = v0 (closed form, roots by
/// bisection to machine precision).
struct LinearWallContact {
  double k, m, eta, g, v0;
  double w0() const { return std::sqrt(k / m); }
  double zeta() const { return eta / (2 * std::sqrt(k * m)); }
  double wd() const { return w0() * std::sqrt(1 - zeta() * zeta()); }
  double x(double t) const {
    const double xeq = m * g / k, a = -xeq, b = (v0 + zeta() * w0() * a) / wd();
    return xeq + std::exp(-zeta() * w0() * t) * (a * std::cos(wd() * t) + b * std::sin(wd() * t));
  }
  double v(double t) const {  // x'(t)
    const double xeq = m * g / k, a = -xeq, b = (v0 + zeta() * w0() * a) / wd();
    const double s = -zeta() * w0(), c = wd();
    return std::exp(s * t) *
           ((s * a + c * b) * std::cos(c * t) + (s * b - c * a) * std::sin(c * t));
  }
  static double bisect(const std::function<double(double)>& f, double lo, double hi) {
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      if ((f(lo) > 0) == (f(mid) > 0))
        lo = mid;
      else
        hi = mid;
    }
    return 0.5 * (lo + hi);
  }
  double peak_time() const {  // first zero of x' in (0, pi/w_d]
    return bisect([this](double t) { return v(t); }, 0.0, pi / wd());
  }
  double end_time() const {  // x back to 0 after the peak, before a full period
    return bisect([this](double t) { return x(t); }, peak_time(), 2 * pi / wd());
  }
};

LinearWallContact linear_wall_contact(const io::Case& c, double m, double g, double v0) {
  const double k = c.contact.normal_stiffness;
  const double eta =
      2 * contact::damping_ratio_from_restitution(c.contact.restitution) * std::sqrt(k * m);
  return {k, m, eta, g, v0};
}

/// Chung & Ooi Test 3 (linear law: exact restitution).
void chung_ooi_restitution(results::CaseResult& out) {
  const Run run = run_benchmark("chung_ooi_3_restitution.toml");
  const double v = run.c.particles.list[0].velocity.norm();
  const LinearWallContact lc = linear_wall_contact(run.c, run.mass0, 0.0, v);
  out.metrics.push_back(within_rel("chung_ooi_3_restitution", run.contact(0, "restitution [1]"),
                                   run.c.contact.restitution, 5e-3, "1",
                                   "rebound / impact normal velocity vs e (linear law, 0.5 %)"));
  out.metrics.push_back(within_rel("chung_ooi_3_duration", run.contact(0, "duration [s]"),
                                   pi / lc.wd(), 5e-3, "s",
                                   "contact duration vs pi / w_d (0.5 %)"));
  out.metrics.push_back(within_rel("chung_ooi_3_peak_overlap", run.contact(0, "peak_overlap [m]"),
                                   lc.x(lc.peak_time()), 5e-3, "m",
                                   "peak overlap vs the damped oscillator's maximum (0.5 %)"));
}

/// Chung & Ooi Tests 4-6 in the gross-sliding regime: Coulomb impulse.
void chung_ooi_oblique(results::CaseResult& out) {
  const Run run = run_benchmark("chung_ooi_4_oblique_sliding.toml");
  const auto& p = run.c.particles.list[0];
  const Vec3 n = run.c.walls[0].normal;
  const double vn = -p.velocity.dot(n);
  const double vt = (p.velocity + vn * n).norm();
  const double mu =
      run.c.contact.wall_friction >= 0 ? run.c.contact.wall_friction : run.c.contact.friction;
  const double r = p.radius;
  const double dvt = 2 * mu * vn;  // (1 + e) mu v_n with e = 1
  out.metrics.push_back(info("chung_ooi_4_incidence_angle", std::atan2(vt, vn) * 180 / pi, "deg",
                             "angle of incidence from the plate normal"));
  out.metrics.push_back(within_rel("chung_ooi_4_rebound_normal_velocity",
                                   run.contact(0, "rebound_normal_velocity [m/s]"), vn, 5e-3, "m/s",
                                   "v_n' = v_n (undamped, 0.5 %)"));
  out.metrics.push_back(within_rel("chung_ooi_4_tangential_velocity_change",
                                   vt - run.contact(0, "rebound_tangential_velocity [m/s]"), dvt,
                                   1e-2, "m/s",
                                   "v_t - v_t' vs the sliding impulse 2 mu v_n (1 %)"));
  out.metrics.push_back(
      within_rel("chung_ooi_4_rebound_spin", run.contact(0, "rebound_angular_velocity [rad/s]"),
                 -2.5 * dvt / r, 1e-2, "rad/s", "w' = -(5/2) 2 mu v_n / R (1 %)"));
  const double cp_ref = vt - 3.5 * dvt;
  out.metrics.push_back(
      within_rel("chung_ooi_4_contact_point_velocity_change",
                 vt - run.contact(0, "rebound_contact_point_tangential_velocity [m/s]"), 3.5 * dvt,
                 1e-2, "m/s", "v_t - (v_t' + R w') vs 7 mu v_n (1 %)"));
  out.metrics.push_back(
      within_abs("chung_ooi_4_rebound_angle",
                 std::atan2(run.contact(0, "rebound_contact_point_tangential_velocity [m/s]"),
                            run.contact(0, "rebound_normal_velocity [m/s]")) *
                     180 / pi,
                 std::atan2(cp_ref, vn) * 180 / pi, 0.2, "deg",
                 "rebound angle of the contact point atan((v_t - 7 mu v_n)/v_n) (0.2 deg)"));
}

/// MFiX DEM01: free fall, contact (closed form with gravity), rebound.
void mfix_dem01(results::CaseResult& out) {
  const Run run = run_benchmark("mfix_dem01_free_fall.toml");
  const double g = -run.c.simulation.gravity.y();
  const double r = run.c.particles.list[0].radius;
  const double h0 = run.c.particles.list[0].position.y();
  const double t_c = std::sqrt(2 * (h0 - r) / g), v_c = g * t_c;
  const LinearWallContact lc = linear_wall_contact(run.c, run.mass0, g, v_c);
  out.metrics.push_back(within_rel("mfix_dem01_contact_time", run.contact(0, "t_start [s]"), t_c,
                                   1e-4, "s", "start of contact vs sqrt(2 (h0 - r)/g)"));
  out.metrics.push_back(within_rel("mfix_dem01_impact_velocity",
                                   run.contact(0, "impact_normal_velocity [m/s]"), v_c, 1e-4, "m/s",
                                   "impact speed vs g t_c"));
  out.metrics.push_back(within_rel("mfix_dem01_duration", run.contact(0, "duration [s]"),
                                   lc.end_time(), 5e-3, "s",
                                   "contact duration vs the root of DEM01's stage-2 solution"));
  out.metrics.push_back(within_rel("mfix_dem01_peak_overlap", run.contact(0, "peak_overlap [m]"),
                                   lc.x(lc.peak_time()), 5e-3, "m",
                                   "peak overlap vs DEM01's stage-2 solution"));
  out.metrics.push_back(within_rel("mfix_dem01_rebound_velocity",
                                   run.contact(0, "rebound_normal_velocity [m/s]"),
                                   -lc.v(lc.end_time()), 5e-3, "m/s",
                                   "rebound speed vs DEM01's stage-2 solution at separation"));
  out.metrics.push_back(
      info("mfix_dem01_rebound_over_e_vc",
           run.contact(0, "rebound_normal_velocity [m/s]") / (run.c.contact.restitution * v_c), "1",
           "rebound speed / (e v_c): gravity during contact shifts it"));
}

/// MFiX DEM02: apex heights after three bounces.
void mfix_dem02(results::CaseResult& out) {
  const Run run = run_benchmark("mfix_dem02_bouncing.toml");
  const double g = -run.c.simulation.gravity.y();
  const double r = run.c.particles.list[0].radius;
  const double h0 = run.c.particles.list[0].position.y();
  const double e = run.c.contact.restitution;
  double v_in = std::sqrt(2 * (h0 - r) * g);
  results::Series s{
      "mfix_dem02_apex",
      {"bounce [1]", "apex_dem [m]", "apex_soft_closed_form [m]", "apex_hard_sphere [m]"},
      {}};
  for (int k = 1; k <= 3; ++k) {
    const LinearWallContact lc = linear_wall_contact(run.c, run.mass0, g, v_in);
    const double v_out = -lc.v(lc.end_time());
    const double apex_ref = r + v_out * v_out / (2 * g);
    const double v_dem = run.contact(k - 1, "rebound_normal_velocity [m/s]");
    const double apex_dem = r + v_dem * v_dem / (2 * g);
    const double apex_hard = (h0 - r) * std::pow(e, 2 * k) + r;
    s.rows.push_back({static_cast<double>(k), apex_dem, apex_ref, apex_hard});
    out.metrics.push_back(within_rel(fmt::format("mfix_dem02_apex_rise_{}", k), apex_dem - r,
                                     apex_ref - r, 5e-3, "m",
                                     "apex rise after bounce k vs the soft-contact closed form"));
    out.metrics.push_back(info(fmt::format("mfix_dem02_apex_vs_hard_sphere_{}", k),
                               (apex_dem - apex_hard) / (apex_hard - r), "1",
                               "relative gap of the rise to the hard-sphere (h0 - r) e^(2k)"));
    v_in = v_out;  // free flight: it lands at the speed it left
  }
  out.series.push_back(std::move(s));
  out.plots.push_back({"mfix_dem02_apex",
                       "MFiX DEM02: apex height after each bounce",
                       "bounce",
                       "apex height [m]",
                       false,
                       false,
                       {{"mfix_dem02_apex", "bounce [1]", "apex_hard_sphere [m]",
                         "hard sphere (h0 - r) e^(2k) + r", "linespoints"},
                        {"mfix_dem02_apex", "bounce [1]", "apex_soft_closed_form [m]",
                         "soft contact, closed form", "linespoints"},
                        {"mfix_dem02_apex", "bounce [1]", "apex_dem [m]", "DEM", "points"}}});
}

/// MFiX DEM03: two stacked spheres at rest on a floor.
void mfix_dem03(results::CaseResult& out) {
  const Run run = run_benchmark("mfix_dem03_stacked_spheres.toml");
  const double g = -run.c.simulation.gravity.y();
  const double k = run.c.contact.normal_stiffness;
  const double w = run.mass0 * g;
  const std::size_t last = run.series("wall_forces").rows.size() - 1;
  out.metrics.push_back(
      within_rel("mfix_dem03_floor_force", run.at("wall_forces", last, "floor_normal [N]"), 2 * w,
                 1e-6, "N", "floor's normal load at rest vs 2 m g (wall_forces series)"));
  out.metrics.push_back(within_rel("mfix_dem03_floor_vertical",
                                   run.at("wall_forces", last, "floor_vertical [N]"), 2 * w, 1e-6,
                                   "N", "floor's vertical load at rest vs 2 m g"));
  const std::size_t e_last = run.series("energy").rows.size() - 1;
  out.metrics.push_back(within_rel(
      "mfix_dem03_elastic_energy", run.at("energy", e_last, "elastic [J]"), 2.5 * w * w / k, 1e-6,
      "J", "elastic energy at rest vs k (d_w^2 + d_12^2)/2 = 5 (m g)^2/(2k)"));
  out.metrics.push_back(
      at_most("mfix_dem03_kinetic_energy_ratio",
              run.at("energy", e_last, "kinetic_translational [J]") / (2.5 * w * w / k), 1e-9, "1",
              "kinetic / elastic energy at end_time (settled)"));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Published DEM benchmarks: Chung & Ooi 2011 Tests 1-6, MFiX DEM01-03";
  r.description =
      "Case files in verification/benchmarks/ (sources, closed forms and tolerances in their "
      "comments) run through fbvv run and read from its contact statistics, wall-force and "
      "energy series: Hertz and linear impacts, restitution, oblique sliding impact (Coulomb "
      "impulse), free fall and bounce, apex heights, stacked spheres at rest.";
  chung_ooi_normal(r);
  chung_ooi_restitution(r);
  chung_ooi_oblique(r);
  mfix_dem01(r);
  mfix_dem02(r);
  mfix_dem03(r);
  return r;
}

FBVV_VERIFICATION_CASE("dem-benchmarks",
                       "Published DEM benchmarks (Chung & Ooi 2011, MFiX DEM01-03)", run);

}  // namespace
}  // namespace fbvv::verification
