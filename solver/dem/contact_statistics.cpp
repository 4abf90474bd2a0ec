// Per-contact statistics of a run (see contact_statistics.hpp).
#include "solver/dem/contact_statistics.hpp"

#include <algorithm>

#include "solver/dem/dem_system.hpp"
#include "solver/dem/impact_interpolation.hpp"

namespace fbvv::dem {
namespace {

ContactStatistics::Body body_of(const ParticleStore& p, std::size_t i) {
  return {p.velocity[i], p.angular_velocity[i], p.force[i] * p.inverse_mass[i],
          p.torque[i] * p.inverse_inertia[i], p.radius[i]};
}

/// Velocities of the bodies half a step earlier (v_{n+1/2}: the velocity of the last
/// drift, before contact the free-flight one).
ContactStatistics::Body half_step_back(ContactStatistics::Body b, double h) {
  b.v -= h * b.a;
  b.w -= h * b.alpha;
  return b;
}

/// Relative velocity of the contact points, a minus b, for contact normal n.
Vec3 contact_point_velocity(const ContactStatistics::Body& a, const ContactStatistics::Body& b,
                            const Vec3& n) {
  return a.v - b.v + (a.radius * a.w + b.radius * b.w).cross(n);
}

/// Component along the impact tangent t (its magnitude when t is zero: head-on).
double along(const Vec3& tangential, const Vec3& t) {
  return t.isZero() ? tangential.norm() : tangential.dot(t);
}

/// Spin component that moves the contact point along t, w . (n x t) (|w| when t is
/// zero: head-on).
double spin_about(const Vec3& w, const Vec3& n, const Vec3& t) {
  return t.isZero() ? w.norm() : w.dot(n.cross(t));
}

Vec3 tangential_part(const Vec3& v, const Vec3& n) {
  return v - v.dot(n) * n;
}

}  // namespace

void ContactStatistics::observe(const DemSystem& sys) {
  ++observation_;
  const auto& p = sys.particles();
  const double dt = sys.settings().time_step;
  const double h = 0.5 * dt;
  const double t = sys.time();
  const PeriodicBox& box = sys.settings().box;
  const NeighborList& list = sys.neighbors();

  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    const PairForce& f = sys.pair_force(k);
    if (!(f.overlap > 0)) continue;
    std::size_t a = list.owner(k), b = list.partner(k);
    if (p.id[a] > p.id[b]) std::swap(a, b);  // a: the lower id, whatever the list order
    Sample cur;
    cur.t = t;
    const Vec3 d = box.separation(p.position[a], p.position[b]);
    cur.normal = d.normalized();
    cur.overlap = p.radius[a] + p.radius[b] - d.norm();
    cur.body[0] = body_of(p, a);
    cur.body[1] = body_of(p, b);
    cur.rate = (cur.body[0].v - cur.body[1].v).dot(cur.normal);
    cur.normal_force = f.normal_force;
    // The step before: positions x - dt v_{n+1/2}, velocities v_{n+1/2}.
    Sample before;
    before.t = t - dt;
    before.body[0] = half_step_back(cur.body[0], h);
    before.body[1] = half_step_back(cur.body[1], h);
    const Vec3 d0 = box.separation(p.position[a] - dt * before.body[0].v,
                                   p.position[b] - dt * before.body[1].v);
    before.normal = d0.normalized();
    before.overlap = p.radius[a] + p.radius[b] - d0.norm();
    touching({false, p.id[a], p.id[b]}, cur, before, dt);
  }

  const auto& walls = sys.walls().walls;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    for (const std::uint32_t i : sys.wall_candidates(w)) {
      const PairForce& f = sys.wall_force(w, i);
      if (!(f.overlap > 0)) continue;
      Sample cur;
      cur.t = t;
      const WallPoint at = wall.nearest(p.position[i], t);
      cur.normal = -at.normal;
      cur.overlap = p.radius[i] - at.distance;
      cur.body[0] = body_of(p, i);
      cur.body[1].v = wall.velocity;
      cur.rate = (cur.body[0].v - wall.velocity).dot(cur.normal);
      cur.normal_force = f.normal_force;
      Sample before = cur;
      before.t = t - dt;
      before.body[0] = half_step_back(cur.body[0], h);
      before.overlap = p.radius[i] - wall.distance(p.position[i] - dt * before.body[0].v, t - dt);
      touching({true, p.id[i], w}, cur, before, dt);
    }
  }

  // Contacts not touching any more ended during the last step.
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (it->second.seen == observation_) {
      ++it;
      continue;
    }
    if (it->second.start_observed) finish(it->second, dt);
    it = tracks_.erase(it);
  }
}

void ContactStatistics::touching(const Key& key, const Sample& cur, const Sample& before,
                                 double dt) {
  auto [it, is_new] = tracks_.try_emplace(key);
  Track& tr = it->second;
  ContactRecord& r = tr.record;
  if (is_new) {
    r.wall = std::get<0>(key);
    r.a = std::get<1>(key);
    r.b = std::get<2>(key);
    if (observation_ == 1) {  // touching when the run starts: the start is unknown
      tr.start_observed = false;
      ++unobserved_starts_;
    } else {
      r.t_start = contact_start_time(before.t, before.overlap, cur.overlap, dt);
      const Vec3& n = before.normal;
      const Vec3 rel = before.body[0].v - before.body[1].v;
      const Vec3 rel_t = tangential_part(rel, n);
      const double rel_t_norm = rel_t.norm();
      tr.tangent = rel_t_norm > 1e-12 * rel.norm() ? Vec3(rel_t / rel_t_norm) : Vec3::Zero();
      r.impact_normal_velocity = rel.dot(n);
      r.impact_tangential_velocity = rel_t_norm;
      r.impact_contact_point_tangential_velocity =
          along(tangential_part(contact_point_velocity(before.body[0], before.body[1], n), n),
                tr.tangent);
      r.impact_angular_velocity = spin_about(before.body[0].w, n, tr.tangent);
    }
  }
  tr.seen = observation_;
  // Peak overlap: the largest sample (the last of equal ones) and its neighbours.
  if (r.steps == 0 || cur.overlap >= r.peak_overlap) {
    r.peak_overlap = cur.overlap;
    tr.peak_step = r.steps;
    tr.has_before = r.steps > 0;
    tr.peak_before = tr.has_before ? tr.prev.overlap : 0.0;
    tr.has_after = false;
  } else if (!tr.has_after && tr.peak_step + 1 == r.steps) {
    tr.peak_after = cur.overlap;
    tr.has_after = true;
  }
  r.peak_normal_force =
      r.steps == 0 ? cur.normal_force : std::max(r.peak_normal_force, cur.normal_force);
  ++r.steps;
  tr.prev2 = tr.prev;
  tr.prev = cur;
}

void ContactStatistics::finish(Track& tr, double dt) {
  ContactRecord& r = tr.record;
  const Sample& last = tr.prev;
  const double s = separation_offset(tr.prev2.overlap, last.overlap, last.rate, dt, r.steps);
  r.duration = last.t + s - r.t_start;
  if (tr.has_before && tr.has_after)
    r.peak_overlap = parabolic_peak(tr.peak_before, r.peak_overlap, tr.peak_after);
  Body after[2];
  for (int k = 0; k < 2; ++k) {
    after[k] = last.body[k];
    after[k].v += s * last.body[k].a;
    after[k].w += s * last.body[k].alpha;
  }
  const Vec3& n = last.normal;
  const Vec3 rel = after[0].v - after[1].v;
  r.rebound_normal_velocity = -rel.dot(n);
  r.rebound_tangential_velocity = along(tangential_part(rel, n), tr.tangent);
  r.rebound_contact_point_tangential_velocity =
      along(tangential_part(contact_point_velocity(after[0], after[1], n), n), tr.tangent);
  r.rebound_angular_velocity = spin_about(after[0].w, n, tr.tangent);
  if (completed_.size() < max_records_)
    completed_.push_back(r);
  else
    ++not_recorded_;
}

}  // namespace fbvv::dem
