// One simulation run end to end (see run_case.hpp).
#include "solver/sim/run_case.hpp"

#include <fmt/core.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "results/atomic_dir.hpp"
#include "results/metric_builders.hpp"
#include "solver/io/resource_estimate.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/sim/agglomerate_snapshot.hpp"
#include "solver/sim/bed_packing.hpp"
#include "solver/sim/build_system.hpp"
#include "solver/sim/coupled_gas_recorder.hpp"
#include "solver/sim/dem_outputs.hpp"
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

results::Series agglomerate_series() {
  return {"agglomerates",
          {"t [s]", "contacts_total [1]", "contacts_sintered [1]", "contacts_physical_only [1]",
           "true_agglomerates [1]", "superficial_agglomerates [1]",
           "mean_bonds_per_particle_3_100 [1]", "mean_neck_area [m^2]",
           "wall_attached_fraction [1]", "necks [1]", "necks_broken_by_rebound [1]",
           "wall_contacts [1]", "wall_contacts_sintered [1]", "largest_true_agglomerate [1]"},
          {}};
}

std::vector<double> agglomerate_row(const AgglomerateSnapshot& a) {
  const auto& an = a.analysis;
  return {a.time,
          static_cast<double>(an.contact_points.total),
          static_cast<double>(an.contact_points.sintered),
          static_cast<double>(an.contact_points.physical_only),
          static_cast<double>(an.true_agglomerates.agglomerate_count),
          static_cast<double>(an.superficial_agglomerates.agglomerate_count),
          an.mean_bonds_per_particle,
          a.mean_neck_area,
          a.wall_attached_fraction,
          static_cast<double>(a.necks),
          static_cast<double>(a.necks_broken),
          static_cast<double>(a.wall_contact_total),
          static_cast<double>(a.wall_contact_sintered),
          static_cast<double>(an.true_agglomerates.largest_size)};
}

/// Fig. 8: cumulative oversize number and mass (weight) fractions per size.
results::Series size_distribution_series(std::string name, const analysis::ComponentAnalysis& c) {
  results::Series s{std::move(name),
                    {"size [1]", "count [1]", "cumulative_count [1]",
                     "cumulative_number_fraction [1]", "cumulative_mass_fraction [1]"},
                    {}};
  for (const auto& k : c.size_distribution)
    s.rows.push_back({static_cast<double>(k.size), static_cast<double>(k.count),
                      static_cast<double>(k.cumulative_count), k.cumulative_number_fraction,
                      k.cumulative_mass_fraction});
  return s;
}

/// Info metrics and Fig. 8 distributions of the report snapshot (end_time, or
/// output.agglomerate_report_time), the time series, and their plots.
void add_agglomerate_results(const AgglomerateSnapshot& a, results::Series series,
                             results::CaseResult& r) {
  const auto& an = a.analysis;
  auto count = [](std::size_t v) { return static_cast<double>(v); };
  r.metrics.push_back(
      results::info("contact_points_total", count(an.contact_points.total), "1",
                    "particle pairs touching or holding a neck at the report time (Table 2)"));
  r.metrics.push_back(results::info("contact_points_sintered", count(an.contact_points.sintered),
                                    "1",
                                    "pairs whose neck survives the rebound criterion (Table 2)"));
  r.metrics.push_back(results::info("contact_points_physical_only",
                                    count(an.contact_points.physical_only), "1",
                                    "pairs in contact without a surviving neck (Table 2)"));
  r.metrics.push_back(results::info("true_agglomerates",
                                    count(an.true_agglomerates.agglomerate_count), "1",
                                    "components of >= 2 particles linked by surviving necks"));
  r.metrics.push_back(results::info("superficial_agglomerates",
                                    count(an.superficial_agglomerates.agglomerate_count), "1",
                                    "components of >= 2 particles linked by contacts or necks"));
  r.metrics.push_back(results::info("largest_true_agglomerate",
                                    count(an.true_agglomerates.largest_size), "1",
                                    "particles in the largest true agglomerate"));
  r.metrics.push_back(
      results::info("mean_bonds_per_particle", an.mean_bonds_per_particle, "1",
                    "sintered neighbours per particle in true agglomerates of 3-100 "
                    "particles (Table 3)"));
  r.metrics.push_back(results::info("mean_neck_area", a.mean_neck_area, "m^2",
                                    "mean sum A = n_c pi x^2 of the surviving particle necks"));
  r.metrics.push_back(results::info("wall_attached_fraction", a.wall_attached_fraction, "1",
                                    "fraction of particles in true components sintered to a wall"));
  r.metrics.push_back(results::info("necks_broken_by_rebound", count(a.necks_broken), "1",
                                    "particle necks failing F_rep < F_c (K21-K28)"));
  r.series.push_back(std::move(series));
  r.series.push_back(size_distribution_series("true_agglomerate_sizes", an.true_agglomerates));
  r.series.push_back(
      size_distribution_series("superficial_agglomerate_sizes", an.superficial_agglomerates));
  r.plots.push_back(
      {"agglomerates",
       "Contact points and agglomerates vs time",
       "t [s]",
       "count",
       false,
       false,
       {{"agglomerates", "t [s]", "contacts_total [1]", "contact points", "lines"},
        {"agglomerates", "t [s]", "contacts_sintered [1]", "sintered", "lines"},
        {"agglomerates", "t [s]", "true_agglomerates [1]", "true agglomerates", "lines"},
        {"agglomerates", "t [s]", "superficial_agglomerates [1]", "superficial agglomerates",
         "lines"}}});
  std::vector<results::PlotLine> dist;
  const auto add = [&](const char* series, const analysis::ComponentAnalysis& c, const char* who) {
    if (c.size_distribution.empty()) return;  // nothing to draw
    dist.push_back({series, "size [1]", "cumulative_number_fraction [1]",
                    std::string(who) + ", number", "linespoints"});
    dist.push_back({series, "size [1]", "cumulative_mass_fraction [1]",
                    std::string(who) + ", weight", "linespoints"});
  };
  add("true_agglomerate_sizes", an.true_agglomerates, "true");
  add("superficial_agglomerate_sizes", an.superficial_agglomerates, "superficial");
  if (!dist.empty())
    r.plots.push_back(
        {"agglomerate_sizes",
         fmt::format("Cumulative oversize distribution at t = {:.3g} s (Fig. 8)", a.time),
         "particles per agglomerate", "fraction of size >= s", true, false, std::move(dist)});
}

/// The final bed as circles coloured by true agglomerate (Kuwagi Figs. 5-7), with the
/// domain outline and, with a nozzle distributor, the nozzles on the bottom face. In a
/// [cone] the side view: each particle at its distance from the axis (r-y plane, every
/// azimuth of the sector folded onto one), with the vessel's meridian.
void add_bed_snapshot(const io::Case& c, const io::ParticleSnapshot& p,
                      const AgglomerateSnapshot& a, results::CaseResult& r) {
  const std::vector<int> label = true_agglomerate_labels(a);
  const bool cone = c.cone.enabled;
  const std::string hx = cone ? "distance from the axis [m]" : "x [m]";
  results::Series bed{"bed_snapshot", {hx, "y [m]", "r [m]", "true_agglomerate [1]"}, {}};
  for (std::size_t i = 0; i < p.position.size(); ++i) {
    const Vec3& x = p.position[i];
    bed.rows.push_back({cone ? std::hypot(x.x(), x.z()) : x.x(), x.y(), p.radius[i],
                        i < label.size() ? static_cast<double>(label[i]) : -1.0});
  }
  const Vec3 lo = c.domain.min, hi = c.domain.max;
  results::Series outline{
      "domain_outline",
      {hx, "y [m]"},
      {{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}, {lo.x(), lo.y()}}};
  if (cone) {  // the axis, the distributor, the cone and the column wall, the top
    const ConeGeometry& g = c.cone.geometry;
    const double y0 = g.base_height, yc = y0 + g.cone_height(), yt = y0 + g.column_height;
    outline.rows = {{0, yt}, {0, y0}, {g.inlet_radius, y0}, {g.top_radius, yc}, {g.top_radius, yt}};
  }
  std::vector<results::PlotLine> lines = {
      {"bed_snapshot", hx, "y [m]", "particles (colour: true agglomerate; grey: none)", "circles",
       "r [m]", "true_agglomerate [1]"},
      {"domain_outline", hx, "y [m]", cone ? "vessel" : "walls", "lines"}};
  r.series.push_back(std::move(bed));
  r.series.push_back(std::move(outline));
  if (c.gas.enabled && !c.gas.inlet.nozzle_cells.empty()) {
    results::Series noz{"nozzles", {"x [m]", "y [m]"}, {}};
    const double dx = (hi.x() - lo.x()) / c.gas.cells_x;
    for (int k : c.gas.inlet.nozzle_cells) {
      noz.rows.push_back({lo.x() + k * dx, lo.y()});
      noz.rows.push_back({lo.x() + (k + 1) * dx, lo.y()});
      noz.rows.push_back({NAN, NAN});  // breaks the line between nozzles
    }
    r.series.push_back(std::move(noz));
    lines.push_back({"nozzles", "x [m]", "y [m]", "nozzles", "lines"});
  }
  r.plots.push_back({"bed_snapshot",
                     fmt::format("Bed at t = {:.3g} s, true agglomerates{}", a.time,
                                 cone ? " (side view: distance from the axis)" : ""),
                     hx, "y [m]", false, false, std::move(lines)});
}

/// Particles removed at the domain's outlet faces: count, mass and one row per removal.
void add_outlet_results(const dem::DemSystem& sys, results::CaseResult& r) {
  const auto& exits = sys.outlet_exits();
  double mass = 0;
  results::Series s{"outlet_exits", {"t [s]", "id [1]", "face [1]", "mass [kg]"}, {}};
  for (const auto& e : exits) {
    mass += e.mass;
    s.rows.push_back({e.time, static_cast<double>(e.id), static_cast<double>(e.face), e.mass});
  }
  r.metrics.push_back(results::info("particles_removed_at_outlets", exits.size(), "1",
                                    "particles that left the box through a domain.outlets face"));
  r.metrics.push_back(results::info("mass_removed_at_outlets", mass, "kg", "their total mass"));
  r.series.push_back(std::move(s));
}

/// The cone's bed before the gas starts (or at the end of a run without gas): height,
/// voidage, bulk density (analysis/cone_bed_packing.hpp; docs/decisions.md, "The cone's
/// initial bed"), beside S2's quoted bulk density. Slabs of half a mean diameter.
void add_settled_bed_results(const io::Case& c, const dem::DemSystem& sys, results::CaseResult& r) {
  const dem::ParticleStore& ps = sys.particles();
  if (ps.size() == 0) return;
  const auto p = bed_packing(c.cone.geometry, c.cone.sector_angle_deg / 360.0, ps);
  const std::string when = c.gas.enabled ? "when the gas starts (gas.start_time)" : "at end_time";
  r.metrics.push_back(
      results::info("settled_bed_height", p.height, "m",
                    "bed height above the distributor " + when +
                        ": where the slab solid fraction falls to half the core's"));
  r.metrics.push_back(results::info("settled_bed_voidage", p.voidage, "1",
                                    "1 - solid volume / vessel volume to the bed height " + when));
  r.metrics.push_back(results::info("settled_bulk_density", p.bulk_density, "kg/m^3",
                                    "bed mass / vessel volume to the bed height " + when));
  r.metrics.push_back(results::info("settled_core_solid_fraction", p.core_solid_fraction, "1",
                                    "median slab solid fraction in the bed's core " + when));
  r.metrics.push_back(
      results::info("bed_mass", p.mass, "kg", "mass of the particles in the vessel " + when));
  results::Series s{"settled_solid_fraction", {"y [m]", "solid_fraction [1]"}, {}};
  for (std::size_t k = 0; k < p.slab_height.size(); ++k)
    s.rows.push_back({p.slab_height[k], p.slab_solid_fraction[k]});
  r.series.push_back(std::move(s));
  r.plots.push_back(
      {"settled_solid_fraction",
       fmt::format("Solid fraction of the settled bed in horizontal slabs "
                   "(bed height {:.4g} m, voidage {:.3f})",
                   p.height, p.voidage),
       "y [m]",
       "solid fraction [1]",
       false,
       false,
       {{"settled_solid_fraction", "y [m]", "solid_fraction [1]", "slabs", "linespoints"}}});
}

/// Rethrows the exception in flight; a ParticleDivergence gains the case keys that
/// set the time step.
[[noreturn]] void rethrow_with_case_keys(const io::Case& c) {
  try {
    throw;
  } catch (const ParticleDivergence& e) {
    throw ParticleDivergence(fmt::format(
        "run '{}': {}. Lower simulation.time_step (now {:.6g} s) or raise "
        "simulation.min_steps_per_contact (now {:.6g}; the check it sets uses one collision, "
        "a packed bed's contacts act together)",
        c.name, e.what(), c.simulation.time_step, c.simulation.min_steps_per_contact));
  }
}

}  // namespace

results::CaseResult run_case(const io::Case& c, const std::filesystem::path& out_dir,
                             const RunOptions& options) {
  namespace fs = std::filesystem;
  const auto wall_start = std::chrono::steady_clock::now();
  const bool snapshots = options.write_snapshots || c.output.snapshots;
  // Memory was checked with the case; the output size needs the folder it goes to.
  io::check_resources(c, io::estimate_resources(c, snapshots), io::free_disk_bytes(out_dir));
  dem::DemSystem sys = build_dem_system(c);
  DemOutputs dem_outputs(c, sys);  // wall forces; contact statistics on request
  const double dt = c.simulation.time_step;
  const auto n_steps = static_cast<std::size_t>(std::llround(c.simulation.end_time / dt));
  const std::size_t out_every =
      c.simulation.output_interval > 0
          ? std::max<std::size_t>(1, std::llround(c.simulation.output_interval / dt))
          : n_steps;
  // Agglomerate analysis (Kuwagi 2000 §2.3.4): with necks or cohesion, or on request.
  const bool agglomerates = laws::forms_agglomerates(c) || c.output.agglomerates;
  const dem::ContactLaws& laws = sys.laws();  // the laws the system was built with
  AgglomerateSnapshotOptions aggl_options;
  aggl_options.method = c.output.agglomerate_rebound == io::ReboundMode::paper
                            ? analysis::ReboundMethod::paper
                            : analysis::ReboundMethod::exact;
  results::Series aggl_series = agglomerate_series();
  AgglomerateSnapshot last_aggl, report_aggl;
  io::ParticleSnapshot report_bed;
  bool reported = false;  // the agglomerate report (distributions, bed) has been taken
  const double report_time = c.output.agglomerate_report_time;

  // Staged in this process's staging folder beside out_dir (results/atomic_dir.hpp).
  const fs::path snap_stage =
      snapshots ? results::make_staging_dir(out_dir, ".snapshots") : fs::path();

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
    dem_outputs.record(sys);
    io::ParticleSnapshot snap;
    if (snapshots) snap = snapshot_of(sys);
    if (agglomerates) {
      last_aggl = analyse_agglomerate_snapshot(sys, laws, aggl_options);
      aggl_series.rows.push_back(agglomerate_row(last_aggl));
      if (!reported && report_time > 0 && sys.time() >= report_time - 0.5 * dt) {
        report_aggl = last_aggl;
        report_bed = snapshot_of(sys);
        reported = true;
      }
      if (snapshots) {
        snap.label = true_agglomerate_labels(last_aggl);
        snap.label_name = "true_agglomerate";
      }
    }
    if (snapshots)
      io::write_vtk_snapshot(snap, snap_stage / fmt::format("particles_{:06}.vtk", snap_index++));
  };

  ProgressLine progress("fbvv run " + c.name, c.simulation.end_time, "s");
  std::unique_ptr<CoupledGasRecorder> gas;
  std::size_t done = 0;
  results::CaseResult settled;  // the cone's bed before the gas starts
  try {
    record();
    // The gas starts at gas.start_time (the particles settle alone until then).
    const auto gas_start =
        static_cast<std::size_t>(std::llround(c.gas.start_time / c.simulation.time_step));
    while (done < n_steps) {
      // An interrupt: stop writing before its cleanup removes the staged snapshots.
      results::throw_if_interrupted();
      if (c.gas.enabled && !gas && done >= gas_start) {
        if (c.cone.enabled) add_settled_bed_results(c, sys, settled);
        gas = std::make_unique<CoupledGasRecorder>(c, sys);
      }
      // One gas step advances dem_substeps DEM steps (the last one may overshoot end_time
      // by less than a gas step, said in the run's metrics); without gas, one DEM step.
      const std::size_t before = done;
      if (gas) {
        gas->step();
        done += static_cast<std::size_t>(c.gas.dem_substeps);
      } else {
        sys.step();
        ++done;
        dem_outputs.after_step(sys);
      }
      if (done / out_every != before / out_every || done >= n_steps) record();
      if (options.progress && (done >> 8) != (before >> 8))
        progress.update(sys.time(),
                        gas ? fmt::format("{} contacts, dP {:.1f} Pa", sys.contact_count(),
                                          gas->last_pressure_drop())
                            : fmt::format("{} contacts", sys.contact_count()));
    }
  } catch (...) {
    // No partial output: the staged snapshots go, the progress line says "stopped".
    if (snapshots) results::discard_staged(snap_stage);
    if (options.progress) progress.stop(sys.time());
    rethrow_with_case_keys(c);
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (options.progress) progress.finish();

  results::CaseResult r;
  r.suite = options.suite;
  r.case_id = options.case_id.empty() ? c.name : options.case_id;
  r.title = "Simulation run: " + c.name;
  r.description = "Case file " + c.source_path;
  r.provenance = results::current_provenance(
      c.source_sha256, c.simulation.threads > 0 ? c.simulation.threads : omp_get_max_threads());
  r.wall_time_s = wall;
  const double particle_steps = static_cast<double>(sys.particles().size()) * done;
  const auto e = sys.energy();
  r.metrics.push_back(
      results::info("particles", sys.particles().size(), "1", "number of particles"));
  r.metrics.push_back(results::info("steps", done, "1", "DEM time steps integrated"));
  r.metrics.push_back(results::info("final_kinetic_energy", e.translational + e.rotational, "J",
                                    "kinetic energy at end_time"));
  r.metrics.push_back(
      results::info("final_contacts", sys.contact_count(), "1", "contacts at end_time"));
  r.metrics.push_back(results::info("neighbor_rebuilds", sys.neighbors().rebuild_count(), "1",
                                    "neighbour-list rebuilds"));
  r.metrics.push_back(results::info("particle_steps_per_second",
                                    wall > 0 ? particle_steps / wall : NAN, "1/s",
                                    "throughput of this run (wall clock, includes output)"));
  if (std::any_of(c.domain.outlets.begin(), c.domain.outlets.end(), [](bool b) { return b; }))
    add_outlet_results(sys, r);
  r.series.push_back(std::move(energy));
  r.plots.push_back(
      {"energy",
       "Energy vs time",
       "t [s]",
       "energy [J]",
       false,
       false,
       {{"energy", "t [s]", "kinetic_translational [J]", "translational kinetic", "lines"},
        {"energy", "t [s]", "elastic [J]", "elastic", "lines"},
        {"energy", "t [s]", "total [J]", "total (incl. gravity)", "lines"}}});
  if (agglomerates) {
    if (!reported) {  // report at end_time (or the report time lies beyond it)
      report_aggl = last_aggl;
      report_bed = snapshot_of(sys);
    }
    add_agglomerate_results(report_aggl, std::move(aggl_series), r);
    add_bed_snapshot(c, report_bed, report_aggl, r);
  }
  dem_outputs.add_results(r);
  if (c.cone.enabled && !gas) add_settled_bed_results(c, sys, settled);
  for (auto& m : settled.metrics) r.metrics.push_back(std::move(m));
  for (auto& s : settled.series) r.series.push_back(std::move(s));
  for (auto& p : settled.plots) r.plots.push_back(std::move(p));
  if (gas) gas->add_results(r);
  results::write_case_result(r, out_dir);
  if (agglomerates) {  // the report bed for ParaView, coloured by true agglomerate
    report_bed.label = true_agglomerate_labels(report_aggl);
    report_bed.label_name = "true_agglomerate";
    io::write_vtk_snapshot(report_bed, out_dir / "bed_report.vtk");
  }
  if (snapshots) results::replace_with_staged(snap_stage, out_dir / "snapshots");
  return r;
}

}  // namespace fbvv::sim
