// Coupled gas phase of a case (gas_coupling.hpp).
#include "solver/sim/gas_coupling.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <numbers>

#include "common/error.hpp"
#include "solver/coupling/cone_gas_domain.hpp"
#include "solver/coupling/drag_scale_factor.hpp"
#include "solver/coupling/voidage_2d_to_3d.hpp"
#include "solver/fluid/cut_wall_shear.hpp"
#include "solver/fluid/geometry_mask.hpp"

namespace fbvv::sim {
namespace {

/// Layer or slab thickness the gas grid's unit depth stands for [m].
double coupling_depth(const io::Case& c, const dem::DemSystem& dem) {
  if (c.gas.depth > 0) return c.gas.depth;
  if (c.simulation.dimension == 3) return c.domain.max.z() - c.domain.min.z();
  // 2D layer: the mean particle diameter.
  const auto& p = dem.particles();
  if (p.size() == 0) throw InputError("gas.depth: no particles to take the layer thickness from");
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) sum += 2 * p.radius[i];
  return sum / static_cast<double>(p.size());
}

/// Checks of a coupled case in a cone (InputError naming the key).
void check_cone_case(const io::Case& c) {
  const ConeGeometry& g = c.cone.geometry;
  if (c.simulation.dimension != 3)
    throw InputError(
        "simulation.dimension: a [cone] case couples 3D particles to the "
        "axisymmetric gas (dimension = 3)");
  const Vec3& gr = c.simulation.gravity;
  if (gr.x() != 0 || gr.z() != 0)
    throw InputError(
        "simulation.gravity: with [cone] gravity must point along the vessel axis "
        "(-y): x and z components 0");
  if (!c.gas.inlet.nozzle_cells.empty())
    throw InputError(
        "gas.inlet.nozzles: not available with [cone] (the inlet is the "
        "distributor disc r < inlet radius)");
  if (c.gas.depth > 0)
    throw InputError(
        "gas.depth: not used with [cone] (the gas grid is per radian; the sector "
        "angle cone.sector_angle stands for the depth)");
  if (!(c.cone.sector_angle_deg > 0 && c.cone.sector_angle_deg <= 360))
    throw InputError("cone.sector_angle: must lie in (0, 360] deg");
  // The DEM box must contain the vessel (the full cone: the disc of radius R_o about the
  // axis; a sector: the axis, with R_o of room from it in x or z).
  const Vec3 &lo = c.domain.min, &hi = c.domain.max;
  const double ro = g.top_radius, y0 = g.base_height, y1 = g.base_height + g.column_height;
  const double tol = 1e-12 * std::max(ro, g.column_height);
  bool contains = lo.y() <= y0 + tol && hi.y() >= y1 - tol;
  if (c.cone.sector_angle_deg >= 360) {
    contains = contains && lo.x() <= -ro + tol && hi.x() >= ro - tol && lo.z() <= -ro + tol &&
               hi.z() >= ro - tol;
  } else {
    const bool axis_inside = lo.x() <= tol && hi.x() >= -tol && lo.z() <= tol && hi.z() >= -tol;
    const double reach = std::max({-lo.x(), hi.x(), -lo.z(), hi.z()});
    contains = contains && axis_inside && reach >= ro - tol;
  }
  if (!contains)
    throw InputError(fmt::format(
        "domain: the box [{}, {}, {}] - [{}, {}, {}] m must contain the cone vessel (y from the "
        "distributor {} to the column top {} m; {} of radius {} m about the axis x = z = 0)",
        lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), y0, y1,
        c.cone.sector_angle_deg >= 360 ? "the disc" : "the sector", ro));
  if (!(c.gas.probe_high > y0 && c.gas.probe_high <= y1 + tol))
    throw InputError(
        fmt::format("gas.probe.y_high: with [cone] the probe runs from the "
                    "distributor (y = {} m) up to y_high, which must lie in ({}, {}] m",
                    y0, y0, y1));
}

/// With cell-centre mapping a particle puts its whole volume into the cell holding its
/// centre; the axis column's cells are the smallest of an r-z grid (Theta dr^2 dz / 2), and
/// a particle larger than half of one would clamp the voidage there and blow the gas up.
void check_axis_cells(const io::Case& c, const dem::DemSystem& dem) {
  if (c.gas.mapping != "cell_centre") return;
  const auto& p = dem.particles();
  double r_max = 0;
  for (std::size_t i = 0; i < p.size(); ++i) r_max = std::max(r_max, p.radius[i]);
  const ConeGeometry& g = c.cone.geometry;
  const double dr = g.top_radius / c.gas.cells_x, dz = g.column_height / c.gas.cells_y;
  const double theta = c.cone.sector_angle_deg * std::numbers::pi / 180;
  const double axis_cell = 0.5 * theta * dr * dr * dz;
  const double v_max = 4.0 / 3.0 * std::numbers::pi * r_max * r_max * r_max;
  if (v_max > 0.5 * axis_cell)
    throw InputError(fmt::format(
        "gas.mapping: \"cell_centre\" with particles of up to {:.3g} m^3 ({:.3g} m radius) "
        "and gas cells next to the axis of {:.3g} m^3 (the sector's share of a {:.3g} m x "
        "{:.3g} m cell): a particle there would fill more than half of its cell and clamp the "
        "voidage; use mapping = \"cloud_in_cell\" or fewer radial cells (gas.cells)",
        v_max, r_max, axis_cell, dr, dz));
}

}  // namespace

CoupledGas::CoupledGas(const io::Case& c, dem::DemSystem& dem) : settings_(c.gas) {
  const io::GasSettings& g = settings_;
  cone_ = c.cone.enabled;
  const bool no_slip = g.side_walls == "no_slip";
  fluid::CutWallShear shear;
  if (cone_) {
    check_cone_case(c);
    check_axis_cells(c, dem);
    const coupling::ConeGasDomain dom =
        coupling::cone_gas_domain(c.cone.geometry, g.cells_x, g.cells_y);
    grid_ = std::make_unique<fluid::StaggeredGrid>(dom.grid);
    mask_ = std::make_unique<fluid::GeometryMask>(fluid::profile_mask(*grid_, dom.wall));
    bc_.emplace(coupling::cone_boundary_conditions(*grid_, 0.0, no_slip));
    shear = no_slip ? fluid::cut_wall_shear(*grid_, dom.wall) : fluid::no_cut_wall_shear(*grid_);
  } else {
    grid_ = std::make_unique<fluid::StaggeredGrid>(
        fluid::GridSpec{g.cells_x, g.cells_y, c.domain.min.x(), c.domain.max.x(), c.domain.min.y(),
                        c.domain.max.y()});
    mask_ = std::make_unique<fluid::GeometryMask>(fluid::open_mask(*grid_));
    bc_.emplace(*grid_);
    const auto wall =
        no_slip ? fluid::BoundaryKind::no_slip_wall : fluid::BoundaryKind::free_slip_wall;
    bc_->wall(fluid::Side::west, wall).wall(fluid::Side::east, wall);
    bc_->pressure_outlet(fluid::Side::north, 0.0);
    shear = fluid::no_cut_wall_shear(*grid_);
  }
  fluid::GasPhysics physics;
  physics.convection = true;
  physics.scheme = g.convection == "central" ? fluid::ConvectionScheme::central
                                             : fluid::ConvectionScheme::upwind;
  physics.viscous_stress = g.viscous_stress;
  physics.gravity = g.gravity;
  physics.gravity_x = c.simulation.gravity.x();
  physics.gravity_y = c.simulation.gravity.y();
  physics.cut_walls_no_slip = cone_ && no_slip;
  fluid::SimpleSettings simple;  // SIMPLEC, as the coupled verification cases
  simple.consistent = true;
  simple.pressure_relaxation = 1.0;
  simple.velocity_relaxation = 0.9;
  simple.max_iterations = g.max_iterations;
  simple.momentum_tolerance = g.tolerance;
  simple.mass_tolerance = g.tolerance;
  // The initial inlet: the constant velocity, or the ramp's first level.
  if (g.ramp.enabled) {
    ramp_ = coupling::VelocitySchedule::stepped_ramp(g.ramp.levels, g.ramp.settling_time,
                                                     g.ramp.window);
    averager_ = std::make_unique<coupling::LevelAverager>(*ramp_);
  }
  const double u0 = ramp_ ? ramp_->level_velocity(0) : g.inlet.superficial_velocity;
  set_inlet(u0);
  gas_ = std::make_unique<fluid::GasSolver>(*grid_, *mask_, std::move(shear), *bc_,
                                            fluid::GasProperties{g.density, g.viscosity}, physics,
                                            simple);
  coupling::CouplerSettings cs;
  cs.dem_substeps = g.dem_substeps;
  cs.law = coupling::drag_law_from_string(g.drag, "gas.drag");
  cs.kuwagi = {g.viscosity, g.density, g.switch_voidage};
  cs.gidaspow.viscosity = g.viscosity;
  cs.gidaspow.density = g.density;
  cs.gidaspow.shape_factor = g.shape_factor;
  cs.gidaspow.drag_scale =
      g.drag_scale_multiplier * (g.drag_scale_from_bond_number
                                     ? coupling::drag_scale_factor(c.cohesion.bond_number)
                                     : g.drag_scale);
  cs.gidaspow.switch_voidage = g.switch_voidage;
  cs.pressure_force =
      coupling::particle_pressure_force_from_string(g.pressure_force, "gas.pressure_force");
  cs.kernel = coupling::mapping_kernel_from_string(g.mapping, "gas.mapping");
  cs.voidage.dimension = c.simulation.dimension;
  depth_ = cone_ ? c.cone.sector_angle_deg * std::numbers::pi / 180.0 : coupling_depth(c, dem);
  cs.voidage.depth = depth_;
  cs.voidage.conversion =
      coupling::voidage_conversion_from_string(g.voidage_conversion, "gas.voidage_conversion");
  cs.coarse_graining = c.coarse_graining.factor;
  coupler_ = std::make_unique<coupling::CfdDemCoupler>(*gas_, *mask_, dem, cs);
  // With [cone] the probe references the distributor (the inlet face; the probe
  // extrapolates the pressure in the half cell next to it).
  probe_ = std::make_unique<coupling::PressureDropProbe>(
      *grid_, cone_ ? c.cone.geometry.base_height : g.probe_low, g.probe_high);
  double weight = 0;
  const auto& p = dem.particles();
  for (std::size_t i = 0; i < p.size(); ++i) weight += p.mass[i] * c.simulation.gravity.norm();
  const double r_in = c.cone.geometry.inlet_radius;
  area_ = cone_ ? depth_ * r_in * r_in / 2  // the distributor disc of the sector
                : (c.domain.max.x() - c.domain.min.x()) * depth_;
  weight_per_area_ = weight / area_;
  start_time_ = dem.time();
  level_ = 0;
}

void CoupledGas::set_inlet(double u) {
  if (u == inlet_velocity_) return;
  const auto& g = settings_;
  if (cone_ || g.inlet.nozzle_cells.empty()) {
    bc_->uniform_inlet(fluid::Side::south, u);
  } else {
    // The nozzles carry the whole flow of the superficial velocity u.
    const double jet = fluid::nozzle_jet_speed(*grid_, fluid::Side::south, g.inlet.nozzle_cells, u);
    bc_->wall(fluid::Side::south, fluid::BoundaryKind::no_slip_wall);
    bc_->nozzle_inlet(fluid::Side::south, g.inlet.nozzle_cells, jet);
  }
  if (gas_) gas_->set_boundary_values(*bc_);
  inlet_velocity_ = u;
}

fluid::SimpleReport CoupledGas::step() {
  const double t = coupler_->time() - start_time_;
  if (ramp_) {
    const int k = ramp_->level_at(t);
    if (k != level_) {
      level_ = k;
      set_inlet(ramp_->level_velocity(k));
    }
  }
  fluid::SimpleReport report;
  try {
    report = coupler_->step();
  } catch (const ParticleDivergence&) {
    throw;  // the particles, not the gas
  } catch (const NumericalError& e) {
    throw NumericalError(
        fmt::format("coupled gas step at t = {:.6g} s: {} (the gas diverged; a shorter gas step, "
                    "gas.dem_substeps, or gas.convection = \"upwind\" damps it)",
                    coupler_->time(), e.what()));
  }
  if (averager_) averager_->add(t, pressure_drop());
  return report;
}

double CoupledGas::pressure_drop() const {
  return probe_->measure(*mask_, gas_->pressure());
}

}  // namespace fbvv::sim
