// One simulation run end to end (see run_case.hpp).
#include "solver/sim/run_case.hpp"

#include <fmt/core.h>

#include <omp.h>

#include <chrono>
#include <cmath>

#include "solver/io/vtk_writer.hpp"
#include "solver/sim/build_system.hpp"
#include "solver/sim/progress.hpp"

namespace fbvv::sim {
namespace {

io::ParticleSnapshot snapshot_of(const dem::DemSystem& sys) {
  const auto& p = sys.particles();
  io::ParticleSnapshot s;
  s.time = sys.time();
  s.position = p.position;
  s.velocity = p.velocity;
  s.angular_velocity = p.angular_velocity;
  s.radius = p.radius;
  s.id.assign(p.id.begin(), p.id.end());
  return s;
}

}  // namespace

results::CaseResult run_case(const io::Case& c, const std::filesystem::path& out_dir,
                             const RunOptions& options) {
  namespace fs = std::filesystem;
  const auto wall_start = std::chrono::steady_clock::now();
  dem::DemSystem sys = build_dem_system(c);
  const double dt = c.simulation.time_step;
  const auto n_steps = static_cast<std::size_t>(std::llround(c.simulation.end_time / dt));
  const std::size_t out_every =
      c.simulation.output_interval > 0
          ? std::max<std::size_t>(1, std::llround(c.simulation.output_interval / dt))
          : n_steps;
  const bool snapshots = options.write_snapshots || c.output.snapshots;

  const fs::path snap_stage = out_dir.string() + ".snapshots.tmp";
  if (snapshots) {
    fs::remove_all(snap_stage);
    fs::create_directories(snap_stage);
  }

  results::Series energy{"energy",
                         {"t [s]", "kinetic_translational [J]", "kinetic_rotational [J]",
                          "elastic [J]", "gravitational [J]", "total [J]", "px [kg m/s]",
                          "py [kg m/s]", "pz [kg m/s]", "contacts [1]"},
                         {}};
  std::size_t snap_index = 0;
  auto record = [&]() {
    const auto e = sys.energy();
    const Vec3 pm = sys.linear_momentum();
    energy.rows.push_back({sys.time(), e.translational, e.rotational, e.elastic, e.gravitational,
                           e.total(), pm[0], pm[1], pm[2],
                           static_cast<double>(sys.contact_count())});
    if (snapshots)
      io::write_vtk_snapshot(snapshot_of(sys),
                             snap_stage / fmt::format("particles_{:06}.vtk", snap_index++));
  };

  ProgressLine progress("fbvv run " + c.name, c.simulation.end_time, "s");
  record();
  for (std::size_t s = 1; s <= n_steps; ++s) {
    sys.step();
    if (s % out_every == 0 || s == n_steps) record();
    if (options.progress && (s & 255) == 0)
      progress.update(sys.time(), fmt::format("{} contacts", sys.contact_count()));
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (options.progress) progress.finish();

  results::CaseResult r;
  r.suite = "run";
  r.case_id = c.name;
  r.title = "Simulation run: " + c.name;
  r.description = "Case file " + c.source_path;
  r.provenance = results::current_provenance(
      c.source_sha256, c.simulation.threads > 0 ? c.simulation.threads : omp_get_max_threads());
  r.wall_time_s = wall;
  const double particle_steps = static_cast<double>(sys.particles().size()) * n_steps;
  const auto e = sys.energy();
  auto info = [](std::string name, double v, std::string unit, std::string d) {
    results::Metric m;
    m.name = std::move(name);
    m.value = v;
    m.unit = std::move(unit);
    m.comparison = results::Comparison::info;
    m.description = std::move(d);
    return m;
  };
  r.metrics.push_back(info("particles", sys.particles().size(), "1", "number of particles"));
  r.metrics.push_back(info("steps", n_steps, "1", "time steps integrated"));
  r.metrics.push_back(info("final_kinetic_energy", e.translational + e.rotational, "J",
                           "kinetic energy at end_time"));
  r.metrics.push_back(info("final_contacts", sys.contact_count(), "1", "contacts at end_time"));
  r.metrics.push_back(info("neighbor_rebuilds", sys.neighbors().rebuild_count(), "1",
                           "neighbour-list rebuilds"));
  r.metrics.push_back(info("particle_steps_per_second", wall > 0 ? particle_steps / wall : NAN,
                           "1/s", "throughput of this run (wall clock, includes output)"));
  r.series.push_back(std::move(energy));
  r.plots.push_back({"energy", "Energy vs time", "t [s]", "energy [J]", false, false,
                     {{"energy", "t [s]", "kinetic_translational [J]", "translational kinetic", "lines"},
                      {"energy", "t [s]", "elastic [J]", "elastic", "lines"},
                      {"energy", "t [s]", "total [J]", "total (incl. gravity)", "lines"}}});
  results::write_case_result(r, out_dir);
  if (snapshots) {
    fs::remove_all(out_dir / "snapshots");
    fs::rename(snap_stage, out_dir / "snapshots");
  }
  return r;
}

}  // namespace fbvv::sim
