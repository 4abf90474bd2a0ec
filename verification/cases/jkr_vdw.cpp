// jkr-vdw: JKR pull-off and separation, and the van der Waals force curve with its
// h_min / h_max cut-offs (physics.md §1.3-1.4; S2 Table 3 Eq. 5-6, Tables 4-5).
//
// References (independent of the laws' own closed forms):
//  - JKR: GSL Brent roots of dF/da = 0 (pull-off, load control), d delta/da = 0
//    (separation, displacement control), F(a) = 0 (zero-load radius) and
//    delta(a) = delta_0 (the law's a(delta) inversion), all with derivatives written
//    out here; the closed forms must agree to 1e-10 (the roots are converged to ~1e-15,
//    the values at a flat extremum err by O(eps));
//  - a displacement-driven approach/retract loop through the law's hysteresis: the
//    contact must form at delta = 0 and break within one overlap step of delta_c;
//  - vdW: the exact Hamaker sphere–sphere and sphere–plate forces (derivatives of
//    Hamaker's 1937 energies): the model H R*/(6 h^2) is their close-approach limit,
//    (F_exact/F_model - 1)/(h/R*) -> -1 as h -> 0; this fixes the R ambiguity of S2's
//    formula (the reading H R*/(12 h^2) would be off by a factor 2);
//  - the Bond number <-> Hamaker conversion round trip.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/jkr.hpp"
#include "solver/contact/van_der_waals.hpp"
#include "solver/core/constants.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/gsl_brent.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

constexpr double pi = constants::pi;

/// Exact Hamaker sphere–sphere attraction at surface gap h (d F/d d of Hamaker's energy).
double hamaker_sphere_sphere(double h_const, double r1, double r2, double h) {
  const double s = r1 + r2, dd = r1 - r2, d = s + h;
  const double a = h * (h + 2 * s);  // d^2 - (R1 + R2)^2 without cancellation
  const double b = d * d - dd * dd;
  return h_const / 6 *
         (4 * r1 * r2 * d / (a * a) + 4 * r1 * r2 * d / (b * b) - 2 * d / a + 2 * d / b);
}
/// Exact Hamaker sphere–plate attraction at gap h.
double hamaker_sphere_plate(double h_const, double r, double h) {
  return h_const / 6 * (r / (h * h) + r / ((h + 2 * r) * (h + 2 * r)) - 1 / h + 1 / (h + 2 * r));
}

void jkr_checks(results::CaseResult& out) {
  // TiO2 simple-agglomerates (S2 Table 5): E = 1.3e8 Pa, nu = 0.33, d = 58 um; Gamma = 0.05.
  const double e_star = contact::effective_youngs_modulus(1.3e8, 0.33, 1.3e8, 0.33);
  const double r_star = 14.5e-6, gamma = 0.05;
  const contact::Jkr jkr({e_star, gamma, contact::JkrEnergyConvention::surface_energy});
  const double w = jkr.work_of_adhesion();
  const double sq = std::sqrt(8 * pi * w * e_star);
  auto f_of_a = [&](double a) {
    return 4 * e_star * a * a * a / (3 * r_star) - sq * std::pow(a, 1.5);
  };
  auto df_da = [&](double a) { return 4 * e_star * a * a / r_star - 1.5 * sq * std::sqrt(a); };
  auto d_of_a = [&](double a) { return a * a / r_star - std::sqrt(2 * pi * w * a / e_star); };
  auto dd_da = [&](double a) {
    return 2 * a / r_star - 0.5 * std::sqrt(2 * pi * w / (e_star * a));
  };
  const double a0 = jkr.zero_load_contact_radius(r_star);

  const double a_po = brent_root(df_da, 1e-3 * a0, a0);
  out.metrics.push_back(within_rel("jkr_pull_off_force", -f_of_a(a_po), jkr.pull_off_force(r_star),
                                   1e-10, "N",
                                   "tensile maximum of F(a) (GSL root of dF/da) vs 1.5 pi w R*"));
  const double a_c = brent_root(dd_da, 1e-4 * a0, a0);
  out.metrics.push_back(within_rel("jkr_separation_overlap", d_of_a(a_c),
                                   jkr.separation_overlap(r_star), 1e-10, "m",
                                   "minimum of delta(a) (GSL root) vs -a0^2/(2 6^(1/3) R*)"));
  out.metrics.push_back(within_rel("jkr_force_at_separation", f_of_a(a_c),
                                   -5.0 / 6.0 * pi * w * r_star, 1e-10, "N",
                                   "F at the separation point vs -(5/6) pi w R*"));
  const double a_zero = brent_root(f_of_a, a_po, 10 * a0);
  out.metrics.push_back(within_rel("jkr_zero_load_radius", a_zero, a0, 1e-10, "m",
                                   "GSL root of F(a) = 0 vs (9 pi w R*^2/(2 E*))^(1/3)"));
  // a(delta) inversion (safeguarded Newton in the header) vs GSL Brent.
  const double dc = jkr.separation_overlap(r_star);
  double worst = 0;
  for (int q = 1; q <= 400; ++q) {  // q = 0 would be the double root at delta_c itself
    const double delta = dc + (std::pow(10.0, -6 + 10.0 * q / 400) - 1e-6) * std::abs(dc);
    const double a_ref = brent_root([&](double a) { return d_of_a(a) - delta; }, a_c,
                                    100 * a0 + std::sqrt(r_star * std::abs(delta)) * 2);
    worst = std::max(worst, rel_error(jkr.contact_radius(delta, r_star), a_ref));
  }
  out.metrics.push_back(at_most("jkr_contact_radius_inversion_error", worst, 1e-10, "1",
                                "max relative error of a(delta) over delta_c..1e4|delta_c| vs GSL "
                                "Brent (401 points)"));
  // Hertz limit.
  const contact::Jkr hertz({e_star, 0.0});
  contact::JkrState hs;
  const double dh = 1e-7;
  out.metrics.push_back(within_rel("jkr_hertz_limit", hertz.normal_force(dh, r_star, hs),
                                   contact::hertz_constant(e_star, r_star) * std::pow(dh, 1.5),
                                   1e-12, "N", "JKR with Gamma = 0 vs the Hertz force"));
  // The energy convention: with Gamma per surface the pull-off is 3 pi Gamma R*, twice the
  // printed 1.5 pi Gamma R*, which holds when Gamma is read as the work of adhesion.
  out.metrics.push_back(info("jkr_pull_off_over_printed_formula",
                             jkr.pull_off_force(r_star) / (1.5 * pi * gamma * r_star), "1",
                             "pull-off of the printed force law / the printed 1.5 pi Gamma R* "
                             "(2: Gamma is a surface energy, w = 2 Gamma)"));

  // Displacement-driven loop over delta = (q - q0) step in [2 delta_c, 6 |delta_c|] (0 on
  // the grid): approach, then retract.
  const int steps = 20000, q0 = 5000;
  const double step = 8.00123 * std::abs(dc) / steps;  // delta_c itself off the grid
  contact::JkrState s;
  results::Series loop{"jkr_loop", {"overlap [1]", "force_approach [1]", "force_retract [1]"}, {}};
  double formed_at = NAN, broken_at = NAN, max_tension = 0, jump_in = NAN;
  std::vector<double> approach(steps + 1);
  for (int q = 0; q <= steps; ++q) {
    const double d = (q - q0) * step;
    const bool before = s.in_contact;
    approach[q] = jkr.normal_force(d, r_star, s);
    if (!before && s.in_contact) {
      formed_at = d;
      jump_in = approach[q];
    }
  }
  for (int q = steps; q >= 0; --q) {
    const double d = (q - q0) * step;
    const bool before = s.in_contact;
    const double f = jkr.normal_force(d, r_star, s);
    if (before && !s.in_contact && std::isnan(broken_at)) broken_at = d;
    max_tension = std::max(max_tension, -f);
    if (q % 40 == 0)
      loop.rows.push_back({d / std::abs(dc), approach[q] / jkr.pull_off_force(r_star),
                           f / jkr.pull_off_force(r_star)});
  }
  std::reverse(loop.rows.begin(), loop.rows.end());
  out.metrics.push_back(
      within_abs("jkr_contact_forms_at_zero_overlap", formed_at, 0.0, 0.0, "m",
                 "approach overlap at which the contact forms (0 is on the grid)"));
  out.metrics.push_back(within_rel("jkr_jump_in_force", jump_in, -4.0 / 3.0 * pi * w * r_star,
                                   1e-10, "N", "force at contact formation vs -(4/3) pi w R*"));
  out.metrics.push_back(within_abs("jkr_break_overlap", broken_at, dc - 0.5 * step, 0.5 * step, "m",
                                   "first retract overlap without contact: in [delta_c - step, "
                                   "delta_c]"));
  // Sampled maximum of a smooth minimum: error (1/8) F'' step^2 ~ 1e-7 relative.
  out.metrics.push_back(within_rel("jkr_loop_max_tension", max_tension, jkr.pull_off_force(r_star),
                                   1e-6, "N",
                                   "largest tension along the retract path vs pull-off"));
  out.series.push_back(std::move(loop));
  out.plots.push_back({"jkr_loop",
                       "JKR force-overlap loop (TiO2, R* = 14.5 um, Gamma = 0.05 J/m2)",
                       "overlap / |delta_c|",
                       "normal force / pull-off force",
                       false,
                       false,
                       {{"jkr_loop", "overlap [1]", "force_approach [1]", "approach", "lines"},
                        {"jkr_loop", "overlap [1]", "force_retract [1]", "retract", "lines"}}});
}

void vdw_checks(results::CaseResult& out) {
  const contact::VanDerWaalsParams p{1.2e-19, 0.5e-9, 15e-6, true};
  const contact::VanDerWaals vdw(p);
  const double r = 29e-6;  // S2 Sauter mean 58 um
  // The law against its closed form, clipped and cut off, at points on both sides of
  // both cut-offs.
  double worst = 0, beyond = 0;
  for (double h :
       {-1e-7, 0.0, 0.1e-9, 0.5e-9, 0.5000001e-9, 1e-9, 1e-8, 1e-7, 1e-6, 14.99e-6, 15e-6}) {
    const double he = std::max(h, p.min_separation);
    worst = std::max(
        worst, rel_error(vdw.attraction(r / 2, h), p.hamaker_constant * (r / 2) / (6 * he * he)));
  }
  for (double h : {15.000001e-6, 20e-6, 1e-3}) beyond = std::max(beyond, vdw.attraction(r / 2, h));
  out.metrics.push_back(
      at_most("vdw_force_law_error", worst, 1e-12, "1",
              "max relative error of F(h) vs H R*/(6 max(h, h_min)^2), h <= h_max"));
  out.metrics.push_back(within_abs("vdw_force_beyond_cutoff", beyond, 0.0, 0.0, "N",
                                   "largest force for h > h_max (must be exactly 0)"));
  // Derjaguin limit of the exact Hamaker forces: (F_exact/F_model - 1)/(h/R*) -> -1.
  struct Geo {
    std::string tag;
    double r1, r2;  // r2 = inf: plate
  };
  results::Series curve{
      "vdw_force_curve",
      {"h [m]", "model [N]", "hamaker_exact_equal [N]", "model_other_reading [N]"},
      {}};
  for (const Geo& g : {Geo{"equal_spheres", r, r}, Geo{"unequal_spheres", r, 10e-6},
                       Geo{"sphere_plate", r, INFINITY}}) {
    const double r_star = std::isinf(g.r2) ? g.r1 : g.r1 * g.r2 / (g.r1 + g.r2);
    const double h = p.min_separation;
    const double exact = std::isinf(g.r2)
                             ? hamaker_sphere_plate(p.hamaker_constant, g.r1, h)
                             : hamaker_sphere_sphere(p.hamaker_constant, g.r1, g.r2, h);
    const double model = vdw.attraction(r_star, h);
    out.metrics.push_back(within_abs("vdw_derjaguin_coefficient_" + g.tag,
                                     (exact / model - 1) / (h / r_star), -1.0, 1e-4, "1",
                                     "(F_exact/F_model - 1)/(h/R*) at h = h_min vs -1 (the "
                                     "first-order correction; next order O(h/R*) = 3e-5)"));
    out.metrics.push_back(within_rel("vdw_exact_over_model_" + g.tag, exact / model, 1.0,
                                     2 * h / r_star, "1",
                                     "exact Hamaker / model at h = h_min (R* reading; the "
                                     "H R*/(12 h^2) reading would give 2)"));
  }
  for (int q = 0; q <= 120; ++q) {
    const double h = 1e-10 * std::pow(10.0, 6.0 * q / 120);  // 0.1 nm .. 100 um
    curve.rows.push_back({h, vdw.attraction(r / 2, h),
                          hamaker_sphere_sphere(p.hamaker_constant, r, r, h),
                          0.5 * vdw.attraction(r / 2, h)});
  }
  out.series.push_back(std::move(curve));
  out.plots.push_back(
      {"vdw_force_curve",
       "Van der Waals force between two 58 um spheres, H = 1.2e-19 J",
       "surface gap h [m]",
       "attraction [N]",
       true,
       true,
       {{"vdw_force_curve", "h [m]", "model [N]", "model (h_min, h_max cut-offs)", "lines"},
        {"vdw_force_curve", "h [m]", "hamaker_exact_equal [N]", "exact Hamaker sphere-sphere",
         "lines"},
        {"vdw_force_curve", "h [m]", "model_other_reading [N]", "H R*/(12 h^2) reading",
         "lines"}}});

  // Bond number <-> Hamaker constant for the reference particle (d_32 = 58 um).
  const double d = 58e-6, g = 9.81;
  double worst_rt = 0;
  for (double bo : {5.0, 15.0, 25.0, 50.0}) {
    for (double rho : {1730.0, 2430.0}) {
      const double h = contact::hamaker_from_granular_bond_number(bo, d, rho, g, p.min_separation);
      worst_rt = std::max(
          worst_rt, rel_error(contact::granular_bond_number(h, d, rho, g, p.min_separation), bo));
      const contact::VanDerWaals eff({h, p.min_separation, p.cutoff_separation, false});
      worst_rt = std::max(
          worst_rt, rel_error(eff.max_attraction(d / 4) / (contact::sphere_mass(d, rho) * g), bo));
      if (rho == 1730.0) {
        out.metrics.push_back(
            info("hamaker_effective_bo" + std::to_string(static_cast<int>(bo)), h, "J",
                 "effective H for Bo_g (d_32 = 58 um, rho = 1730, h_min = 0.5 nm)"));
        out.metrics.push_back(info("vdw_max_force_bo" + std::to_string(static_cast<int>(bo)),
                                   eff.max_attraction(d / 4), "N",
                                   "F_vdw,max of the reference pair (S2 text: 0.4-4.0 nN)"));
      }
    }
  }
  out.metrics.push_back(
      at_most("bond_number_round_trip_error", worst_rt, 1e-12, "1",
              "Bo_g -> H -> Bo_g and Bo_g -> H -> F_max/(m g), rho 1730 and 2430"));
  out.metrics.push_back(info("bond_number_of_printed_hamaker",
                             contact::granular_bond_number(1.2e-19, d, 1730, g, p.min_separation),
                             "1",
                             "Bo_g that S2's H = 1.2e-19 J gives (physics.md §6: inconsistent)"));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "JKR pull-off and separation; van der Waals force with cut-offs";
  r.description =
      "JKR closed forms (pull-off 1.5 pi w R*, separation delta_c, zero-load radius, a(delta)) "
      "against GSL roots of the law's derivatives and a displacement-driven hysteresis loop; "
      "the Hamaker vdW model against the exact Hamaker sphere-sphere and sphere-plate forces "
      "(close-approach limit, the R* reading), its h_min/h_max cut-offs, and the Bo_g <-> H "
      "conversion for the S2 reference particle.";
  jkr_checks(r);
  vdw_checks(r);
  return r;
}

FBVV_VERIFICATION_CASE("jkr-vdw", "JKR pull-off and separation; van der Waals force curve", run);

}  // namespace
}  // namespace fbvv::verification
