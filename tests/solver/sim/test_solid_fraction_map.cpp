// Unit tests of the r-z solid-fraction map (solver/sim/solid_fraction_map.cpp) on a small
// packed cone: R_i = 3 mm, R_o = 6 mm, 60 deg included angle (wall R(y) = 3 mm +
// y tan 30 deg), 10 mm column, a 90 deg sector, 1 mm x 1 mm gas cells, cell-centre
// mapping. Spheres placed at known cells give the expected solid fraction by hand,
// independent of the mapping code: n V_p / (Theta V_open), V_open the cell's open volume
// per radian, r_c dr dz for a cell inside the vessel and, for a cell the wall crosses
// through its bottom and top edges, int (R(y)^2 - r_w^2) / 2 dy = dz ((R_a^2 + R_a R_b +
// R_b^2) / 3 - r_w^2) / 2 (R linear in y; r_w the cell's inner edge). The mask integrates
// that exactly (Simpson on a quadratic), so the comparison is to rounding: 1e-12
// relative. An overpacked cell shows the voidage floor 1 - min_voidage = 0.9 (the rule
// the gas solves with). Also: closed cells have no row; the series names, the even
// choice of plotted levels, and the recorder of a coupled cone run with a ramp (one map
// per level, taken at the level's end, equal to 1 - the coupler's voidage).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "results/validate.hpp"
#include "solver/coupling/cone_gas_domain.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"
#include "solver/sim/gas_coupling.hpp"
#include "solver/sim/solid_fraction_map.hpp"

namespace fbvv::sim {
namespace {

using std::numbers::pi;

ConeGeometry small_cone() {
  ConeGeometry g;
  g.inlet_radius = 3e-3;
  g.top_radius = 6e-3;
  g.included_angle_deg = 60;
  g.column_height = 10e-3;
  g.base_height = 0;
  return g;
}

/// The row of the cell centred at (r, y), or nullptr.
const std::vector<double>* row_at(const results::Series& s, double r, double y) {
  for (const auto& row : s.rows)
    if (std::abs(row[0] - r) < 1e-12 && std::abs(row[1] - y) < 1e-12) return &row;
  return nullptr;
}

Vec3 at(double r, double y, double azimuth_deg = 45) {
  const double a = azimuth_deg * pi / 180;
  return {r * std::cos(a), y, r * std::sin(a)};
}

TEST(SolidFractionMap, KnownParticleVolumesGiveTheSolidFractionPerCell) {
  const ConeGeometry g = small_cone();
  const auto dom = coupling::cone_gas_domain(g, 6, 10);
  const fluid::StaggeredGrid grid(dom.grid);
  const fluid::GeometryMask mask = fluid::profile_mask(grid, dom.wall);
  const double theta = pi / 2;  // sector [rad]
  const double mm = 1e-3, rp_small = 0.3 * mm, rp_big = 0.5 * mm;
  std::vector<Vec3> pos;
  std::vector<double> radius;
  auto add = [&](Vec3 x, double r) {
    pos.push_back(x);
    radius.push_back(r);
  };
  add(at(1.5 * mm, 0.5 * mm), rp_small);  // cell (1, 0): two spheres, full cell
  add(at(1.3 * mm, 0.7 * mm, 20), rp_small);
  add(at(3.2 * mm, 0.5 * mm), rp_small);  // cell (3, 0): cut by the wall
  add(at(0.2 * mm, 5.5 * mm), rp_small);  // cell (0, 5): the axis cell
  for (int k = 0; k < 8; ++k) add(at(2.5 * mm, 7.5 * mm, 10 * k), rp_big);  // (2, 7): overpacked

  coupling::ParticleCellMap map(grid, coupling::MappingKernel::cell_centre);
  map.update(pos);
  coupling::VoidageSettings vs;
  vs.dimension = 3;
  vs.depth = theta;
  coupling::VoidageField field;
  coupling::map_voidage(grid, mask, map, radius, vs, field);
  const results::Series s = solid_fraction_map("solid_fraction_test", grid, mask, field);

  ASSERT_EQ(s.columns, (std::vector<std::string>{"r [m]", "y [m]", "solid_fraction [1]"}));
  const double vp = 4.0 / 3.0 * pi * std::pow(rp_small, 3);
  // Full cell at r_c = 1.5 mm: V = r_c dr dz per radian.
  const auto* full = row_at(s, 1.5 * mm, 0.5 * mm);
  ASSERT_NE(full, nullptr);
  EXPECT_NEAR((*full)[2], 2 * vp / (theta * 1.5 * mm * mm * mm), 1e-12);
  // Cut cell r in [3, 4] mm, y in [0, 1] mm: the wall runs from 3 mm to 3 + tan 30 mm.
  const double ra = 3 * mm, rb = (3 + std::tan(pi / 6)) * mm, rw = 3 * mm;
  const double open = mm * ((ra * ra + ra * rb + rb * rb) / 3 - rw * rw) / 2;
  const auto* cut = row_at(s, 3.5 * mm, 0.5 * mm);
  ASSERT_NE(cut, nullptr);
  EXPECT_NEAR((*cut)[2], vp / (theta * open), 1e-12 * vp / (theta * open));
  // The axis cell: r_c dr dz = 0.5 mm^3 per radian.
  const auto* axis = row_at(s, 0.5 * mm, 5.5 * mm);
  ASSERT_NE(axis, nullptr);
  EXPECT_NEAR((*axis)[2], vp / (theta * 0.5 * mm * mm * mm), 1e-12);
  // Overpacked: 8 x 0.524 mm^3 in a 3.93 mm^3 sector cell, the voidage floor 0.1.
  const auto* packed = row_at(s, 2.5 * mm, 7.5 * mm);
  ASSERT_NE(packed, nullptr);
  EXPECT_NEAR((*packed)[2], 1 - vs.min_voidage, 1e-15);
  EXPECT_EQ(field.clamped_cells, 1);
  // Every other open cell is empty; the closed cells (outside the wall) have no row.
  int open_cells = 0;
  for (double f : mask.cell_fraction) open_cells += f > 0;
  EXPECT_EQ(static_cast<int>(s.rows.size()), open_cells);
  EXPECT_LT(open_cells, grid.cell_count());
  EXPECT_EQ(row_at(s, 5.5 * mm, 0.5 * mm), nullptr);  // R(0.5 mm) = 3.29 mm
  int nonzero = 0;
  for (const auto& row : s.rows) nonzero += row[2] != 0;
  EXPECT_EQ(nonzero, 4);
}

TEST(SolidFractionMap, NamesAndTheEvenChoiceOfPlottedLevels) {
  EXPECT_EQ(solid_fraction_map_name(0.012, coupling::RampBranch::up), "solid_fraction_u0.012_up");
  EXPECT_EQ(solid_fraction_map_name(0.3, coupling::RampBranch::down), "solid_fraction_u0.3_down");
  EXPECT_EQ(evenly_spaced_indices(13, 4), (std::vector<std::size_t>{0, 4, 8, 12}));
  EXPECT_EQ(evenly_spaced_indices(3, 4), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(evenly_spaced_indices(5, 1), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(evenly_spaced_indices(0, 4).empty());
  const results::Series m = vessel_meridian("v", small_cone());
  ASSERT_EQ(m.rows.size(), 5u);
  EXPECT_NEAR(m.rows[3][1], 3e-3 / std::tan(pi / 6), 1e-15);  // the cone's top
}

// A coupled cone case: fixed 1 mm spheres in a 90 deg sector, a two-level ramp of
// 0.5 ms levels (5 gas steps each).
const std::string kRampCase = R"(name = "map-cone"
[simulation]
dimension = 3
time_step = 1e-5
end_time = 0.0015
gravity = [0.0, -9.81, 0.0]
[domain]
min = [-6e-3, 0.0, -6e-3]
max = [6e-3, 10e-3, 6e-3]
[cone]
inlet_diameter = 6e-3
top_diameter = 12e-3
included_angle_deg = 60
column_height = 10e-3
sector_angle_deg = 90
[material]
density = 2500.0
[contact]
normal_stiffness = 2000.0
restitution = 0.9
friction = 0.3
[[particles.list]]
position = [1.5e-3, 0.6e-3, 1.5e-3]
diameter = 1e-3
fixed = true
[[particles.list]]
position = [1.5e-3, 2.6e-3, 0.5e-3]
diameter = 1e-3
fixed = true
[gas]
cells = [4, 10]
density = 1.2
viscosity = 1.8e-5
dem_substeps = 10
mapping = "cloud_in_cell"
[gas.inlet]
superficial_velocity = 0.0
[gas.ramp]
levels = [0.05, 0.1]
settling_time = 0.0003
window = 0.0002
[gas.probe]
y_low = 0.0
y_high = 8e-3
interval = 1e-4
)";

TEST(SolidFractionMapRecorder, OneMapPerRampLevelAtItsEnd) {
  const io::Case c = io::load_case_string(kRampCase, "case.toml");
  dem::DemSystem dem = build_dem_system(c);
  CoupledGas gas(c, dem);
  SolidFractionMapRecorder maps(c, gas);
  // Levels 0.05 up, 0.1 up, 0.05 down, each 0.5 ms = 5 gas steps of 1e-4 s.
  for (int step = 1; step <= 12; ++step) {
    gas.step();
    maps.after_step();
    EXPECT_EQ(maps.map_count(), static_cast<std::size_t>(step / 5)) << "after step " << step;
  }
  results::CaseResult r;
  r.suite = "run";
  r.case_id = "map-cone";
  r.provenance.threads = 1;
  maps.add_results(r);
  ASSERT_EQ(r.plots.size(), 2u);
  EXPECT_EQ(r.plots[0].name, "solid_fraction_u0.05_up");
  EXPECT_EQ(r.plots[1].name, "solid_fraction_u0.1_up");
  EXPECT_EQ(r.plots[0].lines[0].style, "map");
  EXPECT_NO_THROW(results::validate_case_result(r, "map test"));
  // Fixed particles: every map is 1 - the coupler's voidage of now.
  const results::Series& last = r.series.back();
  const auto& grid = gas.grid();
  std::size_t row = 0;
  double total = 0;
  for (int j = 0; j < grid.ny(); ++j)
    for (int i = 0; i < grid.nx(); ++i) {
      const int cell = grid.cell(i, j);
      if (!(gas.coupler().mask().cell_fraction[cell] > 0)) continue;
      ASSERT_LT(row, last.rows.size());
      EXPECT_DOUBLE_EQ(last.rows[row][2], 1 - gas.coupler().voidage().voidage[cell]);
      // Volume: sum of the solid fraction x open volume x sector = the spheres' volume.
      total += last.rows[row][2] * gas.coupler().mask().cell_fraction[cell] *
               grid.cell_volume(i, j) * (pi / 2);
      ++row;
    }
  EXPECT_EQ(row, last.rows.size());
  EXPECT_NEAR(total, 2 * 4.0 / 3.0 * pi * std::pow(0.5e-3, 3), 1e-12 * 1e-9);
}

TEST(SolidFractionMapRecorder, EndModeTakesOneMapAndNoneTakesNothing) {
  io::Case c = io::load_case_string(kRampCase, "case.toml");
  c.output.solid_fraction_maps = io::SolidFractionMaps::end;
  dem::DemSystem dem = build_dem_system(c);
  CoupledGas gas(c, dem);
  SolidFractionMapRecorder maps(c, gas);
  gas.step();
  maps.after_step();
  results::CaseResult r;
  maps.add_results(r);
  ASSERT_EQ(r.plots.size(), 1u);
  EXPECT_EQ(r.plots[0].name, "solid_fraction_end");
  c.output.solid_fraction_maps = io::SolidFractionMaps::none;
  SolidFractionMapRecorder none(c, gas);
  results::CaseResult empty;
  none.add_results(empty);
  EXPECT_TRUE(empty.series.empty());
  EXPECT_TRUE(empty.plots.empty());
}

TEST(SolidFractionMapKey, BadValuesAndMisplacedModesAreInputErrors) {
  auto load_with = [](const std::string& output) {
    return io::load_case_string(kRampCase + "[output]\n" + output + "\n", "case.toml");
  };
  EXPECT_EQ(load_with("solid_fraction_maps = \"end\"").output.solid_fraction_maps,
            io::SolidFractionMaps::end);
  EXPECT_EQ(io::load_case_string(kRampCase, "c.toml").output.solid_fraction_maps,
            io::SolidFractionMaps::automatic);
  try {
    load_with("solid_fraction_maps = \"levels\"");
    FAIL() << "accepted a bad value";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("output.solid_fraction_maps"), std::string::npos) << m;
    EXPECT_NE(m.find("ramp_levels"), std::string::npos) << m;
    EXPECT_NE(m.find("none"), std::string::npos) << m;
  }
  // ramp_levels without a ramp; end without a cone.
  std::string no_ramp = kRampCase.substr(0, kRampCase.find("[gas.ramp]")) +
                        kRampCase.substr(kRampCase.find("[gas.probe]"));
  EXPECT_THROW(
      io::load_case_string(no_ramp + "[output]\nsolid_fraction_maps = \"ramp_levels\"\n", "c.toml"),
      InputError);
  EXPECT_NO_THROW(
      io::load_case_string(no_ramp + "[output]\nsolid_fraction_maps = \"end\"\n", "c.toml"));
  const std::string no_cone = kRampCase.substr(0, kRampCase.find("[cone]")) +
                              kRampCase.substr(kRampCase.find("[material]"));
  EXPECT_THROW(
      io::load_case_string(no_cone + "[output]\nsolid_fraction_maps = \"end\"\n", "c.toml"),
      InputError);
  EXPECT_NO_THROW(
      io::load_case_string(no_cone + "[output]\nsolid_fraction_maps = \"none\"\n", "c.toml"));
}

}  // namespace
}  // namespace fbvv::sim
