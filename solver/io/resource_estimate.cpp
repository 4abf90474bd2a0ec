// Run cost estimate and limits (see resource_estimate.hpp).
#include "solver/io/resource_estimate.hpp"
#include "solver/laws/registry.hpp"

#include <fmt/core.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <system_error>

#include "common/error.hpp"
#include "results/bounded_file_read.hpp"

namespace fbvv::io {
namespace {

// Peak resident bytes per particle: the particle store, the neighbour list with its
// history and scratch, and the force arrays. Measured by `fbvv bench` (resident
// memory of the system per particle, settled beds of 7000 shots): 1.8 kB in 2D,
// 2.1 kB in 3D; rounded up by a fifth (docs/case-format.md, "Resource limits").
constexpr double kBytesPerParticle2D = 2.2e3;
constexpr double kBytesPerParticle3D = 2.5e3;
// Gas: fields, the SIMPLEC matrices and their factorization per cut cell.
constexpr double kBytesPerGasCell = 8.0e3;
// The program itself (libraries, code, buffers).
constexpr double kBaseBytes = 64.0e6;
// One series value in memory (a double in its row vector) and as CSV text (%.17g, at
// most 24 characters, and its separator).
constexpr double kMemoryPerValue = 8.0, kRowOverhead = 40.0, kTextPerValue = 25.0;

bool writes_agglomerates(const Case& c) {
  return laws::forms_agglomerates(c) || c.output.agglomerates;
}
// One particle in an ASCII VTK snapshot (position, velocity, spin, radius, id, label).
constexpr double kSnapshotBytesPerParticle = 180.0;

/// Columns of the per-wall force series: t and normal, tangential, vertical per wall.
double wall_force_columns(const Case& c) {
  return c.walls.empty() ? 0.0 : 1.0 + 3.0 * static_cast<double>(c.walls.size());
}

/// Values per output row over all series written at output_interval: energy
/// (+ agglomerates, + wall forces).
double series_columns(const Case& c) {
  return 10.0 + (writes_agglomerates(c) ? 14.0 : 0.0) + wall_force_columns(c);
}

}  // namespace

double series_row_limit(const Case& c) {
  const double widest =
      std::max({10.0, writes_agglomerates(c) ? 14.0 : 0.0, wall_force_columns(c)});
  const double by_size =
      std::floor(static_cast<double>(results::max_series_csv_bytes) / (widest * kTextPerValue));
  return std::min(static_cast<double>(results::max_series_rows), by_size);
}

ResourceEstimate estimate_resources(const Case& c, bool snapshots) {
  ResourceEstimate e;
  e.particles = static_cast<double>(c.particles.list.size()) +
                (c.particles.random ? static_cast<double>(c.particles.random->count) : 0.0);
  e.time_steps = c.simulation.end_time / c.simulation.time_step;
  e.series_rows = c.simulation.output_interval > 0
                      ? std::floor(c.simulation.end_time / c.simulation.output_interval) + 1
                      : 2;
  const double per_particle =
      c.simulation.dimension == 2 ? kBytesPerParticle2D : kBytesPerParticle3D;
  const double gas_cells =
      c.gas.enabled ? static_cast<double>(c.gas.cells_x) * static_cast<double>(c.gas.cells_y) : 0;
  // The coupled recorder keeps one Delta P sample per gas step.
  const double gas_samples =
      c.gas.enabled && c.gas.dem_substeps > 0 ? e.time_steps / c.gas.dem_substeps : 0;
  const double cols = series_columns(c);
  const double series_memory = e.series_rows * (kRowOverhead + cols * kMemoryPerValue);
  e.memory_bytes = kBaseBytes + e.particles * per_particle + gas_cells * kBytesPerGasCell +
                   series_memory + gas_samples * 2 * kMemoryPerValue;
  const double snapshot_count = snapshots || c.output.snapshots ? e.series_rows : 0;
  e.snapshot_bytes = snapshot_count * e.particles * kSnapshotBytesPerParticle;
  e.output_bytes = e.series_rows * cols * kTextPerValue + e.snapshot_bytes;
  return e;
}

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long size = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

double free_disk_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(path, ec);
  if (ec) return std::numeric_limits<double>::infinity();
  while (!p.empty() && !std::filesystem::exists(p, ec) && p != p.root_path()) p = p.parent_path();
  struct statvfs st {};
  if (p.empty() || statvfs(p.c_str(), &st) != 0) return std::numeric_limits<double>::infinity();
  return static_cast<double>(st.f_bavail) * static_cast<double>(st.f_frsize);
}

std::string format_bytes(double b) {
  if (!std::isfinite(b)) return "unknown";
  if (b >= 1024.0 * 1024 * 1024 * 1024) return fmt::format("{:.3g} TiB", b / std::pow(1024.0, 4));
  if (b >= 1024.0 * 1024 * 1024) return fmt::format("{:.3g} GiB", b / std::pow(1024.0, 3));
  if (b >= 1024.0 * 1024) return fmt::format("{:.3g} MiB", b / (1024.0 * 1024));
  if (b >= 1024.0) return fmt::format("{:.3g} KiB", b / 1024.0);
  return fmt::format("{:.0f} B", b);
}

std::string describe(const ResourceEstimate& e) {
  return fmt::format(
      "{:.6g} particles, {:.6g} time steps, {:.6g} rows per series; estimated memory {}, "
      "output {}{}",
      e.particles, e.time_steps, e.series_rows, format_bytes(e.memory_bytes),
      format_bytes(e.output_bytes),
      e.snapshot_bytes > 0 ? fmt::format(" (snapshots {})", format_bytes(e.snapshot_bytes)) : "");
}

void check_resources(const Case& c, const ResourceEstimate& e, double free_disk) {
  const std::string origin = c.source_path.empty() ? "case \"" + c.name + "\"" : c.source_path;
  const double machine = physical_memory_bytes();
  if (machine > 0 && e.memory_bytes > kMemoryFraction * machine) {
    const bool gas_heavy =
        c.gas.enabled &&
        static_cast<double>(c.gas.cells_x) * c.gas.cells_y * kBytesPerGasCell > e.particles * 1e3;
    throw InputError(fmt::format(
        "{}: the run needs about {} of memory ({:.6g} particles{}), more than {:.0f} % of this "
        "machine's {}; allowed: at most {}. Lower {}",
        origin, format_bytes(e.memory_bytes), e.particles,
        c.gas.enabled ? fmt::format(", {} x {} gas cells", c.gas.cells_x, c.gas.cells_y) : "",
        100 * kMemoryFraction, format_bytes(machine), format_bytes(kMemoryFraction * machine),
        gas_heavy ? "gas.cells_x / gas.cells_y"
                  : (c.particles.random ? (c.particles.random->mass > 0 ? "particles.random.mass"
                                                                        : "particles.random.count")
                                        : "the number of particles")));
  }
  if (e.output_bytes > free_disk)
    throw InputError(fmt::format(
        "{}: the run would write about {} of results{}, but only {} are free where they go; "
        "raise simulation.output_interval (now {:.6g} s){}",
        origin, format_bytes(e.output_bytes),
        e.snapshot_bytes > 0 ? fmt::format(" ({} of VTK snapshots)", format_bytes(e.snapshot_bytes))
                             : "",
        format_bytes(free_disk), c.simulation.output_interval,
        e.snapshot_bytes > 0 ? " or write fewer snapshots" : ""));
}

}  // namespace fbvv::io
