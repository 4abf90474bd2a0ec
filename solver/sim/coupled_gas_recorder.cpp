// Coupled gas run recorder (coupled_gas_recorder.hpp).
#include "solver/sim/coupled_gas_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "solver/analysis/ramp_hysteresis.hpp"
#include "solver/analysis/ums_extraction.hpp"
#include "solver/sim/bed_packing.hpp"

namespace fbvv::sim {

CoupledGasRecorder::CoupledGasRecorder(const io::Case& c, dem::DemSystem& dem)
    : gas_(c, dem),
      maps_(c, gas_),
      end_time_(c.simulation.end_time),
      probe_interval_(c.gas.probe_interval),
      series_{"pressure_drop",
              {"t [s]", "pressure_drop [Pa]", "inlet_velocity [m/s]", "weight_per_area [Pa]"},
              {}} {
  next_sample_ = gas_.coupler().time();
  if (c.cone.enabled && gas_.ramp() != nullptr) {
    dem_ = &dem;
    cone_ = c.cone.geometry;
    sector_fraction_ = c.cone.sector_angle_deg / 360.0;
    level_bed_height_.assign(gas_.ramp()->level_count(), NAN);
  }
}

double CoupledGasRecorder::bed_height() const {
  return bed_packing(cone_, sector_fraction_, dem_->particles()).height;
}

void CoupledGasRecorder::step() {
  // The bed height at the end of each ramp level: taken before the first step of the next.
  if (dem_ != nullptr && dem_->particles().size() > 0) {
    const int k = gas_.ramp()->level_at(gas_.coupler().time() - gas_.start_time());
    if (k != level_) {
      level_bed_height_[level_] = bed_height();
      level_ = k;
    }
  }
  const auto report = gas_.step();
  ++steps_;
  iterations_ += report.iterations;
  if (!report.converged) ++unconverged_;
  const long clamped = gas_.coupler().voidage().clamped_cells;
  if (clamped > 0) ++clamped_steps_;
  clamped_cells_max_ = std::max(clamped_cells_max_, clamped);
  last_dp_ = gas_.pressure_drop();
  maps_.after_step();
  const double t = gas_.coupler().time();
  times_.push_back(t);
  dps_.push_back(last_dp_);
  if (t >= next_sample_ - 1e-12) {
    series_.rows.push_back({t, last_dp_, gas_.inlet_velocity(), gas_.weight_per_area()});
    while (next_sample_ <= t + 1e-12) next_sample_ += probe_interval_;
  }
}

void CoupledGasRecorder::add_results(results::CaseResult& r) const {
  using results::info;
  const double wa = gas_.weight_per_area();
  r.metrics.push_back(info(
      "bed_weight_per_area", wa, "Pa",
      gas_.cone() ? "sum m g / (distributor area of the sector, " +
                        std::to_string(gas_.cross_section()) + " m^2)"
                  : "sum m g / (width x depth), depth " + std::to_string(gas_.depth()) + " m"));
  r.metrics.push_back(info("gas_time_step", gas_.gas_time_step(), "s", "dt_DEM x dem_substeps"));
  r.metrics.push_back(info("gas_iterations_mean", steps_ ? double(iterations_) / steps_ : 0.0, "1",
                           "SIMPLEC iterations per gas step"));
  r.metrics.push_back(info("gas_steps_unconverged", double(unconverged_), "1",
                           "gas steps that ended at max_iterations"));
  r.metrics.push_back(info("voidage_clamped_step_fraction",
                           steps_ ? double(clamped_steps_) / steps_ : 0.0, "1",
                           "share of gas steps whose particle-to-cell map raised a cell to "
                           "the minimum voidage, 0.1 (volume not conserved there)"));
  r.metrics.push_back(info("voidage_clamped_cells_max", double(clamped_cells_max_), "1",
                           "most cells raised to the minimum voidage in one gas step"));
  // Second half of the run: mean and standard deviation of Delta P.
  const double t_half = times_.empty() ? 0 : 0.5 * (times_.front() + times_.back());
  double sum = 0, sq = 0;
  int n = 0;
  for (std::size_t k = 0; k < times_.size(); ++k)
    if (times_[k] >= t_half) {
      sum += dps_[k];
      sq += dps_[k] * dps_[k];
      ++n;
    }
  const double mean = n ? sum / n : NAN;
  const double sd = n > 1 ? std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1))) : NAN;
  r.metrics.push_back(info("mean_pressure_drop", mean, "Pa",
                           "bed pressure drop at the probe, mean over the second half of the run"));
  r.metrics.push_back(info("pressure_drop_std", sd, "Pa",
                           "standard deviation of Delta P over the second half of the run"));
  r.metrics.push_back(info("mean_pressure_drop_over_weight", mean / wa, "1",
                           "mean Delta P / (W / A): 1 for a fluidized bed with the probe spanning "
                           "the whole bed"));
  r.series.push_back(series_);
  r.plots.push_back(
      {"pressure_drop",
       "Bed pressure drop vs time",
       "t [s]",
       "Delta P [Pa]",
       false,
       false,
       {{"pressure_drop", "t [s]", "pressure_drop [Pa]", "Delta P at the probe", "lines"},
        {"pressure_drop", "t [s]", "weight_per_area [Pa]", "bed weight / area", "lines"}}});
  maps_.add_results(r);
  const auto* ramp = gas_.ramp();
  if (ramp == nullptr) return;
  analysis::PressureCurve up, down;
  gas_.ramp_averages()->branch(coupling::RampBranch::up, up.velocity, up.pressure_drop);
  gas_.ramp_averages()->branch(coupling::RampBranch::down, down.velocity, down.pressure_drop);
  const auto* avg = gas_.ramp_averages();
  const std::vector<double> sd_up = avg->branch_stddev(coupling::RampBranch::up);
  const std::vector<double> sd_down = avg->branch_stddev(coupling::RampBranch::down);
  // The bed height at each level's end, by branch (the top level belongs to both).
  std::vector<double> h_up, h_down;
  if (!level_bed_height_.empty()) {
    std::vector<double> hb = level_bed_height_;
    if (std::isnan(hb.back()) && dem_->particles().size() > 0) hb.back() = bed_height();
    const int n = static_cast<int>(hb.size()), top = (n - 1) / 2;
    for (int k = 0; k <= top; ++k) h_up.push_back(hb[k]);
    for (int k = top; k < n; ++k) h_down.push_back(hb[k]);
  }
  results::Series curve{"ramp_curve",
                        {"U [m/s]", "dP up [Pa]", "dP down [Pa]", "W/A [Pa]", "sd up [Pa]",
                         "sd down [Pa]", "bed height up [m]", "bed height down [m]"},
                        {}};
  for (std::size_t k = 0; k < up.velocity.size(); ++k) {
    double dn = NAN, sdn = NAN, hdn = NAN;  // the down branch at the same level velocity
    for (std::size_t m = 0; m < down.velocity.size(); ++m)
      if (down.velocity[m] == up.velocity[k]) {
        dn = down.pressure_drop[m];
        sdn = sd_down[m];
        if (m < h_down.size()) hdn = h_down[m];
      }
    curve.rows.push_back({up.velocity[k], up.pressure_drop[k], dn, wa, sd_up[k], sdn,
                          k < h_up.size() ? h_up[k] : NAN, hdn});
  }
  r.series.push_back(std::move(curve));
  r.plots.push_back(
      {"ramp_curve",
       "Velocity ramp: bed pressure drop vs superficial velocity",
       "superficial velocity U [m/s]",
       "Delta P [Pa]",
       false,
       false,
       {{"ramp_curve", "U [m/s]", "dP up [Pa]", "fluidization (up)", "linespoints"},
        {"ramp_curve", "U [m/s]", "dP down [Pa]", "defluidization (down)", "linespoints"},
        {"ramp_curve", "U [m/s]", "W/A [Pa]", "bed weight / area", "lines"}}});
  // The ramp may end before its last level (end_time): extract only from full branches.
  // Complete once the run reached the ramp's end to within half a gas step (an end_time
  // equal to the ramp length is complete; time is step x dt, exact to rounding).
  const bool complete = gas_.coupler().time() - gas_.start_time() >=
                        ramp->total_duration() - 0.5 * gas_.gas_time_step();
  if (!complete) {
    r.metrics.push_back(info("ramp_complete", 0, "1",
                             "end_time is shorter than the ramp: no onset velocity extracted"));
    return;
  }
  // A cone's bed spouts: the same extraction names u_ms (minimum spouting velocity).
  const std::string u = gas_.cone() ? "u_ms" : "u_mf";
  try {
    const auto defl = analysis::extract_defluidization(down);
    const auto peak = analysis::extract_fluidization_peak(up);
    r.metrics.push_back(info(u + "_defluidization", defl.u_ms, "m/s",
                             "defluidization branch: fixed-bed line meets the plateau (§5)"));
    r.metrics.push_back(info(u + "_fluidization_peak", peak.u_peak, "m/s",
                             "fluidization branch: velocity of the pressure peak"));
    r.metrics.push_back(info("plateau_over_weight", defl.plateau / wa, "1",
                             "defluidization plateau Delta P / (W / A)"));
    r.metrics.push_back(info("pressure_overshoot", analysis::pressure_overshoot(peak, defl), "1",
                             "fluidization peak Delta P / defluidization plateau - 1"));
  } catch (const InputError& e) {
    // A curve without a fixed-bed part or plateau: say so as a metric, do not fail the run.
    r.metrics.push_back(
        info(u + "_extracted", 0, "1", u + " not extracted: " + std::string(e.what())));
  }
  add_ramp_hysteresis(up, down, sd_up, h_up, r);
}

/// Hysteresis area, bubbling onset and bed expansion of a complete ramp.
void CoupledGasRecorder::add_ramp_hysteresis(const analysis::PressureCurve& up,
                                             const analysis::PressureCurve& down,
                                             const std::vector<double>& sd_up,
                                             const std::vector<double>& h_up,
                                             results::CaseResult& r) const {
  using results::info;
  const double wa = gas_.weight_per_area();
  const double span = up.velocity.back() - up.velocity.front();
  try {
    const double area = analysis::hysteresis_area(up, down);
    r.metrics.push_back(info("hysteresis_area", area, "Pa m/s",
                             "integral of (dP up - dP down) du over the ramp's velocities"));
    r.metrics.push_back(info("hysteresis_area_over_weight", area / (wa * span), "1",
                             "hysteresis area / ((W / A) x the ramp's velocity span)"));
  } catch (const InputError& e) {
    r.metrics.push_back(info("hysteresis_extracted", 0, "1", e.what()));
  }
  // u_mb: the fluctuation reaches 5 % of W/A (docs/decisions.md, "u_mb").
  std::vector<double> sd = sd_up;
  bool finite = true;
  for (double x : sd) finite = finite && std::isfinite(x);
  if (finite) {
    const auto umb = analysis::bubbling_onset(up.velocity, sd, 0.05 * wa);
    r.metrics.push_back(
        info(gas_.cone() ? "u_mb" : "u_mb_fluctuation", umb ? *umb : NAN, "m/s",
             umb ? "fluidization branch: the level's Delta P standard deviation "
                   "reaches 5 % of W / A"
                 : "no level of the fluidization branch fluctuates by 5 % of W / A"));
  }
  if (!h_up.empty() && std::isfinite(h_up.front()) && h_up.front() > 0) {
    double hmax = 0;
    for (double h : h_up)
      if (std::isfinite(h)) hmax = std::max(hmax, h);
    r.metrics.push_back(info("bed_expansion_max", hmax / h_up.front(), "1",
                             "largest bed height at a level's end on the fluidization branch / "
                             "that at the first level's end"));
  }
}

}  // namespace fbvv::sim
