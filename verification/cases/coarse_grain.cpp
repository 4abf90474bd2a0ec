// coarse-grain: the same small cohesive bed in a cone at coarse-graining factors l = 1, 2
// and 4 (issue 12, item 7; docs/coarse-grain.md; docs/decisions.md "Coarse graining").
// The whole case-file pipeline runs (as cone-weight): [cone] walls with a lid, random
// insertion, a settle without gas (gas.start_time = 0.12 s), then a [gas.ramp] of 9 levels
// 0.4-3.6 m/s up and back (0.024 s settling + 0.024 s averaging each) with the axisymmetric
// gas, Gidaspow drag (phi = xi = 1) and the resolved pressure force.
//
// Bed: 1728 real glass spheres' worth (1 mm, 2500 kg/m^3, Hertz-Mindlin E = 1e7 Pa,
// nu = 0.3, e = 0.5, mu = 0.3, van der Waals at Bo_g = 10 of the real particle,
// h_min 0.5 nm, h_max 15 um) in a 30 deg cone of 1 cm inlet, 2 cm top, lid at 4 cm; as
// 1728, 216 and 27 parcels at l = 1, 2, 4 (same bed mass, same real particles: the drag
// takes d = 1 mm), at l = 2 and 4 with both cohesion rules (l^2 "tensile_strength", l^3
// "bond_number"). DEM step 8e-6 l s (Hertz contact time ~ l), gas step 1.6e-4 s on a 4 x 16
// r-z grid (2.5 mm cells, cloud-in-cell). In parcel diameters the packed bed is
// h0/(l d) = 11.8, 6.2, 3.3 deep and D_in/(l d) = 10, 5, 2.5 across the inlet.
//
// Metrics per run: the packed Delta P at 0.4 m/s (defluidization branch: the final packed
// bed; the fluidization branch's too), the final bed's h0 (the uniform bed with the
// particles' mean centre height) and voidage (1 - solid volume / vessel volume below h0),
// the semi-analytic fixed bed at that voidage and h0 (solver/analysis/cone_fixed_bed,
// dense branch, the real d): Delta P_fb(0.4 m/s) and u_ms,fb (F_drag = W'), u_ms on the
// defluidization branch and the overshoot (peak / plateau - 1; ums_extraction), and the
// drifts relative to l = 1.
//
// What drifts (study: verification/studies/coarse_grain_study.sh, seeds 1-5, mean/sd;
// docs/coarse-grain.md has the full table):
//   l rule voidage      dP [Pa]   u_ms [m/s] dP/dP_fb     u_ms/u_ms,fb overshoot
//   1 -    0.449/0.002  32.8/0.7  1.42/0.02  0.911/0.004  1.125/0.026  0.000/0.014
//   2 l^2  0.486/0.015  24.4/2.7  1.72/0.06  0.941/0.017  1.124/0.061  0.144/0.038
//   2 l^3  0.488/0.010  23.6/1.9  1.78/0.10  0.929/0.016  1.148/0.030  0.077/0.025
//   4 l^2  0.532/0.025  14.7/5.1  2.18/0.36  0.814/0.100  1.140/0.134  0.13/0.17
//   4 l^3  0.556/0.036  12.5/5.7  2.81/0.42  0.822/0.136  1.320/0.147  0.09/0.12
// The parcels pack looser the fewer fit across the vessel (wall, floor and surface layers
// of high voidage): +0.04 at l = 2, +0.08-0.11 at l = 4, under either rule. The packed
// Delta P (-25 %, -55 %) and u_ms (+21-25 %, +53-97 %) follow the packing: raw, neither rule
// keeps them. The overshoot, absent at l = 1 at this Bo_g, grows with l under both rules
// (at l = 2: +0.14, 3.5 sigma, under l^2; +0.08, 2.7 sigma, under l^3): not kept either.
//
// What coarse graining must keep whatever the packing, and this case checks: the bed's
// response to the gas at its own voidage, i.e. Delta P / Delta P_fb and u_ms / u_ms,fb
// (the drag per unit bed volume of the real particles, the bed's real weight). Both rules
// keep them at l = 2 (drift +3 %/+2 % and 0/+2 %, within 1.7 sigma) and, within the much
// larger spread, at l = 4 (l^3: u_ms ratio +17 %, 1.3 sigma). A drag taking the parcel
// diameter would lower Delta P / Delta P_fb at l = 2 by a factor 2.9 (Ergun at 0.4 m/s:
// viscous term 64 %, inertial 36 %) and raise u_ms / u_ms,fb about as much.
// Reference: the l = 1 run of this case (same seed). Tolerance: the study's 3 sigma of the
// difference of two single-seed runs, 3 sqrt(s_1^2 + s_l^2) / mean_1 (s the sample sd over
// 5 seeds at l = 1 and at l with that rule):
//   Delta P / Delta P_fb  l = 2: 5.7 % (l^2), 5.3 % (l^3);  l = 4: 33 % (l^2), 45 % (l^3)
//   u_ms / u_ms,fb        l = 2: 18 % (l^2), 11 % (l^3);    l = 4: 37 % (l^2), 40 % (l^3)
// (l = 2, l^2: one seed of five packed at 0.513 and carries most of that spread.) The
// case runs one seed per l (seed 1: its l = 1 values are 0.916 and 1.150). The raw
// values, their drifts and the overshoot are reported, not checked. Also checked: the bed
// weight per distributor area at l equals l = 1's to 1e-12 (the same mass as parcels;
// sums of 1728/l^3 masses, rounding ~1e-15).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "solver/analysis/cone_fixed_bed.hpp"
#include "solver/analysis/ums_extraction.hpp"
#include "solver/core/constants.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"
#include "solver/sim/gas_coupling.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using constants::pi;

// The case text of verification/studies/coarse_grain.toml.in (the study runs the same
// text through `fbvv run`; keep the two in step). Placeholders: @L@ factor, @RULE@
// cohesion rule, @SEED@, @COUNT@ = 1728 / l^3 parcels, @DT@ = 8e-6 l s (the Hertz
// contact time grows as l), @SUB@ = 20 / l DEM steps per gas step (gas step 1.6e-4 s).
const char* const kCase = R"(name = "coarse-grain-l@L@-@RULE@-s@SEED@"
[simulation]
dimension = 3
time_step = @DT@
end_time = 0.936
gravity = [0.0, -9.81, 0.0]
seed = @SEED@
threads = 2
[domain]
min = [-0.01, 0.0, -0.01]
max = [0.01, 0.04, 0.01]
[cone]
inlet_diameter = 0.01
top_diameter = 0.02
included_angle_deg = 30
column_height = 0.04
lid = true
[material]
density = 2500.0
youngs_modulus = 1e7
poisson_ratio = 0.3
[contact]
model = "hertz_mindlin"
restitution = 0.5
friction = 0.3
reference_impact_velocity = 1.0
[cohesion]
model = "van_der_waals"
bond_number = 10
reference_diameter = 1e-3
h_min = 0.5e-9
h_max = 15e-6
[coarse_graining]
factor = @L@
cohesion = "@RULE@"
[particles.random]
count = @COUNT@
distribution = "constant"
diameter = 1e-3
region_min = [-0.01, 0.0, -0.01]
region_max = [0.01, 0.04, 0.01]
[gas]
cells = [4, 16]
density = 1.2
viscosity = 1.8e-5
viscous_stress = true
drag = "gidaspow"
pressure_force = "resolved_gradient"
mapping = "cloud_in_cell"
dem_substeps = @SUB@
start_time = 0.12
[gas.inlet]
superficial_velocity = 0.0
[gas.ramp]
levels = [0.4, 0.8, 1.2, 1.6, 2.0, 2.4, 2.8, 3.2, 3.6]
settling_time = 0.024
window = 0.024
[gas.probe]
y_low = 0.0
y_high = 0.04
interval = 1e-3
)";

constexpr double kRealDiameter = 1e-3;   // [m]
constexpr double kPackedVelocity = 0.4;  // the lowest ramp level [m/s]
constexpr int kRealParticles = 1728;     // 12^3: a whole number of parcels at l = 1, 2, 4
constexpr int kSeed = 1;                 // one seed per l (the study runs more)

// Tolerances of the checks at factor l: 3 sigma of the difference of two single-seed
// values, sigma^2 = s_1^2 + s_l^2 with s the study's seed standard deviations (header).
struct Tolerances {
  double dp_over_fixed_bed = 0;    // relative
  double u_ms_over_fixed_bed = 0;  // relative
};

Tolerances tolerances(int l, const std::string& rule) {
  const bool l3 = rule == "bond_number";
  if (l == 2) return l3 ? Tolerances{0.053, 0.105} : Tolerances{0.057, 0.176};
  return l3 ? Tolerances{0.447, 0.399} : Tolerances{0.328, 0.365};
}

std::string replace_all(std::string s, const std::string& key, const std::string& value) {
  for (std::size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size()))
    s.replace(at, key.size(), value);
  return s;
}

std::string case_text(int l, const std::string& rule, int seed) {
  std::string s = kCase;
  s = replace_all(s, "@L@", std::to_string(l));
  s = replace_all(s, "@RULE@", rule);
  s = replace_all(s, "@SEED@", std::to_string(seed));
  s = replace_all(s, "@COUNT@", std::to_string(kRealParticles / (l * l * l)));
  s = replace_all(s, "@DT@", fmt::format("{}e-6", 8 * l));
  s = replace_all(s, "@SUB@", std::to_string(20 / l));
  return s;
}

/// Mean height of a bed of uniform voidage filling the vessel to h [m].
double bed_centroid(const ConeGeometry& g, double h) {
  const int n = 400;
  double s = 0, w = 0;
  for (int k = 0; k < n; ++k) {
    const double z = (k + 0.5) * h / n;
    s += z * g.area_at_height(z);
    w += g.area_at_height(z);
  }
  return s / w;
}

/// h0 whose uniform bed has the particles' mean centre height (bisection; the centroid
/// grows strictly with h).
double bed_height(const ConeGeometry& g, double mean_y) {
  double lo = mean_y, hi = 4 * mean_y;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (bed_centroid(g, mid) < mean_y ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct BedRun {
  int factor = 1;
  std::string rule;
  double parcel_diameter = 0;                   // [m]
  double h0 = 0, voidage = 0;                   // the final (defluidized) packed bed
  double dp_packed_up = 0, dp_packed_down = 0;  // at kPackedVelocity [Pa]
  double dp_fixed_bed = 0;                      // semi-analytic, at the measured voidage [Pa]
  double u_ms = 0, u_ms_fixed_bed = 0;          // [m/s]
  double peak = 0, plateau = 0, overshoot = 0;  // [Pa], [Pa], [1]
  double weight_per_area = 0;                   // [Pa]
  std::vector<double> u, dp_up, dp_down;
};

BedRun run_bed(int l, const std::string& rule, int seed) {
  const std::string name = fmt::format("coarse-grain l={} {}", l, rule);
  const io::Case c = io::load_case_string(case_text(l, rule, seed), name);
  dem::DemSystem dem = sim::build_dem_system(c);
  // The poured bed settles without gas until gas.start_time (as run_case does).
  const long settle = std::lround(c.gas.start_time / c.simulation.time_step);
  for (long k = 0; k < settle; ++k) dem.step();
  sim::CoupledGas gas(c, dem);
  const double t_end = c.simulation.end_time;
  while (dem.time() < t_end - 0.5 * c.simulation.time_step) gas.step();

  BedRun r;
  r.factor = l;
  r.rule = rule;
  r.weight_per_area = gas.weight_per_area();
  analysis::PressureCurve up, down;
  gas.ramp_averages()->branch(coupling::RampBranch::up, up.velocity, up.pressure_drop);
  gas.ramp_averages()->branch(coupling::RampBranch::down, down.velocity, down.pressure_drop);
  const auto defl = analysis::extract_defluidization(down);
  const auto fl = analysis::extract_fluidization_peak(up);
  r.u_ms = defl.u_ms;
  r.plateau = defl.plateau;
  r.peak = fl.peak;
  r.overshoot = analysis::pressure_overshoot(fl, defl);
  auto at_low = [](const analysis::PressureCurve& curve) {
    const auto k =
        std::min_element(curve.velocity.begin(), curve.velocity.end()) - curve.velocity.begin();
    return curve.pressure_drop[static_cast<std::size_t>(k)];
  };
  r.dp_packed_up = at_low(up);
  r.dp_packed_down = at_low(down);
  r.u = up.velocity;
  r.dp_up = up.pressure_drop;
  for (double v : up.velocity) {
    double dn = NAN;
    for (std::size_t m = 0; m < down.velocity.size(); ++m)
      if (down.velocity[m] == v) dn = down.pressure_drop[m];
    r.dp_down.push_back(dn);
  }

  // The final bed (the last level is the lowest velocity: packed): its height from the
  // particles' mean centre height, its voidage from the solid volume below it.
  const ConeGeometry& g = c.cone.geometry;
  const auto& p = dem.particles();
  double mean_y = 0, solid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mean_y += p.position[i].y() - g.base_height;
    solid += 4.0 / 3.0 * pi * std::pow(p.radius[i], 3);
  }
  mean_y /= static_cast<double>(p.size());
  r.parcel_diameter = 2 * p.radius[0];
  r.h0 = bed_height(g, mean_y);
  r.voidage = 1 - solid / g.volume_to_height(r.h0);

  analysis::ConeFixedBedInputs in;
  in.geometry = g;
  in.particle_diameter = kRealDiameter;  // the drag sees the real particles
  in.particle_density = c.material.density;
  in.drag.viscosity = c.gas.viscosity;
  in.drag.density = c.gas.density;
  in.voidage = analysis::VoidageProfile::uniform(r.voidage);
  in.gravity = 9.81;
  const analysis::ConeFixedBed bed(in);
  r.dp_fixed_bed = bed.pressure_drop(kPackedVelocity, r.h0);
  r.u_ms_fixed_bed = bed.minimum_spouting_velocity(r.h0).by_drag_force;
  return r;
}

results::CaseResult run(const Context&) {
  results::CaseResult res;
  res.title = "Coarse graining: one cohesive cone bed at l = 1, 2, 4";
  res.description =
      "1728 real 1 mm cohesive spheres' worth (Bo_g = 10) in a 30 deg cone of 1 cm inlet as "
      "1728, 216 and 27 parcels (l = 1, 2, 4), both cohesion rules, a ramp up to 2.5 m/s and "
      "back: packed Delta P, voidage, u_ms and the overshoot, their drift with l, and the "
      "onset and packed Delta P relative to the semi-analytic fixed bed at the measured "
      "voidage.";
  const BedRun base = run_bed(1, "tensile_strength", kSeed);
  std::vector<BedRun> runs{base};
  for (int l : {2, 4})
    for (const char* rule : {"tensile_strength", "bond_number"})
      runs.push_back(run_bed(l, rule, kSeed));

  results::Series table{
      "coarse_grain_runs",
      {"l [1]", "rule is bond_number [1]", "h0/(l d) [1]", "D_in/(l d) [1]", "voidage [1]",
       "dP packed up [Pa]", "dP packed down [Pa]", "dP fixed bed [Pa]", "u_ms [m/s]",
       "u_ms fixed bed [m/s]", "overshoot [1]"},
      {}};
  const double d_in = 0.01;  // [m]
  for (const BedRun& r : runs) {
    const std::string tag = r.factor == 1 ? "l1" : fmt::format("l{}_{}", r.factor, r.rule);
    const double ld = r.factor * kRealDiameter;
    table.rows.push_back({double(r.factor), r.rule == "bond_number" ? 1.0 : 0.0, r.h0 / ld,
                          d_in / ld, r.voidage, r.dp_packed_up, r.dp_packed_down, r.dp_fixed_bed,
                          r.u_ms, r.u_ms_fixed_bed, r.overshoot});
    res.metrics.push_back(info(tag + "_bed_depth_in_parcels", r.h0 / ld, "1",
                               "h0 / (l d): the final packed bed's depth in parcel diameters"));
    res.metrics.push_back(info(tag + "_voidage", r.voidage, "1",
                               "final packed bed: 1 - solid volume / vessel volume below h0"));
    res.metrics.push_back(info(tag + "_dp_packed", r.dp_packed_down, "Pa",
                               "defluidization branch at 0.4 m/s (the final packed bed)"));
    res.metrics.push_back(info(tag + "_dp_packed_fluidization_branch", r.dp_packed_up, "Pa",
                               "fluidization branch at 0.4 m/s (the poured bed)"));
    res.metrics.push_back(info(tag + "_dp_fixed_bed", r.dp_fixed_bed, "Pa",
                               "semi-analytic fixed bed (cone_fixed_bed, Ergun with the real "
                               "d) at the measured voidage and h0, 0.4 m/s"));
    res.metrics.push_back(info(tag + "_u_ms", r.u_ms, "m/s",
                               "defluidization branch: fixed-bed line meets the plateau"));
    res.metrics.push_back(info(tag + "_u_ms_fixed_bed", r.u_ms_fixed_bed, "m/s",
                               "semi-analytic onset F_drag = W' at the measured voidage and h0"));
    res.metrics.push_back(info(tag + "_overshoot", r.overshoot, "1",
                               "fluidization-branch peak / defluidization plateau - 1"));
    if (r.factor == 1) continue;
    // Raw drifts relative to l = 1 (reported; they follow the packing, see the header).
    res.metrics.push_back(info(tag + "_dp_packed_drift", r.dp_packed_down / base.dp_packed_down - 1,
                               "1", "packed Delta P relative to l = 1, minus 1"));
    res.metrics.push_back(
        info(tag + "_u_ms_drift", r.u_ms / base.u_ms - 1, "1", "u_ms relative to l = 1, minus 1"));
    res.metrics.push_back(info(tag + "_voidage_drift", r.voidage - base.voidage, "1",
                               "voidage minus the l = 1 voidage"));
    // The same bed mass at every l: 1728 / l^3 parcels of l^3 real particles' mass each.
    res.metrics.push_back(within_rel(tag + "_bed_weight", r.weight_per_area, base.weight_per_area,
                                     1e-12, "Pa",
                                     "bed weight per distributor area vs l = 1 (the parcels' "
                                     "mass scales as l^3: equal to rounding)"));
    // The checks: what coarse graining must keep whatever the packing does (header).
    const double dp_ratio = r.dp_packed_down / r.dp_fixed_bed;
    const double dp_ratio_1 = base.dp_packed_down / base.dp_fixed_bed;
    const double ums_ratio = r.u_ms / r.u_ms_fixed_bed;
    const double ums_ratio_1 = base.u_ms / base.u_ms_fixed_bed;
    const Tolerances tol = tolerances(r.factor, r.rule);
    res.metrics.push_back(within_rel(
        tag + "_dp_over_fixed_bed", dp_ratio, dp_ratio_1, tol.dp_over_fixed_bed, "1",
        fmt::format("packed Delta P / fixed bed at the measured voidage vs l = 1 ({:.0f} %: "
                    "3 sigma of the study's seed spread)",
                    100 * tol.dp_over_fixed_bed)));
    res.metrics.push_back(within_rel(
        tag + "_u_ms_over_fixed_bed", ums_ratio, ums_ratio_1, tol.u_ms_over_fixed_bed, "1",
        fmt::format("u_ms / fixed-bed onset at the measured voidage vs l = 1 ({:.0f} %: "
                    "3 sigma of the study's seed spread)",
                    100 * tol.u_ms_over_fixed_bed)));
    // The overshoot drifts (header): reported, not checked.
    res.metrics.push_back(info(tag + "_overshoot_drift", r.overshoot - base.overshoot, "1",
                               "pressure overshoot minus the l = 1 overshoot"));
  }
  res.series.push_back(std::move(table));
  for (const BedRun& r : runs) {
    const std::string tag = r.factor == 1 ? "l1" : fmt::format("l{}_{}", r.factor, r.rule);
    results::Series curve{
        "coarse_grain_ramp_" + tag, {"U [m/s]", "dP up [Pa]", "dP down [Pa]"}, {}};
    for (std::size_t k = 0; k < r.u.size(); ++k)
      curve.rows.push_back({r.u[k], r.dp_up[k], r.dp_down[k]});
    res.series.push_back(std::move(curve));
  }
  std::vector<results::PlotLine> lines;
  for (const BedRun& r : runs) {
    const std::string tag = r.factor == 1 ? "l1" : fmt::format("l{}_{}", r.factor, r.rule);
    lines.push_back(
        {"coarse_grain_ramp_" + tag, "U [m/s]", "dP up [Pa]", tag + " up", "linespoints"});
    lines.push_back(
        {"coarse_grain_ramp_" + tag, "U [m/s]", "dP down [Pa]", tag + " down", "linespoints"});
  }
  res.plots.push_back({"coarse_grain_ramp", "Coarse graining: ramp curves at l = 1, 2, 4",
                       "superficial velocity U [m/s]", "Delta P [Pa]", false, false,
                       std::move(lines)});
  return res;
}

FBVV_VERIFICATION_CASE("coarse-grain", "Coarse graining: one cohesive cone bed at l = 1, 2, 4",
                       run);

}  // namespace
}  // namespace fbvv::verification
