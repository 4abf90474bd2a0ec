// packed-bed: gas through beds of fixed particles (physics notes §3.3; vv-plan).
//
// Checks the whole coupling chain (particle-cell map -> voidage -> per-particle
// coefficients -> implicit gas drag -> steady SIMPLE -> pressure probes -> particle
// forces) against Ergun (1952), at several superficial velocities:
//
// 1. Planar bed. Fixed spheres on a cubic lattice of spacing a (eps_0 = 1 - pi d^3/(6 a^3)
//    = 0.5), three lattice sites per cell width in x and y and two layers in depth, mapped
//    with cloud-in-cell: with an odd number of sites per cell the CIC weights sum to the
//    same solid volume in every cell (also at the side walls, where the clamp gives
//    (m-1)/2 + 1 + (m-1)/2 = m sites), so the bed interior has exactly eps_0 and the
//    discrete steady equations reduce to -dp/dy = beta U/eps^2 = Ergun. The probes sit
//    two cells inside the bed (CIC smears the bed surface over one cell). Reference:
//    Ergun at eps_0 and U over the probe distance; the residual is the SIMPLE tolerance
//    (1e-10) and the beta fixed point (1e-12), far inside the plan's 2 %.
//    Laws: Kuwagi (Ergun branch) with the resolved pressure-gradient force and with
//    the K30 effective buoyancy; Gidaspow dense branch with phi = 0.82, xi = 1 (Ergun
//    with phi d).
// 2. Force balance: sum of the fluid forces on the particles (drag + pressure force)
//    = Delta P A across the whole bed (pressure of the first minus the last cell row,
//    both in particle-free gas), to 1e-6 relative: with the resolved pressure force the
//    two telescope exactly (pressure_gradient_force.hpp), so only the SIMPLE residual
//    remains. The K30 estimate -grad p ~ f/eps is exact in the bed but not at its two
//    faces (face voidage between eps_0 and 1): its imbalance is reported.
//    Exchange: sum_i F_drag,i = - sum_c V_c S_c to round-off (1e-12 relative).
// 3. Narrow planar wedge (cut cells, free-slip sloped walls), half-width 3.0 -> 4.5 mm
//    over 30.5 mm (half-angle 2.8 deg). The fluid-solver notes measure that in a
//    26.6 deg cone the 2D pressure drop is ~10 % above the 1D estimate (6 % for the
//    planar wedge) because the gas spreads radially; the excess scales with tan^2 of the
//    half-angle, (tan 2.8 / tan 26.6)^2 x 6 % ~ 0.06 %, so at this angle the
//    one-dimensional integration is a valid reference. Particles: cell-centre mapping,
//    round(18 theta_c) (at least 1) lattice sites per cut cell, so the cut cells' voidage
//    differs from eps_0; the reference therefore integrates Ergun over the widening
//    cross-section with the solver's own cell fractions and mapped voidages: in each row
//    the pressure gradient G_j is the one that carries the flux Q through the row's cells
//    in parallel (A U + B U^2 = G per cell, sum of theta_c dx U_c = Q), and Delta P =
//    sum G_j dy between the probe rows (half rows at the ends). Tolerance 2 % (plan).
//    The same integral with eps_0 everywhere and the exact wedge width is reported.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/coupling/bed_correlations.hpp"
#include "solver/coupling/cfd_dem_coupler.hpp"
#include "solver/coupling/pressure_drop_probe.hpp"
#include "verification/common/coupled_bed.hpp"
#include "verification/common/parallel_cells.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using constants::pi;
constexpr double kD = 200e-6, kMu = 2.29e-5, kRho = 9.67e-2;  // Kuwagi shot and gas
const double kA = kD * std::cbrt(pi / 3.0);                   // lattice: eps_0 = 0.5
constexpr double kEps0 = 0.5;
constexpr int kSites = 3;  // lattice sites per cell width (odd: uniform CIC)
constexpr int kLayers = 2;

struct Variant {
  std::string tag, label;
  coupling::DragLaw law;
  coupling::ParticlePressureForce pressure;
  double phi;
};

coupling::CouplerSettings settings_for(const Variant& v, coupling::MappingKernel kernel) {
  coupling::CouplerSettings s;
  s.dem_substeps = 1;
  s.law = v.law;
  s.kuwagi = {kMu, kRho, 0.8};
  s.gidaspow.viscosity = kMu;
  s.gidaspow.density = kRho;
  s.gidaspow.shape_factor = v.phi;
  s.pressure_force = v.pressure;
  s.kernel = kernel;
  s.voidage.dimension = 3;
  s.voidage.depth = kLayers * kA;
  return s;
}

dem::DemSystem fixed_dem(dem::ParticleStore p) {
  return make_dem(std::move(p), {}, 800, 0.9, INFINITY, 1e-6, Vec3::Zero(), dem::PeriodicBox{});
}

struct Solved {
  double dp_probe, dp_total, force_y, drag_y, gas_source_y;
};

void planar(results::CaseResult& r, results::Series& curve) {
  const int nx = 4, ny = 24, bed_lo = 4, bed_hi = 20;  // bed rows [4, 20)
  const double h = kSites * kA;
  dem::ParticleStore store;
  for (int k = 0; k < kLayers; ++k)
    for (int j = 0; j < (bed_hi - bed_lo) * kSites; ++j)
      for (int i = 0; i < nx * kSites; ++i)
        store.add({(i + 0.5) * kA, bed_lo * h + (j + 0.5) * kA, (k + 0.5) * kA}, Vec3::Zero(),
                  Vec3::Zero(), kD / 2, 7800, true);
  const double width = nx * h, depth = kLayers * kA;
  const Variant variants[] = {
      {"kuwagi_resolved", "Kuwagi (Ergun branch), resolved -V grad p", coupling::DragLaw::kuwagi,
       coupling::ParticlePressureForce::resolved_gradient, 1.0},
      {"kuwagi_k30", "Kuwagi (Ergun branch), K30 effective buoyancy", coupling::DragLaw::kuwagi,
       coupling::ParticlePressureForce::k30_effective_buoyancy, 1.0},
      {"gidaspow_phi082", "Gidaspow dense, phi = 0.82, xi = 1, resolved -V grad p",
       coupling::DragLaw::gidaspow, coupling::ParticlePressureForce::resolved_gradient, 0.82},
  };
  const double velocities[] = {0.05, 0.26, 0.6, 1.2};
  double worst_ergun[3] = {0, 0, 0}, worst_balance[3] = {0, 0, 0}, worst_exchange = 0;
  for (double u : velocities) {
    std::vector<double> row{u};
    for (int vi = 0; vi < 3; ++vi) {
      const Variant& v = variants[vi];
      GasColumn col{{nx, ny, 0.0, width, 0.0, ny * h}, u, kRho, kMu, false, nullptr, true};
      GasSetup gas = make_gas_column(col, 3000, 1e-10, false);
      dem::DemSystem dem = fixed_dem(store);
      coupling::CfdDemCoupler cpl(gas.solver, gas.mask, dem,
                                  settings_for(v, coupling::MappingKernel::cloud_in_cell));
      cpl.steady_fixed_bed();
      const auto& g = gas.grid;
      const coupling::PressureDropProbe probe(g, g.y_center(bed_lo + 2), g.y_center(bed_hi - 3));
      const coupling::PressureDropProbe whole(g, g.y_center(0), g.y_center(ny - 1));
      const double dp = probe.measure(gas.mask, gas.solver.pressure());
      const double dp_all = whole.measure(gas.mask, gas.solver.pressure());
      const double ref = coupling::ergun_pressure_gradient(kEps0, kD, u, {kMu, kRho}, v.phi) *
                         (probe.y_high() - probe.y_low());
      const auto& b = cpl.balance();
      const double area = width * depth;
      worst_ergun[vi] = std::max(worst_ergun[vi], rel_error(dp, ref));
      worst_balance[vi] =
          std::max(worst_balance[vi], rel_error(b.total_particle_force().y(), dp_all * area));
      worst_exchange =
          std::max(worst_exchange, std::abs(b.particle_drag.y() + b.gas_drag_source.y()) /
                                       std::abs(b.particle_drag.y()));
      row.push_back(dp / (probe.y_high() - probe.y_low()));
      if (vi == 0) row.push_back(ref / (probe.y_high() - probe.y_low()));
      if (vi == 2) row.push_back(ref / (probe.y_high() - probe.y_low()));
    }
    curve.rows.push_back(row);
  }
  for (int vi = 0; vi < 3; ++vi) {
    const Variant& v = variants[vi];
    r.metrics.push_back(
        at_most("planar_ergun_error_" + v.tag, worst_ergun[vi], 0.02, "1",
                "planar bed, " + v.label + ": max over U of |dP - Ergun| / Ergun inside the bed"));
    if (v.pressure == coupling::ParticlePressureForce::resolved_gradient)
      r.metrics.push_back(at_most(
          "planar_force_balance_" + v.tag, worst_balance[vi], 1e-6, "1",
          "planar bed, " + v.label + ": max |sum F_fluid - dP A| / (dP A) over the whole bed"));
    else
      r.metrics.push_back(info("planar_force_balance_" + v.tag, worst_balance[vi], "1",
                               "planar bed, " + v.label +
                                   ": |sum F_fluid - dP A| / (dP A) (K30's -grad p ~ f/eps is "
                                   "not exact at the bed's faces)"));
  }
  r.metrics.push_back(at_most("exchange_equal_opposite", worst_exchange, 1e-12, "1",
                              "|sum F_drag + sum V S_gas| / |sum F_drag|, all runs"));
}

/// Pressure gradient of one row carrying flux q (per metre depth) through cells in parallel.
double row_gradient(const std::vector<double>& width, const std::vector<double>& eps, double q) {
  std::vector<ErgunCell> cells(width.size());
  for (std::size_t i = 0; i < width.size(); ++i) {
    const double e = eps[i];
    cells[i] = {width[i], 150 * (1 - e) * (1 - e) * kMu / (e * e * e * kD * kD),
                1.75 * (1 - e) * kRho / (e * e * e * kD)};
  }
  return parallel_cells_gradient(cells, q);
}

void wedge(results::CaseResult& r) {
  const int nx = 16, ny = 50, bed_lo = 8, bed_hi = 42, per_cell = kSites * kSites * kLayers;
  const double h = kSites * kA, width = nx * h, height = ny * h, depth = kLayers * kA;
  fluid::WallProfile profile = fluid::conical_profile(0.0, 3.0e-3, height, 4.5e-3, height);
  profile.x_axis = width / 2;
  const fluid::StaggeredGrid grid({nx, ny, 0.0, width, 0.0, height});
  const fluid::GeometryMask mask = fluid::profile_mask(grid, profile);
  dem::ParticleStore store;
  for (int j = bed_lo; j < bed_hi; ++j)
    for (int i = 0; i < nx; ++i) {
      const double theta = mask.cell_fraction[grid.cell(i, j)];
      if (theta <= 0) continue;
      const int n = std::max(1, static_cast<int>(std::lround(theta * per_cell)));
      std::vector<Vec3> sites;
      for (int k = 0; k < kLayers; ++k)
        for (int b = 0; b < kSites; ++b)
          for (int a = 0; a < kSites; ++a)
            sites.push_back({i * h + (a + 0.5) * kA, j * h + (b + 0.5) * kA, (k + 0.5) * kA});
      std::stable_sort(sites.begin(), sites.end(), [&](const Vec3& p, const Vec3& q) {
        return std::abs(p.x() - width / 2) < std::abs(q.x() - width / 2);
      });
      for (int s = 0; s < n; ++s)
        store.add(sites[s], Vec3::Zero(), Vec3::Zero(), kD / 2, 7800, true);
    }
  const Variant v{"kuwagi_resolved", "", coupling::DragLaw::kuwagi,
                  coupling::ParticlePressureForce::resolved_gradient, 1.0};
  double worst = 0, worst_1d = 0;
  for (double u : {0.05, 0.26, 0.6}) {
    GasColumn col{grid.spec(), u, kRho, kMu, false, &profile, true};
    GasSetup gas = make_gas_column(col, 3000, 1e-10, false);
    dem::DemSystem dem = fixed_dem(store);
    coupling::CfdDemCoupler cpl(gas.solver, gas.mask, dem,
                                settings_for(v, coupling::MappingKernel::cell_centre));
    cpl.steady_fixed_bed();
    const int j1 = bed_lo + 2, j2 = bed_hi - 3;
    const coupling::PressureDropProbe probe(grid, grid.y_center(j1), grid.y_center(j2));
    const double dp = probe.measure(gas.mask, gas.solver.pressure());
    const double q = u * 2 * profile.half_width(0.0);
    double ref = 0, ref_1d = 0;
    for (int j = j1; j <= j2; ++j) {
      std::vector<double> w(nx), e(nx);
      for (int i = 0; i < nx; ++i) {
        w[i] = gas.mask.cell_fraction[grid.cell(i, j)] * h;
        e[i] = cpl.voidage().voidage[grid.cell(i, j)];
      }
      const double f = (j == j1 || j == j2) ? 0.5 : 1.0;
      ref += f * h * row_gradient(w, e, q);
      const double area = 2 * profile.half_width(grid.y_center(j));
      ref_1d += f * h * coupling::ergun_pressure_gradient(kEps0, kD, q / area, {kMu, kRho});
    }
    worst = std::max(worst, rel_error(dp, ref));
    worst_1d = std::max(worst_1d, rel_error(dp, ref_1d));
    (void)depth;
  }
  r.metrics.push_back(at_most("wedge_ergun_error", worst, 0.02, "1",
                              "narrow wedge (2.8 deg): max over U of |dP - integrated Ergun| / "
                              "Ergun, with the solver's cell fractions and mapped voidages"));
  r.metrics.push_back(info("wedge_ergun_error_uniform_eps", worst_1d, "1",
                           "same, Ergun at eps_0 over the exact wedge width (cut-cell voidage "
                           "rounding not accounted for)"));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Packed bed: pressure drop vs Ergun, force balance";
  r.description =
      "Fixed particles, steady gas through the coupled chain; planar lattice bed (three laws) and "
      "a narrow cut-cell wedge against Ergun; sum of fluid forces = dP A; exchange equal and "
      "opposite.";
  results::Series curve{"packed_bed_dp",
                        {"U [m/s]", "kuwagi resolved [Pa/m]", "Ergun [Pa/m]", "kuwagi K30 [Pa/m]",
                         "gidaspow phi 0.82 [Pa/m]", "Ergun phi 0.82 [Pa/m]"},
                        {}};
  planar(r, curve);
  wedge(r);
  r.series.push_back(std::move(curve));
  r.plots.push_back(
      {"packed_bed_dp",
       "Packed bed (eps = 0.5, d = 200 um, Kuwagi gas): pressure gradient vs U",
       "superficial velocity U [m/s]",
       "-dp/dy [Pa/m]",
       false,
       false,
       {{"packed_bed_dp", "U [m/s]", "kuwagi resolved [Pa/m]", "CFD-DEM, Kuwagi", "points"},
        {"packed_bed_dp", "U [m/s]", "Ergun [Pa/m]", "Ergun", "lines"},
        {"packed_bed_dp", "U [m/s]", "gidaspow phi 0.82 [Pa/m]", "CFD-DEM, Gidaspow phi 0.82",
         "points"},
        {"packed_bed_dp", "U [m/s]", "Ergun phi 0.82 [Pa/m]", "Ergun, phi 0.82", "lines"}}});
  return r;
}

FBVV_VERIFICATION_CASE("packed-bed", "Fixed bed: dP vs Ergun (planar, wedge), sum drag = dP A",
                       run);

}  // namespace
}  // namespace fbvv::verification
