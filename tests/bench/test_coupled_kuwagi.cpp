// The coupled bench case (bench/coupled_kuwagi.hpp): it runs the campaign's base case
// (its gas grid and coupling settings) from the settled 2D bed, its time split covers
// the timed wall time, and the bed stays a bed. Timings are never asserted here.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/coupled_kuwagi.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::bench {
namespace {

const BenchCase& coupled_case() {
  static const std::vector<BenchCase> all = all_bench_cases();
  for (const auto& c : all)
    if (c.name == "coupled-kuwagi") return c;
  throw std::runtime_error("no bench case coupled-kuwagi");
}

TEST(CoupledKuwagiBench, IsListedAndTakesTheCampaignsBaseCase) {
  const BenchCase& c = coupled_case();
  EXPECT_TRUE(c.coupled);
  const io::Case base = c.make_config();
  EXPECT_EQ(base.name, "kuwagi2000-bed");
  EXPECT_TRUE(base.gas.enabled);
  EXPECT_EQ(base.gas.cells_x, 21);
  EXPECT_EQ(base.gas.cells_y, 82);
  EXPECT_EQ(base.gas.dem_substeps, 10);
  EXPECT_THROW(prepare_bench_system(c, 1), InputError);
}

TEST(CoupledKuwagiBench, TimedStepsSplitIntoGasDemAndCoupling) {
  const CoupledBenchResult r = run_coupled_bench(coupled_case(), 1, 20);
  EXPECT_EQ(r.particles, 7000u);
  EXPECT_EQ(r.gas_steps, 20u);
  EXPECT_EQ(r.times.steps, 20);
  EXPECT_GT(r.times.gas, 0);
  EXPECT_GT(r.times.dem, 0);
  EXPECT_GT(r.times.coupling(), 0);
  EXPECT_LE(r.times.total(), r.wall);
  EXPECT_GT(r.times.total(), 0.9 * r.wall);  // the rest is the loop and its counters
  EXPECT_GE(r.iterations_mean, 1.0);
  EXPECT_EQ(r.unconverged, 0);
  EXPECT_TRUE(std::isfinite(r.pressure_drop_over_weight));
  // Still a packed bed in the column: no lower than hexagonal packing allows, and not
  // blown apart in 2.2 ms of gas.
  const double hexagonal =
      7000 * constants::pi / 4 * 200e-6 * 200e-6 / (constants::pi / (2 * std::sqrt(3.0))) / 15.3e-3;
  EXPECT_GT(r.physics.bed_height, 0.99 * hexagonal);
  EXPECT_LT(r.physics.bed_height, 1.3 * hexagonal);
  EXPECT_TRUE(std::isfinite(r.physics.kinetic_energy));
}

}  // namespace
}  // namespace fbvv::bench
