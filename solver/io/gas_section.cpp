// [gas] table reader and checks (gas_section.hpp).
#include "solver/io/gas_section.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "common/error.hpp"

namespace fbvv::io {
namespace {

int read_count(TableReader& t, std::string_view key, int fallback, int minimum,
               std::string_view what) {
  const auto n = t.integer(key);
  if (!n) return fallback;
  if (*n < minimum || *n > 1000000)
    t.fail(key, fmt::format("found {}; allowed: {} in [{}, 1000000]", *n, what, minimum));
  return static_cast<int>(*n);
}

double positive(TableReader& t, std::string_view key, double value, std::string_view what) {
  if (!(value > 0)) t.fail(key, fmt::format("found {:.6g}; allowed: {} > 0", value, what));
  return value;
}

/// Smallest particle diameter the case can hold [m] (explicit list and insertion).
double smallest_diameter(const Case& c) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& p : c.particles.list) d = std::min(d, 2 * p.radius);
  if (const auto& r = c.particles.random) {
    switch (r->distribution) {
      case SizeDistribution::constant:
        d = std::min(d, r->diameter);
        break;
      case SizeDistribution::discrete:
      case SizeDistribution::weight_fractions:
        for (double x : r->class_diameters) d = std::min(d, x);
        break;
      default:
        d = std::min(d, r->diameter_min > 0 ? r->diameter_min : r->diameter);
    }
  }
  return d;
}

void read_inlet(TableReader t, GasSettings& g) {
  g.inlet.superficial_velocity = t.required_number(
      "superficial_velocity", "the superficial gas velocity U over the bottom face [m/s]");
  if (!(g.inlet.superficial_velocity >= 0)) t.fail("superficial_velocity", "must be >= 0 [m/s]");
  if (const auto cells = t.number_array("nozzle_cells")) {
    if (cells->empty()) t.fail("nozzle_cells", "is empty; omit it for a uniform inlet");
    std::set<int> seen;
    for (double x : *cells) {
      if (x != std::floor(x) || x < 0 || x >= g.cells_x)
        t.fail("nozzle_cells",
               fmt::format("holds {:.6g}; allowed: integer cell indices in [0, {}) along x", x,
                           g.cells_x));
      if (!seen.insert(static_cast<int>(x)).second)
        t.fail("nozzle_cells", fmt::format("lists cell {} twice", static_cast<int>(x)));
      g.inlet.nozzle_cells.push_back(static_cast<int>(x));
    }
  }
  t.finish();
}

void read_ramp(TableReader t, GasSettings& g) {
  g.ramp.enabled = true;
  const auto levels = t.number_array("levels");
  if (!levels || levels->size() < 2)
    t.missing("levels", "at least two superficial velocities [m/s], increasing");
  for (std::size_t k = 0; k < levels->size(); ++k)
    if (!((*levels)[k] >= 0) || (k > 0 && !((*levels)[k] > (*levels)[k - 1])))
      t.fail("levels", "must be >= 0 and strictly increasing [m/s]");
  g.ramp.levels = *levels;
  g.ramp.settling_time = t.required_number("settling_time", "time per level before averaging [s]");
  if (!(g.ramp.settling_time >= 0)) t.fail("settling_time", "must be >= 0 [s]");
  g.ramp.window = positive(t, "window", t.required_number("window", "averaging window [s]"),
                           "the averaging window per level [s]");
  t.finish();
}

/// gas.drag_scale: xi as a number, or "from_bond_number": xi(Bo_g) of S2 Fig. 2 from
/// cohesion.bond_number, evaluated (and its range [5, 50] checked) by
/// coupling::drag_scale_factor when the coupling is built.
void read_drag_scale(TableReader& t, const Case& c, GasSettings& g) {
  const TomlValue* v = t.find("drag_scale");
  if (v == nullptr || !v->is_string()) {
    g.drag_scale = positive(t, "drag_scale", t.number("drag_scale").value_or(g.drag_scale),
                            "the drag scale factor xi");
    return;
  }
  const std::string& text = v->as_string().str;
  if (text != "from_bond_number")
    t.fail_at(*v, t.key_path("drag_scale"),
              fmt::format("found \"{}\"; allowed: a number xi > 0, or \"from_bond_number\" "
                          "(xi(Bo_g) of S2 Fig. 2 from cohesion.bond_number)",
                          text));
  if (c.cohesion.model == CohesionModel::none || c.cohesion.bond_number < 0)
    t.fail_at(*v, t.key_path("drag_scale"),
              "\"from_bond_number\" takes xi from cohesion.bond_number, and the case has no "
              "Bond number: give [cohesion] model = \"van_der_waals\" with bond_number (the "
              "paper's Bo_g, 5 .. 50), or gas.drag_scale as a number");
  g.drag_scale_from_bond_number = true;
}

}  // namespace

double dense_bed_relaxation_time(double particle_density, double diameter, double viscosity) {
  const double eps = 0.4;
  return particle_density * eps * diameter * diameter / (150 * (1 - eps) * viscosity);
}

GasSettings read_gas(TableReader t, const Case& c) {
  GasSettings g;
  g.enabled = t.boolean("enabled").value_or(true);
  const auto cells = t.number_array("cells");
  if (!cells) t.missing("cells", "the grid size [nx, ny] over the domain's x and y");
  if (cells->size() != 2 || (*cells)[0] != std::floor((*cells)[0]) ||
      (*cells)[1] != std::floor((*cells)[1]) || (*cells)[0] < 2 || (*cells)[1] < 3 ||
      (*cells)[0] * (*cells)[1] > 4e6)
    t.fail("cells", "expected [nx, ny], integers, nx >= 2, ny >= 3, nx ny <= 4e6");
  g.cells_x = static_cast<int>((*cells)[0]);
  g.cells_y = static_cast<int>((*cells)[1]);
  g.density = positive(t, "density", t.required_number("density", "rho_g [kg/m^3]"),
                       "gas density rho_g [kg/m^3]");
  g.viscosity = positive(t, "viscosity", t.required_number("viscosity", "mu [Pa s]"),
                         "gas viscosity mu [Pa s]");
  g.viscous_stress = t.boolean("viscous_stress").value_or(g.viscous_stress);
  g.gravity = t.boolean("gravity").value_or(g.gravity);
  g.convection = t.choice("convection", {"upwind", "central"}, g.convection);
  g.side_walls = t.choice("side_walls", {"free_slip", "no_slip"}, g.side_walls);
  g.drag = t.choice("drag", {"kuwagi", "gidaspow"}, g.drag);
  g.switch_voidage = t.number("switch_voidage").value_or(g.switch_voidage);
  if (!(g.switch_voidage > 0 && g.switch_voidage <= 1))
    t.fail("switch_voidage", "allowed: the dense/dilute switch voidage in (0, 1]");
  if (g.drag == "gidaspow") {
    g.shape_factor = t.number("shape_factor").value_or(g.shape_factor);
    if (!(g.shape_factor > 0 && g.shape_factor <= 1))
      t.fail("shape_factor", "allowed: the sphericity phi in (0, 1]");
    read_drag_scale(t, c, g);
    g.drag_scale_multiplier =
        positive(t, "drag_scale_multiplier",
                 t.number("drag_scale_multiplier").value_or(g.drag_scale_multiplier),
                 "the multiplier c of the drag scale factor (the drag uses c xi)");
  } else {
    t.forbid("shape_factor", "drag = \"kuwagi\" does not use it (Gidaspow's phi)");
    t.forbid("drag_scale", "drag = \"kuwagi\" does not use it (Gidaspow's xi)");
    t.forbid("drag_scale_multiplier",
             "drag = \"kuwagi\" does not use it (it multiplies Gidaspow's xi)");
  }
  g.pressure_force =
      t.choice("pressure_force", {"k30_effective_buoyancy", "resolved_gradient", "none"},
               g.drag == "kuwagi" ? "k30_effective_buoyancy" : "resolved_gradient");
  if (g.pressure_force == "k30_effective_buoyancy" && g.drag != "kuwagi")
    t.fail("pressure_force",
           "\"k30_effective_buoyancy\" is Kuwagi's K30 and needs drag = \"kuwagi\"; use "
           "\"resolved_gradient\"");
  g.mapping = t.choice("mapping", {"cell_centre", "cloud_in_cell"}, g.mapping);
  g.voidage_conversion = t.choice("voidage_conversion", {"hoomans", "layer"}, g.voidage_conversion);
  g.depth = t.number("depth").value_or(0.0);
  if (!(g.depth >= 0)) t.fail("depth", "allowed: the layer/slab thickness [m] > 0, or 0 = auto");
  const int dim = c.simulation.dimension;
  if (dim == 3 && c.domain.periodic[2] && g.depth > 0)
    t.fail("depth", "a 3D slab's depth is the domain's z extent; omit the key");
  g.dem_substeps = read_count(t, "dem_substeps", g.dem_substeps, 1, "DEM steps per gas step");
  g.start_time = t.number("start_time").value_or(0.0);
  if (!(g.start_time >= 0 && g.start_time < c.simulation.end_time))
    t.fail("start_time", fmt::format("found {:.6g} s; allowed: 0 <= start_time < "
                                     "simulation.end_time = {:.6g} s (the particles settle "
                                     "without gas until then)",
                                     g.start_time, c.simulation.end_time));
  g.max_iterations =
      read_count(t, "max_iterations", g.max_iterations, 1, "SIMPLEC iterations per gas step");
  g.tolerance = positive(t, "tolerance", t.number("tolerance").value_or(g.tolerance),
                         "the momentum and mass residual tolerance");
  if (c.domain.periodic[0] || c.domain.periodic[1])
    t.fail("cells",
           "the gas grid has walls at x and an inlet/outlet in y: the domain must not be "
           "periodic in x or y");
  read_inlet(t.required_table("inlet", "the bottom-face inlet: superficial_velocity, nozzles"), g);
  if (auto r = t.table("ramp")) read_ramp(*r, g);
  {
    TableReader p = t.required_table("probe", "the pressure-drop probe heights y_low, y_high [m]");
    g.probe_low = p.required_number("y_low", "lower probe height [m]");
    g.probe_high = p.required_number("y_high", "upper probe height [m]");
    const double lo = c.domain.min.y(), hi = c.domain.max.y();
    const std::string range =
        fmt::format("need {:.6g} <= y_low < y_high <= {:.6g} (the domain in y) [m]", lo, hi);
    if (!(g.probe_low >= lo && g.probe_low < hi)) p.fail("y_low", range);
    if (!(g.probe_high <= hi && g.probe_high > g.probe_low)) p.fail("y_high", range);
    g.probe_interval = positive(p, "interval", p.number("interval").value_or(g.probe_interval),
                                "the time between Delta P(t) samples [s]");
    p.finish();
  }
  // Stability of the held particle forces over one gas step.
  // A coarse-grained parcel relaxes like its real particles (drag and mass both x l^3).
  const double d = smallest_diameter(c) / c.coarse_graining.factor;
  const double dt_gas = c.simulation.time_step * g.dem_substeps;
  if (std::isfinite(d) && c.material.density > 0) {
    const double tau = dense_bed_relaxation_time(c.material.density, d, g.viscosity);
    if (dt_gas > 0.2 * tau)
      t.fail("dem_substeps",
             fmt::format("gives a gas step {:.3g} s = time_step x dem_substeps above 0.2 of the "
                         "dense-bed drag relaxation time {:.3g} s of the smallest particle "
                         "(d = {:.3g} m): the particle forces held over the sub-steps would be "
                         "unstable; allowed: dem_substeps <= {}",
                         dt_gas, tau, d,
                         std::max(1, static_cast<int>(0.2 * tau / c.simulation.time_step))));
  }
  t.finish();
  return g;
}

}  // namespace fbvv::io
