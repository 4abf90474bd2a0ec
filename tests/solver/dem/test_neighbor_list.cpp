// Unit tests: Verlet neighbour list (solver/dem/neighbor_list.hpp) against a
// brute-force pair search, periodic images, history transfer and the transposed index.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <set>

#include "common/error.hpp"
#include "solver/core/random.hpp"
#include "solver/dem/neighbor_list.hpp"

namespace fbvv::dem {
namespace {

ParticleStore random_particles(std::size_t n, double box, int dim, std::uint64_t seed) {
  ParticleStore p;
  Random rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = rng.uniform(0.5e-3, 1e-3);
    Vec3 x(rng.uniform(0, box), rng.uniform(0, box), dim == 2 ? 0.0 : rng.uniform(0, box));
    p.add(x, Vec3::Zero(), Vec3::Zero(), r, 1000, false);
  }
  return p;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_pairs(const ParticleStore& p,
                                                              const PeriodicBox& box,
                                                              double range_plus_skin) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + range_plus_skin;
      if (box.separation(p.position[i], p.position[j]).squaredNorm() < reach * reach)
        out.insert({i, j});
    }
  return out;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> list_pairs(const NeighborList& nl,
                                                             std::size_t n) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = nl.row_begin(i); k < nl.row_begin(i + 1); ++k) {
      EXPECT_EQ(nl.owner(k), i);
      out.insert({static_cast<std::uint32_t>(i), nl.partner(k)});
    }
  return out;
}

struct Config {
  int dim;
  std::array<bool, 3> periodic;
};

class NeighborListMatchesBruteForce : public ::testing::TestWithParam<Config> {};

TEST_P(NeighborListMatchesBruteForce, SamePairs) {
  const auto cfg = GetParam();
  const double l = 0.02;
  ParticleStore p = random_particles(400, l, cfg.dim, 3);
  PeriodicBox box{Vec3::Zero(), Vec3(l, l, cfg.dim == 2 ? 1e-3 : l), cfg.periodic};
  NeighborListSettings s{0.3e-3, 0.1e-3, cfg.dim};
  NeighborList nl;
  nl.build(p, box, s);
  EXPECT_EQ(list_pairs(nl, p.size()), brute_pairs(p, box, s.skin + s.interaction_range));
}

INSTANTIATE_TEST_SUITE_P(Boxes, NeighborListMatchesBruteForce,
                         ::testing::Values(Config{3, {false, false, false}},
                                           Config{3, {true, true, false}},
                                           Config{3, {true, true, true}},
                                           Config{2, {false, false, false}},
                                           Config{2, {true, false, false}}));

// The threaded build (cells shared out among threads, rows copied back by particle)
// gives the same list, entry for entry, as the serial one, and carries history the same.
TEST(NeighborList, ThreadedBuildEqualsSerialBuild) {
  const double l = 0.02;
  ParticleStore p = random_particles(3000, l, 3, 11);
  PeriodicBox box{Vec3::Zero(), Vec3(l, l, l), {true, true, false}};
  NeighborListSettings serial{0.3e-3, 0.1e-3, 3};
  serial.parallel_threshold = static_cast<std::size_t>(-1);
  NeighborListSettings threaded = serial;
  threaded.parallel_threshold = 0;
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(3);  // more buffers than cores is fine
  NeighborList a, b;
  a.build(p, box, serial);
  b.build(p, box, threaded);
  auto same = [&] {
    ASSERT_EQ(a.pair_count(), b.pair_count());
    for (std::size_t i = 0; i <= p.size(); ++i) ASSERT_EQ(a.row_begin(i), b.row_begin(i));
    for (std::size_t k = 0; k < a.pair_count(); ++k) {
      ASSERT_EQ(a.partner(k), b.partner(k));
      ASSERT_EQ(a.state(k).in_contact, b.state(k).in_contact);
    }
  };
  same();
  for (std::size_t k = 0; k < a.pair_count(); k += 7)
    a.state(k).in_contact = b.state(k).in_contact = true;
  for (std::size_t i = 0; i < p.size(); ++i) p.position[i].x() += 1e-4 * std::sin(double(i));
  a.build(p, box, serial);
  b.build(p, box, threaded);
  same();
  omp_set_num_threads(threads_before);
}

TEST(NeighborList, HistorySurvivesRebuild) {
  ParticleStore p = random_particles(200, 0.02, 3, 5);
  PeriodicBox box{Vec3::Zero(), Vec3(0.02, 0.02, 0.02), {false, false, false}};
  NeighborListSettings s{0.5e-3, 0, 3};
  NeighborList nl;
  nl.build(p, box, s);
  ASSERT_GT(nl.pair_count(), 0u);
  // Mark every pair with its identity.
  for (std::size_t k = 0; k < nl.pair_count(); ++k) {
    nl.state(k).in_contact = true;
    nl.state(k).tangential_spring = Vec3(nl.owner(k), nl.partner(k), 1.0);
  }
  // Move one particle far away: its pairs vanish, the others keep their history.
  p.position[0] = Vec3(0.019, 0.019, 0.019);
  nl.build(p, box, s);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < nl.pair_count(); ++k) {
    const auto& st = nl.state(k);
    if (st.in_contact) {
      ++kept;
      EXPECT_EQ(st.tangential_spring, Vec3(nl.owner(k), nl.partner(k), 1.0));
    }
  }
  EXPECT_GT(kept, 0u);
  EXPECT_EQ(nl.rebuild_count(), 2u);
}

TEST(NeighborList, TransposedIndexListsEveryEntryOnce) {
  ParticleStore p = random_particles(300, 0.02, 3, 9);
  PeriodicBox box{Vec3::Zero(), Vec3(0.02, 0.02, 0.02), {true, false, false}};
  NeighborList nl;
  nl.build(p, box, {0.4e-3, 0, 3});
  std::vector<int> seen(nl.pair_count(), 0);
  for (std::size_t j = 0; j < p.size(); ++j) {
    std::uint32_t last = 0;
    for (std::uint32_t t = nl.transposed_begin(j); t < nl.transposed_begin(j + 1); ++t) {
      const auto k = nl.transposed_entry(t);
      EXPECT_EQ(nl.partner(k), j);
      if (t > nl.transposed_begin(j)) {
        EXPECT_GT(k, last);
      }
      last = k;
      ++seen[k];
    }
  }
  for (int c : seen) EXPECT_EQ(c, 1);
}

TEST(NeighborList, SkinCriterion) {
  ParticleStore p = random_particles(50, 0.02, 3, 1);
  PeriodicBox box{Vec3::Zero(), Vec3(0.02, 0.02, 0.02), {false, false, false}};
  NeighborList nl;
  EXPECT_TRUE(nl.needs_rebuild(p, box));
  nl.build(p, box, {1e-3, 0, 3});
  EXPECT_FALSE(nl.needs_rebuild(p, box));
  p.position[3].x() += 0.49e-3;
  EXPECT_FALSE(nl.needs_rebuild(p, box));
  p.position[3].x() += 0.02e-3;
  EXPECT_TRUE(nl.needs_rebuild(p, box));
}

TEST(NeighborList, PeriodicBoxTooSmallIsAnError) {
  ParticleStore p = random_particles(5, 0.002, 3, 1);
  PeriodicBox box{Vec3::Zero(), Vec3(0.002, 0.002, 0.002), {true, false, false}};
  NeighborList nl;
  EXPECT_THROW(nl.build(p, box, {1e-3, 0, 3}), InputError);
}

}  // namespace
}  // namespace fbvv::dem
