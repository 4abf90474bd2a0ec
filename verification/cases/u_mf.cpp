// u-mf: minimum fluidization velocity from a stepped velocity ramp (physics notes §3.3,
// §5; vv-plan). The bed of small_fluid_bed.hpp (648 glass spheres of 1 mm in air, about
// 18 d deep, 8 mm x 4 mm cross-section, 2 mm gas cells, walls in x, periodic in depth) is taken
// through a stepped ramp up and back down (VelocitySchedule::stepped_ramp), each level
// held 0.04 s to settle and averaged over 0.06 s (LevelAverager). u_mf is extracted with
// the project's §5 definition (solver/analysis/ums_extraction.hpp) from the
// defluidization branch (fixed-bed line meets the plateau); the fluidization branch's
// pressure peak is reported.
// References (plan: 15 %): the Ergun root at the voidage of the defluidized bed (the
// drag law's own u_mf for the packing the DEM makes: this checks the coupled model) is
// the gated one; Wen & Yu (1966) Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7 is reported
// with its distance, not gated: it stands for measured beds at their own eps_mf, while
// the DEM packing of frictional (mu = 0.3) spheres between close walls defluidizes to
// its own voidage (0.41-0.43 here), and Ergun at that voidage is what the coupled model
// must reproduce; measured: +1.7 % from Ergun, +15 % from Wen & Yu (docs/verification.md).
// A 6 d deep bed (216 particles) gives -10 % from Ergun: its fluidized plateau is only
// 0.88 W/A because the whole bed slugs (fluidized-weight).
// The bed voidage is 1 - V_s / (A H) with H = 2 <y> (centre heights above the plate:
// exact for a uniform layer, and free of the ragged-surface bias of the top particle).
// The extraction itself is checked exactly on synthetic two-line and parabolic curves.
// Reductions: 648 particles, a 4 x 30 grid, 17 levels of 0.1 s
// (a production ramp holds each level for seconds).
#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "solver/analysis/ums_extraction.hpp"
#include "solver/coupling/bed_correlations.hpp"
#include "solver/coupling/velocity_schedule.hpp"
#include "verification/common/small_fluid_bed.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

void synthetic(results::CaseResult& r) {
  // Fixed-bed line 1000 u up to u* = 0.6, plateau 600 above: exact two-line curve.
  analysis::PressureCurve c;
  for (double u = 0.1; u < 1.25; u += 0.1) {
    c.velocity.push_back(u);
    c.pressure_drop.push_back(std::min(1000 * u, 600.0));
  }
  const auto d = analysis::extract_defluidization(c);
  r.metrics.push_back(at_most("synthetic_defluidization_error", std::abs(d.u_ms - 0.6) / 0.6, 1e-12,
                              "1", "two-line synthetic curve: |u - 0.6| / 0.6"));
  // Parabola with vertex at 0.63 m/s, sampled every 0.1 m/s.
  analysis::PressureCurve p;
  for (double u = 0.1; u < 1.25; u += 0.1) {
    p.velocity.push_back(u);
    p.pressure_drop.push_back(700 - 2000 * (u - 0.63) * (u - 0.63));
  }
  const auto f = analysis::extract_fluidization_peak(p);
  r.metrics.push_back(at_most("synthetic_peak_error", std::abs(f.u_peak - 0.63) / 0.63, 1e-12, "1",
                              "parabolic synthetic curve: |u_peak - 0.63| / 0.63"));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Minimum fluidization velocity from a velocity ramp vs Ergun and Wen & Yu";
  r.description =
      "Small CFD-DEM bed, stepped ramp up and down; u_mf from the defluidization branch "
      "(fixed-bed line meets the plateau) against the Ergun root at the bed's voidage, Wen & Yu "
      "reported; extraction exact on synthetic curves.";
  synthetic(r);
  using B = SmallFluidBed;
  SmallFluidBedSpec spec;
  spec.particles = 648;
  spec.ny = 30;
  spec.pressure_force = coupling::ParticlePressureForce::resolved_gradient;
  SmallFluidBed bed = make_small_fluid_bed(spec);
  const double umf_wy =
      coupling::wen_yu_minimum_fluidization_velocity(B::d, B::rho_p, bed.bed_gas(), B::g);
  const auto schedule = coupling::VelocitySchedule::stepped_ramp(
      {0.15, 0.3, 0.45, 0.55, 0.65, 0.75, 0.85, 1.0, 1.15}, 0.04, 0.06);
  coupling::LevelAverager avg(schedule);
  const double t0 = bed.coupler->time();
  int level = -1;
  while (bed.coupler->time() - t0 < schedule.total_duration() - 1e-9) {
    const double t = bed.coupler->time() - t0;
    if (schedule.level_at(t) != level) {
      level = schedule.level_at(t);
      bed.set_inlet(schedule.level_velocity(level));
    }
    bed.coupler->step();
    avg.add(t, bed.pressure_drop());
  }
  const double wa = bed.weight / bed.area();
  analysis::PressureCurve up, down;
  avg.branch(coupling::RampBranch::up, up.velocity, up.pressure_drop);
  avg.branch(coupling::RampBranch::down, down.velocity, down.pressure_drop);
  const auto defl = analysis::extract_defluidization(down);
  // Voidage of the defluidized bed (the ramp ends at the lowest level, fixed bed).
  double mean_y = 0, solid = 0;
  const auto& pp = bed.dem->particles();
  for (std::size_t i = 0; i < pp.size(); ++i) {
    mean_y += pp.position[i].y() / static_cast<double>(pp.size());
    solid += 4.0 / 3.0 * std::numbers::pi * std::pow(pp.radius[i], 3);
  }
  const double bed_height = 2 * mean_y;
  const double eps_mf = 1 - solid / (bed.area() * bed_height);
  const double umf_ergun =
      coupling::ergun_minimum_fluidization_velocity(eps_mf, B::d, B::rho_p, bed.bed_gas(), B::g);
  const auto peak = analysis::extract_fluidization_peak(up);
  r.metrics.push_back(within_rel("u_mf_defluidization", defl.u_ms, umf_ergun, 0.15, "m/s",
                                 "u_mf from the defluidization branch vs the Ergun root at the "
                                 "defluidized bed's voidage"));
  r.metrics.push_back(info("u_mf_wen_yu", umf_wy, "m/s", "Wen & Yu (1966)"));
  r.metrics.push_back(info("u_mf_defluidization_vs_wen_yu", defl.u_ms / umf_wy - 1, "1",
                           "relative distance from Wen & Yu (reported, not gated: see header)"));
  r.metrics.push_back(info("u_mf_fluidization_peak", peak.u_peak, "m/s",
                           "fluidization branch: velocity of the pressure peak"));
  r.metrics.push_back(info("eps_mf", eps_mf, "1", "defluidized bed voidage, H = 2 <y>"));
  r.metrics.push_back(info("u_mf_ergun", umf_ergun, "m/s", "Ergun root at eps_mf"));
  r.metrics.push_back(
      info("plateau_over_weight", defl.plateau / wa, "1", "defluidization plateau dP A / W"));
  results::Series s{
      "u_mf_curve", {"U [m/s]", "dP up [Pa]", "dP down [Pa]", "Ergun [Pa]", "W/A [Pa]"}, {}};
  for (std::size_t k = 0; k < up.velocity.size(); ++k) {
    const double u = up.velocity[k];
    const double dn =
        k < down.velocity.size() ? down.pressure_drop[down.velocity.size() - 1 - k] : NAN;
    s.rows.push_back(
        {u, up.pressure_drop[k], dn,
         coupling::ergun_pressure_gradient(eps_mf, B::d, u, bed.bed_gas()) * bed_height, wa});
  }
  r.series.push_back(std::move(s));
  r.plots.push_back(
      {"u_mf_curve",
       "Velocity ramp: bed pressure drop vs superficial velocity",
       "superficial velocity U [m/s]",
       "Delta P [Pa]",
       false,
       false,
       {{"u_mf_curve", "U [m/s]", "dP up [Pa]", "fluidization (up)", "linespoints"},
        {"u_mf_curve", "U [m/s]", "dP down [Pa]", "defluidization (down)", "linespoints"},
        {"u_mf_curve", "U [m/s]", "Ergun [Pa]", "Ergun, eps_mf", "lines"},
        {"u_mf_curve", "U [m/s]", "W/A [Pa]", "bed weight / area", "lines"}}});
  return r;
}

FBVV_VERIFICATION_CASE("u-mf", "u_mf from a velocity ramp vs Ergun (and Wen & Yu)", run);

}  // namespace
}  // namespace fbvv::verification
