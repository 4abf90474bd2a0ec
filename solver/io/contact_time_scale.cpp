// Shortest collision and the stability rule (see contact_time_scale.hpp).
#include "solver/io/contact_time_scale.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/contact/damping.hpp"
#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/jkr.hpp"
#include "solver/contact/linear_spring_dashpot.hpp"
#include "solver/core/constants.hpp"
#include "solver/io/size_distribution.hpp"

namespace fbvv::io {
namespace {

double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * constants::pi * radius * radius * radius * density;
}

/// The two smallest radii of the moving particles, the smallest fixed radius, the
/// two largest moving speeds (any of them may be absent: NaN / 0).
struct BodySummary {
  std::vector<double> moving_radii;  // the two smallest, ascending
  double fixed_radius = NAN;
  std::vector<double> moving_speeds;  // the two largest, descending
};

void keep_two_smallest(std::vector<double>& v, double x) {
  v.push_back(x);
  std::sort(v.begin(), v.end());
  if (v.size() > 2) v.resize(2);
}
void keep_two_largest(std::vector<double>& v, double x) {
  v.push_back(x);
  std::sort(v.begin(), v.end(), std::greater<>());
  if (v.size() > 2) v.resize(2);
}

double random_speed_bound(const RandomInsertion& r, int dimension) {
  return r.velocity.norm() + r.velocity_spread * std::sqrt(static_cast<double>(dimension));
}

BodySummary summarize(const Case& c) {
  BodySummary s;
  for (const auto& p : c.particles.list) {
    if (p.fixed) {
      s.fixed_radius = std::isnan(s.fixed_radius) ? p.radius : std::min(s.fixed_radius, p.radius);
    } else {
      keep_two_smallest(s.moving_radii, p.radius);
      keep_two_largest(s.moving_speeds, p.velocity.norm());
    }
  }
  if (c.particles.random && c.particles.random->count > 0) {
    const auto& r = *c.particles.random;
    const double rmin = 0.5 * smallest_diameter(r);
    const double v = random_speed_bound(r, c.simulation.dimension);
    for (std::size_t k = 0; k < std::min<std::size_t>(2, r.count); ++k) {
      keep_two_smallest(s.moving_radii, rmin);
      keep_two_largest(s.moving_speeds, v);
    }
  }
  return s;
}

/// One candidate collision between body i (moving, radius r_i) and j.
struct Collision {
  std::string what;
  double reduced_mass;    // m* as the DEM computes it (fixed partner: m_i)
  double reduced_radius;  // R*
  double damping_mass;    // the smaller mass of the two, for the "particle" reading
  bool wall;              // rigid partner with no elastic compliance (Hertz E*)
  double approach_speed;  // upper bound at t = 0 [m/s]
};

ContactTimeScale duration_of(const Case& c, const Collision& k) {
  ContactTimeScale t;
  t.collision = k.what;
  t.reduced_mass = k.reduced_mass;
  t.reduced_radius = k.reduced_radius;
  const auto& cs = c.contact;
  if (cs.model == ContactModel::linear_spring_dashpot) {
    const double md = cs.damping_mass == DampingMass::reduced ? k.reduced_mass : k.damping_mass;
    const double gamma = contact::damping_ratio_from_restitution(cs.restitution);
    const double eta = 2.0 * gamma * std::sqrt(cs.normal_stiffness * md);
    t.duration = contact::linear_contact_duration(cs.normal_stiffness, k.reduced_mass, eta);
    t.formula = fmt::format(
        "linear spring-dashpot: t_contact = pi / sqrt(k_n/m* - (eta_n/(2 m*))^2) with "
        "k_n = {:.6g} N/m, m* = {:.6g} kg, eta_n = 2 gamma sqrt(k_n m_d) = {:.6g} kg/s "
        "(gamma = {:.6g} from e = {:.6g}, m_d = {} = {:.6g} kg)",
        cs.normal_stiffness, k.reduced_mass, eta, gamma, cs.restitution,
        cs.damping_mass == DampingMass::reduced ? "m*" : "particle mass", md);
    if (!std::isfinite(t.duration)) {
      // Overdamped: the pair never rebounds; the stiffness still sets the time scale.
      t.duration = constants::pi * std::sqrt(k.reduced_mass / cs.normal_stiffness);
      t.formula += "; the dashpot is overdamped, so the undamped pi sqrt(m*/k_n) is used";
    }
  } else {
    const auto& m = c.material;
    const double e_star =
        k.wall ? contact::effective_youngs_modulus(m.youngs_modulus, m.poisson_ratio, INFINITY, 0)
               : contact::effective_youngs_modulus(m.youngs_modulus, m.poisson_ratio,
                                                   m.youngs_modulus, m.poisson_ratio);
    const double kh = contact::hertz_constant(e_star, k.reduced_radius);
    const double v = std::max(cs.reference_impact_velocity, k.approach_speed);
    t.impact_velocity = v;
    t.duration = contact::hertz_contact_duration(k.reduced_mass, kh, v);
    t.formula = fmt::format(
        "Hertz: t_contact = 3.218 (m*^2 / (K^2 v))^(1/5), K = (4/3) E* sqrt(R*) = {:.6g} "
        "N/m^1.5 with E* = {:.6g} Pa, R* = {:.6g} m, m* = {:.6g} kg, v = {:.6g} m/s "
        "(the larger of contact.reference_impact_velocity = {:.6g} m/s and the largest "
        "approach speed at t = 0, {:.6g} m/s)",
        kh, e_star, k.reduced_radius, k.reduced_mass, v, cs.reference_impact_velocity,
        k.approach_speed);
    if (cs.model == ContactModel::jkr && (!k.wall || cs.walls_cohesive) && cs.jkr_energy > 0) {
      // A slow adhesive contact oscillates about the zero-load equilibrium a_0 with the
      // stiffness dF/d delta = (6/5) E* a_0; strong adhesion makes it faster than the
      // Hertz collision, and then it sets the time scale.
      const contact::Jkr jkr({e_star, cs.jkr_energy,
                              cs.jkr_energy_input == JkrEnergyInput::surface_energy
                                  ? contact::JkrEnergyConvention::surface_energy
                                  : contact::JkrEnergyConvention::work_of_adhesion});
      const double a0 = jkr.zero_load_contact_radius(k.reduced_radius);
      const double k0 = 1.2 * e_star * a0;
      const double t0 = constants::pi * std::sqrt(k.reduced_mass / k0);
      if (t0 < t.duration) {
        t.duration = t0;
        t.formula = fmt::format(
            "JKR: t_contact = pi sqrt(m*/k_0), k_0 = (6/5) E* a_0 = {:.6g} N/m, a_0 = (9 pi w "
            "R*^2 / (2 E*))^(1/3) = {:.6g} m with w = {:.6g} J/m^2, E* = {:.6g} Pa, R* = {:.6g} "
            "m, m* = {:.6g} kg (shorter than the Hertz collision at v = {:.6g} m/s, {:.6g} s)",
            k0, a0, jkr.work_of_adhesion(), e_star, k.reduced_radius, k.reduced_mass, v,
            contact::hertz_contact_duration(k.reduced_mass, kh, v));
      }
    }
  }
  t.max_time_step = t.duration / c.simulation.min_steps_per_contact;
  return t;
}

}  // namespace

std::optional<ContactTimeScale> shortest_contact(const Case& c) {
  const BodySummary s = summarize(c);
  if (s.moving_radii.empty()) return std::nullopt;
  const double rho = c.material.density;
  const double r1 = s.moving_radii[0];
  const double m1 = sphere_mass(r1, rho);
  const double v1 = s.moving_speeds.empty() ? 0.0 : s.moving_speeds[0];

  std::vector<Collision> candidates;
  if (s.moving_radii.size() == 2) {
    const double r2 = s.moving_radii[1];
    const double m2 = sphere_mass(r2, rho);
    const double v2 = s.moving_speeds.size() == 2 ? s.moving_speeds[1] : 0.0;
    candidates.push_back(
        {fmt::format("two moving particles of radius {:.6g} m and {:.6g} m", r1, r2),
         m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2), std::min(m1, m2), false, v1 + v2});
  }
  if (!std::isnan(s.fixed_radius)) {
    const double rf = s.fixed_radius;
    candidates.push_back(
        {fmt::format("a moving particle of radius {:.6g} m on a fixed particle of radius {:.6g} m",
                     r1, rf),
         m1, r1 * rf / (r1 + rf), std::min(m1, sphere_mass(rf, rho)), false, v1});
  }
  if (!c.walls.empty()) {
    double wall_speed = 0;
    for (const auto& w : c.walls) wall_speed = std::max(wall_speed, w.velocity.norm());
    candidates.push_back({fmt::format("a particle of radius {:.6g} m on a wall", r1), m1, r1, m1,
                          true, v1 + wall_speed});
  }
  if (candidates.empty()) return std::nullopt;

  std::optional<ContactTimeScale> best;
  for (const auto& k : candidates) {
    ContactTimeScale t = duration_of(c, k);
    if (!best || t.duration < best->duration) best = std::move(t);
  }
  return best;
}

}  // namespace fbvv::io
