// packed-cone: gas through fixed particles filling a cone, on the axisymmetric r-z gas
// grid coupled to 3D particles (issue 12 item 4; physics notes §2, §3.2;
// docs/coupling.md, "Axisymmetric coupling").
//
// Vessel: a cone of half-angle 3 deg widening from R_i = 21.0 mm at the distributor
// (y = 0) to R_o = 24.4 mm at the column top (65 mm), with a particle-free inlet pipe
// of radius R_i three cell rows long below the distributor (so that the bed does not
// touch the inlet face, which has no gas momentum equation: docs/coupling.md). Gas: air
// (1.2 kg/m^3, 1.8e-5 Pa s), creeping-flow momentum (no gas convection, viscous stress
// at mu/100 - item 2 -, no gas gravity), free-slip cut walls; steady SIMPLE to 1e-10. Grid: 12 x 35
// cells of 2.03 mm. Particles: 1 mm spheres, fixed, filling the cone from the distributor to h0 =
// 24 rows (48.7 mm), the full cone (sector angle 2 pi), built in code: a ring lattice of spacing a
// = d (pi/3)^(1/3) (solid fraction 0.5) with two rings per radial cell width and two layers per
// cell height, each ring holding round(2 pi r / a) particles; a cut cell keeps the innermost
// round(theta_c n_full) (at least 1) of a full cell's n_full sites, so its voidage stays near the
// lattice's, and a sliver with theta_c n_full < 1 gets one sphere of diameter d (theta_c
// n_full)^(1/3) (the lattice's solid fraction, no voidage clamp; the reference takes each cell's
// diameter). The measured voidages enter the reference, whatever they are. Cell-centre mapping; the
// resolved pressure force -V_p grad p. Superficial velocities 0.05, 0.2, 0.5, 1 m/s (Re_p = 3 to
// 67: viscous and inertial Ergun terms).
//
// 1. Delta P against Ergun integrated over the cone at the bed's measured voidage
//    profile: between the centres of rows two inside the bed bottom and three inside its
//    top (the probes of packed-bed's wedge; the bed faces' half cells are not Ergun's),
//    the reference gradient G_j of each row is the one that carries the flux Q through
//    the row's cells in parallel (open cross-section theta_c V_c / dy per radian, the
//    solver's own cell fractions and mapped voidages, A U + B U^2 = G per cell with
//    Ergun's A, B), Delta P = sum_j G_j dy (half rows at the ends). Laws: Kuwagi's dense
//    branch (Ergun with d), and Gidaspow's dense branch with phi = 0.82, xi = 0.3 (xi times
//    Ergun with phi d; S2's values at Bo_g = 5). Tolerance 2 % (vv-plan). Why the 1D
//    integration is valid here: docs/fluid-solver.md measured the 2D radial-spreading
//    excess over a 1D integration at ~10 % in a 26.6 deg cone; it scales with tan^2 of
//    the half-angle (packed-bed's wedge), so at 3 deg it is (tan 3 / tan 26.6)^2 x 10 %
//    ~ 0.1 % - the cone angle is chosen narrow so that the reference is valid. The same
//    filling in a 15 deg cone (the default vessel's half-angle) is run once and its error
//    reported: (tan 15 / tan 3)^2 x 0.1 % ~ 3 % predicted, beyond the tolerance, so a
//    wide cone needs a 2D reference, not this one.
// 2. Force balance: the y-momentum of the whole gas at steady state. Summing the gas
//    momentum equations of all y-faces with the particle forces (drag: equal and
//    opposite; pressure force: the (1 - eps) share of each half control volume,
//    gas_interpolation.hpp), the pressure terms sum by parts, column by column, to
//      sum_i F_y,i = Delta P A_in - F_wall,y,
//      Delta P A_in = sum_i (p_i0 - p_ref) A_i,1      (the inlet-pipe row; p_ref the top
//                                                       row's pressure weighted with A),
//      F_wall,y = -sum_cells (p_c - p_ref) (A_i,j+1 - A_i,j),
//    A_i,f = V_f / dy the mean cross-section of the momentum control volume of y-face f
//    (V_f the mean fluid volume of the two cells; 0 for faces without an equation: the
//    inlet, the outlet, the faces the mask closes). A_i,j+1 - A_i,j is the horizontal
//    projection of the cut wall in cell (i, j) as the discrete gas sees it, so F_wall,y
//    is the vertical force of the gauge gas pressure on the inclined wall (downward:
//    the bed carries more than Delta P A_in). What remains is the SIMPLE residual
//    (1e-10) and the beta fixed point (1e-12), and the gas's viscous stress, which the
//    balance does not contain: the steady solve needs it (a particle-free cell has no
//    momentum coefficient without it), and on the faces the mask closes it acts on the
//    pinned velocity as a normal stress on the wall. At the air viscosity it is ~1e-6 of
//    the drag (measured 0.5e-6 for Ergun at 0.2 m/s - reported by one run at full
//    viscosity - and 1.2e-6 for Gidaspow with xi = 0.3 at 0.05 m/s), so the stress uses a hundredth
//    of the air viscosity (the drag laws keep the full one; Ergun's fixed bed has no viscous-stress
//    term), leaving ~1e-8: tolerance 1e-6 relative. The wall force with the geometric projection
//    (open area of the cell's top face minus its bottom face) is reported beside it (they differ at
//    O(dy^2)).
// 3. Exchange: sum over slots of the r and y drag on the particles = - Theta x the gas's
//    drag sources, to round-off (1e-12 relative); the azimuthal part has no gas
//    counterpart and is reported (0 for particles at rest).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "solver/core/cone_geometry.hpp"
#include "solver/core/constants.hpp"
#include "solver/coupling/cfd_dem_coupler.hpp"
#include "solver/coupling/cone_gas_domain.hpp"
#include "solver/coupling/pressure_drop_probe.hpp"
#include "solver/fluid/cut_wall_shear.hpp"
#include "solver/fluid/geometry_mask.hpp"
#include "verification/common/coupled_bed.hpp"
#include "verification/common/parallel_cells.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using constants::pi;
constexpr double kD = 1e-3, kMu = 1.8e-5, kRhoG = 1.2, kRhoP = 2500;  // glass in air
const double kA = kD * std::cbrt(pi / 3.0);  // lattice spacing: solid fraction 1/2
constexpr int kNr = 12, kPipeRows = 3, kBedRows = 24, kFreeRows = 8;
constexpr double kHalfAngleDeg = 3.0, kFullCone = 2 * pi, kSector60 = pi / 3;
// The gas's viscous stress (needed by the steady solve in the particle-free cells) at a
// hundredth of the air viscosity: see the header, item 2.
constexpr double kStressFactor = 0.01;
const double kCell = 2 * kA;  // two lattice sites per cell width and height

struct Variant {
  std::string tag, label;
  coupling::DragLaw law;
  double phi, xi;
};

const Variant kErgun{"ergun", "Kuwagi dense branch (Ergun, d)", coupling::DragLaw::kuwagi, 1.0,
                     1.0};
const Variant kGidaspow{"gidaspow", "Gidaspow dense branch, phi = 0.82, xi = 0.3",
                        coupling::DragLaw::gidaspow, 0.82, 0.3};

/// The vessel: half-angle `half_angle_deg`, R_o = nr cells, reached at the column top.
ConeGeometry vessel(double half_angle_deg, int nr) {
  ConeGeometry c;
  c.top_radius = nr * kCell;
  c.included_angle_deg = 2 * half_angle_deg;
  const double column = (kBedRows + kFreeRows) * kCell;
  c.inlet_radius = c.top_radius - column * std::tan(c.half_angle());
  c.column_height = c.cone_height();  // the cone reaches R_o at the column top
  c.base_height = 0;
  return c;
}

/// The fixed bed: ring-lattice sites per cell of the bed rows (see the header); the
/// particle diameter of each cell (0: no particles) goes to `cell_diameter`.
dem::ParticleStore fill_cone(const fluid::StaggeredGrid& g, const fluid::GeometryMask& mask,
                             double sector, std::vector<double>& cell_diameter) {
  dem::ParticleStore store;
  cell_diameter.assign(g.cell_count(), 0.0);
  for (int j = kPipeRows; j < kPipeRows + kBedRows; ++j)
    for (int i = 0; i < g.nx(); ++i) {
      const double theta = mask.cell_fraction[g.cell(i, j)];
      if (!(theta > 0)) continue;
      std::vector<Vec3> sites;
      for (int l = 0; l < 2; ++l)
        for (int q = 0; q < 2; ++q) {
          const double r = g.x_face_position(i) + (q + 0.5) * 0.5 * g.dx();
          const double y = g.y_face_position(j) + (l + 0.5) * 0.5 * g.dy();
          const int m = std::max(1, static_cast<int>(std::lround(sector * r / kA)));
          for (int k = 0; k < m; ++k) {
            const double phi = (k + 0.5) * sector / m + 0.5 * l * sector / m;
            sites.push_back({r * std::cos(phi), y, r * std::sin(phi)});
          }
        }
      const double share = theta * static_cast<double>(sites.size());
      std::size_t n = sites.size();
      double d = kD;
      if (theta < 1 - 1e-12) {
        std::stable_sort(sites.begin(), sites.end(), [](const Vec3& a, const Vec3& b) {
          return std::hypot(a.x(), a.z()) < std::hypot(b.x(), b.z());
        });
        n = std::max<std::size_t>(1, std::lround(share));
        // A sliver that one sphere would overfill gets one smaller sphere of the
        // lattice's solid fraction instead (no voidage clamp).
        if (share < 1) d = kD * std::cbrt(share);
      }
      for (std::size_t s = 0; s < n; ++s)
        store.add(sites[s], Vec3::Zero(), Vec3::Zero(), d / 2, kRhoP, true);
      cell_diameter[g.cell(i, j)] = d;
    }
  return store;
}

/// Ergun coefficients of -dp/dy = A U + B U^2 at voidage e (xi times Ergun with phi d).
void ergun_coefficients(double e, double d, const Variant& v, double& a, double& b) {
  const double pd = v.phi * d;
  a = v.xi * 150 * (1 - e) * (1 - e) * kMu / (e * e * e * pd * pd);
  b = v.xi * 1.75 * (1 - e) * kRhoG / (e * e * e * pd);
}

/// Pressure gradient of one row carrying flux q through its cells in parallel.
double row_gradient(const std::vector<double>& area, const std::vector<double>& eps,
                    const std::vector<double>& diameter, double q, const Variant& v) {
  std::vector<ErgunCell> cells(area.size());
  for (std::size_t i = 0; i < area.size(); ++i) {
    cells[i].area = area[i];
    if (area[i] > 0) ergun_coefficients(eps[i], diameter[i], v, cells[i].a, cells[i].b);
  }
  return parallel_cells_gradient(cells, q);
}

struct Worst {
  double ergun = 0, balance = 0, exchange = 0, azimuthal = 0, wall_share = 0, wall_geo = 0,
         distributor = 0, uniform = 0;
};

struct ConeRun {
  std::size_t particles = 0;
  int clamped = 0, dilute = 0;
  double inlet_radius = 0;
  std::vector<Worst> worst;                  ///< per variant
  std::vector<std::vector<double>> dp_rows;  ///< U, then (CFD, reference) per variant
  std::vector<std::vector<double>> voidage_rows;
};

/// One vessel, steady gas at each velocity for each variant. `stress_factor` scales the
/// viscosity of the gas's viscous stress (not of the drag laws).
ConeRun run_cone(double half_angle_deg, int nr, double sector,
                 const std::vector<double>& velocities, const std::vector<Variant>& variants,
                 double stress_factor) {
  const ConeGeometry cone = vessel(half_angle_deg, nr);
  const coupling::ConeGasDomain dom =
      coupling::cone_gas_domain(cone, nr, kPipeRows + kBedRows + kFreeRows, kPipeRows * kCell);
  const fluid::StaggeredGrid grid(dom.grid);
  const fluid::GeometryMask mask = fluid::profile_mask(grid, dom.wall);
  std::vector<double> cell_diameter;
  const dem::ParticleStore store = fill_cone(grid, mask, sector, cell_diameter);
  const int ny = grid.ny(), nx = grid.nx();
  const double dy = grid.dy();
  ConeRun out;
  out.particles = store.size();
  out.inlet_radius = cone.inlet_radius;
  out.worst.resize(variants.size());
  // One DEM system of fixed particles for every run (the coupler only reads it in a
  // steady solve); its box encloses the vessel so that the neighbour grid is not one cell.
  dem::PeriodicBox box;
  box.min = Vec3(-cone.top_radius, grid.spec().y_min, -cone.top_radius);
  box.max = Vec3(cone.top_radius, grid.spec().y_max, cone.top_radius);
  dem::DemSystem dem = make_dem(store, {}, 1000, 0.9, INFINITY, 1e-6, Vec3::Zero(), box);
  for (double u : velocities) {
    std::vector<double> row{u};
    for (std::size_t vi = 0; vi < variants.size(); ++vi) {
      const Variant& v = variants[vi];
      Worst& w = out.worst[vi];
      fluid::GasPhysics physics;
      physics.convection = false;
      physics.viscous_stress = true;
      physics.gravity = false;
      physics.cut_walls_no_slip = false;
      fluid::SimpleSettings simple;  // Patankar's SIMPLE, default relaxation
      simple.max_iterations = 3000;
      simple.momentum_tolerance = simple.mass_tolerance = 1e-10;
      fluid::GasSolver gas(grid, mask, fluid::no_cut_wall_shear(grid),
                           coupling::cone_boundary_conditions(grid, u, false),
                           {kRhoG, kMu * stress_factor}, physics, simple);
      coupling::CouplerSettings cs;
      cs.dem_substeps = 1;
      cs.law = v.law;
      cs.kuwagi = {kMu, kRhoG, 0.8};
      cs.gidaspow.viscosity = kMu;
      cs.gidaspow.density = kRhoG;
      cs.gidaspow.shape_factor = v.phi;
      cs.gidaspow.drag_scale = v.xi;
      cs.pressure_force = coupling::ParticlePressureForce::resolved_gradient;
      cs.kernel = coupling::MappingKernel::cell_centre;
      cs.voidage = {3, sector, coupling::Voidage2DTo3D::hoomans, 0.1};
      coupling::CfdDemCoupler cpl(gas, mask, dem, cs);
      const fluid::SimpleReport rep = cpl.steady_fixed_bed();
      if (!rep.converged)
        throw NumericalError(fmt::format("packed-cone: steady gas not converged at U = {}", u));
      const auto& eps = cpl.voidage().voidage;
      const auto& vol = gas.state().metrics.fluid_volume;
      const auto& p = gas.pressure();
      out.clamped = std::max(out.clamped, cpl.voidage().clamped_cells);
      // 1. Delta P between the probe rows against the row-parallel Ergun integral.
      const int j1 = kPipeRows + 2, j2 = kPipeRows + kBedRows - 3;
      const coupling::PressureDropProbe probe(grid, grid.y_center(j1), grid.y_center(j2));
      const double dp = probe.measure(mask, p);
      double q = 0;  // inflow per radian
      for (int i = 0; i < nx; ++i) q += gas.state().metrics.open_area[1][grid.y_face(i, 0)];
      q *= u;
      double ref = 0, ref_uniform = 0, ref_bed = 0;
      double eps_bed = 0, vol_bed = 0;
      for (int j = kPipeRows; j < kPipeRows + kBedRows; ++j)
        for (int i = 0; i < nx; ++i) {
          eps_bed += eps[grid.cell(i, j)] * vol[grid.cell(i, j)];
          vol_bed += vol[grid.cell(i, j)];
        }
      eps_bed /= vol_bed;
      for (int j = kPipeRows; j < kPipeRows + kBedRows; ++j) {
        std::vector<double> area(nx), e(nx), dc(nx);
        for (int i = 0; i < nx; ++i) {
          area[i] = vol[grid.cell(i, j)] / dy;
          e[i] = eps[grid.cell(i, j)];
          dc[i] = cell_diameter[grid.cell(i, j)];
          if (area[i] > 0 && e[i] >= 0.8) ++out.dilute;
        }
        const double G = row_gradient(area, e, dc, q, v);
        ref_bed += G * dy;
        if (j < j1 || j > j2) continue;
        const double f = (j == j1 || j == j2) ? 0.5 : 1.0;
        ref += f * dy * G;
        // Ergun at the bed's mean voidage over the exact cone cross-section R(y)^2 / 2.
        const double R = cone.radius_at_height(grid.y_center(j));
        double a, b;
        ergun_coefficients(eps_bed, kD, v, a, b);
        const double us = q / (R * R / 2);
        ref_uniform += f * dy * (a * us + b * us * us);
      }
      w.ergun = std::max(w.ergun, rel_error(dp, ref));
      w.uniform = std::max(w.uniform, rel_error(dp, ref_uniform));
      const coupling::PressureDropProbe whole(grid, 0.0, kBedRows * kCell);
      w.distributor = std::max(w.distributor, rel_error(whole.measure(mask, p), ref_bed));
      // 2. Force balance with the wall's pressure force.
      const auto& ay = gas.state().metrics.open_area[1];
      auto cv_area = [&](int i, int f) {  // A_i,f: mean cross-section of y-face f's CV
        if (f <= 0 || f >= ny || !(ay[grid.y_face(i, f)] > 0)) return 0.0;
        return 0.5 * (vol[grid.cell(i, f - 1)] + vol[grid.cell(i, f)]) / dy;
      };
      // p_ref: the top row's pressure weighted with A_i,ny-1, so that the top row's term
      // (p_i,ny-1 - p_ref)(0 - A_i,ny-1) of the sum by parts vanishes.
      double p_ref = 0, a_top = 0;
      for (int i = 0; i < nx; ++i) {
        p_ref += cv_area(i, ny - 1) * p[grid.cell(i, ny - 1)];
        a_top += cv_area(i, ny - 1);
      }
      p_ref /= a_top;
      double inlet_term = 0, wall = 0, wall_geo = 0;
      for (int i = 0; i < nx; ++i) {
        inlet_term += (p[grid.cell(i, 0)] - p_ref) * cv_area(i, 1);
        for (int j = 1; j < ny - 1; ++j) {
          const double gauge = p[grid.cell(i, j)] - p_ref;
          wall -= gauge * (cv_area(i, j + 1) - cv_area(i, j));
          wall_geo -= gauge * (ay[grid.y_face(i, j + 1)] - ay[grid.y_face(i, j)]);
        }
      }
      const auto& bal = cpl.balance();
      const double fy = bal.total_particle_force().y() / sector;  // per radian
      w.balance = std::max(w.balance, rel_error(fy, inlet_term - wall));
      w.wall_share = std::max(w.wall_share, -wall / inlet_term);
      w.wall_geo = std::max(w.wall_geo, std::abs(wall_geo - wall) / std::abs(wall));
      // 3. Exchange.
      const double scale = std::abs(bal.particle_drag.y());
      w.exchange =
          std::max({w.exchange, std::abs(bal.particle_drag.x() + bal.gas_drag_source.x()) / scale,
                    std::abs(bal.particle_drag.y() + bal.gas_drag_source.y()) / scale});
      w.azimuthal = std::max(w.azimuthal, std::abs(bal.particle_drag.z()) / scale);
      row.push_back(dp);
      row.push_back(ref);
      if (u == velocities.front() && vi == 0)
        for (int j = 0; j < ny; ++j) {
          double se = 0, sv = 0, we = 0, wv = 0;
          for (int i = 0; i < nx; ++i) {
            const int c = grid.cell(i, j);
            se += eps[c] * vol[c];
            sv += vol[c];
            if (mask.cell_fraction[c] > 0 && mask.cell_fraction[c] < 1) {
              we += eps[c] * vol[c];
              wv += vol[c];
            }
          }
          out.voidage_rows.push_back({grid.y_center(j), se / sv,
                                      dom.wall.half_width(grid.y_center(j)),
                                      wv > 0 ? we / wv : 1.0});
        }
    }
    out.dp_rows.push_back(row);
  }
  return out;
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Packed cone: dP vs integrated Ergun / Gidaspow, force balance with the wall";
  r.description =
      "Fixed 1 mm spheres filling a 3 deg half-angle cone (full cone) on the axisymmetric gas "
      "grid: dP against Ergun and Gidaspow (phi 0.82, xi 0.3) integrated row by row over the "
      "measured voidages and cell fractions; sum of fluid forces = dP A_in - wall pressure force; "
      "exchange equal and opposite. Reported: the same with the gas's full viscous stress, and "
      "the reference's radial-spreading error in a 15 deg cone.";
  const std::vector<Variant> variants{kErgun, kGidaspow};
  const ConeRun main =
      run_cone(kHalfAngleDeg, kNr, kFullCone, {0.05, 0.2, 0.5, 1.0}, variants, kStressFactor);
  const ConeRun sector = run_cone(kHalfAngleDeg, kNr, kSector60, {0.2}, {kErgun}, kStressFactor);
  const ConeRun full_mu = run_cone(kHalfAngleDeg, kNr, kFullCone, {0.2}, {kErgun}, 1.0);
  const ConeRun wide = run_cone(15.0, 19, kFullCone, {0.2}, {kErgun}, kStressFactor);
  r.metrics.push_back(info("particles", static_cast<double>(main.particles), "1",
                           "fixed spheres filling the 3 deg cone to h0 (full cone)"));
  r.metrics.push_back(info("inlet_radius", main.inlet_radius, "m", "R_i of the 3 deg cone"));
  r.metrics.push_back(info("clamped_cells", main.clamped, "1",
                           "cells whose voidage was raised to min_voidage (none expected: "
                           "slivers get one smaller sphere)"));
  r.metrics.push_back(at_most("dilute_bed_cells", main.dilute, 0, "1",
                              "bed cells at eps >= 0.8 (the reference integrates the dense "
                              "branch; the filling keeps every cell dense)"));
  for (std::size_t vi = 0; vi < variants.size(); ++vi) {
    const Variant& v = variants[vi];
    const Worst& w = main.worst[vi];
    r.metrics.push_back(at_most(
        "ergun_error_" + v.tag, w.ergun, 0.02, "1",
        v.label + ": max over U of |dP - integrated reference| / reference between the probes, "
                  "row by row over the measured voidages and cell fractions"));
    r.metrics.push_back(at_most("force_balance_" + v.tag, w.balance, 1e-6, "1",
                                v.label + ": max |sum F_y - (dP A_in - F_wall,y)| / (dP A_in - "
                                          "F_wall,y) over U (discrete wall projection)"));
    r.metrics.push_back(at_most("exchange_equal_opposite_" + v.tag, w.exchange, 1e-12, "1",
                                v.label + ": |sum F_drag + Theta sum V S_gas| / |sum F_drag,y|, r "
                                          "and y components"));
    r.metrics.push_back(info("azimuthal_drag_" + v.tag, w.azimuthal, "1",
                             "|azimuthal part of sum F_drag| / |sum F_drag,y| (no gas "
                             "counterpart; particles at rest)"));
    r.metrics.push_back(info("wall_force_share_" + v.tag, w.wall_share, "1",
                             "-F_wall,y / (dP A_in): the part of the bed's fluid force the "
                             "inclined wall's gauge pressure adds"));
    r.metrics.push_back(info("wall_force_geometric_difference_" + v.tag, w.wall_geo, "1",
                             "|F_wall (face-aperture projection) - F_wall (control-volume "
                             "projection)| / |F_wall|"));
    r.metrics.push_back(info("ergun_error_distributor_" + v.tag, w.distributor, "1",
                             "dP from the distributor to the bed top against the reference over "
                             "the whole bed (the bed faces' half cells included)"));
    r.metrics.push_back(info("ergun_error_uniform_eps_" + v.tag, w.uniform, "1",
                             "dP between the probes against Ergun at the bed's mean voidage over "
                             "the exact cone cross-section (cut-cell voidages not accounted for)"));
  }
  r.metrics.push_back(at_most("ergun_error_sector60", sector.worst[0].ergun, 0.02, "1",
                              "60 deg sector (Theta = pi/3, its own ring lattice), Ergun, U = 0.2 "
                              "m/s: as ergun_error_ergun"));
  r.metrics.push_back(at_most("force_balance_sector60", sector.worst[0].balance, 1e-6, "1",
                              "60 deg sector: as force_balance_ergun"));
  r.metrics.push_back(at_most("exchange_equal_opposite_sector60", sector.worst[0].exchange, 1e-12,
                              "1", "60 deg sector: as exchange_equal_opposite_ergun"));
  r.metrics.push_back(info("dp_sector60_over_full_cone", sector.dp_rows[0][1] / main.dp_rows[1][1],
                           "1",
                           "dP between the probes at U = 0.2 m/s, 60 deg sector / full cone (the "
                           "lattices differ near the axis)"));
  r.metrics.push_back(info("particles_sector60", static_cast<double>(sector.particles), "1",
                           "fixed spheres of the 60 deg sector"));
  r.metrics.push_back(info("force_balance_full_viscous_stress", full_mu.worst[0].balance, "1",
                           "Ergun, U = 0.2 m/s, gas viscous stress at the full air viscosity: "
                           "the stress on the cut cells' closed faces enters the balance"));
  r.metrics.push_back(info("ergun_error_full_viscous_stress", full_mu.worst[0].ergun, "1",
                           "the same run against the integrated Ergun"));
  r.metrics.push_back(info("ergun_error_15deg", wide.worst[0].ergun, "1",
                           fmt::format("15 deg half-angle cone (R_i = {:.1f} mm), U = 0.2 m/s: "
                                       "the 2D radial spreading the 1D row-by-row reference "
                                       "does not hold",
                                       1e3 * wide.inlet_radius)));
  r.metrics.push_back(info("force_balance_15deg", wide.worst[0].balance, "1",
                           "the 15 deg cone's force balance with the wall"));
  r.metrics.push_back(info("wall_force_share_15deg", wide.worst[0].wall_share, "1",
                           "-F_wall,y / (dP A_in) in the 15 deg cone"));
  r.series.push_back({"packed_cone_dp",
                      {"U [m/s]", "ergun cfd [Pa]", "ergun reference [Pa]", "gidaspow cfd [Pa]",
                       "gidaspow reference [Pa]"},
                      main.dp_rows});
  r.series.push_back({"packed_cone_voidage",
                      {"y [m]", "row voidage [1]", "wall radius [m]", "wall cells voidage [1]"},
                      main.voidage_rows});
  r.plots.push_back(
      {"packed_cone_dp",
       "Packed cone (d = 1 mm, 3 deg half-angle, air): dP between the probes vs U",
       "superficial velocity at the distributor U [m/s]",
       "dP [Pa]",
       false,
       false,
       {{"packed_cone_dp", "U [m/s]", "ergun cfd [Pa]", "CFD-DEM, Kuwagi/Ergun", "points"},
        {"packed_cone_dp", "U [m/s]", "ergun reference [Pa]", "Ergun, integrated row by row",
         "lines"},
        {"packed_cone_dp", "U [m/s]", "gidaspow cfd [Pa]", "CFD-DEM, Gidaspow phi 0.82 xi 0.3",
         "points"},
        {"packed_cone_dp", "U [m/s]", "gidaspow reference [Pa]", "Gidaspow, integrated row by row",
         "lines"}}});
  r.plots.push_back(
      {"packed_cone_voidage",
       "Packed cone: measured voidage by row (U = 0.05 m/s)",
       "height y [m]",
       "voidage [1]",
       false,
       false,
       {{"packed_cone_voidage", "y [m]", "row voidage [1]", "row mean", "linespoints"},
        {"packed_cone_voidage", "y [m]", "wall cells voidage [1]", "cut cells", "linespoints"}}});
  return r;
}

FBVV_VERIFICATION_CASE("packed-cone",
                       "Packed cone: dP vs integrated Ergun/Gidaspow, sum drag = dP A_in - F_wall",
                       run);

}  // namespace
}  // namespace fbvv::verification
