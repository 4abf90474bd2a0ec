// DEM system: force evaluation and velocity-Verlet integration (see dem_system.hpp).
#include "solver/dem/dem_system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace fbvv::dem {

DemSystem::DemSystem(ParticleStore particles, std::vector<Wall> walls, ContactLaws laws,
                     DemSettings settings)
    : particles_(std::move(particles)), laws_(std::move(laws)), settings_(settings) {
  walls_.walls = std::move(walls);
  walls_.resize_history(particles_.size());
  if (settings_.skin <= 0) {
    double r_min = INFINITY;
    for (double r : particles_.radius) r_min = std::min(r_min, r);
    settings_.skin = std::isfinite(r_min) ? 0.2 * r_min : 0.0;
  }
  list_settings_.skin = settings_.skin;
  list_settings_.dimension = settings_.dimension;
  // Laws acting at negative overlap (vdW up to h_max) widen the neighbour search.
  list_settings_.interaction_range = std::visit(
      [](const auto& laws) {
        if constexpr (std::is_same_v<std::decay_t<decltype(laws)>, SinteringLaws>)
          return laws.particle.range();
        else
          return 0.0;
      },
      laws_);
  if (settings_.threads > 0) omp_set_num_threads(settings_.threads);
  if (settings_.dimension == 2)
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      particles_.velocity[i].z() = 0;
      particles_.angular_velocity[i].x() = particles_.angular_velocity[i].y() = 0;
    }
  compute_forces(0.0);  // forces, contacts and diagnostics are valid from t = 0
}

void DemSystem::invalidate() {
  neighbors_.clear();
  max_displacement2_ = INFINITY;
  walls_.resize_history(particles_.size());
  compute_forces(0.0);
}

void DemSystem::ensure_neighbors() {
  // Verlet skin criterion on the displacements the drift accumulates since the last
  // build (no separate pass over the positions).
  if (max_displacement2_ > 0.25 * settings_.skin * settings_.skin) {
    neighbors_.build(particles_, settings_.box, list_settings_);
    pair_force_.assign(neighbors_.pair_count(), PairForce{});
    displacement_.assign(particles_.size(), Vec3::Zero());
    max_displacement2_ = 0;
  }
}

contact::ContactGeometry DemSystem::pair_geometry(std::size_t i, std::size_t j, const Vec3& d,
                                                  double dist) const {
  const auto& p = particles_;
  contact::ContactGeometry g;
  g.normal = d / dist;
  g.overlap = p.radius[i] + p.radius[j] - dist;
  const double inv_sum = p.inverse_mass[i] + p.inverse_mass[j];
  g.reduced_mass = inv_sum > 0 ? 1.0 / inv_sum : 0.5 * (p.mass[i] + p.mass[j]);
  g.particle_mass = 0.5 * (p.mass[i] + p.mass[j]);
  g.reduced_radius = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
  const Vec3 spin =
      p.radius[i] * p.angular_velocity_predicted[i] + p.radius[j] * p.angular_velocity_predicted[j];
  g.relative_velocity = p.velocity_predicted[i] - p.velocity_predicted[j] + spin.cross(g.normal);
  const Vec3 spin_half = p.radius[i] * p.angular_velocity[i] + p.radius[j] * p.angular_velocity[j];
  g.relative_velocity_half = p.velocity[i] - p.velocity[j] + spin_half.cross(g.normal);
  return g;
}

contact::ContactGeometry DemSystem::wall_geometry(std::size_t i, const Wall& w,
                                                  double distance) const {
  const auto& p = particles_;
  contact::ContactGeometry g;
  g.normal = -w.normal;
  g.overlap = p.radius[i] - distance;
  g.reduced_mass = p.mass[i];
  g.particle_mass = p.mass[i];
  g.reduced_radius = p.radius[i];
  g.relative_velocity = p.velocity_predicted[i] - w.velocity +
                        (p.radius[i] * p.angular_velocity_predicted[i]).cross(g.normal);
  g.relative_velocity_half =
      p.velocity[i] - w.velocity + (p.radius[i] * p.angular_velocity[i]).cross(g.normal);
  return g;
}

template <class Law>
void DemSystem::compute_forces(const LawPair<Law>& laws, double dt) {
  auto& p = particles_;
  const std::size_t n = p.size();
  const double arm_shift = settings_.torque_arm_to_contact_point ? 0.5 : 0.0;
  const auto n_pairs = static_cast<std::ptrdiff_t>(neighbors_.pair_count());
  const PeriodicBox& box = settings_.box;
  const std::ptrdiff_t parallel_min = settings_.parallel_threshold;
  constexpr bool kSintering = std::is_same_v<Law, contact::SinteringLinear>;

  // 1. Pair forces, one list entry at a time: each entry and its history belong to
  //    exactly one iteration, so this loop has no write conflicts.
#pragma omp parallel for schedule(static) if (n_pairs > parallel_min)
  for (std::ptrdiff_t k = 0; k < n_pairs; ++k) {
    const std::size_t i = neighbors_.owner(k);
    const std::size_t j = neighbors_.partner(k);
    PairState& state = neighbors_.state(k);
    PairForce& out = pair_force_[k];
    const Vec3 d = box.separation(p.position[i], p.position[j]);
    const double rsum = p.radius[i] + p.radius[j];
    const double dist2 = d.squaredNorm();
    if constexpr (kSintering) {
      // Touching, within the vdW range, or held by a neck (also at negative overlap).
      const double dist = std::sqrt(dist2);
      if (!laws.particle.acts(dist - rsum, state.neck)) {
        if (state.active()) state.reset();
        out = PairForce{};
        continue;
      }
      const contact::ContactGeometry g = pair_geometry(i, j, d, dist);
      const contact::SolidBridgeForce f =
          laws.particle.evaluate(g, state.tangential_spring, state.neck, time_, dt);
      state.in_contact = g.overlap > 0.0;
      out.force = f.contact.force;
      out.n_cross_ft = g.normal.cross(f.contact.tangential_force);
      out.overlap = g.overlap;
      out.normal_force = f.contact.normal_force;
    } else {
      if (dist2 >= rsum * rsum) {
        if (state.in_contact) {  // the contact just ended
          state.reset();
          out = PairForce{};
        }
        continue;
      }
      const double dist = std::sqrt(dist2);
      contact::ContactGeometry g = pair_geometry(i, j, d, dist);
      g.first_step = !state.in_contact;
      const contact::ContactForce f = laws.particle.evaluate(g, state.tangential_spring, dt);
      state.in_contact = true;
      out.force = f.force;
      out.n_cross_ft = g.normal.cross(f.tangential_force);
      out.overlap = g.overlap;
      out.normal_force = f.normal_force;
    }
  }

  // 2. Gather per particle in a fixed order (row entries, then transposed entries),
  //    walls, gravity and external forces: deterministic for any thread count.
  const double time_next = time_;
  const std::size_t n_walls = walls_.walls.size();
  const bool two_d = settings_.dimension == 2;
#pragma omp parallel for schedule(static) if (n > parallel_min)
  for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
    const std::size_t i = ii;
    Vec3 f = p.mass[i] * settings_.gravity + p.external_force[i];
    Vec3 t = Vec3::Zero();
    for (std::uint32_t k = neighbors_.row_begin(i); k < neighbors_.row_begin(i + 1); ++k) {
      const PairForce& pf = pair_force_[k];
      if (pf.overlap == 0) continue;
      f += pf.force;
      t += (p.radius[i] - arm_shift * pf.overlap) * pf.n_cross_ft;
    }
    for (std::uint32_t q = neighbors_.transposed_begin(i); q < neighbors_.transposed_begin(i + 1);
         ++q) {
      const PairForce& pf = pair_force_[neighbors_.transposed_entry(q)];
      if (pf.overlap == 0) continue;
      f -= pf.force;  // Newton's third law; the torque has the same sign (see header)
      t += (p.radius[i] - arm_shift * pf.overlap) * pf.n_cross_ft;
    }
    for (std::size_t w = 0; w < n_walls; ++w) {
      const Wall& wall = walls_.walls[w];
      PairState& state = walls_.state[w * n + i];
      PairForce& out = wall_force_[w * n + i];
      const double distance = wall.distance(p.position[i], time_next);
      if constexpr (kSintering) {
        if (!laws.wall.acts(distance - p.radius[i], state.neck)) {
          if (state.active()) state.reset();
          out = PairForce{};
          continue;
        }
        const contact::ContactGeometry g = wall_geometry(i, wall, distance);
        const contact::SolidBridgeForce cf =
            laws.wall.evaluate(g, state.tangential_spring, state.neck, time_next, dt);
        state.in_contact = g.overlap > 0.0;
        out.force = cf.contact.force;
        out.n_cross_ft = g.normal.cross(cf.contact.tangential_force);
        out.overlap = g.overlap;
        out.normal_force = cf.contact.normal_force;
        f += out.force;
        t += (p.radius[i] - arm_shift * g.overlap) * out.n_cross_ft;
      } else {
        if (distance >= p.radius[i]) {
          if (state.in_contact) {  // the contact just ended
            state.reset();
            out = PairForce{};
          }
          continue;
        }
        contact::ContactGeometry g = wall_geometry(i, wall, distance);
        g.first_step = !state.in_contact;
        const contact::ContactForce cf = laws.wall.evaluate(g, state.tangential_spring, dt);
        state.in_contact = true;
        out.force = cf.force;
        out.n_cross_ft = g.normal.cross(cf.tangential_force);
        out.overlap = g.overlap;
        out.normal_force = cf.normal_force;
        f += cf.force;
        t += (p.radius[i] - arm_shift * g.overlap) * out.n_cross_ft;
      }
    }
    if (two_d) {
      f.z() = 0;
      t.x() = t.y() = 0;
    }
    p.force[i] = f;
    p.torque[i] = t;
  }
}

void DemSystem::compute_forces(double spring_dt) {
  ensure_neighbors();
  wall_force_.resize(walls_.walls.size() * particles_.size());
  std::visit([this, spring_dt](const auto& laws) { compute_forces(laws, spring_dt); }, laws_);
}

void DemSystem::step() {
  auto& p = particles_;
  const std::size_t n = p.size();
  const double dt = settings_.time_step;
  const double h = 0.5 * dt;
  const std::ptrdiff_t parallel_min = settings_.parallel_threshold;

  // Kick (half) and drift; predicted velocities for the dashpots at t_{n+1}; the
  // largest displacement since the last neighbour build (a max: order-independent).
  const bool periodic = settings_.box.any_periodic();
  double max_d2 = max_displacement2_;
#pragma omp parallel for schedule(static) if (n > parallel_min) reduction(max : max_d2)
  for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
    const std::size_t i = ii;
    const Vec3 dv = h * p.inverse_mass[i] * p.force[i];
    const Vec3 dw = h * p.inverse_inertia[i] * p.torque[i];
    p.velocity[i] += dv;
    p.angular_velocity[i] += dw;
    const Vec3 dx = dt * p.velocity[i];
    p.position[i] += dx;
    if (periodic) settings_.box.wrap(p.position[i]);
    displacement_[i] += dx;
    max_d2 = std::max(max_d2, displacement_[i].squaredNorm());
    p.velocity_predicted[i] = p.velocity[i] + dv;
    p.angular_velocity_predicted[i] = p.angular_velocity[i] + dw;
  }
  max_displacement2_ = max_d2;
  time_ += dt;
  ++steps_;
  compute_forces(dt);
#pragma omp parallel for schedule(static) if (n > parallel_min)
  for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
    const std::size_t i = ii;
    p.velocity[i] += h * p.inverse_mass[i] * p.force[i];
    p.angular_velocity[i] += h * p.inverse_inertia[i] * p.torque[i];
  }
}

void DemSystem::advance(std::size_t n_steps) {
  for (std::size_t s = 0; s < n_steps; ++s) step();
}

template <class Law>
double DemSystem::elastic_energy(const LawPair<Law>& laws) const {
  const auto& p = particles_;
  double e = 0;
  for (std::size_t k = 0; k < neighbors_.pair_count(); ++k) {
    if (pair_force_.size() <= k) continue;
    const bool bonded = neighbors_.state(k).neck.bonded;  // bonded necks store energy in tension
    if (pair_force_[k].overlap <= 0 && !bonded) continue;
    const std::size_t i = neighbors_.owner(k), j = neighbors_.partner(k);
    const Vec3 d = settings_.box.separation(p.position[i], p.position[j]);
    const auto g = pair_geometry(i, j, d, d.norm());
    e += laws.elastic_energy(g, neighbors_.state(k).tangential_spring, false);
  }
  const std::size_t n = p.size();
  for (std::size_t w = 0; w < walls_.walls.size(); ++w)
    for (std::size_t i = 0; i < n; ++i) {
      const double distance = walls_.walls[w].distance(p.position[i], time_);
      if (distance >= p.radius[i] && !walls_.state[w * n + i].neck.bonded) continue;
      const auto g = wall_geometry(i, walls_.walls[w], distance);
      e += laws.elastic_energy(g, walls_.state[w * n + i].tangential_spring, true);
    }
  return e;
}

EnergyBreakdown DemSystem::energy() const {
  EnergyBreakdown e;
  const auto& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    e.translational += 0.5 * p.mass[i] * p.velocity[i].squaredNorm();
    if (p.inverse_inertia[i] > 0)
      e.rotational += 0.5 * p.angular_velocity[i].squaredNorm() / p.inverse_inertia[i];
    e.gravitational -= p.mass[i] * settings_.gravity.dot(p.position[i]);
  }
  e.elastic = std::visit([this](const auto& laws) { return elastic_energy(laws); }, laws_);
  return e;
}

Vec3 DemSystem::linear_momentum() const {
  Vec3 m = Vec3::Zero();
  for (std::size_t i = 0; i < particles_.size(); ++i)
    m += particles_.mass[i] * particles_.velocity[i];
  return m;
}

Vec3 DemSystem::angular_momentum() const {
  Vec3 l = Vec3::Zero();
  const auto& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    l += p.mass[i] * p.position[i].cross(p.velocity[i]);
    if (p.inverse_inertia[i] > 0) l += p.angular_velocity[i] / p.inverse_inertia[i];
  }
  return l;
}

std::size_t DemSystem::contact_count() const {
  std::size_t c = 0;
  for (const auto& f : pair_force_) c += f.overlap > 0;
  for (const auto& f : wall_force_) c += f.overlap > 0;
  return c;
}

}  // namespace fbvv::dem
