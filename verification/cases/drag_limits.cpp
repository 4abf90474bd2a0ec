// drag-limits: the drag laws of solver/coupling against their closed forms and
// limits (physics notes §3; Kuwagi 2000 Eq. 29–33; S2 Table 2 Eq. 4–8).
//
// Every reference below is written out here independently of the library:
//  - Stokes: an isolated sphere (eps = 1) at Re = 1e-15 feels 3 pi mu d U (the
//    Schiller–Naumann correction 0.15 Re^0.687 is 3e-12 there), for Kuwagi's Wen–Yu
//    and for Gidaspow (phi = 1);
//  - Newton: at Re = 2000, F = 0.44 (rho U^2/2)(pi d^2/4);
//  - Ergun viscous (Blake–Kozeny) and inertial (Burke–Plummer) limits of Eq. 29,
//    as -dp/dx = f/eps at U_s = eps u, evaluated where the other term is < 1e-11;
//  - Wen–Yu's voidage function eps^-4.65 at fixed Re, and the identity Gidaspow
//    dilute = eps * Wen–Yu per particle (phi = 1);
//  - phi: dense viscous part ~ phi^-2, inertial ~ phi^-1; xi: the force is linear;
//  - the switch at eps = 0.8: the jump of Gidaspow's beta and of Kuwagi's particle
//    force measured (reported) and checked against the ratio of the closed forms;
//    the smooth blend is continuous there.
// All within 1e-10 relative: the laws are a few floating-point operations, so only
// round-off (~1e-15) separates them from the closed forms.
// Figures: beta(eps) across the switch (step and blend) and C_D(Re).
#include <cmath>
#include <string>
#include <vector>

#include "solver/core/constants.hpp"
#include "solver/coupling/bed_correlations.hpp"
#include "solver/coupling/drag_coefficient.hpp"
#include "solver/coupling/ergun.hpp"
#include "solver/coupling/gidaspow_drag.hpp"
#include "solver/coupling/kuwagi_drag.hpp"
#include "solver/coupling/wen_yu.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using constants::pi;

// Kuwagi Table 1 gas (H2:N2 3:1 at 1273 K) and steel shot; S2 air at 300 K and
// TiO2 agglomerates (Sauter mean 58 um, phi = 0.82).
constexpr double mu_k = 2.29e-5, rho_k = 9.67e-2, d_k = 200e-6;
constexpr double mu_a = 1.846e-5, rho_a = 1.177, d_a = 58e-6;
constexpr double tol = 1e-10;

coupling::GidaspowParams air(double phi, double xi = 1.0) {
  coupling::GidaspowParams p;
  p.viscosity = mu_a;
  p.density = rho_a;
  p.shape_factor = phi;
  p.drag_scale = xi;
  return p;
}

double gidaspow_dense_closed(double eps, double slip, double phi) {
  const double es = 1 - eps, pd = phi * d_a;
  return 150 * es * es * mu_a / (eps * pd * pd) + 1.75 * es * rho_a * slip / pd;
}
double gidaspow_dilute_closed(double eps, double slip, double phi) {
  const double re = rho_a * slip * phi * d_a / mu_a;
  const double cd =
      eps * re < 1000 ? 24 / (eps * re) * (1 + 0.15 * std::pow(eps * re, 0.687)) : 0.44;
  return 0.75 * cd * (1 - eps) * eps * rho_a * slip / d_a * std::pow(eps, -2.65);
}

void stokes_newton(results::CaseResult& out) {
  const double re0 = 1e-15, u0 = re0 * mu_k / (rho_k * d_k);
  const double stokes = 3 * pi * mu_k * d_k * u0;
  out.metrics.push_back(within_rel(
      "stokes_wen_yu", coupling::wen_yu_particle_coefficient(1.0, d_k, u0, mu_k, rho_k) * u0,
      stokes, tol, "N", "Kuwagi Wen-Yu force on an isolated sphere at Re = 1e-15 vs 3 pi mu d U"));
  const double ua = re0 * mu_a / (rho_a * d_a), vp = pi * d_a * d_a * d_a / 6;
  out.metrics.push_back(within_rel(
      "stokes_gidaspow", coupling::gidaspow_particle_coefficient(1.0, d_a, vp, ua, air(1.0)) * ua,
      3 * pi * mu_a * d_a * ua, tol, "N",
      "Gidaspow particle force at eps = 1, phi = 1, Re = 1e-15 vs 3 pi mu d U"));
  out.metrics.push_back(
      within_rel("stokes_gidaspow_phi",
                 coupling::gidaspow_particle_coefficient(1.0, d_a, vp, ua, air(0.82)) * ua,
                 3 * pi * mu_a * d_a * ua / 0.82, tol, "N",
                 "same with phi = 0.82: 3 pi mu d U / phi (Re and the 1/d of Eq. 6 use phi d)"));
  const double un = 2000 * mu_k / (rho_k * d_k);
  out.metrics.push_back(within_rel(
      "newton_wen_yu", coupling::wen_yu_particle_coefficient(1.0, d_k, un, mu_k, rho_k) * un,
      0.44 * 0.5 * rho_k * un * un * pi * d_k * d_k / 4, tol, "N",
      "Wen-Yu at Re = 2000, eps = 1 vs 0.44 (rho U^2/2)(pi d^2/4)"));
  const double una = 2000 * mu_a / (rho_a * d_a);
  out.metrics.push_back(within_rel(
      "newton_gidaspow", coupling::gidaspow_particle_coefficient(1.0, d_a, vp, una, air(1.0)) * una,
      0.44 * 0.5 * rho_a * una * una * pi * d_a * d_a / 4, tol, "N",
      "Gidaspow at Re = 2000, eps = 1, phi = 1 vs Newton's drag"));
  out.metrics.push_back(within_rel("stokes_drag_coefficient_times_re",
                                   coupling::drag_coefficient_times_reynolds(0.0), 24.0, tol, "1",
                                   "C_D Re at Re = 0 (Stokes: 24)"));
  const double below = 24.0 / 1000.0 * (1 + 0.15 * std::pow(1000.0, 0.687));
  out.metrics.push_back(
      info("cd_step_at_re_1000", 0.44 / below - 1, "1",
           "relative step of C_D at Re = 1000 (0.44 vs Schiller-Naumann 0.4384)"));

  results::Series s{"drag_coefficient", {"Re [1]", "C_D [1]", "C_D_stokes [1]"}, {}};
  for (int k = 0; k <= 120; ++k) {
    const double re = std::pow(10.0, -2 + 6.0 * k / 120);
    s.rows.push_back({re, coupling::standard_drag_coefficient(re), 24 / re});
  }
  out.series.push_back(std::move(s));
  out.plots.push_back(
      {"drag_coefficient",
       "Standard drag coefficient (Kuwagi Eq. 33)",
       "Re",
       "C_D",
       true,
       true,
       {{"drag_coefficient", "Re [1]", "C_D [1]", "Schiller-Naumann / Newton", "lines"},
        {"drag_coefficient", "Re [1]", "C_D_stokes [1]", "Stokes 24/Re", "lines"}}});
}

void ergun_limits(results::CaseResult& out) {
  const double eps = 0.42;
  // Viscous: at u = 1e-10 m/s the inertial/viscous ratio 1.75 rho u d / (150 (1-eps) mu)
  // is 1.7e-12.
  const double uv = 1e-10, usv = eps * uv;
  const double bk = 150 * (1 - eps) * (1 - eps) * mu_k * usv / (eps * eps * eps * d_k * d_k);
  out.metrics.push_back(within_rel(
      "ergun_viscous_blake_kozeny", coupling::ergun_beta(eps, d_k, uv, mu_k, rho_k) * uv / eps, bk,
      tol, "Pa/m", "Eq. 29 f/eps at u = 1e-10 m/s vs Blake-Kozeny 150 (1-eps)^2 mu U/(eps^3 d^2)"));
  // Inertial: a vanishing viscosity (1e-25 Pa s) at u = 1 m/s.
  const double mu0 = 1e-25, ui = 1.0, usi = eps * ui;
  const double bp = 1.75 * (1 - eps) * rho_k * usi * usi / (eps * eps * eps * d_k);
  out.metrics.push_back(within_rel(
      "ergun_inertial_burke_plummer", coupling::ergun_beta(eps, d_k, ui, mu0, rho_k) * ui / eps, bp,
      tol, "Pa/m", "Eq. 29 f/eps with mu -> 0 vs Burke-Plummer 1.75 (1-eps) rho U^2/(eps^3 d)"));
  const double u = 0.3;
  out.metrics.push_back(within_rel(
      "ergun_force_vs_bed_gradient", coupling::ergun_beta(eps, d_k, u, mu_k, rho_k) * u / eps,
      coupling::ergun_pressure_gradient(eps, d_k, eps * u, {mu_k, rho_k}), tol, "Pa/m",
      "fixed bed: the gas force f/eps equals the Ergun pressure gradient at U_s = eps u"));
}

void wen_yu_and_gidaspow(results::CaseResult& out) {
  // eps^-4.65 at fixed Re.
  double worst = 0;
  for (double re : {0.3, 30.0, 600.0, 3000.0})
    for (double eps : {0.8, 0.9, 0.97}) {
      const double u1 = re * mu_k / (rho_k * d_k), ue = u1 / eps;
      const double f1 = coupling::wen_yu_particle_coefficient(1.0, d_k, u1, mu_k, rho_k) * u1;
      const double fe = coupling::wen_yu_particle_coefficient(eps, d_k, ue, mu_k, rho_k) * ue;
      worst = std::max(worst, rel_error(fe / f1, std::pow(eps, -4.65)));
    }
  out.metrics.push_back(
      at_most("wen_yu_voidage_function", worst, tol, "1",
              "F(eps)/F(1) at fixed Re = eps Re_slip vs eps^-4.65 (Eq. 32), 12 points"));
  worst = 0;
  const double vp = pi * d_a * d_a * d_a / 6;
  for (double eps : {0.8, 0.9, 1.0})
    for (double slip : {1e-3, 0.2, 30.0}) {
      const double g = coupling::gidaspow_particle_coefficient(eps, d_a, vp, slip, air(1.0));
      const double w = coupling::wen_yu_particle_coefficient(eps, d_a, slip, mu_a, rho_a);
      worst = std::max(worst, rel_error(g, eps * w));
    }
  out.metrics.push_back(
      at_most("gidaspow_dilute_equals_eps_wen_yu", worst, tol, "1",
              "Gidaspow dilute particle force (phi = 1) vs eps x Kuwagi Wen-Yu, 9 points"));
  // Closed forms of both branches, phi = 0.82.
  worst = 0;
  for (double slip : {1e-3, 0.05, 0.5, 20.0}) {
    for (double eps : {0.4, 0.6, 0.79})
      worst = std::max(worst, rel_error(coupling::gidaspow_beta(eps, d_a, slip, air(0.82)),
                                        gidaspow_dense_closed(eps, slip, 0.82)));
    for (double eps : {0.8, 0.9, 0.99})
      worst = std::max(worst, rel_error(coupling::gidaspow_beta(eps, d_a, slip, air(0.82)),
                                        gidaspow_dilute_closed(eps, slip, 0.82)));
  }
  out.metrics.push_back(at_most("gidaspow_closed_forms", worst, tol, "1",
                                "beta of S2 Eq. 6-8 (phi = 0.82) vs the closed forms, 24 points"));
  // phi scaling.
  const double eps = 0.5;
  const double v1 = coupling::gidaspow_beta(eps, d_a, 0.0, air(1.0)),
               v2 = coupling::gidaspow_beta(eps, d_a, 0.0, air(0.82));
  out.metrics.push_back(within_rel("phi_viscous_scaling", v2 / v1, std::pow(0.82, -2), tol, "1",
                                   "dense viscous beta(phi = 0.82)/beta(1) vs phi^-2"));
  const double i1 = coupling::gidaspow_beta(eps, d_a, 1.0, air(1.0)) - v1;
  const double i2 = coupling::gidaspow_beta(eps, d_a, 1.0, air(0.82)) - v2;
  out.metrics.push_back(within_rel("phi_inertial_scaling", i2 / i1, 1 / 0.82, tol, "1",
                                   "dense inertial part of beta: phi^-1"));
  // xi.
  const double c1 = coupling::gidaspow_particle_coefficient(0.6, d_a, vp, 0.3, air(0.82, 1.0));
  const double c2 = coupling::gidaspow_particle_coefficient(0.6, d_a, vp, 0.3, air(0.82, 0.3));
  const double c3 = coupling::gidaspow_particle_coefficient(0.6, d_a, vp, 0.3, air(0.82, 0.2));
  out.metrics.push_back(within_rel("xi_scaling_0p3", c2 / c1, 0.3, tol, "1",
                                   "particle force with xi = 0.3 (S2, Bo_g = 5) over xi = 1"));
  out.metrics.push_back(within_rel("xi_scaling_0p2", c3 / c1, 0.2, tol, "1",
                                   "particle force with xi = 0.2 (S2, Bo_g = 50) over xi = 1"));
}

void switch_jumps(results::CaseResult& out) {
  const double below = std::nextafter(0.8, 0.0);
  for (double slip : {1e-12, 0.05, 0.5}) {
    const std::string tag = slip < 1e-6 ? "stokes" : slip < 0.1 ? "0p05" : "0p5";
    const double jump = coupling::gidaspow_beta(below, d_a, slip, air(0.82)) /
                            coupling::gidaspow_beta(0.8, d_a, slip, air(0.82)) -
                        1;
    const double closed =
        gidaspow_dense_closed(0.8, slip, 0.82) / gidaspow_dilute_closed(0.8, slip, 0.82) - 1;
    out.metrics.push_back(info("gidaspow_jump_" + tag, jump, "1",
                               "beta(0.8-)/beta(0.8) - 1, TiO2 in air, phi = 0.82, slip " +
                                   std::to_string(slip) + " m/s"));
    out.metrics.push_back(within_abs("gidaspow_jump_" + tag + "_vs_closed", jump, closed, 1e-9, "1",
                                     "measured jump vs the ratio of the closed-form branches"));
  }
  // Kuwagi: particle force of the two branches in a cell at eps = 0.8 (n V_p = 0.2 V).
  coupling::KuwagiDragParams k{mu_k, rho_k, 0.8};
  const double vp = pi * d_k * d_k * d_k / 6;
  const int n = 50;
  const double V = n * vp / 0.2;
  for (double slip : {1e-12, 0.26}) {
    const std::string tag = slip < 1e-6 ? "stokes" : "0p26";
    const double dense = coupling::kuwagi_dense_particle_coefficient(below, d_k, slip, n, V, k);
    const double dilute = coupling::kuwagi_dilute_particle_coefficient(0.8, d_k, slip, k);
    out.metrics.push_back(info("kuwagi_jump_" + tag, dense / dilute - 1, "1",
                               "Kuwagi per-particle force: Ergun with K30 buoyancy at 0.8- over "
                               "Wen-Yu at 0.8, steel shot, slip " +
                                   std::to_string(slip) + " m/s"));
  }
  // The smooth blend is continuous and is the mean of the branches at 0.8.
  auto blend = air(0.82);
  blend.smooth_blend = true;
  const double a = coupling::gidaspow_beta(0.8 - 1e-9, d_a, 0.05, blend);
  const double b = coupling::gidaspow_beta(0.8 + 1e-9, d_a, 0.05, blend);
  out.metrics.push_back(at_most("blend_continuity", rel_error(a, b), 1e-6, "1",
                                "blend beta across 0.8 +- 1e-9 (the step would be > 10 %)"));
  out.metrics.push_back(within_rel(
      "blend_at_switch", coupling::gidaspow_beta(0.8, d_a, 0.05, blend),
      0.5 * (gidaspow_dense_closed(0.8, 0.05, 0.82) + gidaspow_dilute_closed(0.8, 0.05, 0.82)), tol,
      "kg/(m3 s)", "blend at eps = 0.8 (weight 1/2) vs the mean of the branches"));

  results::Series s{"gidaspow_beta",
                    {"eps [1]", "beta_step_0p05 [kg/(m3 s)]", "beta_blend_0p05 [kg/(m3 s)]",
                     "beta_step_0p5 [kg/(m3 s)]", "beta_blend_0p5 [kg/(m3 s)]"},
                    {}};
  for (int q = 0; q <= 250; ++q) {
    const double e = 0.5 + 0.499 * q / 250;
    s.rows.push_back({e, coupling::gidaspow_beta(e, d_a, 0.05, air(0.82)),
                      coupling::gidaspow_beta(e, d_a, 0.05, blend),
                      coupling::gidaspow_beta(e, d_a, 0.5, air(0.82)),
                      coupling::gidaspow_beta(e, d_a, 0.5, blend)});
  }
  out.series.push_back(std::move(s));
  out.plots.push_back(
      {"gidaspow_switch",
       "Gidaspow beta across the switch (TiO2 in air, phi = 0.82)",
       "voidage eps",
       "beta [kg/(m3 s)]",
       false,
       true,
       {{"gidaspow_beta", "eps [1]", "beta_step_0p05 [kg/(m3 s)]", "switch, slip 0.05 m/s",
         "lines"},
        {"gidaspow_beta", "eps [1]", "beta_blend_0p05 [kg/(m3 s)]", "blend, slip 0.05 m/s",
         "lines"},
        {"gidaspow_beta", "eps [1]", "beta_step_0p5 [kg/(m3 s)]", "switch, slip 0.5 m/s", "lines"},
        {"gidaspow_beta", "eps [1]", "beta_blend_0p5 [kg/(m3 s)]", "blend, slip 0.5 m/s",
         "lines"}}});
}

void bed_scale(results::CaseResult& out) {
  const coupling::BedGas kg{mu_k, rho_k};
  const double ar = coupling::archimedes_number(d_k, 7800, kg, 9.81);
  out.metrics.push_back(
      info("kuwagi_archimedes", ar, "1", "Ar of the Kuwagi steel shot in H2/N2 at 1273 K"));
  out.metrics.push_back(info("kuwagi_umf_wen_yu",
                             coupling::wen_yu_minimum_fluidization_velocity(d_k, 7800, kg, 9.81),
                             "m/s", "Wen & Yu u_mf, Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7"));
  out.metrics.push_back(
      info("kuwagi_umf_ergun_eps045",
           coupling::ergun_minimum_fluidization_velocity(0.45, d_k, 7800, kg, 9.81), "m/s",
           "Ergun u_mf at eps_mf = 0.45"));
  out.metrics.push_back(within_rel("wen_yu_re_mf_formula",
                                   coupling::wen_yu_minimum_fluidization_reynolds(ar),
                                   std::sqrt(33.7 * 33.7 + 0.0408 * ar) - 33.7, tol, "1",
                                   "Re_mf from the library vs the printed correlation"));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Drag laws: Stokes, Newton, Ergun limits, Wen-Yu, Gidaspow switch, phi and xi";
  r.description =
      "Kuwagi 2000 Eq. 29-33 and S2 Table 2 Eq. 4-8 against closed forms and their limits "
      "(1e-10 relative); the discontinuities of the dense/dilute switch at eps = 0.8 measured "
      "and reported; the Lu-Gidaspow blend continuous.";
  stokes_newton(r);
  ergun_limits(r);
  wen_yu_and_gidaspow(r);
  switch_jumps(r);
  bed_scale(r);
  return r;
}

FBVV_VERIFICATION_CASE("drag-limits", "Drag laws against their closed forms and limits", run);

}  // namespace
}  // namespace fbvv::verification
