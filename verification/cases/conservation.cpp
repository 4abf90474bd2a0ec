// conservation: a cluster of elastic (e = 1) spheres in free space, no gravity, no
// walls: total linear and angular momentum are conserved to round-off by the pair
// forces (equal and opposite; tangential forces with the lever arm to the contact
// point, TorqueArm::contact_point, make the torques cancel exactly), and the total
// energy error of the velocity-Verlet scheme is O(dt^2).
//
// Energy order: three step sizes; the observed order of max |E(t) - E(0)| / E(0)
// must be 2 +- 0.3 (frictionless contacts: the potential is smooth in the overlap
// except at contact onset where the linear force is continuous).
#include <fmt/core.h>

#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/core/random.hpp"
#include "solver/sim/build_system.hpp"
#include "verification/common/binary_impact.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

constexpr double kR = 100e-6, kRho = 7800, kKn = 800;

io::Case cluster_case(double dt, double mu, const std::string& model) {
  io::ContactSettings cs;
  cs.model = model;
  cs.normal_stiffness = kKn;
  cs.tangential_stiffness = 2.0 / 7.0 * kKn;
  cs.restitution = 1.0;
  cs.tangential_restitution = 1.0;
  cs.friction = mu;
  cs.torque_arm = io::TorqueArm::contact_point;
  io::Case c = impact_case(cs, {kRho, 8e10, 0.28}, dt);
  // 125 spheres on a jittered 5x5x5 lattice, random velocities with zero total
  // momentum, converging on the centre so that many collide.
  Random rng(7);
  Vec3 total = Vec3::Zero();
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        const Vec3 x = 2.6 * kR * Vec3(i - 2, j - 2, k - 2) +
                       0.2 * kR * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        const Vec3 v = -0.5 * x / (5 * kR) +
                       0.05 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        const Vec3 w = 500.0 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        c.particles.list.push_back({x, v, w, kR, false});
        total += v;
      }
  for (auto& p : c.particles.list) p.velocity -= total / c.particles.list.size();
  return c;
}

struct Drift {
  double energy_max_rel, momentum_max_rel, angular_max_rel;
  std::vector<std::vector<double>> rows;
};

Drift run_cluster(double dt, double mu, const std::string& model, double t_end) {
  dem::DemSystem sys = sim::build_dem_system(cluster_case(dt, mu, model));
  const double e0 = sys.energy().total();
  const Vec3 p0 = sys.linear_momentum(), l0 = sys.angular_momentum();
  double p_scale = 0, l_scale = 0;
  const auto& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    p_scale += p.mass[i] * p.velocity[i].norm();
    l_scale += p.mass[i] * p.position[i].norm() * p.velocity[i].norm() +
               p.angular_velocity[i].norm() / p.inverse_inertia[i];
  }
  Drift d{0, 0, 0, {}};
  const auto n = static_cast<std::size_t>(std::llround(t_end / dt));
  for (std::size_t s = 1; s <= n; ++s) {
    sys.step();
    const double e = sys.energy().total();
    d.energy_max_rel = std::max(d.energy_max_rel, std::abs(e - e0) / e0);
    d.momentum_max_rel =
        std::max(d.momentum_max_rel, (sys.linear_momentum() - p0).norm() / p_scale);
    d.angular_max_rel = std::max(d.angular_max_rel, (sys.angular_momentum() - l0).norm() / l_scale);
    if (s % std::max<std::size_t>(1, n / 200) == 0)
      d.rows.push_back({sys.time(), (e - e0) / e0, static_cast<double>(sys.contact_count())});
  }
  return d;
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Conservation of momentum and energy (elastic cluster, no gravity)";
  r.description =
      "125 Kuwagi steel shots (k = 800 N/m, e = 1) converging in free space. Linear and angular "
      "momentum to round-off (tangential lever arm to the contact point); energy error O(dt^2) "
      "for frictionless contacts; with mu = inf (sticking tangential springs) energy is reported.";
  const double m = 4.0 / 3.0 * constants::pi * kR * kR * kR * kRho;
  const double t_d = constants::pi * std::sqrt(0.5 * m / kKn);
  const double t_end = 40 * t_d;
  std::vector<double> hs, errs;
  results::Series conv{"energy_order", {"dt [s]", "energy_error [1]"}, {}};
  for (int div : {20, 40, 80}) {
    const double dt = t_d / div;
    const Drift d = run_cluster(dt, 0.0, "linear", t_end);
    hs.push_back(dt);
    errs.push_back(d.energy_max_rel);
    conv.rows.push_back({dt, d.energy_max_rel});
    if (div == 40) {
      results::Series s{"energy_drift", {"t [s]", "energy_rel_error [1]", "contacts [1]"}, d.rows};
      r.series.push_back(std::move(s));
      r.metrics.push_back(at_most("linear_momentum_drift", d.momentum_max_rel, 1e-12, "1",
                                  "max |P(t) - P(0)| / sum m|v| (round-off)"));
    }
  }
  r.metrics.push_back(within_abs("energy_error_order", observed_order(hs, errs), 2.0, 0.3, "1",
                                 "observed order of the max relative energy error (frictionless)"));
  r.metrics.push_back(info("energy_max_rel_error_dt_td40", errs[1], "1",
                           "max relative energy error at dt = t_d/40, frictionless"));
  const Drift stick = run_cluster(t_d / 40, INFINITY, "linear", t_end);
  r.metrics.push_back(at_most("angular_momentum_drift_sticking", stick.angular_max_rel, 1e-12, "1",
                              "max |L(t) - L(0)| / scale with sticking friction (round-off)"));
  r.metrics.push_back(at_most("linear_momentum_drift_sticking", stick.momentum_max_rel, 1e-12, "1",
                              "max |P(t) - P(0)| / sum m|v| with sticking friction"));
  r.metrics.push_back(info("energy_max_rel_error_sticking", stick.energy_max_rel, "1",
                           "energy error with sticking tangential springs: with mu = inf a "
                           "tangential spring is still loaded when its contact separates, and "
                           "that elastic energy leaves the system (a property of the model)"));
  r.series.push_back(std::move(conv));
  r.plots.push_back({"energy_drift",
                     "Relative energy error, frictionless elastic cluster (dt = t_d/40)",
                     "t [s]",
                     "(E - E0)/E0",
                     false,
                     false,
                     {{"energy_drift", "t [s]", "energy_rel_error [1]", "DEM", "lines"}}});
  r.plots.push_back({"energy_order",
                     "Energy error vs time step",
                     "dt [s]",
                     "max |E - E0|/E0",
                     true,
                     true,
                     {{"energy_order", "dt [s]", "energy_error [1]", "DEM", "linespoints"}}});
  return r;
}

FBVV_VERIFICATION_CASE("conservation", "Momentum and energy conservation", run);

}  // namespace
}  // namespace fbvv::verification
