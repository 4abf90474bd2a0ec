// Agglomerate analysis of one DEM instant (see agglomerate_snapshot.hpp).
#include "solver/sim/agglomerate_snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace fbvv::sim {
namespace {

using contact::ContactGeometry;
using contact::SinteringLinear;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Mass seen by the pair's relative motion: infinite for a fixed particle.
double free_mass(const dem::ParticleStore& p, std::size_t i) {
  return p.inverse_mass[i] > 0 ? p.mass[i] : kInf;
}

/// Applies the rebound criterion to a bonded contact `c` (geometry g, load sum F_0 and
/// neck already filled in) with the law of that partner.
void apply_criterion(SnapshotContact& c, const ContactGeometry& g, const SinteringLinear& law,
                     bool both_fixed, analysis::ReboundMethod method) {
  const auto& bridge = law.bridge();
  c.neck_area = bridge.neck_area(c.neck_radius);
  c.strength = bridge.tensile_strength(c.neck_radius);
  if (both_fixed) {  // neither particle can move: nothing can load the neck dynamically
    c.repulsion_force = bridge.spring().params().normal_stiffness * c.overlap;
    c.neck_survives = true;
    return;
  }
  analysis::ReboundInput in;
  in.mass = g.reduced_mass;
  in.stiffness = bridge.spring().params().normal_stiffness;
  in.damping = bridge.spring().normal_damping(g);
  in.overlap = c.overlap;
  in.approach_velocity = c.approach_velocity;
  in.compressive_force = c.compressive_force;
  if (!(in.damping < 2.0 * std::sqrt(in.mass * in.stiffness))) {
    // Over-damped K21 (possible with the particle-mass damping reading at low e): no
    // oscillation, no rebound; F_rep is bounded below by the present spring force and
    // the static load.
    c.overdamped = true;
    c.repulsion_force = std::max(in.stiffness * in.overlap, in.compressive_force);
  } else {
    c.repulsion_force = analysis::analyse_rebound(in, method).repulsion_force;
  }
  c.neck_survives = analysis::neck_survives_rebound({0, 0, 0, 0, c.repulsion_force}, c.strength);
}

/// The van der Waals force of this contact along n (> 0: pulls together) [N].
double vdw_load(const SinteringLinear& law, const ContactGeometry& g, bool wall) {
  if (!(law.range() > 0.0) || -g.overlap > law.range() || !law.van_der_waals()) return 0.0;
  const auto f = wall ? law.van_der_waals()->evaluate_wall(g) : law.van_der_waals()->evaluate(g);
  return -f.normal_force;
}

/// A law whose contacts can hold a solid bridge (the rebound criterion applies).
template <class Law>
concept BondingLaw = requires(const Law& law) {
  law.bridge();
};

template <class Law>
void sample_contacts(const dem::DemSystem& sys, const dem::LawPair<Law>& laws,
                     analysis::ReboundMethod method, AgglomerateSnapshot& out) {
  constexpr bool kSintering = BondingLaw<Law>;
  const auto& p = sys.particles();
  const auto& nl = sys.neighbors();
  const auto& box = sys.settings().box;
  const std::size_t n = p.size();

  for (std::size_t k = 0; k < nl.pair_count(); ++k) {
    const std::size_t i = nl.owner(k), j = nl.partner(k);
    const dem::PairState& st = nl.state(k);
    const Vec3 d = box.separation(p.position[i], p.position[j]);
    const double dist = d.norm();
    SnapshotContact c;
    c.i = i;
    c.j = j;
    c.overlap = p.radius[i] + p.radius[j] - dist;
    c.in_contact = c.overlap > 0.0 || st.jkr.in_contact;  // JKR: also at negative overlap
    c.has_neck = kSintering && st.neck.bonded;
    if (!c.in_contact && !c.has_neck) continue;
    if constexpr (kSintering) {
      if (c.has_neck) {
        ContactGeometry g;
        g.normal = d / dist;
        g.overlap = c.overlap;
        const laws::PairMasses pm = laws::pair_masses(p.radius[i], p.mass[i], p.inverse_mass[i],
                                                      p.radius[j], p.mass[j], p.inverse_mass[j]);
        g.reduced_mass = pm.reduced_mass;
        g.particle_mass = pm.particle_mass;
        g.reduced_radius = pm.reduced_radius;
        g.relative_velocity = p.velocity[i] - p.velocity[j];
        g.relative_velocity_half = g.relative_velocity;
        c.approach_velocity = g.relative_velocity.dot(g.normal);
        // Other forces: each particle's total force minus this contact's (on i: +f,
        // on j: -f), in the relative equation of motion; fixed particles are
        // infinitely heavy (pair_compressive_force takes the infinite mass second).
        const Vec3& f = sys.pair_force(k).force;
        const double fi_n = (p.force[i] - f).dot(g.normal);
        const double fj_n = (p.force[j] + f).dot(g.normal);
        const double mi = free_mass(p, i), mj = free_mass(p, j);
        const bool both_fixed = std::isinf(mi) && std::isinf(mj);
        double load = 0;
        if (!both_fixed)
          load = std::isinf(mi) ? analysis::pair_compressive_force(mj, mi, -fj_n, -fi_n)
                                : analysis::pair_compressive_force(mi, mj, fi_n, fj_n);
        c.compressive_force = load + vdw_load(laws.particle, g, false);
        c.neck_radius = st.neck.neck_radius;
        apply_criterion(c, g, laws.particle, both_fixed, method);
      }
    }
    out.contacts.push_back(c);
  }

  const auto& walls = sys.walls();
  for (std::size_t w = 0; w < walls.walls.size(); ++w) {
    const dem::Wall& wall = walls.walls[w];
    for (std::size_t i = 0; i < n; ++i) {
      const dem::PairState& st = walls.state[w * n + i];
      const WallPoint at = wall.nearest(p.position[i], sys.time());
      const double distance = at.distance;
      SnapshotContact c;
      c.i = i;
      c.j = w;
      c.wall = true;
      c.overlap = p.radius[i] - distance;
      c.in_contact = c.overlap > 0.0 || st.jkr.in_contact;
      c.has_neck = kSintering && st.neck.bonded;
      if (!c.in_contact && !c.has_neck) continue;
      if constexpr (kSintering) {
        if (c.has_neck) {
          ContactGeometry g;
          g.normal = -at.normal;
          g.overlap = c.overlap;
          const laws::PairMasses pm = laws::wall_masses(p.radius[i], p.mass[i]);
          g.reduced_mass = pm.reduced_mass;
          g.particle_mass = pm.particle_mass;
          g.reduced_radius = pm.reduced_radius;
          g.relative_velocity = p.velocity[i] - wall.velocity;
          g.relative_velocity_half = g.relative_velocity;
          c.approach_velocity = g.relative_velocity.dot(g.normal);
          const Vec3 other = p.force[i] - sys.wall_force(w, i).force;
          const bool fixed = p.inverse_mass[i] == 0;
          const double load =
              fixed ? 0.0
                    : analysis::pair_compressive_force(p.mass[i], kInf, other.dot(g.normal), 0);
          c.compressive_force = load + vdw_load(laws.wall, g, true);
          c.neck_radius = st.neck.neck_radius;
          apply_criterion(c, g, laws.wall, fixed, method);
        }
      }
      out.wall_contacts.push_back(c);
    }
  }
}

}  // namespace

AgglomerateSnapshot analyse_agglomerate_snapshot(const dem::DemSystem& sys,
                                                 const dem::ContactLaws& laws,
                                                 const AgglomerateSnapshotOptions& options) {
  AgglomerateSnapshot out;
  out.time = sys.time();
  out.min_size = options.agglomerates.min_size;
  std::visit([&](const auto& l) { sample_contacts(sys, l, options.method, out); }, laws);

  const auto& p = sys.particles();
  const std::size_t n = p.size();
  std::vector<analysis::ContactEdge> edges;
  edges.reserve(out.contacts.size());
  double area_sum = 0;
  std::size_t surviving = 0;
  for (const auto& c : out.contacts) {
    edges.push_back({c.i, c.j, c.in_contact, c.has_neck, c.has_neck && c.neck_survives});
    out.necks += c.has_neck;
    out.necks_broken += c.has_neck && !c.neck_survives;
    out.overdamped_contacts += c.overdamped;
    if (c.has_neck && c.neck_survives) {
      area_sum += c.neck_area;
      ++surviving;
    }
  }
  out.mean_neck_area = surviving > 0 ? area_sum / static_cast<double>(surviving) : 0.0;
  out.analysis = analysis::analyse_agglomerates(n, p.mass, edges, options.agglomerates);

  // Wall attachment: true components holding a surviving wall neck.
  const auto& labels = out.analysis.true_agglomerates.label_of_particle;
  std::vector<char> attached(out.analysis.true_agglomerates.components.size(), 0);
  for (const auto& c : out.wall_contacts) {
    ++out.wall_contact_total;
    out.overdamped_contacts += c.overdamped;
    if (c.has_neck && c.neck_survives) {
      ++out.wall_contact_sintered;
      attached[labels[c.i]] = 1;
    }
  }
  for (std::size_t a = 0; a < attached.size(); ++a)
    if (attached[a])
      out.wall_attached_particles += out.analysis.true_agglomerates.components[a].size;
  out.wall_attached_fraction =
      n > 0 ? static_cast<double>(out.wall_attached_particles) / static_cast<double>(n) : 0.0;
  return out;
}

std::vector<int> true_agglomerate_labels(const AgglomerateSnapshot& s) {
  const auto& t = s.analysis.true_agglomerates;
  // Agglomerates numbered 0, 1, ... in the order of their component labels (smallest
  // member first), skipping the components below min_size.
  std::vector<int> index(t.components.size(), -1);
  int next = 0;
  for (std::size_t a = 0; a < t.components.size(); ++a)
    if (t.components[a].size >= s.min_size) index[a] = next++;
  std::vector<int> out(t.label_of_particle.size(), -1);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = index[t.label_of_particle[i]];
  return out;
}

}  // namespace fbvv::sim
