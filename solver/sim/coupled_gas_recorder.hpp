// Records a coupled gas run for `fbvv run`: the bed pressure drop Delta P(t) at the
// probe (physics.md §3.3; Kuwagi 2000 Fig. 4a), its mean and fluctuation over the second
// half of the run against the bed weight per area, the gas solver's iteration counts,
// and, with a [gas.ramp], the per-level (U, Delta P) curves of both branches and the
// u_mf of physics.md §5 (solver/analysis/ums_extraction.hpp), the overshoot, the
// hysteresis between the branches, the bubbling onset u_mb from the level fluctuations
// (solver/analysis/ramp_hysteresis.hpp) and, with [cone], the bed height per level and
// the r-z solid-fraction maps (solid_fraction_map.hpp).
#pragma once
#include "results/results.hpp"
#include "solver/analysis/ums_extraction.hpp"
#include "solver/core/cone_geometry.hpp"
#include "solver/sim/gas_coupling.hpp"
#include "solver/sim/solid_fraction_map.hpp"

namespace fbvv::sim {

class CoupledGasRecorder {
 public:
  CoupledGasRecorder(const io::Case& c, dem::DemSystem& dem);
  /// One gas step (and its DEM sub-steps); samples Delta P.
  void step();
  double last_pressure_drop() const { return last_dp_; }
  /// Metrics, series and plots of the gas phase.
  void add_results(results::CaseResult& r) const;

 private:
  double bed_height() const;  ///< analysis/cone_bed_packing of the particles now [m]
  void add_ramp_hysteresis(const analysis::PressureCurve& up, const analysis::PressureCurve& down,
                           const std::vector<double>& sd_up, const std::vector<double>& h_up,
                           results::CaseResult& r) const;
  CoupledGas gas_;
  SolidFractionMapRecorder maps_;  ///< after gas_ (it reads the coupling's voidage)
  double end_time_;
  double probe_interval_;
  double next_sample_ = 0;
  double last_dp_ = 0;
  std::vector<double> times_, dps_;  ///< every gas step (statistics)
  results::Series series_;           ///< sampled every probe_interval
  long iterations_ = 0, unconverged_ = 0, steps_ = 0;
  /// Gas steps whose voidage map raised a cell to min_voidage, and the most cells raised
  /// in one step: parcels concentrated beyond what the cells can hold (cells too small).
  long clamped_steps_ = 0, clamped_cells_max_ = 0;
  // A cone's ramp: the bed height at the end of each level (its expansion).
  const dem::DemSystem* dem_ = nullptr;
  ConeGeometry cone_;
  double sector_fraction_ = 1;
  int level_ = 0;
  std::vector<double> level_bed_height_;  ///< [m], NaN until the level ended
};

}  // namespace fbvv::sim
