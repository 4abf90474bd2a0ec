// cone-weight: a cohesionless bed fluidized well above its onset in a cone (issue
// "Conical spouted bed", item 4): where the bed's weight goes. The whole coupled
// pipeline of a case file runs: [cone] walls (distributor, frustum, lid), random
// insertion inside them, the axisymmetric r-z gas (sim/gas_coupling), Gidaspow drag
// with the resolved pressure-gradient force.
//
// Two balances, time-averaged over 0.3 s after 0.2 s of start-up:
// 1. The particles' momentum (the mean of d(sum m v)/dt vanishes):
//      sum_i F_fluid,y,i + F_walls,y = W,
//    F_walls,y the vertical force of the vessel's DEM walls on the particles, W the bed
//    weight. Exact in the mean; what remains is the change of the bed's momentum over
//    the window (its fluctuations), here a few 1e-3: tolerance 2 % (plan).
// 2. The gas's momentum over the vessel (steady in the mean; gauge pressures, the
//    outlet at 0):
//      sum_i F_fluid,y,i = Delta P A_in + F_gas-wall,y + (M_in - M_out),
//    Delta P the probe's pressure drop from the distributor (extrapolated) to the outlet,
//    F_gas-wall,y = sum_cells p_c (A_top - A_bottom) the vertical push of the gas pressure
//    on the inclined wall (A the open areas of the cell's horizontal faces: the wall's
//    horizontal projection within the cell; > 0 in a widening cone), M the gas momentum
//    fluxes through the inlet and the outlet. Combined with 1:
//      Delta P A_in + F_walls,y + F_gas-wall,y + (M_in - M_out) = W,
//    so Delta P A_in < W: the walls carry the rest, the inclined wall through the
//    particles resting on it and through the gas pressure on it. Tolerance 2 %: the
//    cell-centred pressure on the cut wall (the control-volume form differs by ~1 %,
//    packed-cone) and the gas's viscous stress on the wall, not in the balance.
// Every term is reported; the gas weight is off (gas.gravity = false).
#include <fmt/core.h>

#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"
#include "solver/sim/gas_coupling.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using constants::pi;

// 700 glass spheres of 1 mm in a cone of 1 cm inlet, 30 deg, closed 5 cm above the
// distributor; air at 1.2 m/s at the inlet (about twice the semi-analytic onset).
const char* const kCase = R"(name = "cone-weight"
[simulation]
dimension = 3
time_step = 4e-6
end_time = 0.5
gravity = [0.0, -9.81, 0.0]
seed = 11
threads = 2
[domain]
min = [-0.01, 0.0, -0.01]
max = [0.01, 0.05, 0.01]
[cone]
inlet_diameter = 0.01
top_diameter = 0.02
included_angle_deg = 30
column_height = 0.05
lid = true
[material]
density = 2500.0
youngs_modulus = 1e7
poisson_ratio = 0.3
[contact]
model = "hertz_mindlin"
restitution = 0.9
friction = 0.3
reference_impact_velocity = 1.0
[particles.random]
count = 700
distribution = "constant"
diameter = 1e-3
region_min = [-0.01, 0.0, -0.01]
region_max = [0.01, 0.03, 0.01]
[gas]
cells = [8, 40]
density = 1.2
viscosity = 1.8e-5
viscous_stress = true
drag = "gidaspow"
pressure_force = "resolved_gradient"
dem_substeps = 25
[gas.inlet]
superficial_velocity = 1.2
[gas.probe]
y_low = 0.0
y_high = 0.05
interval = 1e-3
)";

/// F_gas-wall,y: the gauge gas pressure on the cut walls, per radian [N/rad].
double gas_wall_force(const sim::CoupledGas& gas) {
  const fluid::StaggeredGrid& grid = gas.grid();
  const auto& ay = gas.gas_solver().state().metrics.open_area[1];
  const Eigen::VectorXd& p = gas.gas_solver().pressure();
  double f = 0;
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i)
      f += p[grid.cell(i, j)] * (ay[grid.y_face(i, j + 1)] - ay[grid.y_face(i, j)]);
  return f;
}

/// M_in - M_out: the gas's y-momentum flux into the vessel minus out of it [N/rad].
double momentum_flux_balance(const sim::CoupledGas& gas) {
  const fluid::StaggeredGrid& grid = gas.grid();
  const auto& s = gas.gas_solver().state();
  double m = 0;
  for (int i = 0; i < grid.nx(); ++i) {
    const int in = grid.y_face(i, 0), out = grid.y_face(i, grid.ny());
    m += s.flux[1][in] * s.velocity[1][in] - s.flux[1][out] * s.velocity[1][out];
  }
  return m;
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Fluidized bed in a cone: where the weight goes";
  r.description =
      "700 glass spheres (1 mm) fluidized in a 30 deg cone (1 cm inlet) by air at 1.2 m/s, "
      "axisymmetric gas, Gidaspow drag with the resolved pressure force: the particles' and "
      "the gas's mean momentum balances over 0.3 s, with the DEM walls' and the gas "
      "pressure's share of the weight on the inclined wall.";
  const io::Case c = io::load_case_string(kCase, "cone-weight");
  dem::DemSystem dem = sim::build_dem_system(c);
  sim::CoupledGas gas(c, dem);
  const auto& p = dem.particles();
  double weight = 0;
  for (std::size_t i = 0; i < p.size(); ++i) weight += p.mass[i] * 9.81;
  const double sector = 2 * pi;  // the full cone: per-radian gas sums times 2 pi
  const double area_in = pi * 0.005 * 0.005;
  const double t_start = 0.2, t_end = c.simulation.end_time;
  double dp = 0, walls = 0, fluid = 0, gas_wall = 0, flux = 0;
  long samples = 0;
  results::Series ts{"cone_weight_t",
                     {"t [s]", "dP A_in / W [1]", "F_walls / W [1]", "F_gas_wall / W [1]",
                      "F_fluid / W [1]"},
                     {}};
  while (dem.time() < t_end - 1e-12) {
    gas.step();
    double wall_y = 0;
    for (std::size_t w = 0; w < dem.walls().walls.size(); ++w) wall_y += dem.wall_load(w).y();
    const double f_fluid = gas.coupler().balance().total_particle_force().y();
    const double f_gw = sector * gas_wall_force(gas);
    if (dem.time() >= t_start) {
      dp += gas.pressure_drop();
      walls += wall_y;
      fluid += f_fluid;
      gas_wall += f_gw;
      flux += sector * momentum_flux_balance(gas);
      ++samples;
    }
    if (dem.step_count() % 2500 == 0)
      ts.rows.push_back({dem.time(), gas.pressure_drop() * area_in / weight, wall_y / weight,
                         f_gw / weight, f_fluid / weight});
  }
  const double n = static_cast<double>(samples);
  dp /= n;
  walls /= n;
  fluid /= n;
  gas_wall /= n;
  flux /= n;
  r.metrics.push_back(info("bed_weight", weight, "N", "W = sum m g"));
  r.metrics.push_back(info("dp_area_over_weight", dp * area_in / weight, "1",
                           "mean Delta P A_in / W (< 1: the walls carry the rest)"));
  r.metrics.push_back(info("dem_wall_share", walls / weight, "1",
                           "mean vertical force of the vessel's DEM walls on the particles / W"));
  r.metrics.push_back(info("gas_wall_share", gas_wall / weight, "1",
                           "mean vertical gas-pressure force on the inclined wall / W"));
  r.metrics.push_back(info("momentum_flux_share", flux / weight, "1",
                           "mean gas momentum flux in minus out / W"));
  r.metrics.push_back(info("fluid_force_share", fluid / weight, "1",
                           "mean sum of the fluid forces on the particles / W"));
  r.metrics.push_back(within_rel("particle_balance", fluid + walls, weight, 2e-2, "N",
                                 "mean sum F_fluid,y + F_walls,y vs W (2 %)"));
  r.metrics.push_back(within_rel("weight_balance", dp * area_in + walls + gas_wall + flux, weight,
                                 2e-2, "N",
                                 "mean Delta P A_in + F_walls + F_gas-wall + (M_in - M_out) vs W "
                                 "(2 %)"));
  r.series.push_back(std::move(ts));
  r.plots.push_back({"cone_weight",
                     "Fluidized cone bed: shares of the bed weight",
                     "t [s]",
                     "force / W [1]",
                     false,
                     false,
                     {{"cone_weight_t", "t [s]", "dP A_in / W [1]", "Delta P A_in", "lines"},
                      {"cone_weight_t", "t [s]", "F_walls / W [1]", "DEM walls", "lines"},
                      {"cone_weight_t", "t [s]", "F_gas_wall / W [1]", "gas on the wall", "lines"},
                      {"cone_weight_t", "t [s]", "F_fluid / W [1]", "fluid on particles",
                       "lines"}}});
  return r;
}

FBVV_VERIFICATION_CASE("cone-weight", "Fluidized bed in a cone: where the weight goes", run);

}  // namespace
}  // namespace fbvv::verification
