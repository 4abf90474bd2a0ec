// fluidized-weight: a bed above u_mf carries its weight on the gas (physics notes
// §3.3): the time-averaged pressure drop from the distributor plate to the top of the
// column equals the bed weight over the cross-section. With the resolved
// pressure-gradient force the fluid forces on the particles are exactly the gas's
// pressure drop times the area, so what remains are the bed's momentum fluctuations
// (zero in the mean), contacts with the plate and the walls (a fluidized bed rests on
// neither; the plate row is still struck by falling particles) and the finite
// averaging window: 3 % (plan).
// Bed: small_fluid_bed.hpp with 648 glass spheres of 1 mm in air (about 18 d deep,
// 8 mm x 4 mm cross-section, walls in x, periodic in depth; Wen & Yu u_mf = 0.54 m/s),
// at 1.5 and 2 u_mf; 0.1 s to reach the fluidized state, then 0.6 s of averaging. A
// shallower bed (6 d) slugs as a whole and drops on the plate: 0.92-0.94 at 2 u_mf,
// the plate carrying 5-9 % (docs/coupling.md). Figure: Delta P(t) against W/A.
#include <fmt/core.h>

#include "solver/coupling/bed_correlations.hpp"
#include "verification/common/small_fluid_bed.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Fluidized bed: time-averaged pressure drop = bed weight / area";
  r.description =
      "Small 3D-slab CFD-DEM bed (648 glass spheres, 1 mm, in air), Kuwagi drag with the "
      "resolved pressure-gradient force, above u_mf; Delta P (plate to top) averaged over 0.6 s.";
  using B = SmallFluidBed;
  const double umf =
      coupling::wen_yu_minimum_fluidization_velocity(B::d, B::rho_p, {B::mu, B::rho_g}, B::g);
  r.metrics.push_back(info("u_mf_wen_yu", umf, "m/s", "Wen & Yu u_mf of the bed"));
  results::Series ts{
      "fluidized_dp_t", {"t [s]", "dP 1.5 umf [Pa]", "dP 2 umf [Pa]", "W/A [Pa]"}, {}};
  std::vector<std::vector<double>> columns(2);
  double wa = 0, dt_gas = 0;
  int k_col = 0;
  for (double f : {1.5, 2.0}) {
    SmallFluidBedSpec spec;
    spec.pressure_force = coupling::ParticlePressureForce::resolved_gradient;
    spec.particles = 648;
    spec.ny = 30;
    SmallFluidBed bed = make_small_fluid_bed(spec);
    wa = bed.weight / bed.area();
    dt_gas = bed.coupler->gas_time_step();
    bed.set_inlet(f * umf);
    double sum = 0, force = 0, plate = 0, walls = 0;
    int count = 0;
    const double t0 = bed.coupler->time();
    while (bed.coupler->time() < t0 + 0.7 - 1e-9) {
      bed.coupler->step();
      const double dp = bed.pressure_drop();
      columns[k_col].push_back(dp);
      if (bed.coupler->time() > t0 + 0.1) {
        sum += dp;
        force += bed.coupler->balance().total_particle_force().y();
        plate += bed.wall_force_y(bed.plate_wall);
        walls += bed.all_walls_force_y();
        ++count;
      }
    }
    const double mean = sum / count;
    const std::string tag = fmt::format("{:.1f}umf", f);
    r.metrics.push_back(within_rel("mean_dp_over_weight_" + tag, mean / wa, 1.0, 0.03, "1",
                                   fmt::format("U = {} u_mf: time-averaged dP A / W", f)));
    r.metrics.push_back(info("mean_fluid_force_over_weight_" + tag, force / count / bed.weight, "1",
                             "time-averaged sum of the fluid forces on the particles / W"));
    r.metrics.push_back(info("plate_force_over_weight_" + tag, plate / count / bed.weight, "1",
                             "time-averaged distributor-plate contact force / W"));
    r.metrics.push_back(info("side_and_lid_force_over_weight_" + tag,
                             (walls - plate) / count / bed.weight, "1",
                             "time-averaged contact force of the other DEM walls / W"));
    ++k_col;
  }
  // Every tenth gas step (1 ms) is enough for the figure.
  for (std::size_t s = 9; s < columns[0].size() && s < columns[1].size(); s += 10)
    ts.rows.push_back({(s + 1) * dt_gas, columns[0][s], columns[1][s], wa});
  r.series.push_back(std::move(ts));
  r.plots.push_back({"fluidized_dp_t",
                     "Fluidized bed: pressure drop vs time against the bed weight per area",
                     "t [s] (from the velocity step)",
                     "Delta P [Pa]",
                     false,
                     false,
                     {{"fluidized_dp_t", "t [s]", "dP 1.5 umf [Pa]", "U = 1.5 u_mf", "lines"},
                      {"fluidized_dp_t", "t [s]", "dP 2 umf [Pa]", "U = 2 u_mf", "lines"},
                      {"fluidized_dp_t", "t [s]", "W/A [Pa]", "bed weight / area", "lines"}}});
  return r;
}

FBVV_VERIFICATION_CASE("fluidized-weight", "Fluidized bed: time-averaged dP = weight / area", run);

}  // namespace
}  // namespace fbvv::verification
