// r-z solid-fraction maps of a [cone] run (solid_fraction_map.hpp).
#include "solver/sim/solid_fraction_map.hpp"

#include <fmt/core.h>

#include <cmath>

#include "results/metric_builders.hpp"
#include "solver/sim/gas_coupling.hpp"

namespace fbvv::sim {

results::Series solid_fraction_map(std::string name, const fluid::StaggeredGrid& grid,
                                   const fluid::GeometryMask& mask,
                                   const coupling::VoidageField& voidage) {
  results::Series s{std::move(name), {map_r_column, map_y_column, map_value_column}, {}};
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i) {
      const int c = grid.cell(i, j);
      if (!(mask.cell_fraction[c] > 0)) continue;  // outside the vessel
      s.rows.push_back({grid.x_center(i), grid.y_center(j), 1.0 - voidage.voidage[c]});
    }
  return s;
}

std::string solid_fraction_map_name(double velocity, coupling::RampBranch branch) {
  return fmt::format("solid_fraction_u{}_{}", velocity,
                     branch == coupling::RampBranch::up ? "up" : "down");
}

std::vector<std::size_t> evenly_spaced_indices(std::size_t n, std::size_t k) {
  std::vector<std::size_t> out;
  if (n == 0 || k == 0) return out;
  if (n <= k || k == 1) {
    for (std::size_t i = 0; i < (k == 1 ? 1 : n); ++i) out.push_back(i);
    return out;
  }
  for (std::size_t m = 0; m < k; ++m)
    out.push_back(static_cast<std::size_t>(
        std::llround(static_cast<double>(m) * static_cast<double>(n - 1) / (k - 1))));
  return out;
}

results::Series vessel_meridian(std::string name, const ConeGeometry& g) {
  const double y0 = g.base_height, yc = y0 + g.cone_height(), yt = y0 + g.column_height;
  return {std::move(name),
          {map_r_column, map_y_column},
          {{0, yt}, {0, y0}, {g.inlet_radius, y0}, {g.top_radius, yc}, {g.top_radius, yt}}};
}

SolidFractionMapRecorder::SolidFractionMapRecorder(const io::Case& c, const CoupledGas& gas)
    : gas_(&gas), geometry_(c.cone.geometry) {
  using io::SolidFractionMaps;
  if (!gas.cone()) return;  // maps of the r-z grid only
  mode_ = c.output.solid_fraction_maps;
  if (mode_ == SolidFractionMaps::automatic)
    mode_ = gas.ramp() ? SolidFractionMaps::ramp_levels : SolidFractionMaps::end;
  if (mode_ == SolidFractionMaps::ramp_levels && !gas.ramp()) mode_ = SolidFractionMaps::end;
}

SolidFractionMapRecorder::Map SolidFractionMapRecorder::map_now(std::string name,
                                                                std::string when) const {
  const auto& coupler = gas_->coupler();
  Map m{solid_fraction_map(std::move(name), gas_->grid(), coupler.mask(), coupler.voidage()), {}};
  m.caption = fmt::format("Solid fraction 1 - eps (azimuthal mean), {}, t = {:.4g} s", when,
                          coupler.time());
  return m;
}

void SolidFractionMapRecorder::after_step() {
  if (mode_ != io::SolidFractionMaps::ramp_levels) return;
  const coupling::VelocitySchedule& ramp = *gas_->ramp();
  const double t = gas_->coupler().time() - gas_->start_time();
  const double half_step = 0.5 * gas_->gas_time_step();
  while (next_level_ < ramp.level_count() &&
         t >= (next_level_ + 1) * ramp.level_duration() - half_step) {
    const int k = next_level_++;
    const double u = ramp.level_velocity(k);
    const coupling::RampBranch b = ramp.level_branch(k);
    maps_.push_back(map_now(
        solid_fraction_map_name(u, b),
        fmt::format("U = {} m/s, {} branch (end of ramp level {} of {})", u,
                    b == coupling::RampBranch::up ? "up" : "down", k + 1, ramp.level_count())));
  }
}

void SolidFractionMapRecorder::add_results(results::CaseResult& r) const {
  if (mode_ == io::SolidFractionMaps::none) return;
  std::vector<Map> maps = maps_;
  if (mode_ == io::SolidFractionMaps::end)
    maps.push_back(map_now("solid_fraction_end",
                           fmt::format("end of the run, U = {} m/s", gas_->inlet_velocity())));
  r.metrics.push_back(results::info(
      "solid_fraction_maps", static_cast<double>(maps.size()), "1",
      fmt::format("r-z solid-fraction maps written (series solid_fraction_*), at most {} plotted",
                  plotted_maps)));
  if (maps.empty()) return;  // the run ended before its first level did
  const std::string meridian = "solid_fraction_vessel";
  r.series.push_back(vessel_meridian(meridian, geometry_));
  for (std::size_t k : evenly_spaced_indices(maps.size(), plotted_maps)) {
    const Map& m = maps[k];
    r.plots.push_back({m.series.name,
                       m.caption,
                       "r [m] (distance from the axis)",
                       "y [m]",
                       false,
                       false,
                       {{m.series.name, map_r_column, map_y_column, "solid fraction", "map", "", "",
                         map_value_column},
                        {meridian, map_r_column, map_y_column, "vessel", "lines"}}});
  }
  for (auto& m : maps) r.series.push_back(std::move(m.series));
}

}  // namespace fbvv::sim
