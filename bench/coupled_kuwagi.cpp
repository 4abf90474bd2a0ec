// The coupled bench case (see coupled_kuwagi.hpp).
#include "bench/coupled_kuwagi.hpp"

#include <fmt/core.h>

#include <chrono>

#include "results/metric_builders.hpp"

#include "common/error.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"

namespace fbvv::bench {
namespace {

constexpr std::size_t kLeadInGasSteps = 200;  // 2 ms: the gas flow through the bed set up
constexpr std::size_t kTimedGasSteps = 500;   // 5 ms

const BenchCase& settled_2d_case() {
  static const std::vector<BenchCase> all = all_bench_cases();
  for (const auto& c : all)
    if (c.name == "settled-2d") return c;
  throw std::logic_error("bench: no settled-2d case");
}

/// The base case with its particles replaced by the settled-2d bed (the same 7000
/// shots in the same 15.3 mm column, settled without gas). Explicit touching particles
/// overlap by the contact deflections, which case validation refuses, so the validated
/// base case is changed after validation.
io::Case coupled_config(int threads) {
  io::Case cfg = kuwagi_base_case();
  const dem::DemSystem settled = prepare_bench_system(settled_2d_case(), threads);
  const auto& p = settled.particles();
  cfg.particles.random.reset();
  cfg.particles.list.clear();
  for (std::size_t i = 0; i < p.size(); ++i) {
    io::ParticleSpec s;
    s.position = p.position[i];
    s.velocity = p.velocity[i];
    s.angular_velocity = p.angular_velocity[i];
    s.radius = p.radius[i];
    cfg.particles.list.push_back(s);
  }
  cfg.simulation.threads = threads;
  cfg.simulation.adapt_threads = false;  // a benchmark measures the thread count it is given
  return cfg;
}

}  // namespace

io::Case kuwagi_base_case() {
  return io::load_case_file(std::filesystem::path(FBVV_SOURCE_DIR) / "validation" / "kuwagi2000" /
                            "bed.toml");
}

BenchCase coupled_kuwagi_bench_case() {
  BenchCase c;
  c.name = "coupled-kuwagi";
  c.description =
      "the kuwagi2000 base case (7000 shots, 21 x 82 gas cells, three nozzles, 10 DEM "
      "sub-steps per gas step) from the settled-2d bed after 200 untimed gas steps; steps = "
      "gas steps";
  c.make_config = [] { return kuwagi_base_case(); };
  c.settle_steps = kLeadInGasSteps;
  c.steps = kTimedGasSteps;
  c.coupled = true;
  return c;
}

CoupledBench::CoupledBench(const BenchCase& c, int threads)
    : case_(c),
      config_(coupled_config(threads)),
      dem_(sim::build_dem_system(config_)),
      gas_(config_, dem_) {
  advance(c.settle_steps, "during the untimed lead-in");
  reset_counters();
}

void CoupledBench::advance(std::size_t gas_steps, const std::string& stage) {
  try {
    for (std::size_t k = 0; k < gas_steps; ++k) {
      const fluid::SimpleReport r = gas_.step();
      iterations_ += r.iterations;
      unconverged_ += r.converged ? 0 : 1;
      ++steps_;
    }
  } catch (const NumericalError& e) {
    throw NumericalError("bench case " + case_.name + " " + stage + ": " + e.what());
  }
}

CoupledBenchResult run_coupled_bench(const BenchCase& c, int threads, std::size_t gas_steps) {
  CoupledBench bed(c, threads);
  const std::size_t steps = gas_steps ? gas_steps : c.steps;
  const coupling::CouplerTimes before = bed.gas().coupler().times();
  const auto t0 = std::chrono::steady_clock::now();
  bed.advance(steps, "during the timed steps");
  CoupledBenchResult r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const coupling::CouplerTimes& after = bed.gas().coupler().times();
  r.times.mapping = after.mapping - before.mapping;
  r.times.gas = after.gas - before.gas;
  r.times.particle_forces = after.particle_forces - before.particle_forces;
  r.times.dem = after.dem - before.dem;
  r.times.steps = after.steps - before.steps;
  r.particles = bed.dem().particles().size();
  r.gas_steps = steps;
  const double dem_steps = static_cast<double>(steps) * bed.config().gas.dem_substeps;
  r.particle_steps_per_s = static_cast<double>(r.particles) * dem_steps / r.wall;
  r.iterations_mean = static_cast<double>(bed.iterations()) / static_cast<double>(steps);
  r.unconverged = bed.unconverged();
  r.pressure_drop_over_weight = bed.gas().pressure_drop() / bed.gas().weight_per_area();
  r.physics = bed_physics(bed.dem());
  return r;
}

std::string coupled_bench_line(const BenchCase& c, int threads, const CoupledBenchResult& m) {
  const double w = m.times.total() > 0 ? m.times.total() : 1.0;
  return fmt::format(
      "{:<18} {:>7} {:>3} {:>9} {:>14.4g} {:>9.1f}   gas {:.0f} %, DEM {:.0f} %, coupling {:.0f} "
      "%; {:.1f} SIMPLEC it/step, {} unconverged; dP/W {:.3f}, KE {:.4g} J, bed {:.4f} mm",
      c.name, m.particles, threads, m.gas_steps, m.particle_steps_per_s,
      1e9 / m.particle_steps_per_s, 100 * m.times.gas / w, 100 * m.times.dem / w,
      100 * m.times.coupling() / w, m.iterations_mean, m.unconverged, m.pressure_drop_over_weight,
      m.physics.kinetic_energy, 1e3 * m.physics.bed_height);
}

void add_coupled_bench_metrics(const CoupledBenchResult& m, int threads, results::CaseResult& r) {
  using results::info;
  const std::string t = fmt::format("_t{}", threads);
  const double w = m.times.total() > 0 ? m.times.total() : 1.0;
  r.metrics.push_back(info("particle_steps_per_s" + t, m.particle_steps_per_s, "1/s",
                           "DEM particle-steps per second of the coupled bed (gas included)"));
  r.metrics.push_back(info("ns_per_particle_step" + t, 1e9 / m.particle_steps_per_s, "ns",
                           "cost per DEM particle-step, gas included"));
  r.metrics.push_back(info("ms_per_gas_step" + t, 1e3 * m.wall / m.gas_steps, "ms",
                           "wall time per coupled step (gas step and its DEM sub-steps)"));
  r.metrics.push_back(info("gas_share" + t, m.times.gas / w, "1", "share of the gas solve"));
  r.metrics.push_back(info("dem_share" + t, m.times.dem / w, "1", "share of the DEM sub-steps"));
  r.metrics.push_back(info("coupling_share" + t, m.times.coupling() / w, "1",
                           "share of the mapping, voidage, drag coefficients and particle forces"));
  r.metrics.push_back(
      info("gas_iterations_mean" + t, m.iterations_mean, "1", "SIMPLEC iterations per gas step"));
  r.metrics.push_back(info("gas_steps_unconverged" + t, static_cast<double>(m.unconverged), "1",
                           "timed gas steps that ended at max_iterations"));
  r.metrics.push_back(info("pressure_drop_over_weight_end" + t, m.pressure_drop_over_weight, "1",
                           "bed pressure drop at the probe / (W / A) after the timed steps"));
  r.metrics.push_back(info("kinetic_energy_end" + t, m.physics.kinetic_energy, "J",
                           "kinetic energy after the timed steps"));
  r.metrics.push_back(info("bed_height_end" + t, m.physics.bed_height, "m",
                           "mean top of the highest 1 % of particles"));
  r.metrics.push_back(info("particles", static_cast<double>(m.particles), "1", "particles"));
}

}  // namespace fbvv::bench
