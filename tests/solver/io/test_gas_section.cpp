// Unit tests: the [gas] case-file table (solver/io/gas_section.cpp;
// docs/case-format.md, "Gas"): a full table parses with its defaults, and each kind of
// bad input (unknown key, wrong type, out-of-range value, nozzle outside the grid,
// keys of the other drag law, a periodic domain, an unstable gas step) is an
// InputError naming the key and its line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "solver/io/gas_section.hpp"
#include "tests/solver/io/case_text.hpp"

namespace fbvv::io::testing {
namespace {

using ::testing::HasSubstr;

const std::string kGasTables = R"(
[gas]
cells = [10, 20]
density = 1.2
viscosity = 1.8e-5
dem_substeps = 20

[gas.inlet]
superficial_velocity = 0.3
nozzle_cells = [2, 7]

[gas.probe]
y_low = 0.0
y_high = 0.008
)";

std::string with_gas(const std::string& tables = kGasTables) {
  return k2DCase + tables;
}

TEST(GasSection, TableParsesWithDefaults) {
  const Case c = load_case_string(with_gas(), "case.toml");
  const GasSettings& g = c.gas;
  EXPECT_TRUE(g.enabled);
  EXPECT_EQ(g.cells_x, 10);
  EXPECT_EQ(g.cells_y, 20);
  EXPECT_EQ(g.density, 1.2);
  EXPECT_EQ(g.viscosity, 1.8e-5);
  EXPECT_EQ(g.dem_substeps, 20);
  EXPECT_EQ(g.inlet.superficial_velocity, 0.3);
  EXPECT_EQ(g.inlet.nozzle_cells, (std::vector<int>{2, 7}));
  EXPECT_EQ(g.probe_low, 0.0);
  EXPECT_EQ(g.probe_high, 0.008);
  // Defaults: Kuwagi's switches and drag.
  EXPECT_FALSE(g.viscous_stress);
  EXPECT_FALSE(g.gravity);
  EXPECT_EQ(g.convection, "upwind");
  EXPECT_EQ(g.drag, "kuwagi");
  EXPECT_EQ(g.pressure_force, "k30_effective_buoyancy");
  EXPECT_EQ(g.mapping, "cell_centre");
  EXPECT_EQ(g.voidage_conversion, "hoomans");
  EXPECT_EQ(g.switch_voidage, 0.8);
  EXPECT_FALSE(g.ramp.enabled);
  EXPECT_EQ(g.probe_interval, 1e-3);
}

TEST(GasSection, AbsentTableMeansNoGas) {
  EXPECT_FALSE(load_case_string(k2DCase, "case.toml").gas.enabled);
}

TEST(GasSection, GidaspowDefaultsToTheResolvedPressureForce) {
  const std::string t = replace_line(kGasTables, "dem_substeps = 20",
                                     "dem_substeps = 20\ndrag = \"gidaspow\"\nshape_factor = 0.82\n"
                                     "drag_scale = 0.3");
  const Case c = load_case_string(with_gas(t), "case.toml");
  EXPECT_EQ(c.gas.drag, "gidaspow");
  EXPECT_EQ(c.gas.shape_factor, 0.82);
  EXPECT_EQ(c.gas.drag_scale, 0.3);
  EXPECT_EQ(c.gas.pressure_force, "resolved_gradient");
}

/// Gidaspow drag with gas.drag_scale = `scale` (a TOML value), after `cohesion`.
std::string gidaspow_case(const std::string& scale, const std::string& cohesion) {
  return with_gas(replace_line(kGasTables, "dem_substeps = 20",
                               "dem_substeps = 20\ndrag = \"gidaspow\"\ndrag_scale = " + scale)) +
         cohesion;
}
const std::string kBondCohesion =
    "\n[cohesion]\nmodel = \"van_der_waals\"\nbond_number = 25.0\nreference_diameter = 2e-4\n"
    "h_max = 5e-6\n";

TEST(GasSection, DragScaleFromTheBondNumber) {
  const Case c =
      load_case_string(gidaspow_case("\"from_bond_number\"", kBondCohesion), "case.toml");
  EXPECT_TRUE(c.gas.drag_scale_from_bond_number);
  const Case n = load_case_string(gidaspow_case("0.25", kBondCohesion), "case.toml");
  EXPECT_FALSE(n.gas.drag_scale_from_bond_number);
  EXPECT_EQ(n.gas.drag_scale, 0.25);
}

TEST(GasSection, DragScaleMultiplierIsPositiveAndGidaspowOnly) {
  const Case c = load_case_string(
      gidaspow_case("\"from_bond_number\"\ndrag_scale_multiplier = 0.02", kBondCohesion),
      "case.toml");
  EXPECT_EQ(c.gas.drag_scale_multiplier, 0.02);
  EXPECT_EQ(load_case_string(gidaspow_case("0.3", ""), "case.toml").gas.drag_scale_multiplier, 1.0);
  const std::string zero = gidaspow_case("0.3\ndrag_scale_multiplier = 0", "");
  EXPECT_THAT(load_error(zero), HasSubstr("gas.drag_scale_multiplier"));
  const std::string kuwagi = with_gas(replace_line(kGasTables, "dem_substeps = 20",
                                                   "dem_substeps = 20\ndrag_scale_multiplier = 2"));
  EXPECT_THAT(load_error(kuwagi), HasSubstr("gas.drag_scale_multiplier"));
  EXPECT_THAT(load_error(kuwagi), HasSubstr("kuwagi"));
}

TEST(GasSection, DragScaleFromBondNumberNeedsOne) {
  const std::string no_cohesion = gidaspow_case("\"from_bond_number\"", "");
  EXPECT_THAT(load_error(no_cohesion), HasSubstr("gas.drag_scale"));
  EXPECT_THAT(load_error(no_cohesion), HasSubstr("cohesion.bond_number"));
  const std::string hamaker = gidaspow_case(
      "\"from_bond_number\"",
      "\n[cohesion]\nmodel = \"van_der_waals\"\nhamaker_constant = 1e-20\nh_max = 5e-6\n");
  EXPECT_THAT(load_error(hamaker), HasSubstr("cohesion.bond_number"));
  const std::string other = gidaspow_case("\"from_bond\"", kBondCohesion);
  EXPECT_THAT(load_error(other), HasSubstr("gas.drag_scale"));
  EXPECT_THAT(load_error(other), HasSubstr("\"from_bond_number\""));
}

TEST(GasSection, RampParses) {
  const std::string t = kGasTables + R"(
[gas.ramp]
levels = [0.1, 0.2, 0.4]
settling_time = 0.05
window = 0.1
)";
  const Case c = load_case_string(with_gas(t), "case.toml");
  EXPECT_TRUE(c.gas.ramp.enabled);
  EXPECT_EQ(c.gas.ramp.levels, (std::vector<double>{0.1, 0.2, 0.4}));
  EXPECT_EQ(c.gas.ramp.window, 0.1);
}

struct BadGas {
  const char* what;
  std::string old_line, new_line;  ///< replaced in kGasTables
  std::string key;                 ///< the message must name it
  std::string allowed;             ///< and say this
};

class GasSectionBad : public ::testing::TestWithParam<BadGas> {};

TEST_P(GasSectionBad, NamesTheKeyAndLine) {
  const BadGas& b = GetParam();
  const std::string tables = replace_line(kGasTables, b.old_line, b.new_line);
  const std::string text = with_gas(tables);
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(b.key)) << b.what;
  EXPECT_THAT(msg, HasSubstr(b.allowed)) << b.what;
  // The offending line is the last one written.
  const std::string last = b.new_line.substr(b.new_line.rfind('\n') + 1);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, last)))) << b.what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, GasSectionBad,
    ::testing::Values(
        BadGas{"unknown key", "density = 1.2", "density = 1.2\ndensty = 3", "gas.densty",
               "unknown"},
        BadGas{"wrong type", "density = 1.2", "density = \"air\"", "gas.density", "number"},
        BadGas{"negative viscosity", "viscosity = 1.8e-5", "viscosity = -1e-5", "gas.viscosity",
               "> 0"},
        BadGas{"one-cell grid", "cells = [10, 20]", "cells = [1, 20]", "gas.cells", "nx >= 2"},
        BadGas{"fractional cells", "cells = [10, 20]", "cells = [10.5, 20]", "gas.cells",
               "integers"},
        BadGas{"unknown convection scheme", "dem_substeps = 20", "convection = \"quick\"",
               "gas.convection", "central"},
        BadGas{"unknown drag law", "dem_substeps = 20", "drag = \"stokes\"", "gas.drag",
               "gidaspow"},
        BadGas{"Gidaspow key with Kuwagi drag", "dem_substeps = 20", "shape_factor = 0.8",
               "gas.shape_factor", "kuwagi"},
        BadGas{"switch voidage above 1", "dem_substeps = 20", "switch_voidage = 1.2",
               "gas.switch_voidage", "(0, 1]"},
        BadGas{"K30 with Gidaspow", "dem_substeps = 20",
               "drag = \"gidaspow\"\npressure_force = \"k30_effective_buoyancy\"",
               "gas.pressure_force", "resolved_gradient"},
        BadGas{"nozzle outside the grid", "nozzle_cells = [2, 7]", "nozzle_cells = [2, 10]",
               "gas.inlet.nozzle_cells", "[0, 10)"},
        BadGas{"nozzle twice", "nozzle_cells = [2, 7]", "nozzle_cells = [2, 2]",
               "gas.inlet.nozzle_cells", "twice"},
        BadGas{"negative inlet velocity", "superficial_velocity = 0.3",
               "superficial_velocity = -0.3", "gas.inlet.superficial_velocity", ">= 0"},
        BadGas{"probe outside the domain", "y_high = 0.008", "y_high = 0.02", "gas.probe.y_high",
               "the domain in y"},
        BadGas{"no substeps", "dem_substeps = 20", "dem_substeps = 0", "gas.dem_substeps",
               "[1, 1000000]"},
        BadGas{"unstable gas step", "dem_substeps = 20", "dem_substeps = 200000",
               "gas.dem_substeps", "unstable"}));

TEST(GasSection, MissingTablesAndKeysAreNamed) {
  EXPECT_THAT(load_error(with_gas(
                  replace_line(kGasTables, "[gas.probe]\ny_low = 0.0\ny_high = 0.008", ""))),
              HasSubstr("gas.probe"));
  EXPECT_THAT(load_error(with_gas(replace_line(kGasTables, "density = 1.2", ""))),
              HasSubstr("gas.density"));
  const std::string ramp_without_window = kGasTables +
                                          "\n[gas.ramp]\nlevels = [0.1, 0.2]\n"
                                          "settling_time = 0.05\n";
  EXPECT_THAT(load_error(with_gas(ramp_without_window)), HasSubstr("gas.ramp.window"));
  const std::string decreasing = kGasTables +
                                 "\n[gas.ramp]\nlevels = [0.3, 0.2]\n"
                                 "settling_time = 0.05\nwindow = 0.1\n";
  EXPECT_THAT(load_error(with_gas(decreasing)), HasSubstr("increasing"));
}

TEST(GasSection, PeriodicDomainIsRejected) {
  const std::string text = replace_line(with_gas(), "max = [0.01, 0.01]",
                                        "max = [0.01, 0.01]\nperiodic = [true, false]");
  EXPECT_THAT(load_error(text), HasSubstr("periodic"));
}

TEST(GasSection, RelaxationTimeIsTheErgunViscousOne) {
  // tau = rho_p eps d^2 / (150 (1 - eps) mu) at eps = 0.4.
  EXPECT_NEAR(dense_bed_relaxation_time(2500, 1e-3, 1.8e-5), 2500 * 0.4 * 1e-6 / (90 * 1.8e-5),
              1e-15);
}

}  // namespace
}  // namespace fbvv::io::testing

namespace fbvv::io::testing {
namespace {

TEST(GasSection, StartTimeLetsTheBedSettleFirst) {
  const std::string tables =
      replace_line(kGasTables, "dem_substeps = 20", "dem_substeps = 20\nstart_time = 4e-4");
  EXPECT_DOUBLE_EQ(load_case_string(with_gas(tables), "case.toml").gas.start_time, 4e-4);
  EXPECT_DOUBLE_EQ(load_case_string(with_gas(), "case.toml").gas.start_time, 0.0);
  for (const char* bad : {"start_time = -1e-4", "start_time = 1e-3", "start_time = nan"}) {
    const std::string msg = load_error(with_gas(
        replace_line(kGasTables, "dem_substeps = 20", std::string("dem_substeps = 20\n") + bad)));
    EXPECT_THAT(msg, HasSubstr("gas.start_time")) << bad;
  }
  // A whole number of DEM steps.
  const std::string frac =
      replace_line(kGasTables, "dem_substeps = 20", "dem_substeps = 20\nstart_time = 4.5e-6");
  EXPECT_THAT(load_error(with_gas(frac)), HasSubstr("whole number of time steps"));
}

}  // namespace
}  // namespace fbvv::io::testing
