// neck-growth: Kuczynski neck growth (Kuwagi 2000 Eq. 5, 6, 14), the iron surface
// diffusivity with its 1180 K switch (Eq. 7) and the roughness strength ratios
// (Eq. 16-18); physics.md §1.5.
//
// References:
//  - SUNDIALS CVODE on the growth ODE dx/dt = C/(n x^{n-1}) (n = 7 surface, 5 volume) at
//    rtol 1e-12 from x(t_0) on [1e-8 s, 100 s]: the law's closed form must agree to 1e-8
//    and the CVODE solution's least-squares log-log slope must be 1/n within 1e-6;
//  - K14's rescaling x_0 (t/t_0)^{1/7} vs the direct law (1e-12, round-off only);
//  - the Arrhenius law: least-squares fits of ln D_s against 1/T on each side of the
//    switch recover -E/R and ln D_0 (1e-9), the jump at 1180 K vs the analytic ratio;
//  - the bridge strengths F_c = sigma n_c pi x^2 of the solid-bridge law for the three
//    roughness cases: ratios 3 10^{-6/7} and 9 10^{-6/7} (1e-4; the printed 0.417 and
//    1.25 within half a unit of their last digit) and the Fig. 3 ordering at all times.
// Figures: neck cross-section area vs neck time for the three cases (Kuwagi Fig. 3),
// D_s vs 1/T, and CVODE vs closed form.
#include <cmath>
#include <string>
#include <vector>

#include "solver/contact/iron_surface_diffusivity.hpp"
#include "solver/contact/kuczynski_neck_growth.hpp"
#include "solver/contact/solid_bridge.hpp"
#include "solver/contact/surface_roughness.hpp"
#include "solver/core/constants.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/cvode_integrator.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

/// Least-squares slope and intercept of y against x.
std::pair<double, double> fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
  }
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  const double slope = sxy / sxx;
  return {slope, my - slope * mx};
}

void kuczynski_checks(results::CaseResult& out) {
  contact::KuczynskiParams p;  // Table 1, Case 1 (a = 100 um), D_s(1273 K)
  p.diffusivity = contact::iron_surface_diffusivity(1273.0);
  results::Series s{"kuczynski_cvode",
                    {"t [s]", "x_surface_law [m]", "x_surface_cvode [m]", "x_volume_law [m]",
                     "x_volume_cvode [m]"},
                    {}};
  std::vector<double> ts;
  for (int q = 0; q <= 100; ++q) ts.push_back(1e-8 * std::pow(10.0, 10.0 * q / 100));
  std::vector<std::vector<double>> cols(4, std::vector<double>(ts.size()));
  for (int mech = 0; mech < 2; ++mech) {
    const auto m = mech == 0 ? contact::NeckGrowthMechanism::surface_diffusion
                             : contact::NeckGrowthMechanism::volume_diffusion;
    const int n = contact::kuczynski_exponent(m);
    const std::string tag = mech == 0 ? "surface" : "volume";
    const contact::KuczynskiNeckGrowth law(p, m);
    const double c = law.rate_constant();
    // Scaled unknown xi = x / x(1 s) keeps the absolute tolerance meaningful.
    const double x_ref = law.radius(1.0);
    CvodeOptions opt;
    opt.rtol = 1e-12;
    opt.atol = 1e-16;
    CvodeIntegrator ode(
        [=](double, const double* y, double* dy) {
          dy[0] = c / (n * std::pow(y[0] * x_ref, n - 1)) / x_ref;
        },
        {law.radius(ts[0]) / x_ref}, ts[0], opt);
    double worst = 0;
    std::vector<double> lt, lx;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const double x_cv = (i == 0 ? ode.state()[0] : ode.advance_to(ts[i])[0]) * x_ref;
      const double x_law = law.radius(ts[i]);
      worst = std::max(worst, rel_error(x_law, x_cv));
      lt.push_back(std::log(ts[i]));
      lx.push_back(std::log(x_cv));
      cols[2 * mech][i] = x_law;
      cols[2 * mech + 1][i] = x_cv;
    }
    out.metrics.push_back(at_most("kuczynski_" + tag + "_law_vs_cvode", worst, 1e-8, "1",
                                  "max relative difference of the closed form and CVODE (rtol "
                                  "1e-12) on dx/dt = C/(n x^(n-1)), 1e-8..100 s"));
    const auto [slope, icpt] = fit_line(lt, lx);
    out.metrics.push_back(within_abs(
        "kuczynski_" + tag + "_slope", slope, 1.0 / n, 1e-6, "1",
        "least-squares log-log slope of the CVODE neck radius vs 1/" + std::to_string(n)));
    out.metrics.push_back(within_rel("kuczynski_" + tag + "_intercept", std::exp(icpt * n), c, 1e-6,
                                     "m^" + std::to_string(n) + "/s",
                                     "exp(n intercept) of the fit vs the rate constant C"));
  }
  for (std::size_t i = 0; i < ts.size(); ++i)
    s.rows.push_back({ts[i], cols[0][i], cols[1][i], cols[2][i], cols[3][i]});
  out.series.push_back(std::move(s));
  out.plots.push_back(
      {"kuczynski_cvode",
       "Kuczynski neck radius: closed form vs CVODE (Case 1, 1273 K)",
       "neck time [s]",
       "neck radius [m]",
       true,
       true,
       {{"kuczynski_cvode", "t [s]", "x_surface_law [m]", "surface diffusion (K5)", "lines"},
        {"kuczynski_cvode", "t [s]", "x_surface_cvode [m]", "CVODE", "points"},
        {"kuczynski_cvode", "t [s]", "x_volume_law [m]", "volume diffusion (K6, D_v = D_s)",
         "lines"},
        {"kuczynski_cvode", "t [s]", "x_volume_cvode [m]", "CVODE", "points"}}});
  // K14 rescaling.
  double worst14 = 0;
  const double t0 = 1e-6, x0 = contact::kuczynski_surface_radius(p, t0);
  for (double t : {1e-6, 3e-5, 1e-3, 0.1, 7.0})
    worst14 = std::max(worst14, rel_error(contact::kuczynski_rescale(x0, t0, t, 7),
                                          contact::kuczynski_surface_radius(p, t)));
  out.metrics.push_back(at_most("k14_rescaling_error", worst14, 1e-12, "1",
                                "x_0 (t/t_0)^(1/7) vs the direct K5 law"));
  out.metrics.push_back(info("neck_radius_case1_1s", contact::kuczynski_surface_radius(p, 1.0), "m",
                             "Case 1 neck radius after 1 s at 1273 K"));
}

void diffusivity_checks(results::CaseResult& out) {
  const contact::IronSurfaceDiffusivityParams ip;
  results::Series s{"iron_diffusivity", {"1000/T [1/K]", "D_s [m2/s]"}, {}};
  for (int side = 0; side < 2; ++side) {
    std::vector<double> inv_t, ln_d;
    const double t_lo = side == 0 ? 900.0 : 1180.0, t_hi = side == 0 ? 1179.999 : 1400.0;
    for (int q = 0; q <= 50; ++q) {
      const double t = t_lo + (t_hi - t_lo) * q / 50;
      inv_t.push_back(1 / t);
      ln_d.push_back(std::log(contact::iron_surface_diffusivity(t)));
    }
    const auto [slope, icpt] = fit_line(inv_t, ln_d);
    const std::string tag = side == 0 ? "alpha" : "gamma";
    const double e = side == 0 ? ip.alpha_activation_energy : ip.gamma_activation_energy;
    const double d0 = side == 0 ? ip.alpha_frequency_factor : ip.gamma_frequency_factor;
    out.metrics.push_back(within_rel("arrhenius_activation_energy_" + tag, -slope * ip.gas_constant,
                                     e, 1e-9, "J/mol",
                                     "-R d ln D_s / d(1/T) fitted on " + tag + "-Fe vs E_s (K7)"));
    out.metrics.push_back(within_rel("arrhenius_frequency_factor_" + tag, std::exp(icpt), d0, 1e-9,
                                     "m^2/s",
                                     "exp(intercept) fitted on " + tag + "-Fe vs D_0 (K7)"));
  }
  const double below = contact::iron_surface_diffusivity(1180.0 * (1 - 1e-12));
  const double above = contact::iron_surface_diffusivity(1180.0);
  const double jump_ref = ip.alpha_frequency_factor / ip.gamma_frequency_factor *
                          std::exp(-(ip.alpha_activation_energy - ip.gamma_activation_energy) /
                                   (ip.gas_constant * 1180.0));
  out.metrics.push_back(within_rel("diffusivity_jump_at_1180K", below / above, jump_ref, 1e-9, "1",
                                   "D_s(1180- K)/D_s(1180 K) vs the analytic ratio (the switch is "
                                   "discontinuous)"));
  out.metrics.push_back(info("diffusivity_1273K", contact::iron_surface_diffusivity(1273.0),
                             "m^2/s", "D_s at Kuwagi's 1273 K (gamma-Fe)"));
  for (int q = 0; q <= 100; ++q) {
    const double t = 900 + 5.0 * q;
    s.rows.push_back({1000 / t, contact::iron_surface_diffusivity(t)});
  }
  out.series.push_back(std::move(s));
  out.plots.push_back(
      {"iron_diffusivity",
       "Iron surface diffusivity (K7), alpha/gamma switch at 1180 K",
       "1000 / T [1/K]",
       "D_s [m^2/s]",
       false,
       true,
       {{"iron_diffusivity", "1000/T [1/K]", "D_s [m2/s]", "D_s (Matsumura)", "points"}}});
}

void roughness_checks(results::CaseResult& out) {
  contact::LinearSpringDashpotParams spring;
  spring.normal_stiffness = spring.tangential_stiffness = 800;
  spring.restitution = spring.tangential_restitution = 0.9;
  contact::SolidBridgeParams bp;
  bp.roughness = contact::kuwagi_roughness(contact::RoughnessCase::smooth);
  const contact::SolidBridge case1(bp, spring);
  bp.roughness = contact::kuwagi_roughness(contact::RoughnessCase::three_micro_contacts);
  const contact::SolidBridge case2(bp, spring);
  bp.roughness = contact::kuwagi_roughness(contact::RoughnessCase::nine_micro_contacts);
  const contact::SolidBridge case3(bp, spring);
  const double r2_ref = 3 * std::pow(10.0, -6.0 / 7.0), r3_ref = 9 * std::pow(10.0, -6.0 / 7.0);
  double worst2 = 0, worst3 = 0;
  bool ordered = true;
  results::Series area{"neck_area", {"t_neck [s]", "case1 [m2]", "case2 [m2]", "case3 [m2]"}, {}};
  for (int q = 0; q <= 120; ++q) {
    const double t = 1e-6 * std::pow(10.0, 7.0 * q / 120);  // 1 us .. 10 s
    auto fc = [&](const contact::SolidBridge& b) { return b.tensile_strength(b.neck_radius(t)); };
    auto a = [&](const contact::SolidBridge& b) { return b.neck_area(b.neck_radius(t)); };
    worst2 = std::max(worst2, rel_error(fc(case2) / fc(case1), r2_ref));
    worst3 = std::max(worst3, rel_error(fc(case3) / fc(case1), r3_ref));
    ordered = ordered && fc(case3) > fc(case1) && fc(case1) > fc(case2);
    area.rows.push_back({t, a(case1), a(case2), a(case3)});
  }
  const double t = 0.5;
  const double r2 =
      case2.tensile_strength(case2.neck_radius(t)) / case1.tensile_strength(case1.neck_radius(t));
  const double r3 =
      case3.tensile_strength(case3.neck_radius(t)) / case1.tensile_strength(case1.neck_radius(t));
  out.metrics.push_back(
      within_rel("roughness_ratio_case2", r2, r2_ref, 1e-4, "1",
                 "F_c(3 micro-contacts, a = 10 um)/F_c(smooth) vs 3 10^(-6/7) (K17)"));
  out.metrics.push_back(
      within_rel("roughness_ratio_case3", r3, r3_ref, 1e-4, "1",
                 "F_c(9 micro-contacts, a = 10 um)/F_c(smooth) vs 9 10^(-6/7) (K18)"));
  out.metrics.push_back(within_abs("roughness_ratio_case2_printed", r2, 0.417, 5e-4, "1",
                                   "vs the printed 0.417 (half a unit of the third decimal)"));
  out.metrics.push_back(within_abs("roughness_ratio_case3_printed", r3, 1.25, 5e-3, "1",
                                   "vs the printed 1.25 (half a unit of the second decimal)"));
  out.metrics.push_back(at_most("roughness_ratio_time_variation", std::max(worst2, worst3), 1e-12,
                                "1",
                                "largest deviation of the ratios from K17/K18 over 1 us..10 s"));
  out.metrics.push_back(within_abs("fig3_ordering_case3_case1_case2", ordered ? 1.0 : 0.0, 1.0, 0.0,
                                   "1",
                                   "1 if F_c: Case 3 > Case 1 > Case 2 at every sampled time"));
  out.series.push_back(std::move(area));
  out.plots.push_back(
      {"neck_area",
       "Neck cross-section area by surface diffusion (Kuwagi Fig. 3, 1273 K)",
       "neck time [s]",
       "total neck area sum A [m^2]",
       true,
       true,
       {{"neck_area", "t_neck [s]", "case1 [m2]", "Case 1: smooth (a = 100 um)", "lines"},
        {"neck_area", "t_neck [s]", "case2 [m2]", "Case 2: 3 micro-contacts (a = 10 um)", "lines"},
        {"neck_area", "t_neck [s]", "case3 [m2]", "Case 3: 9 micro-contacts (a = 10 um)",
         "lines"}}});
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Kuczynski neck growth, iron surface diffusivity, roughness ratios";
  r.description =
      "Kuwagi 2000 Table 1 conditions (1273 K, gamma_s = 1.72 N/m, delta = 2.89e-10 m): the "
      "K5/K6 closed forms against CVODE on the growth ODE, log-log slopes 1/7 and 1/5, K14 "
      "rescaling, the K7 Arrhenius law on both sides of the 1180 K switch, and the K16-K18 "
      "roughness strength ratios from the solid-bridge law.";
  kuczynski_checks(r);
  diffusivity_checks(r);
  roughness_checks(r);
  return r;
}

FBVV_VERIFICATION_CASE("neck-growth", "Kuczynski neck growth, K7 diffusivity, roughness ratios",
                       run);

}  // namespace
}  // namespace fbvv::verification
