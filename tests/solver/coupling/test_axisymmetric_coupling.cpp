// 3D particles on an axisymmetric (r-z) gas grid (particle_cell_map.hpp, voidage_mapping,
// gas_interpolation, momentum_exchange): the particle volume is conserved exactly for
// both kernels, the full cone and a sector, with and without cut cells; uniform and
// radially linear fields are interpolated exactly (u_r -> 0 on the axis); the r-z drag
// exchange is equal and opposite to round-off for both laws and kernels, the azimuthal
// part being the particles' own; the pressure gradient's axis and cut-wall rule; a
// particle outside the grid is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/core/random.hpp"
#include "solver/coupling/gidaspow_particle_force.hpp"
#include "solver/coupling/kuwagi_particle_force.hpp"
#include "solver/coupling/momentum_exchange.hpp"
#include "solver/coupling/voidage_mapping.hpp"
#include "solver/fluid/flow_metrics.hpp"

using namespace fbvv;
using namespace fbvv::coupling;
using constants::pi;

namespace {
constexpr double kR = 6e-3, kH = 8e-3;  // grid r in [0, 6 mm], y in [0, 8 mm]

fluid::StaggeredGrid axi_grid(int nr = 6, int ny = 8) {
  return fluid::StaggeredGrid({nr, ny, 0.0, kR, 0.0, kH, fluid::CoordinateSystem::axisymmetric});
}

/// A cone from r = 3 mm at y = 0 to 6 mm at y = 8 mm.
fluid::WallProfile cone() {
  return fluid::conical_profile(0.0, 3e-3, kH, kR, kH);
}

/// n points uniform in the sector 0 <= phi < sector of the region r < R(y) (rejection).
void random_in(const fluid::WallProfile& wall, double sector, int n, std::vector<Vec3>& x,
               std::vector<double>& r, Random& rng) {
  while (static_cast<int>(x.size()) < n) {
    const double y = rng.uniform(0, kH), rad = kR * std::sqrt(rng.uniform(0, 1));
    if (rad >= wall.half_width(y)) continue;
    const double phi = rng.uniform(0, sector);
    x.push_back({rad * std::cos(phi), y, rad * std::sin(phi)});
    r.push_back(rng.uniform(40e-6, 80e-6));
  }
}

std::vector<double> fluid_volume(const fluid::StaggeredGrid& g, const fluid::GeometryMask& m) {
  return fluid::flow_metrics(g, m).fluid_volume;
}
}  // namespace

TEST(AxisymmetricCoupling, VolumeConservedBothKernelsFullConeAndSectorWithCutCells) {
  const auto g = axi_grid();
  const auto wall = cone();
  for (const bool cut : {false, true}) {
    const auto mask = cut ? fluid::profile_mask(g, wall) : fluid::open_mask(g);
    const auto open_wall = fluid::conical_profile(0.0, kR, kH, kR, kH);
    for (const double sector : {2 * pi, pi / 6}) {
      Random rng(11);
      std::vector<Vec3> x;
      std::vector<double> rad;
      random_in(cut ? wall : open_wall, sector, 2000, x, rad, rng);
      x.push_back({0, 0, 0});  // on the axis, at the corners
      rad.push_back(60e-6);
      x.push_back({kR, kH, 0});
      rad.push_back(60e-6);
      double total = 0;
      for (double ri : rad) total += sphere_volume(ri);
      for (auto k : {MappingKernel::cell_centre, MappingKernel::cloud_in_cell}) {
        ParticleCellMap map(g, k);
        map.update(x);
        VoidageField f;
        map_voidage(g, mask, map, rad, {3, sector, Voidage2DTo3D::hoomans, 1e-3}, f);
        double from_eps = 0, solid = 0;
        for (int j = 0; j < g.ny(); ++j)
          for (int i = 0; i < g.nx(); ++i) {
            const int c = g.cell(i, j);
            solid += f.solid_volume[c];
            from_eps += (1 - f.voidage[c]) * mask.cell_fraction[c] * g.cell_volume(i, j);
          }
        EXPECT_NEAR(solid * sector, total, 1e-13 * total);
        if (f.clamped_cells == 0) {
          EXPECT_NEAR(from_eps * sector, total, 1e-12 * total) << cut << " " << sector;
        } else {
          // The corner particle at (R, H) sits in a cell the cone barely enters.
          EXPECT_TRUE(cut);
        }
        for (std::size_t i = 0; i < x.size(); ++i) {
          double w = 0;
          for (int s = 0; s < max_cells_per_particle; ++s) w += map.weight(i, s);
          EXPECT_NEAR(w, 1.0, 1e-15);
        }
      }
    }
  }
}

TEST(AxisymmetricCoupling, VoidageOfOneAnnularCellFromItsParticles) {
  // 40 particles in cell (2, 3) of the full cone: eps = 1 - 40 V_p / (2 pi V_c).
  const auto g = axi_grid();
  const auto mask = fluid::open_mask(g);
  std::vector<Vec3> x;
  for (int k = 0; k < 40; ++k) {
    const double phi = 2 * pi * k / 40.0;
    x.push_back({2.5e-3 * std::cos(phi), 3.5e-3, 2.5e-3 * std::sin(phi)});
  }
  const std::vector<double> rad(x.size(), 100e-6);
  ParticleCellMap map(g, MappingKernel::cell_centre);
  map.update(x);
  VoidageField f;
  map_voidage(g, mask, map, rad, {3, 2 * pi, Voidage2DTo3D::hoomans, 0.1}, f);
  const double vc = 2 * pi * 2.5e-3 * 1e-3 * 1e-3;  // 2 pi r_c dr dz
  EXPECT_NEAR(f.voidage[g.cell(2, 3)], 1 - 40 * sphere_volume(100e-6) / vc, 1e-14);
  EXPECT_EQ(f.voidage[g.cell(1, 3)], 1.0);
}

TEST(AxisymmetricCoupling, UniformAndRadiallyLinearFieldsInterpolatedExactly) {
  const auto g = axi_grid();
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(g.cell_count()), uy = zero, ur_lin = zero,
                  ur_const = zero;
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i) {
      uy[g.cell(i, j)] = 0.7;
      ur_lin[g.cell(i, j)] = 40.0 * g.x_center(i);  // u_r = a r
      ur_const[g.cell(i, j)] = 0.3;
    }
  Random rng(2);
  for (int n = 0; n < 500; ++n) {
    // Radii from the axis to the last centre, some within the axis half cell.
    const double rad = n < 100 ? rng.uniform(0, 0.5e-3) : rng.uniform(0, kR - 0.5e-3);
    const double phi = rng.uniform(0, 2 * pi), y = rng.uniform(0, kH);
    const Vec3 p(rad * std::cos(phi), y, rad * std::sin(phi));
    const Vec3 rhat = rad > 0 ? Vec3(p.x() / rad, 0, p.z() / rad) : Vec3::UnitX();
    for (auto k : {MappingKernel::cell_centre, MappingKernel::cloud_in_cell}) {
      ParticleCellMap map(g, k);
      map.update({p});
      // A uniform axial field and a uniform scalar: exact everywhere, both kernels.
      EXPECT_NEAR((interpolate_to_particle(map, 0, zero, uy) - Vec3(0, 0.7, 0)).norm(), 0, 1e-15);
      EXPECT_NEAR(map.gather(0, uy.data()), 0.7, 1e-15);
      const Vec3 lin = interpolate_to_particle(map, 0, ur_lin, zero);
      const Vec3 cst = interpolate_to_particle(map, 0, ur_const, zero);
      EXPECT_NEAR(lin.y(), 0, 1e-15);
      EXPECT_NEAR(lin.dot(rhat.cross(Vec3::UnitY())), 0, 1e-15);  // no swirl
      if (rad < 0.5e-3) {
        // The axis half cell: both kernels go linearly to 0, exact for u_r = a r.
        EXPECT_NEAR((lin - 40.0 * rad * rhat).norm(), 0, 1e-14);
        EXPECT_NEAR((cst - 0.3 * (rad / 0.5e-3) * rhat).norm(), 0, 1e-14);
      } else if (k == MappingKernel::cloud_in_cell) {
        EXPECT_NEAR((lin - 40.0 * rad * rhat).norm(), 0, 1e-14);
        EXPECT_NEAR((cst - 0.3 * rhat).norm(), 0, 1e-14);
      } else {
        const int i = static_cast<int>(rad / 1e-3);
        EXPECT_NEAR((lin - 40.0 * g.x_center(i) * rhat).norm(), 0, 1e-14);
      }
    }
  }
  // On the axis itself the radial part vanishes whatever direction is taken.
  ParticleCellMap map(g, MappingKernel::cell_centre);
  map.update({{0, 1e-3, 0}});
  EXPECT_EQ(interpolate_to_particle(map, 0, ur_const, zero).norm(), 0.0);
}

TEST(AxisymmetricCoupling, ExchangeEqualAndOppositeInRzBothLawsBothKernelsSwirlIsTheParticles) {
  const auto g = axi_grid();
  const auto wall = cone();
  const auto mask = fluid::profile_mask(g, wall);
  const auto volume = fluid_volume(g, mask);
  for (const double sector : {2 * pi, pi / 4}) {
    Random rng(7);
    std::vector<Vec3> x, v;
    std::vector<double> rad;
    // Dense near the bottom (both Kuwagi branches), some in the axis half cell.
    random_in(wall, sector, 3000, x, rad, rng);
    for (auto& p : x) p.y() *= 0.5;
    for (int k = 0; k < 50; ++k) {
      const double rr = rng.uniform(0, 0.5e-3), phi = rng.uniform(0, sector);
      x.push_back({rr * std::cos(phi), rng.uniform(0, kH), rr * std::sin(phi)});
      rad.push_back(60e-6);
    }
    for (std::size_t i = 0; i < x.size(); ++i)
      v.push_back({rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)});
    GasAtCells gas;
    for (int a = 0; a < 2; ++a) {
      gas.velocity[a].resize(g.cell_count());
      gas.pressure_gradient[a].setZero(g.cell_count());
      for (int c = 0; c < g.cell_count(); ++c) gas.velocity[a][c] = rng.uniform(-0.5, 0.5);
    }
    for (auto k : {MappingKernel::cell_centre, MappingKernel::cloud_in_cell})
      for (int law = 0; law < 2; ++law) {
        ParticleCellMap map(g, k);
        map.update(x);
        VoidageField f;
        map_voidage(g, mask, map, rad, {3, sector, Voidage2DTo3D::hoomans, 0.1}, f);
        int dense = 0, dilute = 0;
        for (int c = 0; c < g.cell_count(); ++c)
          if (f.solid_volume[c] > 0) (f.voidage[c] < 0.8 ? dense : dilute)++;
        ASSERT_GT(dense, 0);
        ASSERT_GT(dilute, 0);
        DragEntries e;
        if (law == 0) {
          kuwagi_particle_coefficients(map, f, volume, gas, v, rad, sector, {1.8e-5, 1.2, 0.8},
                                       true, e);
        } else {
          GidaspowParams p;
          p.viscosity = 1.8e-5;
          p.density = 1.2;
          p.shape_factor = 0.82;
          p.drag_scale = 0.3;
          gidaspow_particle_coefficients(map, f, volume, gas, v, rad, p, e);
        }
        GasDragInput drag;
        assemble_gas_drag(map, e, volume, sector, drag);
        Vec3 grid = Vec3::Zero();
        double scale = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
          const SlotSums s = particle_slot_force(map, i, e.drag, e.reference_velocity, gas);
          grid += s.grid;
          scale += s.force.norm();
        }
        const Vec3 source = total_gas_drag_source(drag, volume, gas) * sector;
        EXPECT_GT(scale, 0);
        EXPECT_NEAR(grid.x() + source.x(), 0.0, 1e-13 * scale) << law << " " << sector;
        EXPECT_NEAR(grid.y() + source.y(), 0.0, 1e-13 * scale) << law << " " << sector;
        EXPECT_GT(std::abs(grid.z()), 1e-6 * scale);  // random swirl: a real azimuthal part
        // Without azimuthal particle velocity there is no azimuthal force.
        std::vector<Vec3> v2 = v;
        for (std::size_t i = 0; i < x.size(); ++i) {
          const Vec3 phi = map.azimuthal_unit(i);
          v2[i] -= v2[i].dot(phi) * phi;
        }
        if (law == 0)
          kuwagi_particle_coefficients(map, f, volume, gas, v2, rad, sector, {1.8e-5, 1.2, 0.8},
                                       true, e);
        else
          gidaspow_particle_coefficients(map, f, volume, gas, v2, rad, GidaspowParams{1.8e-5, 1.2},
                                         e);
        double swirl = 0;
        for (std::size_t i = 0; i < x.size(); ++i)
          swirl +=
              std::abs(particle_slot_force(map, i, e.drag, e.reference_velocity, gas).grid.z());
        EXPECT_LT(swirl, 1e-14 * scale);
      }
  }
}

TEST(AxisymmetricCoupling, ParticleAtRestOnTheAxisFeelsNoRadialDrag) {
  const auto g = axi_grid();
  const auto mask = fluid::open_mask(g);
  const auto volume = fluid_volume(g, mask);
  GasAtCells gas;
  for (int a = 0; a < 2; ++a) {
    gas.velocity[a] = Eigen::VectorXd::Constant(g.cell_count(), a == 0 ? 0.4 : 1.0);
    gas.pressure_gradient[a].setZero(g.cell_count());
  }
  const std::vector<Vec3> x{{0, 2e-3, 0}}, v{Vec3::Zero()};
  const std::vector<double> rad{60e-6};
  for (auto k : {MappingKernel::cell_centre, MappingKernel::cloud_in_cell}) {
    ParticleCellMap map(g, k);
    map.update(x);
    VoidageField f;
    map_voidage(g, mask, map, rad, {3, 2 * pi, Voidage2DTo3D::hoomans, 0.1}, f);
    DragEntries e;
    gidaspow_particle_coefficients(map, f, volume, gas, v, rad, GidaspowParams{1.8e-5, 1.2}, e);
    const Vec3 fd = particle_drag_force(map, 0, e, gas);
    EXPECT_GT(fd.y(), 0);
    EXPECT_NEAR(fd.x(), 0, 1e-15 * fd.y());
    EXPECT_NEAR(fd.z(), 0, 1e-15 * fd.y());
  }
}

TEST(AxisymmetricCoupling, PressureGradientZeroOnTheAxisAndOnMaskClosedFaces) {
  const auto g = axi_grid();
  const auto mask = fluid::profile_mask(g, cone());
  Eigen::VectorXd p(g.cell_count());
  for (int j = 0; j < g.ny(); ++j)
    for (int i = 0; i < g.nx(); ++i)
      p[g.cell(i, j)] = 3.0 * g.x_center(i) * g.x_center(i) - 100.0 * g.y_center(j);
  Eigen::VectorXd dpdr, dpdy;
  cell_pressure_gradient(g, mask, p, dpdr, dpdy);
  const double dr = g.dx();
  // Axis cell: (0 + G_1) / 2, G_1 = 3 (r_1^2 - r_0^2) / dr = 6 dr: exact 6 r_c0 = 3 dr.
  EXPECT_NEAR(dpdr[g.cell(0, 4)], 3.0 * dr, 1e-12);
  // An interior cell: the mean of its two faces (exact for p quadratic in r).
  EXPECT_NEAR(dpdr[g.cell(1, 4)], 6.0 * g.x_center(1), 1e-12);
  // Bottom row, open inlet face: the one-sided gradient of the upper face.
  EXPECT_NEAR(dpdy[g.cell(0, 0)], -100.0, 1e-10);
  // The lowest open cell of column 4 (r in [4, 5] mm) has its bottom face closed by the
  // cone (R = 4 mm at y = 8/3 mm): half the gradient of its upper face.
  int j0 = 0;
  while (!(mask.cell_fraction[g.cell(4, j0)] > 0)) ++j0;
  ASSERT_EQ(mask.y_aperture[g.y_face(4, j0)], 0.0);
  EXPECT_NEAR(dpdy[g.cell(4, j0)], -50.0, 1e-10);
}

TEST(AxisymmetricCoupling, ParticleOutsideTheGridIsRefused) {
  const auto g = axi_grid();
  ParticleCellMap map(g, MappingKernel::cell_centre);
  EXPECT_NO_THROW(map.update({{-4e-3, 1e-3, -4e-3}}));         // r = 5.66 mm
  EXPECT_THROW(map.update({{5e-3, 1e-3, 4e-3}}), InputError);  // r = 6.4 mm > R
  EXPECT_THROW(map.update({{1e-3, -1e-4, 0}}), InputError);    // below the grid
  EXPECT_THROW(map.update({{1e-3, 9e-3, 0}}), InputError);     // above
  try {
    map.update({{0, 1e-3, 7e-3}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sqrt(x^2 + z^2)"), std::string::npos);
  }
}
