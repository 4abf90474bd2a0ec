// Shortest collision and the stability rule (see contact_time_scale.hpp).
#include "solver/io/contact_time_scale.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/core/constants.hpp"
#include "solver/io/size_distribution.hpp"
#include "solver/laws/registry.hpp"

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

ContactTimeScale duration_of(const Case& c, const Collision& k) {
  ContactTimeScale t;
  t.collision = k.what;
  t.reduced_mass = k.reduced_mass;
  t.reduced_radius = k.reduced_radius;
  laws::contact_duration(c, k, t);  // the law of the case: its own formula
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
