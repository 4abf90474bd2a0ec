// neck-rupture: the solid bridge under ramped tensile and shear loads at the single-contact
// level (Kuwagi 2000 Eq. 19-20; physics.md §1.5): the law's own step-by-step update must
// break the neck at the first step whose load reaches the strength, and reset the neck
// clock.
//
// Set-up: two Kuwagi steel shots (k = k_t = 800 N/m, e = 0.9, mu = inf), sintering from
// t = 0, dt = 1e-6 s. A resting contact (overlap 0.1 nm) grows a neck for 10 ms; then
//  - tensile ramp: the overlap decreases at constant rate r into tension, so the load is
//    T(t) = k r (t - t_a) - k delta_a + eta r;
//  - shear ramp: constant tangential velocity u at constant overlap, so |F_t|(t) =
//    k_t u (t - t_a) + eta_t u;
// while the strength grows as sigma (or tau) n_c pi x(t_neck)^2 with t_neck = 10 ms +
// (t - t_a). Reference: the crossing time t* of load and strength by GSL Brent on these
// closed forms; the law must rupture at the first step time >= t*, i.e.
// 0 <= (t_break - t*)/dt < 1. Ramps are run for the smooth and the nine-micro-contact
// surfaces (tension) and the smooth surface (shear).
#include <cmath>
#include <string>
#include <vector>

#include "solver/contact/solid_bridge.hpp"
#include "solver/core/constants.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/gsl_brent.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

constexpr double pi = constants::pi;
const double kMass = 7800 * 4.0 / 3.0 * pi * std::pow(100e-6, 3);
constexpr double kDt = 1e-6;
constexpr int kGrowSteps = 10000;
constexpr double kRest = 1e-10;  // resting overlap [m]

contact::ContactGeometry geometry(double overlap, double vn, const Vec3& vt) {
  contact::ContactGeometry g;
  g.normal = Vec3::UnitX();
  g.overlap = overlap;
  g.relative_velocity = g.relative_velocity_half = vn * Vec3::UnitX() + vt;
  g.reduced_mass = kMass / 2;
  g.particle_mass = kMass;
  g.reduced_radius = 50e-6;
  return g;
}

struct RampOutcome {
  double t_break = NAN;  ///< time of the rupture step - t_a [s]
  double t_star = NAN;   ///< reference crossing - t_a [s]
  bool mode_ok = false;
  bool clock_reset = false;
  bool contact_after_ok = false;
  results::Series path;
};

RampOutcome ramp(const contact::SolidBridge& b, bool tensile, const std::string& name) {
  contact::NeckState s;
  Vec3 spring = Vec3::Zero();
  const Vec3 zero = Vec3::Zero();
  for (int n = 1; n <= kGrowSteps; ++n)
    b.evaluate(geometry(kRest, 0, zero), spring, s, n * kDt, kDt);
  const double t_a = kGrowSteps * kDt;
  const double neck_a = kGrowSteps * kDt;  // rate 1 at rest (no approach speed)
  const auto& sp = b.spring().params();
  const auto g0 = geometry(kRest, 0, zero);
  // Ramp rates that reach the strength after about 1000 steps.
  const double strength_a =
      tensile ? b.tensile_strength(b.neck_radius(neck_a)) : b.shear_strength(b.neck_radius(neck_a));
  const double stiff = tensile ? sp.normal_stiffness : sp.tangential_stiffness;
  const double rate = strength_a / (stiff * 1000 * kDt);
  const double eta = tensile ? b.spring().normal_damping(g0) : b.spring().tangential_damping(g0);
  auto load = [&](double tau) {  // tau = t - t_a
    return tensile ? sp.normal_stiffness * (rate * tau - kRest) + eta * rate
                   : sp.tangential_stiffness * rate * tau + eta * rate;
  };
  auto strength = [&](double tau) {
    const double x = b.neck_radius(neck_a + tau);
    return tensile ? b.tensile_strength(x) : b.shear_strength(x);
  };
  RampOutcome out;
  out.path = {name, {"t - t_a [s]", "load [N]", "strength [N]"}, {}};
  out.t_star = brent_root([&](double tau) { return load(tau) - strength(tau); }, 0.0, 0.1);
  for (int n = 1; n < 100000; ++n) {
    const double tau = n * kDt;
    const auto g =
        tensile ? geometry(kRest - rate * tau, -rate, zero) : geometry(kRest, 0, Vec3(0, rate, 0));
    const double x_before = b.neck_radius(s.neck_time + kDt);
    const Vec3 spring_before = spring;
    const auto f = b.evaluate(g, spring, s, t_a + tau, kDt);
    const double l = tensile ? -f.contact.normal_force : f.contact.tangential_force.norm();
    if (n % 20 == 0 || f.rupture != contact::NeckRupture::none)
      out.path.rows.push_back(
          {tau, f.rupture == contact::NeckRupture::none ? l : load(tau),
           tensile ? b.tensile_strength(x_before) : b.shear_strength(x_before)});
    if (f.rupture != contact::NeckRupture::none) {
      out.t_break = tau;
      out.mode_ok =
          f.rupture == (tensile ? contact::NeckRupture::tensile : contact::NeckRupture::shear);
      out.clock_reset = s.neck_time == 0.0 && s.real_neck_time == 0.0 && s.neck_radius == 0.0 &&
                        !s.bonded && s.ruptures == 1;
      if (tensile) {
        // Apart and unbonded: the contact is over (no force this step or the next).
        const auto f2 = b.evaluate(geometry(kRest - rate * (tau + kDt), -rate, zero), spring, s,
                                   t_a + tau + kDt, kDt);
        out.contact_after_ok = g.overlap < 0 && f.contact.force.norm() == 0.0 &&
                               f2.contact.force.norm() == 0.0 && !s.active();
      } else {
        // Still touching: from the rupture step on, the ordinary spring-dashpot contact.
        Vec3 lsd_spring = spring_before;
        const auto ref = b.spring().evaluate(g, lsd_spring, kDt);
        out.contact_after_ok = (f.contact.force - ref.force).norm() <= 1e-15 * ref.force.norm() &&
                               (lsd_spring - spring).norm() <= 1e-15 * spring.norm();
      }
      for (int q = 1; q <= 50; ++q) out.path.rows.push_back({tau + q * 20 * kDt, 0.0, NAN});
      break;
    }
  }
  return out;
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Solid-bridge rupture under ramped tensile and shear loads (Kuwagi K19-K20)";
  r.description =
      "A 10 ms neck between two Kuwagi steel shots at 1273 K is loaded by a tensile overlap ramp "
      "(smooth and nine-micro-contact surfaces) and by a tangential displacement ramp (smooth): "
      "the law must break it at the first step whose load reaches sigma sum A (tau sum A), and "
      "reset t_neck; GSL Brent on the closed-form load and strength gives the crossing time.";
  contact::LinearSpringDashpotParams spring;
  spring.normal_stiffness = spring.tangential_stiffness = 800;
  spring.restitution = spring.tangential_restitution = 0.9;
  contact::SolidBridgeParams p;
  p.sintering_start_time = 0.0;
  struct Run {
    std::string tag;
    contact::RoughnessCase roughness;
    bool tensile;
  };
  for (const Run& run :
       {Run{"tensile_smooth", contact::RoughnessCase::smooth, true},
        Run{"tensile_nine_micro_contacts", contact::RoughnessCase::nine_micro_contacts, true},
        Run{"shear_smooth", contact::RoughnessCase::smooth, false}}) {
    p.roughness = contact::kuwagi_roughness(run.roughness);
    const contact::SolidBridge b(p, spring);
    RampOutcome o = ramp(b, run.tensile, "rupture_" + run.tag);
    const double lag = (o.t_break - o.t_star) / kDt;
    r.metrics.push_back(
        within_abs("break_lag_steps_" + run.tag, lag, 0.5, 0.5, "1",
                   "(t_break - t*)/dt: the rupture step is the first at or after the "
                   "crossing of load and strength (GSL Brent), in [0, 1]"));
    r.metrics.push_back(info("crossing_time_" + run.tag, o.t_star, "s",
                             "time from the start of the ramp to the load = strength crossing"));
    r.metrics.push_back(within_abs("rupture_mode_" + run.tag, o.mode_ok ? 1.0 : 0.0, 1.0, 0.0, "1",
                                   std::string("1 if the rupture is reported as ") +
                                       (run.tensile ? "tensile (K19)" : "shear (K20)")));
    r.metrics.push_back(
        within_abs("clock_reset_" + run.tag, o.clock_reset ? 1.0 : 0.0, 1.0, 0.0, "1",
                   "1 if t_neck, the neck radius and the bond are reset at rupture"));
    r.metrics.push_back(
        within_abs("after_rupture_" + run.tag, o.contact_after_ok ? 1.0 : 0.0, 1.0, 0.0, "1",
                   run.tensile ? "1 if the contact ends (no force) once broken apart"
                               : "1 if the broken contact is the spring-dashpot law "
                                 "(force and spring) from the rupture step on"));
    const std::string title =
        run.tensile ? "Tensile ramp on a 10 ms neck (" : "Shear ramp on a 10 ms neck (";
    r.plots.push_back(
        {o.path.name,
         title + run.tag + ")",
         "t - t_a [s]",
         "force [N]",
         false,
         false,
         {{o.path.name, "t - t_a [s]", "load [N]", run.tensile ? "tension -F_n" : "|F_t|", "lines"},
          {o.path.name, "t - t_a [s]", "strength [N]", run.tensile ? "sigma sum A" : "tau sum A",
           "lines"}}});
    r.series.push_back(std::move(o.path));
  }
  return r;
}

FBVV_VERIFICATION_CASE("neck-rupture", "Solid-bridge rupture under ramped loads (K19-K20)", run);

}  // namespace
}  // namespace fbvv::verification
