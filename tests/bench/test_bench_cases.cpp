// Benchmark cases (bench/bench_cases.hpp): each prepared bed is finite and physical —
// settled beds at rest at the height a disc or sphere packing of the shots must have,
// the Hertz bed at the linear bed's height, the agitated bed losing energy. Timings are
// never asserted here (docs/performance.md).
#include <gtest/gtest.h>

#include <cmath>

#include "bench/bench_cases.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::bench {
namespace {

constexpr double kD = 200e-6, kWidth = 15.3e-3, kDensity = 7800.0, kG = 9.81;
constexpr std::size_t kN = 7000;
/// One thread: CTest runs two tests at once on the two cores, and the physics checked
/// here does not depend on the thread count (bit-identical, tests/solver/dem).
constexpr int kThreads = 1;

const BenchCase& bench_case(const std::string& name) {
  static const std::vector<BenchCase> all = all_bench_cases();
  for (const auto& c : all)
    if (c.name == name) return c;
  throw std::runtime_error("no bench case " + name);
}

/// "At rest": an rms speed below 0.2 sqrt(g d), a fifth of what a shot gains falling half
/// a diameter; as kinetic energy, N m (0.2)^2 g d / 2 [J].
double at_rest_energy(std::size_t n = kN) {
  const double m = kDensity * constants::pi / 6 * kD * kD * kD;
  return n * m * 0.04 * kG * kD / 2;
}

/// Height of N discs of diameter d in the 2D column at the densest (hexagonal) packing,
/// pi / (2 sqrt 3): no settled bed can be lower [m].
double hexagonal_height() {
  return kN * constants::pi / 4 * kD * kD / (constants::pi / (2 * std::sqrt(3.0))) / kWidth;
}

TEST(BenchCases, Settled2dRestsAtAPackedBedHeight) {
  dem::DemSystem sys = prepare_bench_system(bench_case("settled-2d"), kThreads);
  sys.advance(500);
  const BedPhysics b = bed_physics(sys);
  EXPECT_LT(b.kinetic_energy, at_rest_energy());
  // Denser than hexagonal is impossible (bar the contact overlaps, < 1e-3 d); walls
  // and defects make it at most a few per cent looser.
  EXPECT_GT(b.bed_height, 0.99 * hexagonal_height());
  EXPECT_LT(b.bed_height, 1.05 * hexagonal_height());
}

TEST(BenchCases, Hertz2dRelaxesToTheLinearBedsHeight) {
  dem::DemSystem lin = prepare_bench_system(bench_case("settled-2d"), kThreads);
  dem::DemSystem hertz = relax_from_settled_linear(bench_case("hertz-2d"), lin, kThreads);
  hertz.advance(500);
  const BedPhysics bl = bed_physics(lin), bh = bed_physics(hertz);
  EXPECT_LT(bh.kinetic_energy, at_rest_energy());
  // The same packing with stiffer contacts: switching the law sets the bed ringing (it
  // stands ~0.2 d higher after the 2 ms of relaxation), but it keeps its rows: within
  // half a diameter of the linear bed (a row is 0.87 d).
  EXPECT_NEAR(bh.bed_height, bl.bed_height, 0.5 * kD);
}

TEST(BenchCases, Agitated2dLosesEnergy) {
  dem::DemSystem sys = prepare_bench_system(bench_case("agitated-2d"), kThreads);
  const double e0 = sys.energy().total();
  const double k0 = bed_physics(sys).kinetic_energy;
  // Random 0.5 m/s velocities: N m v^2 / 2.
  const double m = kDensity * constants::pi / 6 * kD * kD * kD;
  EXPECT_NEAR(k0, kN * 0.5 * m * 0.25, 1e-9 * k0);
  sys.advance(3000);
  const double e1 = sys.energy().total();
  ASSERT_TRUE(std::isfinite(e1));
  // Inelastic collisions (e = 0.9) and no energy input: the total (kinetic, elastic
  // and gravitational) cannot grow beyond the integrator's O(dt^2) error.
  EXPECT_LT(e1, e0 + 1e-6 * std::abs(e0));
}

TEST(BenchCases, Agitated2dStaysInItsBoxForItsTimedSteps) {
  // The whole benchmark (its default timed steps): the open top of the box must be
  // high enough for the shots that collisions throw up (one reaches 51.7 mm).
  const BenchCase& c = bench_case("agitated-2d");
  dem::DemSystem sys = prepare_bench_system(c, kThreads);
  ASSERT_NO_THROW(advance_bench(sys, c, c.steps, "while timing"));
  EXPECT_EQ(sys.particles().size(), kN);
}

TEST(BenchCases, Settled3dLiesBetweenRandomCloseAndSimpleCubicPacking) {
  dem::DemSystem sys = prepare_bench_system(bench_case("settled-3d-7k"), kThreads);
  const BedPhysics b = bed_physics(sys);
  const double cell = 18 * 1.05 * kD;  // periodic cell side
  const double solid = kN * constants::pi / 6 * kD * kD * kD;
  const double rcp = solid / 0.64 / (cell * cell);          // random close packing
  const double cubic = std::ceil(kN / (18.0 * 18.0)) * kD;  // layers of a cubic stack
  EXPECT_LT(b.kinetic_energy, at_rest_energy());
  EXPECT_GT(b.bed_height, rcp);
  EXPECT_LT(b.bed_height, cubic + kD);
}

TEST(BenchCases, Cone3dIsTheConicalExamplesBedInsideItsVessel) {
  // The deck is the example's DEM: the same parcels, law and vessel; every inserted
  // parcel lies wholly inside the cone's walls (the settled bed is timed, not tested:
  // its 120000 settling steps belong to the benchmark).
  const BenchCase& c = bench_case("cone-3d");
  const io::Case cfg = c.make_config();
  EXPECT_TRUE(cfg.cone.enabled);
  EXPECT_EQ(cfg.contact.model, "hertz_mindlin");
  EXPECT_DOUBLE_EQ(cfg.coarse_graining.factor, 40.0);
  const dem::DemSystem sys = prepare_bench_system({c.name, c.description, c.make_config, 0, 0},
                                                  kThreads);  // inserted, not settled
  const auto& p = sys.particles();
  ASSERT_EQ(p.size(), cfg.particles.random->count);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const auto& w : cfg.walls)
      ASSERT_GE(w.distance(p.position[i]), p.radius[i] * (1 - 1e-12)) << w.name << " " << i;
}

}  // namespace
}  // namespace fbvv::bench
