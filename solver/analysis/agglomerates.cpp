// Agglomerate analysis (Kuwagi 2000 §2.3.4, Tables 2-3, Fig. 8): see agglomerates.hpp.
#include "solver/analysis/agglomerates.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "common/error.hpp"

namespace fbvv::analysis {
namespace {

/// Union–find with union by size and path halving.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t find(std::size_t a) {
    while (parent_[a] != a) {
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<std::size_t> parent_;
  std::vector<std::size_t> size_;
};

using Edge = std::pair<std::size_t, std::size_t>;

void check_edges(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<Edge> sorted;
  sorted.reserve(edges.size());
  for (const auto& [i, j] : edges) {
    if (i >= n || j >= n)
      throw InputError("agglomerates: contact (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") refers to a particle index >= the particle count " + std::to_string(n));
    if (i == j)
      throw InputError("agglomerates: contact (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") joins a particle to itself");
    sorted.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end())
    throw InputError("agglomerates: contact (" + std::to_string(dup->first) + ", " +
                     std::to_string(dup->second) + ") is listed more than once");
}

}  // namespace

ComponentAnalysis connected_components(std::size_t n, const std::vector<double>& masses,
                                       const std::vector<Edge>& edges, std::size_t min_size) {
  if (masses.size() != n)
    throw InputError("agglomerates: " + std::to_string(masses.size()) + " masses for " +
                     std::to_string(n) + " particles (one mass per particle required)");
  for (double m : masses)
    if (!(m > 0.0) || !std::isfinite(m))
      throw InputError("agglomerates: particle masses must be finite and > 0");
  if (min_size < 1) throw InputError("agglomerates.min_size = 0: must be >= 1");
  check_edges(n, edges);

  DisjointSets sets(n);
  for (const auto& [i, j] : edges) sets.unite(i, j);

  ComponentAnalysis out;
  out.label_of_particle.assign(n, 0);
  std::vector<std::size_t> label_of_root(n, n);
  for (std::size_t p = 0; p < n; ++p) {  // scan in index order: labels by smallest member
    const std::size_t root = sets.find(p);
    if (label_of_root[root] == n) {
      label_of_root[root] = out.components.size();
      Agglomerate a;
      a.label = out.components.size();
      a.first_particle = p;
      out.components.push_back(a);
    }
    Agglomerate& a = out.components[label_of_root[root]];
    out.label_of_particle[p] = a.label;
    a.size += 1;
    a.mass += masses[p];
  }
  for (const auto& [i, j] : edges) out.components[out.label_of_particle[i]].bonds += 1;

  // Size distribution of the agglomerates (components of at least min_size particles).
  std::vector<SizeClass> classes;
  double total_mass = 0;
  for (const auto& a : out.components) {
    if (a.size < min_size) continue;
    out.agglomerate_count += 1;
    out.particles_in_agglomerates += a.size;
    out.largest_size = std::max(out.largest_size, a.size);
    total_mass += a.mass;
  }
  if (out.agglomerate_count > 0)
    out.mean_size = static_cast<double>(out.particles_in_agglomerates) / out.agglomerate_count;
  std::vector<std::size_t> count_of_size(out.largest_size + 1, 0);
  std::vector<double> mass_of_size(out.largest_size + 1, 0.0);
  for (const auto& a : out.components) {
    if (a.size < min_size) continue;
    count_of_size[a.size] += 1;
    mass_of_size[a.size] += a.mass;
  }
  std::size_t cum_count = 0;
  double cum_mass = 0;
  for (std::size_t s = out.largest_size; s >= 1 && s >= min_size; --s) {
    if (count_of_size[s] == 0) continue;
    cum_count += count_of_size[s];
    cum_mass += mass_of_size[s];
    SizeClass c;
    c.size = s;
    c.count = count_of_size[s];
    c.mass = mass_of_size[s];
    c.cumulative_count = cum_count;
    c.cumulative_number_fraction = static_cast<double>(cum_count) / out.agglomerate_count;
    c.cumulative_mass_fraction = cum_mass / total_mass;
    classes.push_back(c);
  }
  std::reverse(classes.begin(), classes.end());
  out.size_distribution = std::move(classes);
  return out;
}

AgglomerateAnalysis analyse_agglomerates(std::size_t n, const std::vector<double>& masses,
                                         const std::vector<ContactEdge>& contacts,
                                         const AgglomerateOptions& options) {
  if (options.bonds_min_size > options.bonds_max_size)
    throw InputError(
        "agglomerates.bonds_min_size = " + std::to_string(options.bonds_min_size) +
        ": must be <= agglomerates.bonds_max_size = " + std::to_string(options.bonds_max_size));
  std::vector<Edge> all, true_edges, superficial_edges;
  all.reserve(contacts.size());
  AgglomerateAnalysis out;
  for (const auto& c : contacts) {
    all.emplace_back(c.i, c.j);
    if (c.neck_survives && !c.has_neck)
      throw InputError("agglomerates: contact (" + std::to_string(c.i) + ", " +
                       std::to_string(c.j) + ") has neck_survives without has_neck");
    const bool sintered = c.has_neck && c.neck_survives;
    const bool superficial = c.in_contact || c.has_neck;
    if (sintered) true_edges.emplace_back(c.i, c.j);
    if (superficial) superficial_edges.emplace_back(c.i, c.j);
    if (superficial) out.contact_points.total += 1;
    if (sintered) out.contact_points.sintered += 1;
  }
  check_edges(n, all);  // reports a repeated pair even if its flags differ
  out.contact_points.physical_only = out.contact_points.total - out.contact_points.sintered;
  out.contact_points.physical_fraction =
      out.contact_points.total > 0
          ? static_cast<double>(out.contact_points.physical_only) / out.contact_points.total
          : 0.0;
  out.true_agglomerates = connected_components(n, masses, true_edges, options.min_size);
  out.superficial_agglomerates =
      connected_components(n, masses, superficial_edges, options.min_size);

  std::size_t bond_ends = 0;
  for (const auto& a : out.true_agglomerates.components) {
    if (a.size < options.bonds_min_size || a.size > options.bonds_max_size) continue;
    out.bonds_window_agglomerates += 1;
    out.bonds_window_particles += a.size;
    bond_ends += 2 * a.bonds;
  }
  if (out.bonds_window_particles > 0)
    out.mean_bonds_per_particle = static_cast<double>(bond_ends) / out.bonds_window_particles;
  return out;
}

}  // namespace fbvv::analysis
