// The coupled bench case `coupled-kuwagi`: the kuwagi2000 campaign's base case
// (validation/kuwagi2000/bed.toml: 7000 shots, 2D, 21 x 82 gas cells, three nozzles,
// Kuwagi drag, 10 DEM sub-steps per gas step) started from the settled-2d bench bed
// (the same shots in the same column, settled without gas), brought into the flow by
// untimed gas steps, then a fixed number of timed gas steps. It reports particle-steps
// per second like the DEM cases and how the wall time splits between the gas solve,
// the DEM sub-steps and the coupling (mapping, voidage, drag coefficients, particle
// forces).
#pragma once
#include <filesystem>
#include <string>

#include "bench/bench_cases.hpp"
#include "results/results.hpp"
#include "solver/coupling/cfd_dem_coupler.hpp"
#include "solver/sim/gas_coupling.hpp"

namespace fbvv::bench {

/// The bench case's entry in all_bench_cases(): `steps` are timed gas steps and
/// `settle_steps` the untimed gas steps of the lead-in.
BenchCase coupled_kuwagi_bench_case();

/// The base case of the campaign, as `fbvv validate` loads it (bed.toml, validated).
io::Case kuwagi_base_case();

/// A coupled bed ready for timing: the DEM system (settled-2d bed in the base case's
/// column, with its contact law and sintering settings) and its gas phase after the
/// untimed lead-in. The gas phase keeps a reference to the DEM system, so both live
/// here and the object is not movable.
class CoupledBench {
 public:
  CoupledBench(const BenchCase& c, int threads);
  CoupledBench(const CoupledBench&) = delete;
  CoupledBench& operator=(const CoupledBench&) = delete;

  /// `gas_steps` coupled steps; a diverging bed is reported naming the case and stage.
  void advance(std::size_t gas_steps, const std::string& stage);
  dem::DemSystem& dem() { return dem_; }
  const sim::CoupledGas& gas() const { return gas_; }
  const io::Case& config() const { return config_; }
  /// SIMPLEC iterations and unconverged gas steps since the last reset_counters().
  long iterations() const { return iterations_; }
  long unconverged() const { return unconverged_; }
  long steps() const { return steps_; }
  void reset_counters() { iterations_ = unconverged_ = steps_ = 0; }

 private:
  const BenchCase& case_;
  io::Case config_;
  dem::DemSystem dem_;
  sim::CoupledGas gas_;
  long iterations_ = 0, unconverged_ = 0, steps_ = 0;
};

/// What one timed run of the case measured.
struct CoupledBenchResult {
  std::size_t particles = 0;
  std::size_t gas_steps = 0;
  double wall = 0;  ///< timed wall time [s]
  double particle_steps_per_s = 0;
  coupling::CouplerTimes times;  ///< of the timed steps only
  double iterations_mean = 0;    ///< SIMPLEC iterations per gas step
  long unconverged = 0;
  double pressure_drop_over_weight = 0;  ///< at the end
  BedPhysics physics;
};

/// Prepares the case with `threads` threads and times `gas_steps` steps (0: the case's).
CoupledBenchResult run_coupled_bench(const BenchCase& c, int threads, std::size_t gas_steps);

/// The result as one line of the `fbvv bench` table (and its shares) and as info metrics
/// suffixed _t<threads>.
std::string coupled_bench_line(const BenchCase& c, int threads, const CoupledBenchResult& m);
void add_coupled_bench_metrics(const CoupledBenchResult& m, int threads, results::CaseResult& r);

}  // namespace fbvv::bench
