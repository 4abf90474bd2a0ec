// Unit tests: true and superficial agglomerates, contact points, Table 3 bond number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <queue>
#include <random>
#include <string>

#include "common/error.hpp"
#include "solver/analysis/agglomerates.hpp"

namespace fbvv::analysis {
namespace {

ContactEdge sintered(std::size_t i, std::size_t j) {
  return {i, j, true, true, true};
}
ContactEdge weak_neck(std::size_t i, std::size_t j) {
  return {i, j, true, true, false};
}
ContactEdge physical(std::size_t i, std::size_t j) {
  return {i, j, true, false, false};
}

// 11 particles: chain {0,1,2} sintered; {3}-{4} weak neck, {4}-{5} physical; ring
// {6,7,8,9} sintered with the diagonal 6-8 (5 bonds); 10 alone.
std::vector<ContactEdge> hand_graph() {
  return {sintered(0, 1), sintered(1, 2), weak_neck(3, 4), physical(4, 5), sintered(6, 7),
          sintered(7, 8), sintered(8, 9), sintered(9, 6),  sintered(6, 8)};
}
std::vector<double> masses(std::size_t n) {
  std::vector<double> m(n);
  for (std::size_t i = 0; i < n; ++i) m[i] = 1.0 + i;
  return m;
}

TEST(Agglomerates, TrueAndSuperficialComponents) {
  const auto a = analyse_agglomerates(11, masses(11), hand_graph());
  const auto& t = a.true_agglomerates;
  // True: {0,1,2}, {3}, {4}, {5}, {6,7,8,9}, {10}.
  ASSERT_EQ(t.components.size(), 6u);
  EXPECT_EQ(t.agglomerate_count, 2u);
  EXPECT_EQ(t.particles_in_agglomerates, 7u);
  EXPECT_EQ(t.largest_size, 4u);
  EXPECT_DOUBLE_EQ(t.mean_size, 3.5);
  EXPECT_EQ(t.label_of_particle[0], t.label_of_particle[2]);
  EXPECT_NE(t.label_of_particle[3], t.label_of_particle[4]);
  EXPECT_EQ(t.components[t.label_of_particle[6]].bonds, 5u);
  EXPECT_EQ(t.components[t.label_of_particle[0]].bonds, 2u);
  EXPECT_DOUBLE_EQ(t.components[t.label_of_particle[6]].mass, 7 + 8 + 9 + 10);
  // Superficial: {0,1,2}, {3,4,5}, {6,7,8,9}, {10}.
  const auto& s = a.superficial_agglomerates;
  EXPECT_EQ(s.components.size(), 4u);
  EXPECT_EQ(s.agglomerate_count, 3u);
  EXPECT_EQ(s.label_of_particle[3], s.label_of_particle[5]);
}

TEST(Agglomerates, DeterministicLabelsBySmallestMember) {
  auto edges = hand_graph();
  const auto ref = analyse_agglomerates(11, masses(11), edges);
  std::mt19937 rng(7);
  for (int k = 0; k < 5; ++k) {
    std::shuffle(edges.begin(), edges.end(), rng);
    for (auto& e : edges)
      if (rng() % 2) std::swap(e.i, e.j);
    const auto a = analyse_agglomerates(11, masses(11), edges);
    EXPECT_EQ(a.true_agglomerates.label_of_particle, ref.true_agglomerates.label_of_particle);
    EXPECT_EQ(a.superficial_agglomerates.label_of_particle,
              ref.superficial_agglomerates.label_of_particle);
  }
  // Labels 0, 1, ... in order of the smallest member: 0 -> 0, 3 -> 1, 4 -> 2, ...
  const std::vector<std::size_t> expected{0, 0, 0, 1, 2, 3, 4, 4, 4, 4, 5};
  EXPECT_EQ(ref.true_agglomerates.label_of_particle, expected);
  for (std::size_t l = 0; l < ref.true_agglomerates.components.size(); ++l)
    EXPECT_EQ(ref.true_agglomerates.components[l].label, l);
}

TEST(Agglomerates, ContactPointCountsTable2) {
  const auto a = analyse_agglomerates(11, masses(11), hand_graph());
  EXPECT_EQ(a.contact_points.total, 9u);
  EXPECT_EQ(a.contact_points.sintered, 7u);
  EXPECT_EQ(a.contact_points.physical_only, 2u);
  EXPECT_DOUBLE_EQ(a.contact_points.physical_fraction, 2.0 / 9.0);
}

TEST(Agglomerates, MeanBondsPerParticleTable3) {
  // Agglomerates of 3..100: {0,1,2} (2 bonds) and {6..9} (5 bonds): (2*2 + 2*5)/(3 + 4) = 2.
  const auto a = analyse_agglomerates(11, masses(11), hand_graph());
  EXPECT_DOUBLE_EQ(a.mean_bonds_per_particle, 2.0);
  EXPECT_EQ(a.bonds_window_particles, 7u);
  EXPECT_EQ(a.bonds_window_agglomerates, 2u);
  // Window 4..100 keeps only the ring: 10/4.
  AgglomerateOptions o;
  o.bonds_min_size = 4;
  EXPECT_DOUBLE_EQ(analyse_agglomerates(11, masses(11), hand_graph(), o).mean_bonds_per_particle,
                   2.5);
  // A pair (size 2) never enters the 3..100 window.
  const auto pair = analyse_agglomerates(2, masses(2), {sintered(0, 1)});
  EXPECT_EQ(pair.mean_bonds_per_particle, 0.0);
  EXPECT_EQ(pair.true_agglomerates.agglomerate_count, 1u);
}

TEST(Agglomerates, TreeHasTwoMinusTwoOverNBonds) {
  // A chain of N particles: 2 (N - 1) / N bonds per particle.
  std::vector<ContactEdge> chain;
  for (std::size_t i = 0; i + 1 < 50; ++i) chain.push_back(sintered(i, i + 1));
  const auto a = analyse_agglomerates(50, masses(50), chain);
  EXPECT_DOUBLE_EQ(a.mean_bonds_per_particle, 2.0 * 49 / 50);
  // Beyond 100 particles: outside the window.
  std::vector<ContactEdge> long_chain;
  for (std::size_t i = 0; i + 1 < 101; ++i) long_chain.push_back(sintered(i, i + 1));
  EXPECT_EQ(analyse_agglomerates(101, masses(101), long_chain).bonds_window_particles, 0u);
}

TEST(Agglomerates, SizeDistributionsFig8) {
  const auto a = analyse_agglomerates(11, masses(11), hand_graph());
  const auto& d = a.true_agglomerates.size_distribution;
  ASSERT_EQ(d.size(), 2u);
  const double m3 = 1 + 2 + 3, m4 = 7 + 8 + 9 + 10;
  EXPECT_EQ(d[0].size, 3u);
  EXPECT_EQ(d[0].count, 1u);
  EXPECT_EQ(d[0].cumulative_count, 2u);
  EXPECT_DOUBLE_EQ(d[0].cumulative_number_fraction, 1.0);
  EXPECT_DOUBLE_EQ(d[0].cumulative_mass_fraction, 1.0);
  EXPECT_DOUBLE_EQ(d[0].mass, m3);
  EXPECT_EQ(d[1].size, 4u);
  EXPECT_EQ(d[1].cumulative_count, 1u);
  EXPECT_DOUBLE_EQ(d[1].cumulative_number_fraction, 0.5);
  EXPECT_DOUBLE_EQ(d[1].cumulative_mass_fraction, m4 / (m3 + m4));
}

TEST(Agglomerates, MatchesBreadthFirstSearchOnARandomGraph) {
  const std::size_t n = 2000;
  std::mt19937_64 rng(12345);
  std::vector<ContactEdge> edges;
  std::vector<std::pair<std::size_t, std::size_t>> seen;
  for (int k = 0; k < 1800; ++k) {
    std::size_t i = rng() % n, j = rng() % n;
    if (i == j) continue;
    const auto key = std::make_pair(std::min(i, j), std::max(i, j));
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
    seen.push_back(key);
    edges.push_back({i, j, true, true, (rng() % 3) != 0});
  }
  const auto a = analyse_agglomerates(n, std::vector<double>(n, 1.0), edges);
  // Reference: BFS over the surviving-neck edges.
  std::vector<std::vector<std::size_t>> adj(n);
  for (const auto& e : edges)
    if (e.neck_survives) {
      adj[e.i].push_back(e.j);
      adj[e.j].push_back(e.i);
    }
  std::vector<int> comp(n, -1);
  int nc = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    std::queue<std::size_t> q;
    q.push(s);
    comp[s] = nc;
    while (!q.empty()) {
      const auto u = q.front();
      q.pop();
      for (auto v : adj[u])
        if (comp[v] < 0) {
          comp[v] = nc;
          q.push(v);
        }
    }
    ++nc;
  }
  ASSERT_EQ(a.true_agglomerates.components.size(), static_cast<std::size_t>(nc));
  for (std::size_t i = 0; i < n; ++i)  // BFS in index order labels by smallest member too
    EXPECT_EQ(a.true_agglomerates.label_of_particle[i], static_cast<std::size_t>(comp[i]));
}

TEST(Agglomerates, RejectsBadInput) {
  auto expect_msg = [](std::size_t n, std::vector<double> m, std::vector<ContactEdge> e,
                       const std::string& what) {
    try {
      analyse_agglomerates(n, m, e);
      FAIL() << "accepted: " << what;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(what), std::string::npos) << err.what();
    }
  };
  expect_msg(3, masses(3), {sintered(0, 3)}, "particle index");
  expect_msg(3, masses(3), {sintered(1, 1)}, "itself");
  expect_msg(3, masses(3), {sintered(0, 1), physical(1, 0)}, "more than once");
  expect_msg(3, masses(2), {sintered(0, 1)}, "masses");
  expect_msg(3, {1.0, -1.0, 1.0}, {sintered(0, 1)}, "masses");
  expect_msg(3, masses(3), {{0, 1, true, false, true}}, "neck_survives without has_neck");
  AgglomerateOptions o;
  o.bonds_min_size = 200;
  EXPECT_THROW(analyse_agglomerates(3, masses(3), {}, o), InputError);
}

}  // namespace
}  // namespace fbvv::analysis
