// terminal-velocity: one particle settling in quiescent gas (physics notes §3.3).
//
//   m dv/dt = -m g + rho_g V_p g + c(|u - v|) (u - v),   u = 0, v(0) = 0,
//
// integrated with SUNDIALS CVODE (rtol 1e-12) with the project's drag laws, against
// the terminal velocity from the force balance c(v_t) v_t = (m - rho_g V_p) g, solved
// by GSL's Brent root finder to 1e-14. The particle relaxes exponentially, so after
// 40 drag relaxation times the ODE's velocity equals v_t to ~e^-40 plus the
// integrator's error: the 0.1 % acceptance of the plan has a large margin, and the
// measured difference is reported.
// Cases: the Kuwagi steel shot (200 um, 7800 kg/m^3) in the H2/N2 gas at 1273 K with
// Kuwagi's law at eps = 1 (Wen–Yu: an isolated sphere); a TiO2 agglomerate (58 um,
// 1730 kg/m^3, phi = 0.82) in air at 300 K with Gidaspow, xi = 1 and the S2 scale
// factor xi = 0.3. Figure: v(t)/v_t against t/tau.
#include <cmath>
#include <functional>
#include <string>

#include "solver/core/constants.hpp"
#include "solver/coupling/gidaspow_drag.hpp"
#include "solver/coupling/kuwagi_drag.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/cvode_integrator.hpp"
#include "verification/reference/gsl_brent.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using constants::pi;
constexpr double g = 9.81;

struct Settler {
  std::string tag, label;
  double d, rho_p, rho_g, mu;
  std::function<double(double)> coefficient;  ///< c(slip) [kg/s]
};

/// GSL Brent root of c(v) v = W' (the bracket's upper end found by doubling).
double force_balance_root(const Settler& s, double buoyant_weight) {
  auto f = [&](double v) { return s.coefficient(v) * v - buoyant_weight; };
  double hi = 1e-3;
  while (f(hi) < 0) hi *= 2;
  return brent_root(f, 0.0, hi, 1e-14);
}

void settle(const Settler& s, results::CaseResult& out) {
  results::Series curve{"settling_" + s.tag, {"t/tau [1]", "v/v_t [1]"}, {}};
  const double vp = pi * s.d * s.d * s.d / 6, m = s.rho_p * vp;
  const double w = (m - s.rho_g * vp) * g;
  const double vt = force_balance_root(s, w);
  const double tau = m / s.coefficient(vt);  // drag relaxation time at v_t
  CvodeOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14 * vt;
  opt.stiff = true;
  // Upward positive; the gas is at rest, so the slip is -v.
  CvodeIntegrator ode(
      [&](double, const double* y, double* dy) {
        const double slip = -y[0];
        dy[0] = (-m * g + s.rho_g * vp * g + s.coefficient(std::abs(slip)) * slip) / m;
      },
      {0.0}, 0.0, opt);
  double t99 = -1;
  for (int k = 1; k <= 400; ++k) {
    const double t = 40.0 * tau * k / 400;
    const double v = -ode.advance_to(t)[0];
    if (t99 < 0 && v >= 0.99 * vt) t99 = t;
    curve.rows.push_back({t / tau, v / vt});
  }
  const double v_end = -ode.state()[0];
  out.metrics.push_back(
      within_rel("terminal_velocity_" + s.tag, v_end, vt, 1e-3, "m/s",
                 s.label + ": CVODE v(40 tau) vs the GSL root of the force balance"));
  out.metrics.push_back(
      info("terminal_velocity_" + s.tag + "_root", vt, "m/s", s.label + ": v_t (root)"));
  out.metrics.push_back(info("terminal_velocity_" + s.tag + "_rel_error", rel_error(v_end, vt), "1",
                             s.label + ": |v(40 tau) - v_t| / v_t"));
  out.metrics.push_back(info("terminal_reynolds_" + s.tag, s.rho_g * vt * s.d / s.mu, "1",
                             s.label + ": Re_t = rho_g v_t d / mu"));
  out.metrics.push_back(
      info("time_to_99pct_" + s.tag, t99, "s", s.label + ": first t with v >= 0.99 v_t"));
  out.series.push_back(std::move(curve));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Terminal velocity of a single particle in quiescent gas";
  r.description =
      "m dv/dt = drag + buoyancy + gravity with the project's drag laws (Kuwagi/Wen-Yu for the "
      "steel shot in the Kuwagi gas; Gidaspow with phi = 0.82, xi = 1 and 0.3 for a TiO2 "
      "agglomerate in air), integrated by CVODE and compared with the GSL root of the force "
      "balance.";
  const coupling::KuwagiDragParams kg{2.29e-5, 9.67e-2, 0.8};
  coupling::GidaspowParams air;
  air.viscosity = 1.846e-5;
  air.density = 1.177;
  air.shape_factor = 0.82;
  auto air3 = air;
  air3.drag_scale = 0.3;
  const double da = 58e-6, vpa = pi * da * da * da / 6;
  const Settler cases[] = {
      {"steel_kuwagi", "steel shot 200 um in H2/N2 1273 K (Kuwagi Wen-Yu, eps = 1)", 200e-6, 7800,
       kg.density, kg.viscosity,
       [&](double slip) {
         return coupling::kuwagi_dilute_particle_coefficient(1.0, 200e-6, slip, kg);
       }},
      {"tio2_xi1", "TiO2 58 um in air 300 K (Gidaspow, phi = 0.82, xi = 1)", da, 1730, air.density,
       air.viscosity,
       [&](double slip) {
         return coupling::gidaspow_particle_coefficient(1.0, da, vpa, slip, air);
       }},
      {"tio2_xi03", "TiO2 58 um in air 300 K (Gidaspow, phi = 0.82, xi = 0.3)", da, 1730,
       air.density, air.viscosity,
       [&](double slip) {
         return coupling::gidaspow_particle_coefficient(1.0, da, vpa, slip, air3);
       }},
  };
  for (const auto& s : cases) settle(s, r);
  r.plots.push_back(
      {"settling_approach",
       "Approach to the terminal velocity (tau = m / c(v_t))",
       "t / tau",
       "v / v_t",
       false,
       false,
       {{"settling_steel_kuwagi", "t/tau [1]", "v/v_t [1]", "steel shot, Kuwagi gas", "lines"},
        {"settling_tio2_xi1", "t/tau [1]", "v/v_t [1]", "TiO2 in air, xi = 1", "lines"},
        {"settling_tio2_xi03", "t/tau [1]", "v/v_t [1]", "TiO2 in air, xi = 0.3", "lines"}}});
  return r;
}

FBVV_VERIFICATION_CASE("terminal-velocity", "Single particle settling: ODE vs force-balance root",
                       run);

}  // namespace
}  // namespace fbvv::verification
