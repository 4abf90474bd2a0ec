// r-z solid-fraction maps of a [cone] run (S2 Figs. 6 and 9: the bed at chosen inlet
// velocities of the ramp). The map is the azimuthally averaged solid fraction 1 - eps_c
// of every gas cell open to the vessel, eps_c the coupling's own voidage
// (coupling/voidage_mapping.hpp; S2 Table 2 Eq. 3):
//
//   1 - eps_c = sum_i w_ic V_p,i / (Theta theta_c V_c),
//
// the particle volume mapped into the annular cut cell (weights w_ic of the case's
// gas.mapping kernel) over the cell's open volume in the sector Theta (theta_c its open
// fraction, V_c = r_c dr dz per radian). It is the voidage the gas solves with, so it is
// kept >= min_voidage = 0.1: an overpacked cell shows 0.9. Cells outside the vessel
// (theta_c = 0) have no row. Taken at the end of every level of a [gas.ramp] (the
// voidage of the level's last gas step, mapped from the particles at that step's start)
// or at the end of the run (output.solid_fraction_maps; docs/metrics.md, "Solid-fraction
// maps").
#pragma once
#include <string>
#include <vector>

#include "results/results.hpp"
#include "solver/core/cone_geometry.hpp"
#include "solver/coupling/velocity_schedule.hpp"
#include "solver/coupling/voidage_mapping.hpp"
#include "solver/fluid/geometry_mask.hpp"
#include "solver/fluid/staggered_grid.hpp"
#include "solver/io/case.hpp"

namespace fbvv::sim {

class CoupledGas;

/// Column names of a map series: the cell centre and its solid fraction.
inline constexpr const char* map_r_column = "r [m]";
inline constexpr const char* map_y_column = "y [m]";
inline constexpr const char* map_value_column = "solid_fraction [1]";

/// The map `name`: one row (r_c [m], y_c [m], 1 - eps_c [1]) per cell with open fraction
/// > 0, in cell order (r fastest).
results::Series solid_fraction_map(std::string name, const fluid::StaggeredGrid& grid,
                                   const fluid::GeometryMask& mask,
                                   const coupling::VoidageField& voidage);

/// Series name of the map at the end of a ramp level: "solid_fraction_u<U>_<up|down>",
/// U the level's velocity [m/s] as the shortest decimal that reads back exactly (the
/// case file's own digits), e.g. "solid_fraction_u0.012_up".
std::string solid_fraction_map_name(double velocity, coupling::RampBranch branch);

/// `k` of the indices 0 .. n-1, spread evenly with the first and the last included
/// (all n when n <= k).
std::vector<std::size_t> evenly_spaced_indices(std::size_t n, std::size_t k);

/// The vessel's meridian in the r-y plane, columns "r [m]", "y [m]": the axis, the
/// distributor, the cone wall, the column wall up to the top.
results::Series vessel_meridian(std::string name, const ConeGeometry& g);

/// Takes the maps of one coupled [cone] run (the mode output.solid_fraction_maps; none
/// for a planar gas run) and adds them to its results.
class SolidFractionMapRecorder {
 public:
  /// Keeps a reference to `gas`, which must outlive the recorder.
  SolidFractionMapRecorder(const io::Case& c, const CoupledGas& gas);
  /// After each gas step: the maps of the ramp levels that ended with it (a level ends
  /// once the time since the gas start reaches (k + 1) T to within half a gas step).
  void after_step();
  /// Every map as a series (with the "end" mode, the map of now), the vessel meridian,
  /// an info metric of the count, and figures of at most plotted_maps of them chosen
  /// evenly over the levels.
  void add_results(results::CaseResult& r) const;

  static constexpr std::size_t plotted_maps = 4;
  std::size_t map_count() const { return maps_.size(); }

 private:
  struct Map {
    results::Series series;
    std::string caption;
  };
  Map map_now(std::string name, std::string when) const;

  const CoupledGas* gas_;
  io::SolidFractionMaps mode_ = io::SolidFractionMaps::none;
  ConeGeometry geometry_;
  int next_level_ = 0;
  std::vector<Map> maps_;
};

}  // namespace fbvv::sim
