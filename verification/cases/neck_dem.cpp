// neck-dem: the solid-bridge neck in a DEM run (dem::DemSystem with
// LawPair<SinteringLinear>; Kuwagi 2000 Eq. 5, 7, 9-14): two 200 um steel shots approach
// at v_r, collide with sintering on (start at t = 0) and are then held pressed together,
// so the contact stays loaded and the deformation period ends at t_d,Hooke.
//
// Reference (closed form, computed here independently of the law's code):
//   onset t_0 = gap_0 / v_r (no force before contact),
//   rate = t_d,Hertz / t_d,Hooke, t_d,Hertz = 2.44 (m^2 / (alpha^2 v_r))^{1/5} (K11, m the
//   particle mass, alpha = E sqrt(2R) / (3 (1 - nu^2)), K13), t_d,Hooke = pi sqrt(m*/k) (K12),
//   t_neck(T) = rate t_d,Hooke + (T - t_0 - t_d,Hooke)                       (K9-K10),
//   x(T) = (56 gamma_s delta^4 D_s a^3 t_neck / (k_B T_K))^{1/7}, D_s from K7 at 1273 K.
// Tolerance 1e-8 relative: the DEM reproduces the onset inside its step exactly (the
// overlap grows linearly before any force acts), so only round-off remains (positions
// ~5e-3 m carry 1e-18 m against overlaps >= 1e-8 m; 2000 additions of dt to the time).
#include <fmt/core.h>

#include <cmath>
#include <string>

#include "solver/core/constants.hpp"
#include "solver/dem/dem_system.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

constexpr double kRadius = 100e-6, kDensity = 7800, kK = 800, kE = 8e10, kNu = 0.28;
constexpr double kTemperature = 1273.0;

struct DemNeck {
  double neck_radius = 0, neck_time = 0, rate = 0, min_overlap = INFINITY, end_time = 0;
  bool bonded = false;
};

DemNeck run_pair(double v_r) {
  contact::SolidBridgeParams b;  // Table 1, Case 1, paper clock, no K15
  b.sintering_start_time = 0.0;
  b.temperature = kTemperature;
  b.youngs_modulus = kE;
  b.poisson_ratio = kNu;
  contact::LinearSpringDashpotParams sp;
  sp.normal_stiffness = kK;
  sp.tangential_stiffness = 2.0 / 7.0 * kK;
  sp.restitution = 0.3;  // a well-damped contact stays loaded under the push
  sp.tangential_restitution = 0.3;
  sp.friction = INFINITY;
  dem::SinteringLaws laws{contact::SinteringLinear(b, sp, contact::BridgePartner::particle),
                          contact::SinteringLinear(b, sp, contact::BridgePartner::wall)};
  dem::ParticleStore p;
  const double c = 5e-3, gap0 = 2.5e-6;
  p.add(Vec3(c - kRadius - 0.5 * gap0, c, c), Vec3(0.5 * v_r, 0, 0), Vec3::Zero(), kRadius,
        kDensity, false);
  p.add(Vec3(c + kRadius + 0.5 * gap0, c, c), Vec3(-0.5 * v_r, 0, 0), Vec3::Zero(), kRadius,
        kDensity, false);
  dem::DemSettings s;
  s.time_step = 1e-6;
  s.box.min = Vec3::Zero();
  s.box.max = Vec3(0.01, 0.01, 0.01);
  dem::DemSystem sys(p, {}, laws, s);
  const double m_star = 0.5 * sys.particles().mass[0];
  // Push: equilibrium overlap twice the impact amplitude v_r / omega keeps delta > 0.
  const double push = kK * 2.0 * v_r * std::sqrt(m_star / kK);
  DemNeck out;
  bool touched = false;
  for (int step = 0; step < 2000; ++step) {
    sys.step();
    const double overlap = sys.pair_force(0).overlap;
    if (!touched && overlap > 0) {
      touched = true;
      sys.particles().external_force[0] = Vec3(push, 0, 0);
      sys.particles().external_force[1] = Vec3(-push, 0, 0);
    }
    if (touched) out.min_overlap = std::min(out.min_overlap, overlap);
  }
  const auto& neck = sys.neighbors().state(0).neck;
  out.neck_radius = neck.neck_radius;
  out.neck_time = neck.neck_time;
  out.rate = neck.clock.rate;
  out.bonded = neck.bonded;
  out.end_time = sys.time();
  return out;
}

results::CaseResult run(const Context&) {
  results::CaseResult out;
  out.title = "Neck radius in a two-particle DEM run vs Kuczynski with the collision clock";
  out.description =
      "Two 200 um steel shots (rho = 7800, E = 80 GPa, nu = 0.28), k = 800 N/m, e = 0.3, "
      "sintering from t = 0 at 1273 K (smooth, paper clock), collide at v_r = 0.05, 0.2, 1 m/s "
      "and are then pressed together for 2 ms: the DEM neck radius vs the closed form "
      "x = (C t_neck)^{1/7} with t_neck = rate t_Hooke + (t - t_0 - t_Hooke).";
  const double mass = kDensity * 4.0 / 3.0 * constants::pi * std::pow(kRadius, 3);
  const double m_star = 0.5 * mass;
  const double alpha = kE * std::sqrt(2.0 * kRadius) / (3.0 * (1.0 - kNu * kNu));
  const double t_hooke = constants::pi * std::sqrt(m_star / kK);
  const double d_s = 5.2e-2 * std::exp(-2.21e5 / (constants::gas_constant * kTemperature));
  const double c_s =
      56.0 * 1.72 * std::pow(2.89e-10, 4) * d_s * std::pow(kRadius, 3) / (1.38e-23 * kTemperature);
  results::Series series{
      "neck_dem", {"v_r [m/s]", "x_dem [m]", "x_reference [m]", "rate_reference [1]"}, {}};
  for (double v : {0.05, 0.2, 1.0}) {
    const DemNeck r = run_pair(v);
    const std::string tag = fmt::format("v{:g}", v);
    const double t0 = 2.5e-6 / v;
    const double t_hertz = 2.44 * std::pow(mass * mass / (alpha * alpha * v), 0.2);
    const double rate = std::min(1.0, t_hertz / t_hooke);
    const double t_neck = rate * t_hooke + (r.end_time - t0 - t_hooke);
    const double x_ref = std::pow(c_s * t_neck, 1.0 / 7.0);
    out.metrics.push_back(at_most("contact_unloaded_" + tag, r.min_overlap > 0 ? 0.0 : 1.0, 0.0,
                                  "1",
                                  "1 if the overlap returned to zero after onset (the "
                                  "reference assumes a loaded contact)"));
    out.metrics.push_back(at_most("bond_lost_" + tag, r.bonded ? 0.0 : 1.0, 0.0, "1",
                                  "1 if the neck broke or never formed"));
    out.metrics.push_back(within_rel("clock_rate_" + tag, r.rate, rate, 1e-12, "1",
                                     "K10 rate t_Hertz(K11) / t_Hooke(K12) at the onset"));
    out.metrics.push_back(within_rel("neck_time_" + tag, r.neck_time, t_neck, 1e-8, "s",
                                     "clock-corrected neck time after 2 ms"));
    out.metrics.push_back(within_rel("neck_radius_" + tag, r.neck_radius, x_ref, 1e-8, "m",
                                     "DEM neck radius vs Kuczynski K5 with the K9-K14 clock"));
    series.rows.push_back({v, r.neck_radius, x_ref, rate});
  }
  out.series.push_back(std::move(series));
  return out;
}

FBVV_VERIFICATION_CASE("neck-dem", "Neck radius in a DEM run vs Kuczynski with the collision clock",
                       run);

}  // namespace
}  // namespace fbvv::verification
