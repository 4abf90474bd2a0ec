// The coupled gas phase of a case with a [gas] table (docs/case-format.md, "Gas";
// docs/coupling.md): builds the gas grid, its boundary conditions, the SIMPLEC gas
// solver, the CFD-DEM coupler around a DEM system, the bed pressure-drop probe and the
// inlet schedule (constant, or a stepped ramp up and down with per-level averages).
//  planar   the grid over the domain's x-y extent; uniform or nozzle inlet on the bottom
//           face, pressure outlet on the top, free- or no-slip side walls.
//  [cone]   (Case::cone.enabled; docs/coupling.md, "Axisymmetric coupling") the
//           axisymmetric r-z grid r in [0, R_o], y from the distributor to the column
//           top (gas.cells = [radial, axial]) masked to the vessel of ConeGeometry
//           (frustum, then cylinder; coupling/cone_gas_domain.hpp); the inlet over the
//           distributor disc r < R_i at the superficial velocity U_in, the outlet at the
//           top, the cut walls and the cylinder free-slip unless gas.side_walls =
//           "no_slip", the axis the symmetry line; the particle domain's sector angle is
//           the coupling depth; the Delta P probe runs from the distributor to
//           gas.probe.y_high; the weight per area is over the distributor disc.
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
  /// Bed weight per cross-section, sum m g / area [Pa] (area: width x depth, or the
  /// distributor disc of the sector with [cone]).
  double weight_per_area() const { return weight_per_area_; }
  /// Cross-section of weight_per_area [m^2].
  double cross_section() const { return area_; }
  /// Slab or layer thickness [m], or the sector angle [rad] with [cone].
  double depth() const { return depth_; }
  bool cone() const { return cone_; }
  /// Time the gas was switched on (the ramp's and the probe's zero) [s].
  double start_time() const { return start_time_; }
  const coupling::CfdDemCoupler& coupler() const { return *coupler_; }
  const fluid::GasSolver& gas_solver() const { return *gas_; }
  const fluid::StaggeredGrid& grid() const { return *grid_; }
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
  double start_time_ = 0, inlet_velocity_ = -1, weight_per_area_ = 0, depth_ = 0, area_ = 0;
  bool cone_ = false;
  int level_ = -1;
};

}  // namespace fbvv::sim
