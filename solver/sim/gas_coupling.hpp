// The coupled gas phase of a case with a [gas] table (docs/case-format.md, "Gas";
// docs/coupling.md): builds the planar gas grid over the domain's x-y extent, its
// boundary conditions (uniform or nozzle inlet on the bottom face, pressure outlet on
// the top, free- or no-slip side walls), the SIMPLEC gas solver, the CFD-DEM coupler
// around a DEM system, the bed pressure-drop probe and the inlet schedule (constant,
// or a stepped ramp up and down with per-level averages).
#pragma once
#include <memory>
#include <optional>

#include "solver/coupling/cfd_dem_coupler.hpp"
#include "solver/coupling/pressure_drop_probe.hpp"
#include "solver/coupling/velocity_schedule.hpp"
#include "solver/dem/dem_system.hpp"
#include "solver/io/case.hpp"

namespace fbvv::sim {

class CoupledGas {
 public:
  /// Keeps a reference to `dem`, which must outlive this object. Throws InputError.
  CoupledGas(const io::Case& c, dem::DemSystem& dem);
  CoupledGas(const CoupledGas&) = delete;
  CoupledGas& operator=(const CoupledGas&) = delete;

  /// One gas step and its DEM sub-steps, the inlet set from the schedule first.
  fluid::SimpleReport step();
  double gas_time_step() const { return coupler_->gas_time_step(); }
  /// Bed pressure drop between the probe heights [Pa].
  double pressure_drop() const;
  /// Inlet superficial velocity in force [m/s].
  double inlet_velocity() const { return inlet_velocity_; }
  /// Bed weight per cross-section, sum m g / (width depth) [Pa].
  double weight_per_area() const { return weight_per_area_; }
  double depth() const { return depth_; }
  const coupling::CfdDemCoupler& coupler() const { return *coupler_; }
  /// The ramp's schedule and its per-level averages of the pressure drop, if a ramp.
  const coupling::VelocitySchedule* ramp() const { return ramp_ ? &*ramp_ : nullptr; }
  const coupling::LevelAverager* ramp_averages() const { return averager_.get(); }

 private:
  void set_inlet(double u);

  const io::GasSettings settings_;
  std::unique_ptr<fluid::StaggeredGrid> grid_;
  std::unique_ptr<fluid::GasSolver> gas_;
  std::unique_ptr<coupling::CfdDemCoupler> coupler_;
  std::unique_ptr<coupling::PressureDropProbe> probe_;
  std::optional<coupling::VelocitySchedule> ramp_;
  std::unique_ptr<coupling::LevelAverager> averager_;
  std::optional<fluid::BoundaryConditions> bc_;
  std::unique_ptr<fluid::GeometryMask> mask_;
  double start_time_ = 0, inlet_velocity_ = -1, weight_per_area_ = 0, depth_ = 0;
  int level_ = -1;
};

}  // namespace fbvv::sim
