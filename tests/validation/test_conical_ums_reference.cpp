// Unit tests: reference_data/conical_ums/quantities.toml, the numbers of the conical
// spouted-bed paper (S2) that the conical_ums campaign compares with, read by
// validation/reference_values.hpp.
//
// Checks, each against an independent computation in this file:
// - every id the campaign needs is present with its unit, four values where per h0;
// - each `_recomputed` relative error equals 100 (u_sim - u_exp)/u_exp from the stored
//   u_ms (tolerance 1e-9 percentage points: the file holds 12 significant digits of
//   numbers below 30 %, a rounding of at most 5e-11);
// - each column MRE (mean over h0 of |error|, %) equals the mean of its cell errors,
//   printed or recomputed, and the worst cell its largest;
// - the printed errors differ from the recomputed ones exactly in the cells that
//   README.md ("Printed and recomputed errors") lists, by the same classes: agrees
//   (|printed - recomputed| <= 0.005, half a unit of the printed last digit), last
//   digit (< 0.05), off (>= 0.05), and, of those off, the ones that no u_sim, u_exp
//   rounding to the printed two decimals can give;
// - the trends the campaign validates against hold in the tables; the counts and
//   Bond numbers the README derives (bulk density x cone volume, H -> Bo_g) follow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "solver/contact/van_der_waals.hpp"
#include "solver/core/cone_geometry.hpp"
#include "solver/core/constants.hpp"
#include "solver/io/toml_reader.hpp"
#include "validation/reference_values.hpp"

namespace fbvv::validation {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(FBVV_SOURCE_DIR) / "reference_data" / "conical_ums";
constexpr double kRecomputeTol = 1e-9;  // percentage points (12 significant digits stored)

const ReferenceValues& ref() {
  static const ReferenceValues r = load_reference_values(kDir / "quantities.toml");
  return r;
}

std::vector<double> values(const std::string& id) {
  return ref().quantity(id).values;
}

/// A compared column of u_ms: its id, the ids of its printed and recomputed errors and
/// MREs.
struct Column {
  std::string name;  // suffix of the ids
  std::string ums;   // u_ms id
};

const std::vector<Column>& columns() {
  static const std::vector<Column> c = {{"gaussian_bo5", "ums_paper_gaussian_bo5"},
                                        {"gaussian_bo15", "ums_paper_gaussian_bo15"},
                                        {"gaussian_bo25", "ums_paper_gaussian_bo25"},
                                        {"gaussian_bo50", "ums_paper_gaussian_bo50"},
                                        {"table8_gaussian", "ums_paper_table8_gaussian"},
                                        {"narrow_bo25", "ums_paper_narrow_bo25"}};
  return c;
}

std::vector<double> relative_errors_percent(const std::vector<double>& sim,
                                            const std::vector<double>& exp) {
  std::vector<double> e;
  for (std::size_t i = 0; i < sim.size(); ++i) e.push_back(100.0 * (sim[i] - exp[i]) / exp[i]);
  return e;
}

double mean_abs(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += std::abs(x);
  return s / static_cast<double>(v.size());
}

TEST(ConicalUmsReference, EveryIdTheCampaignNeedsIsPresentWithItsUnit) {
  const std::map<std::string, std::string> per_h0 = {
      {"static_bed_height", "m"},           {"ums_experiment", "m/s"},
      {"ums_paper_gaussian_bo5", "m/s"},    {"ums_paper_gaussian_bo15", "m/s"},
      {"ums_paper_gaussian_bo25", "m/s"},   {"ums_paper_gaussian_bo50", "m/s"},
      {"ums_paper_table8_gaussian", "m/s"}, {"ums_paper_narrow_bo25", "m/s"},
      {"bulk_density", "kg/m^3"},           {"max_packing", "1"},
      {"particle_count_paper", "1"},        {"bed_volume_implied", "m^3"},
      {"bed_mass_implied", "kg"},           {"particle_count_implied_d32", "1"}};
  for (const auto& [id, unit] : per_h0) {
    SCOPED_TRACE(id);
    ASSERT_NO_THROW(ref().quantity(id));
    EXPECT_EQ(ref().quantity(id).unit, unit);
    EXPECT_EQ(values(id).size(), 4u);
    EXPECT_FALSE(ref().quantity(id).source.empty());
  }
  for (const auto& c : columns()) {
    SCOPED_TRACE(c.name);
    for (const auto& id :
         {"ums_paper_error_printed_" + c.name, "ums_paper_error_recomputed_" + c.name}) {
      ASSERT_NO_THROW(ref().quantity(id)) << id;
      EXPECT_EQ(ref().quantity(id).unit, "%");
      EXPECT_EQ(values(id).size(), 4u) << id;
    }
    for (const auto& id : {"mre_printed_" + c.name}) {
      ASSERT_NO_THROW(ref().quantity(id)) << id;
      EXPECT_EQ(values(id).size(), 1u) << id;
    }
  }
  const std::map<std::string, std::string> scalars = {
      {"mre_recomputed_gaussian_bo5", "%"},
      {"mre_recomputed_gaussian_bo15", "%"},
      {"mre_recomputed_gaussian_bo25", "%"},
      {"mre_recomputed_gaussian_bo50", "%"},
      {"mre_recomputed_narrow_bo25", "%"},
      {"max_abs_error_recomputed_gaussian_bo25", "%"},
      {"max_abs_error_recomputed_narrow_bo25", "%"},
      {"ums_paper_gaussian_bo25_h024", "m/s"},
      {"ums_paper_narrow_bo25_h024", "m/s"},
      {"umb_paper_gaussian_bo25_h024", "m/s"},
      {"umb_paper_narrow_bo25_h024", "m/s"},
      {"umb_over_ums_recomputed_gaussian_bo25_h024", "1"},
      {"umb_over_ums_recomputed_narrow_bo25_h024", "1"},
      {"umb_over_ums_stated", "1"},
      {"particle_density", "kg/m^3"},
      {"particle_density_text", "kg/m^3"},
      {"sauter_mean_diameter", "m"},
      {"shape_factor", "1"},
      {"young_modulus", "Pa"},
      {"poisson_ratio", "1"},
      {"hamaker_constant", "J"},
      {"normal_spring_constant", "N/m"},
      {"restitution_coefficient", "1"},
      {"friction_coefficient", "1"},
      {"cutoff_distance_min", "m"},
      {"cutoff_distance_max", "m"},
      {"gas_pressure", "Pa"},
      {"gas_temperature", "K"},
      {"drag_scale_factor_bo5", "1"},
      {"drag_scale_factor_bo50", "1"},
      {"grid_cell_count_chosen", "1"},
      {"simulated_time", "s"}};
  for (const auto& [id, unit] : scalars) {
    SCOPED_TRACE(id);
    ASSERT_NO_THROW(ref().quantity(id));
    EXPECT_EQ(ref().quantity(id).unit, unit);
    EXPECT_EQ(values(id).size(), 1u);
  }
  EXPECT_EQ(values("grid_cell_count").size(), 5u);
  EXPECT_EQ(values("grid_ums_relative_change_printed").size(), 5u);
  EXPECT_EQ(values("bond_numbers"), (std::vector<double>{5, 15, 25, 50}));
  EXPECT_EQ(values("inlet_velocity_ramp"), (std::vector<double>{0.0, 0.7}));
  EXPECT_EQ(values("static_bed_height"), (std::vector<double>{0.012, 0.024, 0.036, 0.048}));
}

TEST(ConicalUmsReference, RecomputedErrorsFollowFromTheStoredUms) {
  const auto exp = values("ums_experiment");
  for (const auto& c : columns()) {
    SCOPED_TRACE(c.name);
    const auto want = relative_errors_percent(values(c.ums), exp);
    const auto got = values("ums_paper_error_recomputed_" + c.name);
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], kRecomputeTol) << i;
  }
}

TEST(ConicalUmsReference, ColumnMreIsTheMeanOfItsCellErrors) {
  for (const auto& c : columns()) {
    SCOPED_TRACE(c.name);
    const auto printed = values("ums_paper_error_printed_" + c.name);
    EXPECT_NEAR(ref().value("mre_printed_" + c.name), mean_abs(printed), kRecomputeTol);
    if (c.name == "table8_gaussian") continue;  // its recomputation is gaussian_bo25's
    const auto recomputed = values("ums_paper_error_recomputed_" + c.name);
    EXPECT_NEAR(ref().value("mre_recomputed_" + c.name), mean_abs(recomputed), kRecomputeTol);
    double worst = 0;
    for (double e : recomputed) worst = std::max(worst, std::abs(e));
    EXPECT_NEAR(ref().value("max_abs_error_recomputed_" + c.name), worst, kRecomputeTol);
  }
  // The paper's best column, as the vv-plan's goal states it: Bo_g 25 within 5.5 %.
  EXPECT_LT(ref().value("max_abs_error_recomputed_gaussian_bo25"), 5.5);
}

enum class Agreement { agrees, last_digit, off };

/// How far a printed error is from the recomputation (README "Printed and recomputed").
Agreement classify(double printed, double recomputed) {
  const double d = std::abs(printed - recomputed);
  if (d <= 0.005 + 1e-12) return Agreement::agrees;
  if (d < 0.05) return Agreement::last_digit;
  return Agreement::off;
}

/// Whether some u_sim in [sim +- 0.005] and u_exp in [exp +- 0.005] (values that round
/// to the printed two decimals) give the printed error to within its own half unit.
bool reachable_by_rounding(double printed, double sim, double exp) {
  const double lo = 100.0 * ((sim - 0.005) / (exp + 0.005) - 1.0);
  const double hi = 100.0 * ((sim + 0.005) / (exp - 0.005) - 1.0);
  return printed >= lo - 0.005 && printed <= hi + 0.005;
}

TEST(ConicalUmsReference, PrintedErrorsDifferExactlyWhereTheReadmeSays) {
  // The lists of README.md, "Printed and recomputed errors": column, h0 index (0 = 1.2 cm).
  using Cell = std::pair<std::string, int>;
  const std::set<Cell> last_digit = {
      {"gaussian_bo5", 0},  {"gaussian_bo5", 1},  {"gaussian_bo15", 0}, {"gaussian_bo15", 1},
      {"gaussian_bo15", 3}, {"gaussian_bo50", 0}, {"gaussian_bo50", 1}, {"table8_gaussian", 3}};
  const std::set<Cell> off = {{"gaussian_bo25", 1},   {"gaussian_bo50", 2}, {"table8_gaussian", 1},
                              {"table8_gaussian", 2}, {"narrow_bo25", 0},   {"narrow_bo25", 1},
                              {"narrow_bo25", 3}};
  const std::set<Cell> unreachable = {{"gaussian_bo25", 1}, {"table8_gaussian", 2}};

  const auto exp = values("ums_experiment");
  std::set<Cell> got_last, got_off, got_unreachable;
  for (const auto& c : columns()) {
    const auto sim = values(c.ums);
    const auto printed = values("ums_paper_error_printed_" + c.name);
    // Recomputed here, not read from the file, so the classes do not rest on it.
    const auto recomputed = relative_errors_percent(sim, exp);
    for (int i = 0; i < 4; ++i) {
      const Cell cell{c.name, i};
      switch (classify(printed[i], recomputed[i])) {
        case Agreement::agrees:
          break;
        case Agreement::last_digit:
          got_last.insert(cell);
          break;
        case Agreement::off:
          got_off.insert(cell);
          break;
      }
      if (!reachable_by_rounding(printed[i], sim[i], exp[i])) got_unreachable.insert(cell);
    }
  }
  EXPECT_EQ(got_last, last_digit);
  EXPECT_EQ(got_off, off);
  EXPECT_EQ(got_unreachable, unreachable);
}

TEST(ConicalUmsReference, TablesAgreeWithEachOtherAndFigureTen) {
  EXPECT_EQ(values("ums_paper_table8_gaussian"), values("ums_paper_gaussian_bo25"));
  EXPECT_EQ(ref().value("ums_paper_gaussian_bo25_h024"), ref().value("ums_paper_gaussian_bo25", 1));
  EXPECT_EQ(ref().value("ums_paper_narrow_bo25_h024"), ref().value("ums_paper_narrow_bo25", 1));
  EXPECT_NEAR(
      ref().value("umb_over_ums_recomputed_gaussian_bo25_h024"),
      ref().value("umb_paper_gaussian_bo25_h024") / ref().value("ums_paper_gaussian_bo25_h024"),
      1e-12);
  EXPECT_NEAR(ref().value("umb_over_ums_recomputed_narrow_bo25_h024"),
              ref().value("umb_paper_narrow_bo25_h024") / ref().value("ums_paper_narrow_bo25_h024"),
              1e-11);  // 12 significant digits stored
  // README inconsistency: the text calls the u_mb trend the reverse of the u_ms trend;
  // the printed numbers order both the same way (narrow-cut higher).
  EXPECT_GT(ref().value("umb_paper_narrow_bo25_h024"), ref().value("umb_paper_gaussian_bo25_h024"));
  EXPECT_GT(ref().value("ums_paper_narrow_bo25_h024"), ref().value("ums_paper_gaussian_bo25_h024"));
}

TEST(ConicalUmsReference, TrendsTheCampaignValidatesHoldInTheTables) {
  const std::vector<std::string> bo = {"ums_paper_gaussian_bo5", "ums_paper_gaussian_bo15",
                                       "ums_paper_gaussian_bo25", "ums_paper_gaussian_bo50"};
  std::vector<std::string> all = bo;
  all.push_back("ums_paper_narrow_bo25");
  all.push_back("ums_experiment");
  for (const auto& id : all) {  // u_ms strictly increasing in h0
    const auto v = values(id);
    for (int i = 0; i + 1 < 4; ++i) EXPECT_LT(v[i], v[i + 1]) << id << " " << i;
  }
  for (int i = 0; i < 4; ++i) {
    // u_ms increasing in Bo_g at every h0 (the text says the opposite: README).
    for (std::size_t b = 0; b + 1 < bo.size(); ++b)
      EXPECT_LT(ref().value(bo[b], i), ref().value(bo[b + 1], i)) << bo[b] << " h0 " << i;
    // narrow-cut above Gaussian at every h0
    EXPECT_GT(ref().value("ums_paper_narrow_bo25", i), ref().value("ums_paper_gaussian_bo25", i));
  }
  // Bo_g 25 has the smallest column MRE (section 4.2.2).
  for (const std::string b : {"bo5", "bo15", "bo50"})
    EXPECT_LT(ref().value("mre_recomputed_gaussian_bo25"),
              ref().value("mre_recomputed_gaussian_" + b));
}

/// A TOML number, integer or float.
double number(const io::TomlValue& doc, const std::string& table, const std::string& key) {
  const auto& v = toml::find(doc, table, key);
  return v.is_integer() ? static_cast<double>(v.as_integer()) : v.as_floating();
}

TEST(ConicalUmsReference, ImpliedBedFollowsFromBulkDensityAndTheProjectsCone) {
  std::ifstream in(kDir / "vessel.toml");
  ASSERT_TRUE(in);
  std::ostringstream text;
  text << in.rdbuf();
  const io::TomlValue vessel = io::parse_toml(text.str(), "vessel.toml");
  ConeGeometry cone;
  cone.inlet_radius = 0.5 * number(vessel, "given", "inlet_diameter");
  cone.top_radius = 0.5 * number(vessel, "given", "top_diameter");
  cone.included_angle_deg = number(vessel, "chosen", "included_angle_deg");
  cone.column_height = number(vessel, "chosen", "column_height");
  EXPECT_EQ(toml::find<std::vector<double>>(vessel, "given", "static_bed_heights"),
            values("static_bed_height"));

  const auto h0 = values("static_bed_height");
  const auto rho_b = values("bulk_density");
  const double rho_p = ref().value("particle_density");
  const double d32 = ref().value("sauter_mean_diameter");
  const double m_p = rho_p * constants::pi * d32 * d32 * d32 / 6.0;
  const auto count_paper = values("particle_count_paper");
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(i);
    const double v = cone.volume_to_height(h0[i]);
    EXPECT_NEAR(ref().value("bed_volume_implied", i), v, 1e-11 * v);
    EXPECT_NEAR(ref().value("bed_mass_implied", i), rho_b[i] * v, 1e-11 * rho_b[i] * v);
    const double n = rho_b[i] * v / m_p;
    EXPECT_NEAR(ref().value("particle_count_implied_d32", i), n, 1e-11 * n);
    // README: the paper's counts are a third to a half of what its bulk density implies.
    EXPECT_GT(n / count_paper[i], 1.9);
    EXPECT_LT(n / count_paper[i], 3.1);
    if (i > 0) {
      // README: the paper's counts grow by 1.5 per step (to its 5 digits) ...
      EXPECT_NEAR(count_paper[i] / count_paper[i - 1], 1.5, 2e-5);
      // ... while any vessel widening upward holds at least twice the mass at twice
      // the height: V(2h) >= 2 V(h), so N(2.4 cm)/N(1.2 cm) >= 2 rho_b(2.4)/rho_b(1.2).
    }
  }
  EXPECT_GE(cone.volume_to_height(h0[1]) / cone.volume_to_height(h0[0]), 2.0);
  EXPECT_LT(count_paper[1] / count_paper[0], 2.0 * rho_b[1] / rho_b[0]);
}

TEST(ConicalUmsReference, StatedHamakerAndForceRangeDoNotGiveTheStatedBondNumbers) {
  // README "van der Waals": Bo_g by the project's definition (docs/decisions.md),
  // g = 9.81 m/s^2.
  const double d32 = ref().value("sauter_mean_diameter");
  const double rho = ref().value("particle_density");
  const double h_min = ref().value("cutoff_distance_min");
  const double g = 9.81;
  const double bo_h =
      contact::granular_bond_number(ref().value("hamaker_constant"), d32, rho, g, h_min);
  EXPECT_NEAR(bo_h, 669.05, 0.01);
  const double weight = rho * constants::pi * d32 * d32 * d32 / 6.0 * g;
  const auto f = values("vdw_force_range_stated");
  EXPECT_NEAR(f[0] / weight, 0.2307, 1e-4);
  EXPECT_NEAR(f[1] / weight, 2.307, 1e-3);
  // The Bond numbers of the study need 8.7 to 87 nN and an H of 0.90e-21 to 8.97e-21 J.
  const auto bo = values("bond_numbers");
  EXPECT_NEAR(bo.front() * weight, 8.669e-9, 1e-12);
  EXPECT_NEAR(bo.back() * weight, 8.669e-8, 1e-11);
  EXPECT_NEAR(contact::hamaker_from_granular_bond_number(bo.front(), d32, rho, g, h_min), 8.968e-22,
              1e-25);
  EXPECT_NEAR(contact::hamaker_from_granular_bond_number(bo.back(), d32, rho, g, h_min), 8.968e-21,
              1e-24);
}

}  // namespace
}  // namespace fbvv::validation
