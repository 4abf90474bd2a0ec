// Unit tests: a case with a [gas] table runs through run_case (the path `fbvv run`
// takes; solver/sim/gas_coupling.cpp, coupled_gas_recorder.cpp): the coupled run
// advances whole gas steps, samples Delta P(t) at the probe interval, computes the bed
// weight per area from the layer depth, a complete ramp reports u_mf, and
// gas.drag_scale = "from_bond_number" runs with xi(Bo_g) of S2 Fig. 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "common/error.hpp"
#include "solver/coupling/drag_scale_factor.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/run_case.hpp"

namespace fbvv::sim {
namespace {

namespace fs = std::filesystem;

// 2D layer of 40 fixed 1 mm glass spheres (a packed bed) in air, 4 x 12 cells over
// 8 mm x 24 mm; uniform inlet.
const std::string kGasCase = R"(name = "gas-bed"
[simulation]
dimension = 2
time_step = 1e-5
end_time = 0.02
gravity = [0.0, -9.81]
[domain]
min = [0.0, 0.0]
max = [8e-3, 24e-3]
[[walls]]
name = "plate"
point = [0.0, 0.0]
normal = [0.0, 1.0]
[material]
density = 2500.0
[contact]
normal_stiffness = 2000.0
restitution = 0.9
friction = 0.3
[[particles.list]]
position = [1e-3, 1e-3]
diameter = 1e-3
fixed = true
[gas]
cells = [4, 12]
density = 1.2
viscosity = 1.8e-5
dem_substeps = 10
pressure_force = "resolved_gradient"
[gas.inlet]
superficial_velocity = 0.2
[gas.probe]
y_low = 0.0
y_high = 24e-3
interval = 2e-3
)";

/// kGasCase with a lattice of fixed particles, 8 per row, `rows` rows.
std::string lattice_case(int rows, const std::string& extra = "") {
  std::string text = kGasCase;
  const std::string one =
      "[[particles.list]]\nposition = [1e-3, 1e-3]\ndiameter = 1e-3\nfixed = true\n";
  std::string all;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < 8; ++i)
      all += "[[particles.list]]\nposition = [" + std::to_string(0.5e-3 + i * 1e-3) + ", " +
             std::to_string(0.5e-3 + j * 1e-3) + "]\ndiameter = 1e-3\nfixed = true\n";
  text.replace(text.find(one), one.size(), all);
  return text + extra;
}

double metric(const results::CaseResult& r, const std::string& name) {
  for (const auto& m : r.metrics)
    if (m.name == name) return m.value;
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

const results::Series* series(const results::CaseResult& r, const std::string& name) {
  for (const auto& s : r.series)
    if (s.name == name) return &s;
  return nullptr;
}

results::CaseResult run(const std::string& text, const std::string& tag) {
  const io::Case c = io::load_case_string(text, "case.toml");
  const fs::path out = fs::path(::testing::TempDir()) / ("fbvv_gas_" + tag);
  fs::remove_all(out);
  RunOptions opt;
  opt.progress = false;
  return run_case(c, out, opt);
}

TEST(GasCoupling, RunAdvancesGasStepsAndSamplesThePressureDrop) {
  const auto r = run(lattice_case(5), "lattice");
  EXPECT_EQ(metric(r, "steps"), 2000.0);  // 200 gas steps of 10 DEM steps
  EXPECT_NEAR(metric(r, "gas_time_step"), 1e-4, 1e-18);
  EXPECT_EQ(metric(r, "gas_steps_unconverged"), 0.0);
  // W / A with A = width x layer depth (the mean diameter in 2D).
  const double m = 2500 * std::numbers::pi / 6 * 1e-9;
  EXPECT_NEAR(metric(r, "bed_weight_per_area"), 40 * m * 9.81 / (8e-3 * 1e-3), 1e-9);
  const results::Series* dp = series(r, "pressure_drop");
  ASSERT_NE(dp, nullptr);
  EXPECT_EQ(dp->rows.size(), 11u);  // t = 1e-4, then every 2 ms up to 0.02 s
  // Gas through a fixed bed: a positive, steady pressure drop (the bed does not move).
  const double last = dp->rows.back()[1];
  EXPECT_GT(last, 0.0);
  EXPECT_NEAR(dp->rows[dp->rows.size() - 2][1], last, 1e-3 * last);
  EXPECT_GT(metric(r, "pressure_drop_std"), -1.0);
}

TEST(GasCoupling, NoFlowNoPressureDrop) {
  std::string text = lattice_case(2);
  text.replace(text.find("superficial_velocity = 0.2"), 26, "superficial_velocity = 0.0");
  const auto r = run(text, "still");
  EXPECT_NEAR(metric(r, "mean_pressure_drop"), 0.0, 1e-9);
}

TEST(GasCoupling, CompleteRampReportsBothBranches) {
  const std::string ramp =
      "[gas.ramp]\nlevels = [0.05, 0.1, 0.2, 0.3]\nsettling_time = 1e-3\nwindow = 1e-3\n";
  std::string text = lattice_case(3, ramp);
  text.replace(text.find("end_time = 0.02"), 15, "end_time = 0.014");  // 7 levels x 2 ms
  const auto r = run(text, "ramp");
  const results::Series* curve = series(r, "ramp_curve");
  ASSERT_NE(curve, nullptr);
  EXPECT_EQ(curve->rows.size(), 4u);
  // A fixed bed never fluidizes: Delta P rises with U on both branches, the same on both.
  for (std::size_t k = 1; k < curve->rows.size(); ++k)
    EXPECT_GT(curve->rows[k][1], curve->rows[k - 1][1]);
  for (const auto& row : curve->rows) EXPECT_NEAR(row[2], row[1], 1e-3 * row[1]);
  // end_time equals the ramp length: the ramp is complete, and extraction was tried
  // (a fixed bed has no plateau inside the sampled velocities, so it is flagged).
  for (const auto& m : r.metrics) EXPECT_NE(m.name, "ramp_complete") << m.description;
  bool flagged = false;
  for (const auto& m : r.metrics)
    if (m.name == "u_mf_extracted") {
      flagged = true;
      EXPECT_THAT(m.description, ::testing::HasSubstr("u_mf not extracted"));
    }
  EXPECT_TRUE(flagged);
}

/// The packed lattice with Gidaspow drag, gas.drag_scale = `scale`, and a Bond number.
std::string gidaspow_bed(const std::string& scale, double bond_number) {
  std::string text = lattice_case(
      3, "[cohesion]\nmodel = \"van_der_waals\"\nbond_number = " + std::to_string(bond_number) +
             "\nreference_diameter = 1e-3\nh_max = 1e-6\n");
  text.replace(text.find("dem_substeps = 10"), 17,
               "dem_substeps = 10\ndrag = \"gidaspow\"\ndrag_scale = " + scale);
  return text;
}

TEST(GasCoupling, DragScaleFromTheBondNumberIsXiOfFig2) {
  // The run with the string must be the run with the number xi(25) (= 0.3 - 0.1 log10 5,
  // test_drag_scale_factor.cpp): the same Delta P, bit for bit; and differ from xi = 0.3.
  const double xi25 = coupling::drag_scale_factor(25.0);
  ASSERT_NEAR(xi25, 0.3 - 0.1 * std::log10(5.0), 1e-15);
  const auto from_bond = run(gidaspow_bed("\"from_bond_number\"", 25.0), "xi_bond");
  char number[64];
  std::snprintf(number, sizeof number, "%.17g", xi25);
  const auto given = run(gidaspow_bed(number, 25.0), "xi_number");
  const auto other = run(gidaspow_bed("0.3", 25.0), "xi_other");
  const double dp = metric(from_bond, "mean_pressure_drop");
  EXPECT_GT(dp, 0.0);
  EXPECT_EQ(dp, metric(given, "mean_pressure_drop"));
  // More drag, more pressure drop: the scale factor reaches the coupling.
  EXPECT_GT(metric(other, "mean_pressure_drop"), dp * 1.05);
}

TEST(GasCoupling, TheDragScaleMultiplierScalesXi) {
  // c xi(Bo_g) with c = 0.5 must run as the number 0.5 xi(25): the same Delta P, bit for
  // bit (the multiplier reaches the coupling and nothing else).
  std::string scaled = gidaspow_bed("\"from_bond_number\"\ndrag_scale_multiplier = 0.5", 25.0);
  char number[64];
  std::snprintf(number, sizeof number, "%.17g", 0.5 * coupling::drag_scale_factor(25.0));
  const auto a = run(scaled, "xi_scaled");
  const auto b = run(gidaspow_bed(number, 25.0), "xi_half");
  EXPECT_EQ(metric(a, "mean_pressure_drop"), metric(b, "mean_pressure_drop"));
}

TEST(GasCoupling, DragScaleFromABondNumberOutsideFig2IsRefused) {
  try {
    run(gidaspow_bed("\"from_bond_number\"", 60.0), "xi_out");
    ADD_FAILURE() << "Bo_g = 60 accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cohesion.bond_number = 60"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("[5, 50]"));
  }
}

}  // namespace
}  // namespace fbvv::sim

namespace fbvv::sim {
namespace {

TEST(GasCoupling, GasStartsAtItsStartTimeAndTheRampWithIt) {
  // The gas switched on at 4 ms: the Delta P series begins then, the steps before it are
  // single DEM steps, and a ramp that starts with the gas is complete at end_time.
  const std::string ramp =
      "[gas.ramp]\nlevels = [0.05, 0.1, 0.2, 0.3]\nsettling_time = 1e-3\nwindow = 1e-3\n";
  std::string text = lattice_case(3, ramp);
  text.replace(text.find("end_time = 0.02"), 15, "end_time = 0.018");  // 4 ms + 7 levels
  text.replace(text.find("dem_substeps = 10"), 17, "dem_substeps = 10\nstart_time = 4e-3");
  const auto r = run(text, "start");
  EXPECT_EQ(metric(r, "steps"), 1800.0);  // 400 DEM steps alone, then 140 gas steps of 10
  const results::Series* dp = series(r, "pressure_drop");
  ASSERT_NE(dp, nullptr);
  EXPECT_GE(dp->rows.front()[0], 4e-3 - 1e-12);
  EXPECT_TRUE(series(r, "ramp_curve") != nullptr);
  for (const auto& m : r.metrics) EXPECT_NE(m.name, "ramp_complete") << "the ramp is complete";
}

}  // namespace
}  // namespace fbvv::sim
