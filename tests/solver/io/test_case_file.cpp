// Case-file loader: good files parse into the expected values; every kind of bad
// input (missing file, TOML syntax, unknown key, wrong type, missing value,
// unphysical value, 2D inconsistency, infeasible insertion) is an InputError whose
// message names the file, the dotted key and, where the file has it, the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "results/results.hpp"
#include "solver/io/case_file.hpp"
#include "tests/solver/io/case_text.hpp"

namespace fbvv::io {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace fbvv::io::testing;

// ---------------------------------------------------------------- good files

TEST(CaseFileGood, FullCaseParsesEveryKey) {
  const Case c = load_case_string(kFullCase, "case.toml");
  EXPECT_EQ(c.name, "full-case");
  EXPECT_EQ(c.source_path, "");
  EXPECT_EQ(c.source_sha256, results::sha256_hex(kFullCase));

  EXPECT_EQ(c.simulation.dimension, 3);
  EXPECT_DOUBLE_EQ(c.simulation.time_step, 1e-6);
  EXPECT_DOUBLE_EQ(c.simulation.end_time, 1e-3);
  EXPECT_DOUBLE_EQ(c.simulation.output_interval, 1e-4);
  EXPECT_EQ(c.simulation.gravity, Vec3(0.0, -9.81, 0.5));
  EXPECT_EQ(c.simulation.seed, 5u);
  EXPECT_DOUBLE_EQ(c.simulation.min_steps_per_contact, 10.0);
  EXPECT_EQ(c.simulation.threads, 1);

  EXPECT_EQ(c.domain.min, Vec3(0, 0, 0));
  EXPECT_EQ(c.domain.max, Vec3(0.01, 0.01, 0.01));
  EXPECT_EQ(c.domain.periodic, (std::array<bool, 3>{false, false, true}));

  ASSERT_EQ(c.walls.size(), 2u);
  EXPECT_EQ(c.walls[0].name, "floor");
  EXPECT_EQ(c.walls[0].normal, Vec3(0, 1, 0));  // [0, 2, 0] normalised exactly
  EXPECT_EQ(c.walls[1].name, "left");
  EXPECT_EQ(c.walls[1].velocity, Vec3(0, 0.01, 0));

  EXPECT_DOUBLE_EQ(c.material.density, 7800.0);
  EXPECT_DOUBLE_EQ(c.material.youngs_modulus, 8.0e10);
  EXPECT_DOUBLE_EQ(c.material.poisson_ratio, 0.28);

  EXPECT_EQ(c.contact.model, std::string("linear"));
  EXPECT_DOUBLE_EQ(c.contact.normal_stiffness, 800.0);  // integer accepted as a number
  EXPECT_DOUBLE_EQ(c.contact.tangential_stiffness, 300.0);
  EXPECT_DOUBLE_EQ(c.contact.restitution, 0.9);
  EXPECT_DOUBLE_EQ(c.contact.tangential_restitution, 0.8);
  EXPECT_DOUBLE_EQ(c.contact.friction, 0.5);
  EXPECT_DOUBLE_EQ(c.contact.wall_friction, 0.25);
  EXPECT_EQ(c.contact.damping_mass, DampingMass::particle);
  EXPECT_EQ(c.contact.torque_arm, TorqueArm::contact_point);

  ASSERT_EQ(c.particles.list.size(), 2u);
  const auto& p0 = c.particles.list[0];
  EXPECT_EQ(p0.position, Vec3(0.002, 0.002, 0.002));
  EXPECT_EQ(p0.velocity, Vec3(0.1, 0, 0));
  EXPECT_EQ(p0.angular_velocity, Vec3(0, 0, 5));
  EXPECT_DOUBLE_EQ(p0.radius, 1e-4);
  EXPECT_FALSE(p0.fixed);
  EXPECT_DOUBLE_EQ(c.particles.list[1].radius, 1e-4);  // diameter 2e-4
  EXPECT_TRUE(c.particles.list[1].fixed);

  ASSERT_TRUE(c.particles.random.has_value());
  const auto& r = *c.particles.random;
  EXPECT_EQ(r.count, 10u);
  EXPECT_EQ(r.distribution, SizeDistribution::constant);
  EXPECT_DOUBLE_EQ(r.diameter, 1.8e-4);
  EXPECT_EQ(r.region_min, Vec3(0, 0.005, 0));
  EXPECT_EQ(r.region_max, Vec3(0.01, 0.01, 0.01));
  EXPECT_EQ(r.velocity, Vec3(0, -0.1, 0));
  EXPECT_DOUBLE_EQ(r.velocity_spread, 0.01);
  EXPECT_EQ(r.max_attempts, 500u);

  EXPECT_TRUE(c.output.snapshots);
  EXPECT_FALSE(c.output.energy_series);
}

TEST(CaseFileGood, MinimalCaseTakesTheDocumentedDefaults) {
  const Case c = load_case_string(kMinimalCase, "case.toml");
  EXPECT_EQ(c.simulation.dimension, 3);
  EXPECT_EQ(c.simulation.output_interval, 0.0);
  EXPECT_EQ(c.simulation.gravity, Vec3(0, -9.81, 0));
  EXPECT_EQ(c.simulation.seed, 1u);
  EXPECT_EQ(c.simulation.min_steps_per_contact, 10.0);
  EXPECT_EQ(c.simulation.threads, 0);
  EXPECT_EQ(c.domain.periodic, (std::array<bool, 3>{false, false, false}));
  EXPECT_TRUE(c.walls.empty());
  EXPECT_EQ(c.material.youngs_modulus, 0.0);
  EXPECT_EQ(c.material.poisson_ratio, 0.3);
  EXPECT_EQ(c.contact.model, std::string("linear"));
  EXPECT_DOUBLE_EQ(c.contact.tangential_stiffness, 2.0 / 7.0 * 800.0);
  EXPECT_LT(c.contact.tangential_restitution, 0.0);  // "same as restitution"
  EXPECT_TRUE(std::isinf(c.contact.friction));       // TOML inf
  EXPECT_LT(c.contact.wall_friction, 0.0);           // "same as friction"
  EXPECT_EQ(c.contact.damping_mass, DampingMass::reduced);
  EXPECT_EQ(c.contact.torque_arm, TorqueArm::radius);
  EXPECT_EQ(c.contact.reference_impact_velocity, 1.0);
  EXPECT_FALSE(c.particles.list[0].fixed);
  EXPECT_EQ(c.particles.list[0].velocity, Vec3::Zero());
  EXPECT_FALSE(c.particles.random.has_value());
  EXPECT_FALSE(c.output.snapshots);
  EXPECT_TRUE(c.output.energy_series);
}

TEST(CaseFileGood, TwoDimensionalVectorsMayOmitZ) {
  const Case c = load_case_string(k2DCase, "case.toml");
  EXPECT_EQ(c.simulation.dimension, 2);
  EXPECT_EQ(c.simulation.gravity, Vec3(0, -9.81, 0));
  EXPECT_EQ(c.domain.max, Vec3(0.01, 0.01, 0));
  EXPECT_EQ(c.particles.list[0].position, Vec3(0.002, 0.002, 0));
  EXPECT_EQ(c.particles.list[0].angular_velocity, Vec3(0, 0, 3.0));  // a number: spin about z
  EXPECT_EQ(c.particles.random->region_min, Vec3(0, 0.004, 0));
}

TEST(CaseFileGood, HertzCaseParses) {
  const Case c = load_case_string(kHertzCase, "case.toml");
  EXPECT_EQ(c.contact.model, std::string("hertz_mindlin"));
  EXPECT_DOUBLE_EQ(c.contact.reference_impact_velocity, 0.5);
  EXPECT_DOUBLE_EQ(c.particles.list[0].radius, 15e-6);
}

TEST(CaseFileGood, RandomRegionDefaultsToTheDomain) {
  const std::string text =
      replace_line(replace_line(kFullCase, "region_min = [0.0, 0.005, 0.0]", ""),
                   "region_max = [0.01, 0.01, 0.01]", "");
  const Case c = load_case_string(text, "case.toml");
  EXPECT_EQ(c.particles.random->region_min, c.domain.min);
  EXPECT_EQ(c.particles.random->region_max, c.domain.max);
}

TEST(CaseFileGood, DistributionsParse) {
  const std::string base = replace_line(kFullCase, "diameter = 1.8e-4", "");
  {
    const Case c = load_case_string(
        replace_line(base, "distribution = \"constant\"",
                     "distribution = \"uniform\"\ndiameter_min = 1.8e-4\ndiameter_max = 3e-4"),
        "case.toml");
    EXPECT_EQ(c.particles.random->distribution, SizeDistribution::uniform);
    EXPECT_DOUBLE_EQ(c.particles.random->diameter_min, 1.8e-4);
    EXPECT_DOUBLE_EQ(c.particles.random->diameter_max, 3e-4);
  }
  {
    const Case c = load_case_string(
        replace_line(base, "distribution = \"constant\"",
                     "distribution = \"gaussian\"\ndiameter = 2e-4\ndiameter_std = 1e-5"),
        "case.toml");
    const auto& r = *c.particles.random;
    EXPECT_EQ(r.distribution, SizeDistribution::gaussian);
    EXPECT_DOUBLE_EQ(r.diameter_min, 2e-4 - 3 * 1e-5);  // default truncation: mean -/+ 3 std
    EXPECT_DOUBLE_EQ(r.diameter_max, 2e-4 + 3 * 1e-5);
  }
  {
    const Case c = load_case_string(
        replace_line(base, "distribution = \"constant\"",
                     "distribution = \"discrete\"\nclass_diameters = [1.8e-4, 2e-4]\n"
                     "class_fractions = [0.25, 0.75]"),
        "case.toml");
    const auto& r = *c.particles.random;
    EXPECT_EQ(r.distribution, SizeDistribution::discrete);
    EXPECT_EQ(r.class_diameters, (std::vector<double>{1.8e-4, 2e-4}));
    EXPECT_EQ(r.class_fractions, (std::vector<double>{0.25, 0.75}));
  }
}

TEST(CaseFileGood, TouchingExplicitParticlesAreAllowed) {
  // Centres exactly one diameter apart (a lattice written in decimal).
  const std::string text = replace_line(kFullCase, "position = [0.004, 0.002, 0.002]",
                                        "position = [0.0022, 0.002, 0.002]");
  EXPECT_NO_THROW(load_case_string(text, "case.toml"));
}

TEST(CaseFileGood, LoadsFromDiskWithPathAndHash) {
  const auto dir = std::filesystem::temp_directory_path() / "fbvv_test_case_file";
  std::filesystem::create_directories(dir);
  const auto path = dir / "full.toml";
  {
    std::ofstream out(path, std::ios::binary);
    out << kFullCase;
  }
  const Case c = load_case_file(path);
  EXPECT_EQ(c.source_path, std::filesystem::absolute(path).lexically_normal().string());
  EXPECT_EQ(c.source_sha256, results::sha256_hex(kFullCase));
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------- file & syntax

TEST(CaseFileErrors, MissingFileNamesThePath) {
  try {
    load_case_file("/nonexistent-dir/no-such-case.toml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent-dir/no-such-case.toml"));
    EXPECT_THAT(e.what(), HasSubstr("no such file"));
  }
}

TEST(CaseFileErrors, DirectoryIsNotACaseFile) {
  const auto dir = std::filesystem::temp_directory_path();
  try {
    load_case_file(dir);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("directory"));
  }
}

TEST(CaseFileErrors, SyntaxErrorNamesFileAndLine) {
  const std::string text = replace_line(kFullCase, "restitution = 0.9", "restitution = = 0.9");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "restitution = = 0.9"))));
  EXPECT_THAT(msg, HasSubstr("TOML syntax error"));
}

TEST(CaseFileErrors, DuplicateKeyIsASyntaxError) {
  const std::string text =
      replace_line(kFullCase, "restitution = 0.9", "restitution = 0.9\nrestitution = 0.8");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "restitution = 0.9") + 1)));
  EXPECT_THAT(msg, HasSubstr("TOML syntax error"));
}

// ---------------------------------------------------------------- unknown keys

TEST(CaseFileErrors, UnknownKeyInATableSuggestsTheNearestKey) {
  const std::string text =
      replace_line(kFullCase, "friction = 0.5", "friction = 0.5\nfrcition = 0.3");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "frcition = 0.3"))));
  EXPECT_THAT(msg, HasSubstr("contact.frcition"));
  EXPECT_THAT(msg, HasSubstr("unknown key"));
  EXPECT_THAT(msg, HasSubstr("did you mean \"friction\"?"));
}

TEST(CaseFileErrors, UnknownTopLevelTableSuggestsTheNearestTable) {
  const std::string text = replace_line(kFullCase, "[output]", "[ouptut]");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "[ouptut]"))));
  EXPECT_THAT(msg, HasSubstr("ouptut: unknown table"));
  EXPECT_THAT(msg, HasSubstr("did you mean \"output\"?"));
}

TEST(CaseFileErrors, UnknownKeyInAnArrayOfTablesNamesTheEntry) {
  const std::string text = replace_line(kFullCase, "velocity = [0.0, 0.01, 0.0]",
                                        "velocity = [0.0, 0.01, 0.0]\nveloctiy = [0.0, 0.0, 0.0]");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "veloctiy = [0.0, 0.0, 0.0]"))));
  EXPECT_THAT(msg, HasSubstr("walls[1].veloctiy"));
  EXPECT_THAT(msg, HasSubstr("did you mean \"velocity\"?"));
}

TEST(CaseFileErrors, UnknownKeyInANestedTable) {
  const std::string text =
      replace_line(kFullCase, "max_attempts = 500", "max_attempts = 500\nregion_mni = [0, 0, 0]");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "region_mni = [0, 0, 0]"))));
  EXPECT_THAT(msg, HasSubstr("particles.random.region_mni"));
  EXPECT_THAT(msg, HasSubstr("did you mean \"region_min\"?"));
}

TEST(CaseFileErrors, UnknownKeyFarFromEveryKeyListsTheAllowedOnes) {
  const std::string text = replace_line(kFullCase, "threads = 1", "threads = 1\nbanana = 3");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "banana = 3"))));
  EXPECT_THAT(msg, HasSubstr("simulation.banana"));
  EXPECT_THAT(msg, Not(HasSubstr("did you mean")));
  EXPECT_THAT(msg, HasSubstr("keys allowed in [simulation]: dimension, time_step, end_time"));
}

TEST(CaseFileErrors, MisspeltRequiredKeyIsReportedAsATypo) {
  // The required key is missing; the message points at the near miss.
  const std::string text = replace_line(kFullCase, "restitution = 0.9", "restitutoin = 0.9");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr("contact.restitution"));
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "[contact]"))));
  EXPECT_THAT(msg, HasSubstr("line " + std::to_string(line_number(text, "restitutoin = 0.9")) +
                             " has the unknown key \"restitutoin\""));
  EXPECT_THAT(msg, HasSubstr("did you mean \"restitution\"?"));
}

TEST(CaseFileErrors, MisspeltOptionValueSuggestsTheNearestValue) {
  const std::string text = replace_line(kFullCase, "model = \"linear\"", "model = \"linaer\"");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "model = \"linaer\""))));
  EXPECT_THAT(msg, HasSubstr("contact.model"));
  EXPECT_THAT(msg, HasSubstr("allowed: \"linear\", \"hertz_mindlin\""));
  EXPECT_THAT(msg, HasSubstr("did you mean \"linear\"?"));
}

TEST(CaseFileErrors, KeyOfTheOtherContactModelIsRejected) {
  const std::string text =
      replace_line(kHertzCase, "friction = 0.1", "friction = 0.1\nnormal_stiffness = 800.0");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "normal_stiffness = 800.0"))));
  EXPECT_THAT(msg, HasSubstr("contact.normal_stiffness"));
  EXPECT_THAT(msg, HasSubstr("linear"));

  const std::string lin =
      replace_line(kFullCase, "friction = 0.5", "friction = 0.5\nreference_impact_velocity = 1.0");
  const std::string msg2 = load_error(lin);
  EXPECT_THAT(msg2, HasSubstr(at_line(line_number(lin, "reference_impact_velocity = 1.0"))));
  EXPECT_THAT(msg2, HasSubstr("contact.reference_impact_velocity"));
}

TEST(CaseFileErrors, KeyOfAnotherDistributionIsRejected) {
  const std::string text =
      replace_line(kFullCase, "diameter = 1.8e-4", "diameter = 1.8e-4\ndiameter_std = 1e-5");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "diameter_std = 1e-5"))));
  EXPECT_THAT(msg, HasSubstr("particles.random.diameter_std"));
  EXPECT_THAT(msg, HasSubstr("distribution = \"constant\" does not use it"));
}

// ---------------------------------------------------------------- bad values

/// One bad input: `old_line` of `base` becomes `new_line`; the message must hold
/// `key` followed by ": " and `expected`, and cite the line `cited` (default: the
/// first line of new_line; "" for no line check).
struct BadInput {
  const std::string* base;
  std::string old_line, new_line, key, expected;
  std::optional<std::string> cited = std::nullopt;
};
std::ostream& operator<<(std::ostream& os, const BadInput& b) {
  return os << b.key << " <- " << b.new_line;
}

class CaseFileBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CaseFileBadInput, NamesFileKeyLineAndWhatIsAllowed) {
  const auto& p = GetParam();
  const std::string text = replace_line(*p.base, p.old_line, p.new_line);
  const std::string msg = load_error(text);
  const std::string cited = p.cited.value_or(p.new_line.substr(0, p.new_line.find('\n')));
  if (!cited.empty()) {
    EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, cited)) + " " + p.key + ": ")) << msg;
  } else if (p.cited) {  // explicitly no line: the message names the file only
    EXPECT_THAT(msg, HasSubstr("case.toml: " + p.key + ": ")) << msg;
  }
  EXPECT_THAT(msg, HasSubstr(p.key + ": ")) << msg;
  EXPECT_THAT(msg, HasSubstr(p.expected)) << msg;
}

const std::string* const F = &kFullCase;
const std::string* const M = &kMinimalCase;
const std::string* const D2 = &k2DCase;
const std::string* const H = &kHertzCase;
/// The size lines of kFullCase's [particles.random], replaced to change distribution.
const std::string kRandomSizeLines = "distribution = \"constant\"\ndiameter = 1.8e-4";

INSTANTIATE_TEST_SUITE_P(
    WrongType, CaseFileBadInput,
    ::testing::Values(
        BadInput{F, "restitution = 0.9", "restitution = \"0.9\"", "contact.restitution",
                 "expected a number, found a string (\"0.9\")"},
        BadInput{F, "dimension = 3", "dimension = 3.0", "simulation.dimension",
                 "expected an integer, found a float (3)"},
        BadInput{F, "fixed = true", "fixed = 1", "particles.list[1].fixed",
                 "expected a boolean (true or false), found an integer (1)"},
        BadInput{F, "model = \"linear\"", "model = 1", "contact.model",
                 "expected a string, found an integer (1)"},
        BadInput{F, "name = \"full-case\"", "name = 7", "name", "expected a string"},
        BadInput{F, "gravity = [0.0, -9.81, 0.5]", "gravity = -9.81", "simulation.gravity",
                 "expected an array of 3 numbers [x, y, z], found a float (-9.81)"},
        BadInput{F, "position = [0.002, 0.002, 0.002]", "position = [0.002, \"0.002\", 0.002]",
                 "particles.list[0].position[1]", "expected a number, found a string"},
        BadInput{F, "periodic = [false, false, true]", "periodic = [false, 0, true]",
                 "domain.periodic[1]", "expected a boolean"},
        BadInput{F, "count = 10", "count = 10.5", "particles.random.count",
                 "expected an integer, found a float"},
        BadInput{F, "[simulation]", "simulation = 5\n[simulation_old]", "simulation",
                 "expected a table ([simulation]), found an integer (5)"},
        BadInput{F, "end_time = 1e-3", "end_time = inf", "simulation.end_time",
                 "expected a finite number"},
        BadInput{F, "density = 7800.0", "density = nan", "material.density", "found nan"},
        BadInput{F, "threads = 1", "threads = true", "simulation.threads",
                 "expected an integer, found a boolean (true)"}));

TEST(CaseFileErrors, SingleWallTableIsNotAnArrayOfTables) {
  const std::string text = kMinimalCase + "\n[walls]\nname = \"floor\"\n";
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "[walls]"))));
  EXPECT_THAT(msg, HasSubstr("walls: expected an array of tables ([[walls]] entries)"));
}

// Required values: the message names the key and cites the table it belongs in.
INSTANTIATE_TEST_SUITE_P(
    MissingValue, CaseFileBadInput,
    ::testing::Values(
        BadInput{F, "name = \"full-case\"", "", "name", "required value is missing", ""},
        BadInput{F, "time_step = 1e-6", "", "simulation.time_step", "required value is missing",
                 "[simulation]"},
        BadInput{F, "end_time = 1e-3", "", "simulation.end_time", "required value is missing",
                 "[simulation]"},
        BadInput{F, "min = [0.0, 0.0, 0.0]", "", "domain.min", "required value is missing",
                 "[domain]"},
        BadInput{F, "max = [0.01, 0.01, 0.01]", "", "domain.max", "required value is missing",
                 "[domain]"},
        BadInput{F, "density = 7800.0", "", "material.density", "required value is missing",
                 "[material]"},
        BadInput{F, "restitution = 0.9", "", "contact.restitution", "required value is missing",
                 "[contact]"},
        BadInput{F, "friction = 0.5", "", "contact.friction", "required value is missing",
                 "[contact]"},
        BadInput{F, "normal_stiffness = 800", "", "contact.normal_stiffness",
                 "required value is missing", "[contact]"},
        BadInput{H, "youngs_modulus = 1.3e8", "", "material.youngs_modulus",
                 "required value is missing", "[material]"},
        BadInput{F, "point = [0.0, 0.0, 0.0]", "", "walls[0].point", "required value is missing",
                 "[[walls]]"},
        BadInput{F, "normal = [0.0, 2.0, 0.0]", "", "walls[0].normal", "required value is missing",
                 "[[walls]]"},
        BadInput{F, "position = [0.002, 0.002, 0.002]", "", "particles.list[0].position",
                 "required value is missing", "[[particles.list]]"},
        BadInput{F, "radius = 1e-4", "", "particles.list[0].radius",
                 "required value is missing in [particles.list[0]] (the particle size: give "
                 "radius or diameter",
                 "[[particles.list]]"},
        BadInput{F, "count = 10", "", "particles.random.count", "required value is missing",
                 "[particles.random]"},
        BadInput{F, "diameter = 1.8e-4", "", "particles.random.diameter",
                 "required value is missing", "[particles.random]"},
        BadInput{F, "distribution = \"constant\"",
                 "distribution = \"uniform\"\ndiameter_min = 1e-4", "particles.random.diameter_max",
                 "required value is missing", "[particles.random]"},
        BadInput{F, "distribution = \"constant\"", "distribution = \"gaussian\"",
                 "particles.random.diameter_std", "required value is missing",
                 "[particles.random]"},
        BadInput{F, kRandomSizeLines, "distribution = \"discrete\"\nclass_diameters = [1e-4]",
                 "particles.random.class_fractions", "required value is missing",
                 "[particles.random]"},
        // Missing tables: cited at the file level (no line), with the near miss as a hint.
        BadInput{M, "[domain]", "[domain_x]", "domain",
                 "required value is missing at the top level", ""},
        BadInput{M, "[material]", "[materials]", "material",
                 "required value is missing at the top level", ""},
        BadInput{M, "[simulation]", "[simulations]", "simulation",
                 "required value is missing at the top level", ""},
        BadInput{M, "[contact]", "[contacts]", "contact",
                 "required value is missing at the top level", ""},
        BadInput{M, "[[particles.list]]", "[[particle.list]]", "particles",
                 "required value is missing at the top level", ""}));

// Out-of-range and unphysical values.
INSTANTIATE_TEST_SUITE_P(
    OutOfRange, CaseFileBadInput,
    ::testing::Values(
        BadInput{F, "time_step = 1e-6", "time_step = 0", "simulation.time_step",
                 "must be a finite number > 0, found 0"},
        BadInput{F, "time_step = 1e-6", "time_step = -1e-6", "simulation.time_step",
                 "must be a finite number > 0, found -1e-06"},
        BadInput{F, "end_time = 1e-3", "end_time = 0.0", "simulation.end_time",
                 "must be a finite number > 0"},
        BadInput{F, "end_time = 1e-3", "end_time = 5e-7", "simulation.end_time",
                 "shorter than one time step"},
        BadInput{F, "end_time = 1e-3", "end_time = 1.5e-6", "simulation.end_time",
                 "not a whole number of time steps"},
        BadInput{F, "output_interval = 1e-4", "output_interval = -1e-4",
                 "simulation.output_interval", "allowed: 0 (write only the final state)"},
        BadInput{F, "output_interval = 1e-4", "output_interval = 2e-3",
                 "simulation.output_interval", "between time_step = 1e-06 s and end_time"},
        BadInput{F, "output_interval = 1e-4", "output_interval = 1.5e-6",
                 "simulation.output_interval", "not a whole number of time steps"},
        BadInput{F, "dimension = 3", "dimension = 4", "simulation.dimension",
                 "found 4; allowed: 2 (one particle layer in the x-y plane) or 3"},
        BadInput{F, "min_steps_per_contact = 10", "min_steps_per_contact = 1.5",
                 "simulation.min_steps_per_contact", "allowed: a number >= 2"},
        BadInput{F, "threads = 1", "threads = -1", "simulation.threads",
                 "found -1; allowed: a thread count >= 0"},
        BadInput{F, "seed = 5", "seed = -5", "simulation.seed", "found -5; allowed: a seed >= 0"},
        BadInput{F, "density = 7800.0", "density = 0.0", "material.density",
                 "must be a finite number > 0"},
        BadInput{F, "density = 7800.0", "density = -7800.0", "material.density", "found -7800"},
        BadInput{F, "youngs_modulus = 8.0e10", "youngs_modulus = -1.0", "material.youngs_modulus",
                 "allowed: a Young's modulus > 0"},
        BadInput{H, "youngs_modulus = 1.3e8", "youngs_modulus = 0.0", "material.youngs_modulus",
                 "needs a Young's modulus > 0"},
        BadInput{F, "poisson_ratio = 0.28", "poisson_ratio = 0.5", "material.poisson_ratio",
                 "allowed: 0 <= nu < 0.5"},
        BadInput{F, "poisson_ratio = 0.28", "poisson_ratio = -0.1", "material.poisson_ratio",
                 "allowed: 0 <= nu < 0.5"},
        BadInput{F, "normal_stiffness = 800", "normal_stiffness = 0", "contact.normal_stiffness",
                 "must be a finite number > 0"},
        BadInput{F, "normal_stiffness = 800", "normal_stiffness = -800", "contact.normal_stiffness",
                 "must be a finite number > 0, found -800"},
        BadInput{F, "tangential_stiffness = 300.0", "tangential_stiffness = -1.0",
                 "contact.tangential_stiffness", "allowed: k_t >= 0"},
        BadInput{F, "restitution = 0.9", "restitution = 0.0", "contact.restitution",
                 "found 0; allowed: 0 < e <= 1"},
        BadInput{F, "restitution = 0.9", "restitution = 1.1", "contact.restitution",
                 "found 1.1; allowed: 0 < e <= 1"},
        BadInput{F, "restitution = 0.9", "restitution = -0.5", "contact.restitution",
                 "allowed: 0 < e <= 1"},
        BadInput{F, "tangential_restitution = 0.8", "tangential_restitution = 0.0",
                 "contact.tangential_restitution", "allowed: 0 < e_t <= 1"},
        BadInput{F, "tangential_restitution = 0.8", "tangential_restitution = 1.5",
                 "contact.tangential_restitution", "allowed: 0 < e_t <= 1"},
        BadInput{F, "friction = 0.5", "friction = -0.1", "contact.friction",
                 "allowed: mu >= 0, or inf"},
        BadInput{F, "friction = 0.5", "friction = -inf", "contact.friction",
                 "allowed: mu >= 0, or inf"},
        BadInput{F, "wall_friction = 0.25", "wall_friction = -1.0", "contact.wall_friction",
                 "allowed: mu >= 0 or inf"},
        BadInput{H, "reference_impact_velocity = 0.5", "reference_impact_velocity = 0.0",
                 "contact.reference_impact_velocity", "allowed: a speed > 0"},
        BadInput{H, "friction = 0.1", "friction = 0.1\ndamping_mass = \"particle\"",
                 "contact.damping_mass", "not used here", "damping_mass = \"particle\""},
        BadInput{F, "damping_mass = \"particle\"", "damping_mass = \"both\"",
                 "contact.damping_mass", "allowed: \"reduced\", \"particle\""},
        BadInput{F, "torque_arm = \"contact_point\"", "torque_arm = \"centre\"",
                 "contact.torque_arm", "allowed: \"radius\", \"contact_point\""},
        BadInput{F, "name = \"full-case\"", "name = \"full case\"", "name",
                 "is not allowed: the name labels result folders"},
        BadInput{F, "name = \"full-case\"", "name = \"\"", "name", "is empty"},
        // Domain and vectors
        BadInput{F, "max = [0.01, 0.01, 0.01]", "max = [0.01, 0.0, 0.01]", "domain.max",
                 "max y = 0 m must be greater than min y = 0 m"},
        BadInput{F, "max = [0.01, 0.01, 0.01]", "max = [0.01, 0.01, -0.01]", "domain.max",
                 "must be greater than min z"},
        BadInput{F, "gravity = [0.0, -9.81, 0.5]", "gravity = [0.0, -9.81]", "simulation.gravity",
                 "has 2 element(s); expected an array of 3 numbers [x, y, z]"},
        BadInput{F, "min = [0.0, 0.0, 0.0]", "min = [0.0, 0.0, 0.0, 0.0]", "domain.min",
                 "has 4 element(s)"},
        BadInput{F, "periodic = [false, false, true]", "periodic = [false, true]",
                 "domain.periodic", "has 2 element(s); expected 3 booleans"},
        // Walls
        BadInput{F, "normal = [0.0, 2.0, 0.0]", "normal = [0.0, 0.0, 0.0]", "walls[0].normal",
                 "is the zero vector"},
        BadInput{F, "name = \"left\"", "name = \"floor\"", "walls[1].name",
                 "\"floor\" is used by an earlier wall", "name = \"floor\"@2"},
        // Particles
        BadInput{F, "position = [0.002, 0.002, 0.002]", "position = [0.02, 0.002, 0.002]",
                 "particles.list[0].position",
                 "is outside the domain in x: allowed 0 <= x - r and x + r <= 0.01"},
        BadInput{F, "position = [0.002, 0.002, 0.002]", "position = [0.002, 0.002, 0.0101]",
                 "particles.list[0].position",
                 "is outside the domain in z: allowed 0 <= z <= 0.01 (periodic direction: the "
                 "centre inside)"},
        BadInput{F, "position = [0.002, 0.002, 0.002]", "position = [0.002, 0.00995, 0.002]",
                 "particles.list[0].position", "is outside the domain in y"},
        BadInput{F, "point = [0.0, 0.0, 0.0]", "point = [0.0, 0.00195, 0.0]",
                 "particles.list[0].position", "is overlapping wall 0 \"floor\"",
                 "position = [0.002, 0.002, 0.002]"},
        BadInput{F, "point = [0.0, 0.0, 0.0]", "point = [0.0, 0.0025, 0.0]",
                 "particles.list[0].position", "is behind wall 0 \"floor\"",
                 "position = [0.002, 0.002, 0.002]"},
        BadInput{F, "position = [0.004, 0.002, 0.002]", "position = [0.00215, 0.002, 0.002]",
                 "particles.list[0]", "overlaps particles.list[1]", "[[particles.list]]"},
        BadInput{F, "radius = 1e-4", "radius = 1e-4\ndiameter = 2e-4", "particles.list[0].diameter",
                 "both radius and diameter are given", "diameter = 2e-4"},
        BadInput{F, "radius = 1e-4", "radius = -1e-4", "particles.list[0].radius",
                 "the particle radius [m] must be a finite number > 0"},
        // A diameter is checked as a radius but reported under the key the file used.
        BadInput{F, "diameter = 2e-4", "diameter = -2e-4", "particles.list[1].diameter",
                 "the particle radius [m] must be a finite number > 0, found -0.0001"},
        BadInput{F, "angular_velocity = [0.0, 0.0, 5.0]", "angular_velocity = [0.0, 5.0]",
                 "particles.list[0].angular_velocity",
                 "expected an array of 3 numbers [wx, wy, wz]"},
        // Random insertion
        BadInput{F, "count = 10", "count = 0", "particles.random.count",
                 "found 0; allowed: the number of particles >= 1"},
        BadInput{F, "max_attempts = 500", "max_attempts = 0", "particles.random.max_attempts",
                 "allowed: attempts per particle >= 1"},
        BadInput{F, "velocity_spread = 0.01", "velocity_spread = -0.01",
                 "particles.random.velocity_spread", "allowed: >= 0"},
        BadInput{F, "region_max = [0.01, 0.01, 0.01]", "region_max = [0.011, 0.01, 0.01]",
                 "particles.random.region_max", "leaves the domain"},
        BadInput{F, "region_min = [0.0, 0.005, 0.0]", "region_min = [0.0, -0.001, 0.0]",
                 "particles.random.region_min", "leaves the domain"},
        BadInput{F, "region_min = [0.0, 0.005, 0.0]", "region_min = [0.0, 0.00999, 0.0]",
                 "particles.random.region_max", "less than the largest diameter 0.00018 m",
                 "region_max = [0.01, 0.01, 0.01]"},
        BadInput{F, "region_min = [0.0, 0.005, 0.0]", "region_min = [0.0, 0.011, 0.0]",
                 "particles.random.region_max",
                 "region_max y = 0.01 m must be greater than region_min y = 0.011 m",
                 "region_max = [0.01, 0.01, 0.01]"},
        BadInput{F, "point = [0.0, 0.003, 0.0]", "point = [0.001, 0.003, 0.0]",
                 "particles.random.region_min", "reaches behind wall 1 \"left\"",
                 "region_min = [0.0, 0.005, 0.0]"},
        BadInput{F, "count = 10", "count = 100000", "particles.random.count",
                 "above 0.3841 = the saturation volume fraction of random sequential "
                 "insertion in 3D"},
        BadInput{F, kRandomSizeLines,
                 "distribution = \"discrete\"\nclass_diameters = [1e-4, 2e-4]\n"
                 "class_fractions = [0.5, 0.4]",
                 "particles.random.class_fractions", "the number fractions sum to 0.9; allowed: 1",
                 "class_fractions = [0.5, 0.4]"},
        BadInput{F, kRandomSizeLines,
                 "distribution = \"discrete\"\nclass_diameters = [1e-4, 2e-4]\n"
                 "class_fractions = [1.0]",
                 "particles.random.class_fractions", "has 1 entries but class_diameters has 2",
                 "class_fractions = [1.0]"},
        BadInput{F, kRandomSizeLines,
                 "distribution = \"discrete\"\nclass_diameters = [1e-4, 2e-4]\n"
                 "class_fractions = [1.5, -0.5]",
                 "particles.random.class_fractions[1]", "allowed: a number fraction in [0, 1]",
                 "class_fractions = [1.5, -0.5]"},
        BadInput{F, kRandomSizeLines,
                 "distribution = \"discrete\"\nclass_diameters = [1e-4, 0.0]\n"
                 "class_fractions = [0.5, 0.5]",
                 "particles.random.class_diameters[1]", "a class diameter [m] must be",
                 "class_diameters = [1e-4, 0.0]"},
        BadInput{F, kRandomSizeLines,
                 "distribution = \"uniform\"\ndiameter_min = 3e-4\ndiameter_max = 1e-4",
                 "particles.random.diameter_max", "allowed: diameter_max > diameter_min",
                 "diameter_max = 1e-4"},
        BadInput{F, kRandomSizeLines,
                 "distribution = \"gaussian\"\ndiameter = 2e-4\ndiameter_std = 1e-5\ndiameter_min "
                 "= 3e-4\n"
                 "diameter_max = 4e-4",
                 "particles.random.diameter_min", "of the Gaussian", "diameter_min = 3e-4"},
        BadInput{F, kRandomSizeLines,
                 "distribution = \"gaussian\"\ndiameter = 2e-4\ndiameter_std = 1e-4",
                 "particles.random.diameter_min",
                 "the default truncation diameter - 3 diameter_std = -0.0001 m is not positive",
                 "[particles.random]"},
        BadInput{
            F, kRandomSizeLines, "distribution = \"gaussian\"\ndiameter = 2e-4\ndiameter_std = 0.0",
            "particles.random.diameter_std", "must be a finite number > 0", "diameter_std = 0.0"}));

// 2D cases: one layer in the x-y plane, so every z component must vanish.
INSTANTIATE_TEST_SUITE_P(
    TwoDimensional, CaseFileBadInput,
    ::testing::Values(
        BadInput{D2, "gravity = [0.0, -9.81]", "gravity = [0.0, -9.81, 1.0]", "simulation.gravity",
                 "has z component 1 in a 2D case"},
        BadInput{D2, "position = [0.002, 0.002]", "position = [0.002, 0.002, 0.001]",
                 "particles.list[0].position", "has z component 0.001 in a 2D case"},
        BadInput{D2, "velocity = [0.0, -0.1]", "velocity = [0.0, -0.1, 0.1]",
                 "particles.list[0].velocity", "has z component 0.1 in a 2D case"},
        BadInput{D2, "angular_velocity = 3.0", "angular_velocity = [1.0, 0.0, 3.0]",
                 "particles.list[0].angular_velocity", "particles spin about z only"},
        BadInput{D2, "normal = [0.0, 1.0]", "normal = [0.0, 1.0, 0.5]", "walls[0].normal",
                 "in a 2D case"},
        BadInput{D2, "max = [0.01, 0.01]", "max = [0.01, 0.01, 0.01]", "domain.max",
                 "in a 2D case"},
        BadInput{D2, "region_max = [0.01, 0.01]", "region_max = [0.01, 0.01, 0.001]",
                 "particles.random.region_max", "in a 2D case"},
        BadInput{D2, "region_max = [0.01, 0.01]",
                 "region_max = [0.01, 0.01]\nvelocity = [0.0, 0.0, -1.0]",
                 "particles.random.velocity", "in a 2D case", "velocity = [0.0, 0.0, -1.0]"},
        BadInput{D2, "max = [0.01, 0.01]", "max = [0.01, 0.01]\nperiodic = [false, false, true]",
                 "domain.periodic", "z cannot be periodic in a 2D case",
                 "periodic = [false, false, true]"},
        BadInput{D2, "gravity = [0.0, -9.81]", "gravity = [0.0]", "simulation.gravity",
                 "[x, y, z] or, in 2D, [x, y]"},
        BadInput{D2, "count = 50", "count = 5000", "particles.random.count",
                 "above 0.5472 = the saturation area fraction of random sequential insertion "
                 "in 2D"}));

TEST(CaseFileErrors, PeriodicDirectionShorterThanTwoDiameters) {
  // One particle (d = 0.2 mm) in a box 0.3 mm long and periodic in x: it would touch
  // its own image; the minimum image needs L >= 2 d = 0.4 mm.
  const std::string text =
      replace_line(replace_line(kMinimalCase, "max = [0.01, 0.01, 0.01]",
                                "max = [0.0003, 0.01, 0.01]\nperiodic = [true, false, false]"),
                   "position = [0.005, 0.005, 0.005]", "position = [0.00015, 0.005, 0.005]");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "periodic = [true, false, false]")) +
                             " domain.periodic: "));
  EXPECT_THAT(msg, HasSubstr("less than twice the largest particle diameter (0.0002 m); "
                             "allowed: at least 0.0004 m"));
}

TEST(CaseFileErrors, NoParticlesAtAll) {
  const std::string text =
      replace_line(replace_line(replace_line(kMinimalCase, "[[particles.list]]", "[particles]"),
                                "position = [0.005, 0.005, 0.005]", ""),
                   "radius = 1e-4", "");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr(at_line(line_number(text, "[particles]"))));
  EXPECT_THAT(msg, HasSubstr("particles.list: [particles] defines no particles"));
}

TEST(CaseFileErrors, InsertionLimitMessageSaysHowManyFit) {
  // 2D: region 0.01 x 0.006 m = 6e-5 m^2; discs of area pi (1e-4)^2 = 3.1416e-8 m^2;
  // the explicit particle at y = 0.002 is outside the region. At most
  // floor(0.5472 * 6e-5 / 3.1416e-8) = 1045 fit.
  const std::string text = replace_line(k2DCase, "count = 50", "count = 5000");
  const std::string msg = load_error(text);
  EXPECT_THAT(msg, HasSubstr("at most about 1045 particles can be placed"));
}

}  // namespace
}  // namespace fbvv::io
