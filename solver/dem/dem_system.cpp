// DEM system: force evaluation and velocity-Verlet integration (see dem_system.hpp).
#include "solver/dem/dem_system.hpp"

#include <fmt/core.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <type_traits>

namespace fbvv::dem {

DemSystem::DemSystem(ParticleStore particles, std::vector<Wall> walls, ContactLaws laws,
                     DemSettings settings)
    : particles_(std::move(particles)),
      laws_(std::move(laws)),
      settings_(settings),
      thread_budget_(settings.threads, settings.adaptive_threads) {
  walls_.walls = std::move(walls);
  walls_.resize_history(particles_.size());
  if (settings_.skin <= 0) {
    double r_min = INFINITY;
    for (double r : particles_.radius) r_min = std::min(r_min, r);
    settings_.skin = std::isfinite(r_min) ? 0.2 * r_min : 0.0;
  }
  list_settings_.skin = settings_.skin;
  list_settings_.dimension = settings_.dimension;
  list_settings_.parallel_threshold =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(settings_.parallel_threshold, 0));
  // Laws acting at negative overlap (vdW up to h_max) widen the neighbour search; JKR
  // contacts form on touching (range 0) and formed ones are kept by PairState::active().
  std::visit(
      [this](const auto& laws) {
        using Unit = laws::UnitOf<typename std::decay_t<decltype(laws)>::model_type>;
        list_settings_.interaction_range = Unit::range(laws.particle);
        wall_range_ = Unit::range(laws.wall);
        for (const auto& w : laws.walls) wall_range_ = std::max(wall_range_, Unit::range(w));
      },
      laws_);
  assign_particle_types();
  freeze_out_of_plane();
  compute_forces(0.0);  // forces, contacts and diagnostics are valid from t = 0
}

void DemSystem::freeze_out_of_plane() {
  if (settings_.dimension != 2) return;
  auto& p = particles_;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i].z() = p.velocity_predicted[i].z() = 0;
    p.angular_velocity[i].x() = p.angular_velocity[i].y() = 0;
    p.angular_velocity_predicted[i].x() = p.angular_velocity_predicted[i].y() = 0;
  }
}

void DemSystem::invalidate() {
  assign_particle_types();
  neighbors_.clear();
  max_displacement2_ = INFINITY;
  walls_.resize_history(particles_.size());
  wall_force_.assign(walls_.walls.size() * particles_.size(), PairForce{});
  freeze_out_of_plane();
  compute_forces(0.0);
}

void DemSystem::ensure_neighbors() {
  // Verlet skin criterion on the displacements the drift accumulates since the last
  // build (no separate pass over the positions).
  if (max_displacement2_ > 0.25 * settings_.skin * settings_.skin) {
    handle_domain_exits();
    neighbors_.build(particles_, settings_.box, list_settings_);
    pair_force_.assign(neighbors_.pair_count(), PairForce{});
    // A pair whose history carried over is flagged, so the force loop need not load
    // the history of the others (see the flag's invariant in dem_system.hpp).
    pair_acting_.resize(neighbors_.pair_count());
    for (std::size_t k = 0; k < neighbors_.pair_count(); ++k)
      pair_acting_[k] = neighbors_.state(k).active() ? 1 : 0;
    displacement_.assign(particles_.size(), Vec3::Zero());
    max_displacement2_ = 0;
    build_wall_candidates();
  }
}

void DemSystem::handle_domain_exits() {
  const auto& p = particles_;
  const std::size_t n = p.size();
  std::vector<std::uint8_t> keep;
  for (std::size_t i = 0; i < n; ++i) {
    const int face = face_left(p.position[i], settings_.box, settings_.dimension);
    if (face < 0) continue;
    const auto f = static_cast<BoxFace>(face);
    // A particle that went through a wall, or moves more than its radius per step,
    // did not leave through an opening: its motion diverged (a time step too long for
    // the contact stiffness), which is the time step's fault, not the box's.
    const Vec3& x = p.position[i];
    const double step_length = p.velocity[i].norm() * settings_.time_step;
    const Wall* crossed = nullptr;
    for (const Wall& w : walls_.walls)
      if (w.distance(x, time_) < 0) crossed = &w;
    if (crossed != nullptr || step_length > p.radius[i])
      throw ParticleDivergence(fmt::format(
          "the particle motion diverged at t = {:.6g} s (step {}): particle {} (id {}) {} and "
          "left the domain through its {} face (centre [{:.6g}, {:.6g}, {:.6g}] m, {:.3g} m "
          "per step against its radius {:.3g} m); the time step {:.6g} s is too long for the "
          "stiffest contact it met, or a force diverged",
          time_, steps_, i, p.id[i],
          crossed != nullptr ? fmt::format("passed through wall \"{}\"", crossed->name)
                             : std::string("moved more than its radius in one step"),
          box_face_name(f), x.x(), x.y(), x.z(), step_length, p.radius[i], settings_.time_step));
    if (!settings_.outlets.outlet[face]) {
      throw ParticleLeftDomain(fmt::format(
          "particle {} (id {}) left the domain through its {} face at t = {:.6g} s (step {}), "
          "centre at [{:.6g}, {:.6g}, {:.6g}] m: no wall holds it there. Add a wall on that "
          "face, enlarge the domain, or declare the face an outlet (domain.outlets = "
          "[\"{}\"]) to remove particles that cross it",
          i, p.id[i], box_face_name(f), time_, steps_, x.x(), x.y(), x.z(), box_face_name(f)));
    }
    if (keep.empty()) keep.assign(n, 1);
    keep[i] = 0;
    outlet_exits_.push_back({p.id[i], time_, f, p.mass[i]});
  }
  if (keep.empty()) return;
  // Compact every per-particle array in order (indices stay ascending, so the
  // neighbour rows stay sorted and their history carries over).
  std::vector<std::uint32_t> order;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) order.push_back(static_cast<std::uint32_t>(i));
  neighbors_.remove_particles(keep);
  walls_.keep_particles(order, n);
  particles_.select(order);
  assign_particle_types();
  std::vector<Vec3> moved(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) moved[k] = displacement_[order[k]];
  displacement_.swap(moved);
  wall_force_.assign(walls_.walls.size() * particles_.size(), PairForce{});
}

void DemSystem::build_wall_candidates() {
  // Until the next build no particle moves more than skin/2, so one farther than
  // R + range + skin from a fixed wall cannot reach it; pairs with active history
  // (a bonded neck holds at any separation) stay. A plane moving along its normal (a
  // frustum moving at all) lists every particle.
  const auto& p = particles_;
  const std::size_t n = p.size();
  wall_candidates_.resize(walls_.walls.size());
  for (std::size_t w = 0; w < walls_.walls.size(); ++w) {
    const Wall& wall = walls_.walls[w];
    std::vector<std::uint32_t>& list = wall_candidates_[w];
    list.clear();
    const bool moves =
        wall.frustum ? wall.velocity.squaredNorm() > 0 : wall.velocity.dot(wall.normal) != 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double reach = p.radius[i] + wall_range_ + settings_.skin;
      if (moves || wall.distance(p.position[i], time_) < reach || walls_.state[w * n + i].active())
        list.push_back(static_cast<std::uint32_t>(i));
    }
  }
}

void DemSystem::assign_particle_types() {
  // A type is one (radius, mass, fixed) triple: every per-pair constant of a law is a
  // function of the two types, so a table of them replaces the divisions and square
  // roots per contact. Past kMaxParticleTypes (a continuous size distribution) the
  // constants are computed per contact, from the same formulas.
  const auto& p = particles_;
  std::map<std::tuple<double, double, double>, std::uint32_t> seen;
  particle_type_.resize(p.size());
  type_representative_.clear();
  for (std::size_t i = 0; i < p.size() && type_representative_.size() <= kMaxParticleTypes; ++i) {
    const auto key = std::make_tuple(p.radius[i], p.mass[i], p.inverse_mass[i]);
    const auto [it, added] = seen.emplace(key, static_cast<std::uint32_t>(seen.size()));
    if (added) type_representative_.push_back(static_cast<std::uint32_t>(i));
    particle_type_[i] = it->second;
  }
  if (type_representative_.size() > kMaxParticleTypes) type_representative_.clear();
  ++type_generation_;
}

laws::PairMasses DemSystem::pair_masses(std::size_t i, std::size_t j) const {
  const auto& p = particles_;
  return laws::pair_masses(p.radius[i], p.mass[i], p.inverse_mass[i], p.radius[j], p.mass[j],
                           p.inverse_mass[j]);
}

// Inlined into the force loop (its result is consumed field by field there).
[[gnu::always_inline]] inline contact::ContactGeometry DemSystem::pair_geometry(
    std::size_t i, std::size_t j, const Vec3& d, double dist, const laws::PairMasses& pm) const {
  const auto& p = particles_;
  contact::ContactGeometry g;
  g.normal = d / dist;
  g.overlap = p.radius[i] + p.radius[j] - dist;
  g.reduced_mass = pm.reduced_mass;
  g.particle_mass = pm.particle_mass;
  g.reduced_radius = pm.reduced_radius;
  const Vec3 spin =
      p.radius[i] * p.angular_velocity_predicted[i] + p.radius[j] * p.angular_velocity_predicted[j];
  g.relative_velocity = p.velocity_predicted[i] - p.velocity_predicted[j] + spin.cross(g.normal);
  const Vec3 spin_half = p.radius[i] * p.angular_velocity[i] + p.radius[j] * p.angular_velocity[j];
  g.relative_velocity_half = p.velocity[i] - p.velocity[j] + spin_half.cross(g.normal);
  return g;
}

contact::ContactGeometry DemSystem::pair_geometry(std::size_t i, std::size_t j, const Vec3& d,
                                                  double dist) const {
  return pair_geometry(i, j, d, dist, pair_masses(i, j));
}

contact::ContactGeometry DemSystem::wall_geometry(std::size_t i, const Wall& w,
                                                  const WallPoint& at) const {
  const auto& p = particles_;
  contact::ContactGeometry g;
  g.normal = -at.normal;
  g.overlap = p.radius[i] - at.distance;
  const laws::PairMasses pm = laws::wall_masses(p.radius[i], p.mass[i]);
  g.reduced_mass = pm.reduced_mass;
  g.particle_mass = pm.particle_mass;
  g.reduced_radius = pm.reduced_radius;
  g.relative_velocity = p.velocity_predicted[i] - w.velocity +
                        (p.radius[i] * p.angular_velocity_predicted[i]).cross(g.normal);
  g.relative_velocity_half =
      p.velocity[i] - w.velocity + (p.radius[i] * p.angular_velocity[i]).cross(g.normal);
  return g;
}

template <class Unit>
const PairTable<Unit>& DemSystem::pair_table(const LawPair<typename Unit::Model>& laws) {
  auto* table = std::get_if<PairTable<Unit>>(&tables_);
  if (table != nullptr && table->generation == type_generation_) return *table;
  PairTable<Unit> t;
  t.generation = type_generation_;
  t.types = type_representative_.size();
  const auto& p = particles_;
  t.pairs.resize(t.types * t.types);
  for (std::size_t a = 0; a < t.types; ++a)
    for (std::size_t b = 0; b < t.types; ++b) {
      const laws::PairMasses pm = pair_masses(type_representative_[a], type_representative_[b]);
      t.pairs[a * t.types + b] = {pm, Unit::coefficients(laws.particle, pm)};
    }
  const std::size_t n_walls = walls_.walls.size();
  t.walls.resize(n_walls * t.types);
  for (std::size_t w = 0; w < n_walls; ++w)
    for (std::size_t a = 0; a < t.types; ++a) {
      const std::size_t i = type_representative_[a];
      const laws::PairMasses pm = laws::wall_masses(p.radius[i], p.mass[i]);
      t.walls[w * t.types + a] = {pm, Unit::coefficients(laws.wall_law(w), pm)};
    }
  tables_ = std::move(t);
  return std::get<PairTable<Unit>>(tables_);
}

template <class Model>
void DemSystem::compute_forces(const LawPair<Model>& laws, double dt) {
  using Unit = laws::UnitOf<Model>;
  using Entry = typename PairTable<Unit>::Entry;
  auto& p = particles_;
  const std::size_t n = p.size();
  const double arm_shift = settings_.torque_arm_to_contact_point ? 0.5 : 0.0;
  const auto n_pairs = static_cast<std::ptrdiff_t>(neighbors_.pair_count());
  const PeriodicBox& box = settings_.box;
  const std::ptrdiff_t parallel_min = settings_.parallel_threshold;
  const PairTable<Unit>& table = pair_table<Unit>(laws);
  const std::size_t types = table.types;  // 0: constants per contact
  const Model& law = laws.particle;

  // 1. Pair forces, one list entry at a time: each entry and its history belong to
  //    exactly one iteration, so this loop has no write conflicts. The law decides
  //    which pairs act (the cheap test before the square root, the exact one after).
#pragma omp parallel for schedule(static) if (n_pairs > parallel_min)
  for (std::ptrdiff_t k = 0; k < n_pairs; ++k) {
    const std::size_t i = neighbors_.owner(k);
    const std::size_t j = neighbors_.partner(k);
    PairState& state = neighbors_.state(k);
    PairForce& out = pair_force_[k];
    std::uint8_t& acting = pair_acting_[k];
    const Vec3 d = box.separation(p.position[i], p.position[j]);
    const double rsum = p.radius[i] + p.radius[j];
    const double dist2 = d.squaredNorm();
    if (Unit::out_of_reach(law, dist2, rsum, state)) {
      // The interaction just ended. Only a flagged pair can hold a force or a history
      // (most listed pairs never touch, and their history is not loaded).
      if (acting) {
        if (state.active()) state.reset();
        out = PairForce{};
        acting = 0;
      }
      continue;
    }
    const double dist = std::sqrt(dist2);
    Entry local;
    if (types == 0) {
      local.masses = pair_masses(i, j);
      local.coefficients = Unit::coefficients(law, local.masses);
    }
    const Entry& e =
        types != 0 ? table.pairs[particle_type_[i] * types + particle_type_[j]] : local;
    if (!Unit::interacts(law, rsum - dist, e.masses.reduced_radius, state)) {
      if (state.active()) state.reset();
      out = PairForce{};
      acting = 0;
      continue;
    }
    contact::ContactGeometry g = pair_geometry(i, j, d, dist, e.masses);
    const contact::ContactForce f = Unit::force(law, e.coefficients, g, state, time_, dt);
    out.force = f.force;
    out.n_cross_ft = g.normal.cross(f.tangential_force);
    out.overlap = g.overlap;
    out.normal_force = f.normal_force;
    acting = out.overlap != 0 || state.active();
  }

  // 2. Gather per particle in a fixed order (row entries, then transposed entries),
  //    gravity and external forces: deterministic for any thread count. The dense
  //    acting flags spare loading the (cache-line sized) force of every listed pair
  //    that does not touch.
  const bool two_d = settings_.dimension == 2;
#pragma omp parallel for schedule(static) if (static_cast <std::ptrdiff_t>(n) > parallel_min)
  for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
    const std::size_t i = ii;
    Vec3 f = p.mass[i] * settings_.gravity + p.external_force[i];
    Vec3 t = Vec3::Zero();
    const double r = p.radius[i];
    for (std::uint32_t k = neighbors_.row_begin(i); k < neighbors_.row_begin(i + 1); ++k) {
      if (!pair_acting_[k]) continue;
      const PairForce& pf = pair_force_[k];
      f += pf.force;
      t += (r - arm_shift * pf.overlap) * pf.n_cross_ft;
    }
    for (std::uint32_t q = neighbors_.transposed_begin(i); q < neighbors_.transposed_begin(i + 1);
         ++q) {
      const std::uint32_t k = neighbors_.transposed_entry(q);
      if (!pair_acting_[k]) continue;
      const PairForce& pf = pair_force_[k];
      f -= pf.force;  // Newton's third law; the torque has the same sign (see header)
      t += (r - arm_shift * pf.overlap) * pf.n_cross_ft;
    }
    if (two_d) {
      f.z() = 0;
      t.x() = t.y() = 0;
    }
    p.force[i] = f;
    p.torque[i] = t;
  }

  // 3. Walls, one after the other, each over its candidate particles (the only ones
  //    that can touch it until the next neighbour build); a particle appears once per
  //    wall, so the additions keep the order pairs, wall 0, wall 1, ...
  const double time_next = time_;
  for (std::size_t w = 0; w < walls_.walls.size(); ++w) {
    const Wall& wall = walls_.walls[w];
    const Model& wall_law = laws.wall_law(w);
    const std::vector<std::uint32_t>& candidates = wall_candidates_[w];
    const auto n_candidates = static_cast<std::ptrdiff_t>(candidates.size());
#pragma omp parallel for schedule(static) if (n_candidates > parallel_min)
    for (std::ptrdiff_t c = 0; c < n_candidates; ++c) {
      const std::size_t i = candidates[c];
      PairState& state = walls_.state[w * n + i];
      PairForce& out = wall_force_[w * n + i];
      const WallPoint at = wall.nearest(p.position[i], time_next);
      const double distance = at.distance;
      if (!Unit::interacts(wall_law, p.radius[i] - distance, p.radius[i], state)) {
        if (state.active()) state.reset();
        out = PairForce{};
        continue;
      }
      Entry local;
      if (types == 0) {
        local.masses = laws::wall_masses(p.radius[i], p.mass[i]);
        local.coefficients = Unit::coefficients(wall_law, local.masses);
      }
      const Entry& e = types != 0 ? table.walls[w * types + particle_type_[i]] : local;
      contact::ContactGeometry g = wall_geometry(i, wall, at);
      const contact::ContactForce cf =
          Unit::force(wall_law, e.coefficients, g, state, time_next, dt);
      out.force = cf.force;
      out.n_cross_ft = g.normal.cross(cf.tangential_force);
      out.overlap = g.overlap;
      out.normal_force = cf.normal_force;
      Vec3& f = p.force[i];
      Vec3& t = p.torque[i];
      f += out.force;
      t += (p.radius[i] - arm_shift * out.overlap) * out.n_cross_ft;
      if (two_d) {
        f.z() = 0;
        t.x() = t.y() = 0;
      }
    }
    // The wall's total load, summed in candidate order (ascending particle index):
    // the same sum for any thread count. Non-touching candidates hold a zero force.
    Vec3 load = Vec3::Zero();
    for (const std::uint32_t i : candidates) load += wall_force_[w * n + i].force;
    wall_load_[w] = load;
  }
}

void DemSystem::compute_forces(double spring_dt) {
  ensure_neighbors();
  wall_force_.resize(walls_.walls.size() * particles_.size());
  wall_load_.resize(walls_.walls.size());
  std::visit([this, spring_dt](const auto& laws) { compute_forces(laws, spring_dt); }, laws_);
}

// Velocity-Verlet pieces, per dimension. In 2D only x and y translate and only z
// rotates (the force gather zeroes the other components, the constructor and
// invalidate() the velocities), so the loops skip the frozen components.
namespace {
template <int kDim>
constexpr int kFirstRotating = kDim == 2 ? 2 : 0;  // rotating components: [this, 3)
}  // namespace

template <int kDim>
double DemSystem::kick_drift(double h, double dt) {
  auto& p = particles_;
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  const bool periodic = settings_.box.any_periodic();
  double max_d2 = max_displacement2_;
  bool non_finite = false;  // a NaN displacement would vanish in the max reduction
#pragma omp parallel for schedule(static) if (n > settings_.parallel_threshold) \
    reduction(max                                                               \
              : max_d2) reduction(||                                            \
                                  : non_finite)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double a = h * p.inverse_mass[i];
    const double b = h * p.inverse_inertia[i];
    const Vec3& f = p.force[i];
    const Vec3& t = p.torque[i];
    Vec3& v = p.velocity[i];
    Vec3& x = p.position[i];
    Vec3& moved = displacement_[i];
    for (int k = 0; k < kDim; ++k) {
      const double dv = a * f[k];
      v[k] += dv;
      const double dx = dt * v[k];
      x[k] += dx;
      moved[k] += dx;
      p.velocity_predicted[i][k] = v[k] + dv;
    }
    for (int k = kFirstRotating<kDim>; k < 3; ++k) {
      const double dw = b * t[k];
      p.angular_velocity[i][k] += dw;
      p.angular_velocity_predicted[i][k] = p.angular_velocity[i][k] + dw;
    }
    if (periodic) settings_.box.wrap(x);
    const double d2 = moved.squaredNorm();
    non_finite = non_finite || !std::isfinite(d2);
    max_d2 = std::max(max_d2, d2);
  }
  if (non_finite) report_divergence();
  return max_d2;
}

void DemSystem::report_divergence() const {
  const auto& p = particles_;
  std::size_t i = 0;
  // The test kick_drift made: a non-finite position or an overflowing displacement.
  while (i < p.size() && p.position[i].allFinite() && std::isfinite(displacement_[i].squaredNorm()))
    ++i;
  const std::size_t id = i < p.size() ? p.id[i] : 0;
  throw ParticleDivergence(fmt::format(
      "the particle motion diverged at t = {:.6g} s (step {}): the position of particle {} "
      "(id {}) is no longer finite; the time step {:.6g} s is too long for the "
      "stiffest contact it met (an explicit integrator needs dt well below the contact "
      "period), or a force diverged",
      time_ + settings_.time_step, steps_ + 1, i, id, settings_.time_step));
}

template <int kDim>
void DemSystem::kick(double h) {
  auto& p = particles_;
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n > settings_.parallel_threshold)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double a = h * p.inverse_mass[i];
    const double b = h * p.inverse_inertia[i];
    for (int k = 0; k < kDim; ++k) p.velocity[i][k] += a * p.force[i][k];
    for (int k = kFirstRotating<kDim>; k < 3; ++k) p.angular_velocity[i][k] += b * p.torque[i][k];
  }
}

void DemSystem::step() {
  thread_budget_.update();  // fewer threads while the machine is busy (no effect on results)
  const double dt = settings_.time_step;
  const double h = 0.5 * dt;
  const bool two_d = settings_.dimension == 2;
  // Kick (half) and drift; predicted velocities for the dashpots at t_{n+1}; the
  // largest displacement since the last neighbour build (a max: order-independent).
  max_displacement2_ = two_d ? kick_drift<2>(h, dt) : kick_drift<3>(h, dt);
  ++steps_;
  time_ = static_cast<double>(steps_) * dt;  // not a running sum: no drift of the clock
  compute_forces(dt);
  two_d ? kick<2>(h) : kick<3>(h);
}

void DemSystem::advance(std::size_t n_steps) {
  for (std::size_t s = 0; s < n_steps; ++s) step();
}

template <class Model>
double DemSystem::elastic_energy(const LawPair<Model>& laws) const {
  using Unit = laws::UnitOf<Model>;
  const auto& p = particles_;
  double e = 0;
  for (std::size_t k = 0; k < neighbors_.pair_count(); ++k) {
    if (pair_force_.size() <= k) continue;
    // Bonded necks and formed JKR contacts also store energy at negative overlap.
    const PairState& st = neighbors_.state(k);
    if (pair_force_[k].overlap <= 0 && !st.neck.bonded && !st.jkr.in_contact) continue;
    const std::size_t i = neighbors_.owner(k), j = neighbors_.partner(k);
    const Vec3 d = settings_.box.separation(p.position[i], p.position[j]);
    e += Unit::elastic_energy(laws.particle, pair_geometry(i, j, d, d.norm()), st);
  }
  const std::size_t n = p.size();
  for (std::size_t w = 0; w < walls_.walls.size(); ++w)
    for (std::size_t i = 0; i < n; ++i) {
      const WallPoint at = walls_.walls[w].nearest(p.position[i], time_);
      const PairState& st = walls_.state[w * n + i];
      if (at.distance >= p.radius[i] && !st.neck.bonded && !st.jkr.in_contact) continue;
      e += Unit::elastic_energy(laws.wall_law(w), wall_geometry(i, walls_.walls[w], at), st);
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
  // A formed JKR contact at negative overlap still touches over its contact patch.
  std::size_t c = 0;
  for (std::size_t k = 0; k < pair_force_.size(); ++k)
    c += pair_force_[k].overlap > 0 ||
         (k < neighbors_.pair_count() && neighbors_.state(k).jkr.in_contact);
  for (std::size_t k = 0; k < wall_force_.size(); ++k)
    c += wall_force_[k].overlap > 0 || (k < walls_.state.size() && walls_.state[k].jkr.in_contact);
  return c;
}

}  // namespace fbvv::dem
