// Unit tests: a contact.model = "jkr" case turned into a DEM system and run the way
// `fbvv run` runs it (solver/sim/build_system.cpp, run_case.cpp): law choice, walls
// non-cohesive by default, and a slow pair that ends stuck together.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"
#include "solver/sim/run_case.hpp"

namespace fbvv::sim {
namespace {

namespace fs = std::filesystem;

/// Two TiO2-like 58 um spheres (S2 Table 5) approaching at 1 cm/s above a floor.
const std::string kJkrCase = R"(name = "jkr-pair"

[simulation]
time_step = 1e-7
end_time = 2e-4
output_interval = 1e-5
gravity = [0.0, 0.0, 0.0]

[domain]
min = [0.0, 0.0, 0.0]
max = [0.001, 0.001, 0.001]

[[walls]]
name = "floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]

[material]
density = 1730.0
youngs_modulus = 1.3e8
poisson_ratio = 0.33

[contact]
model = "jkr"
surface_energy = 0.05
restitution = 0.5
friction = 0.3
wall_friction = 0.2

[[particles.list]]
position = [0.00047, 0.0005, 0.0005]
velocity = [0.005, 0.0, 0.0]
diameter = 58e-6

[[particles.list]]
position = [0.0005281, 0.0005, 0.0005]
velocity = [-0.005, 0.0, 0.0]
diameter = 58e-6
)";

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

TEST(BuildJkr, CaseSelectsTheJkrLawsWithNonCohesiveWalls) {
  const io::Case c = io::load_case_string(kJkrCase, "case.toml");
  const dem::ContactLaws laws = make_contact_laws(c);
  ASSERT_TRUE(std::holds_alternative<dem::JkrLaws>(laws));
  const auto& l = std::get<dem::JkrLaws>(laws);
  const double e_pair = contact::effective_youngs_modulus(1.3e8, 0.33, 1.3e8, 0.33);
  const double e_wall = contact::effective_youngs_modulus(1.3e8, 0.33, INFINITY, 0);
  EXPECT_DOUBLE_EQ(l.particle.jkr().work_of_adhesion(), 0.1);  // w = 2 Gamma
  EXPECT_DOUBLE_EQ(l.particle.params().jkr.effective_youngs_modulus, e_pair);
  EXPECT_DOUBLE_EQ(l.particle.params().restitution, 0.5);
  EXPECT_DOUBLE_EQ(l.particle.params().friction, 0.3);
  EXPECT_EQ(l.wall.jkr().work_of_adhesion(), 0.0);  // Hertz–Mindlin on the rigid wall
  EXPECT_DOUBLE_EQ(l.wall.params().jkr.effective_youngs_modulus, e_wall);
  EXPECT_DOUBLE_EQ(l.wall.params().friction, 0.2);

  const io::Case cw =
      io::load_case_string(replace_once(kJkrCase, "surface_energy = 0.05",
                                        "work_of_adhesion = 0.1\nwalls_cohesive = true"),
                           "case.toml");
  const dem::ContactLaws laws_w = make_contact_laws(cw);
  const auto& lw = std::get<dem::JkrLaws>(laws_w);
  EXPECT_DOUBLE_EQ(lw.particle.jkr().work_of_adhesion(), 0.1);
  EXPECT_DOUBLE_EQ(lw.wall.jkr().work_of_adhesion(), 0.1);
}

TEST(BuildJkr, RunCaseRunsAJkrCaseAndThePairSticks) {
  const io::Case c = io::load_case_string(kJkrCase, "case.toml");
  const fs::path out = fs::path(::testing::TempDir()) / "fbvv_jkr_run";
  fs::remove_all(out);
  RunOptions opt;
  opt.progress = false;
  const results::CaseResult r = run_case(c, out, opt);
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / "series" / "energy.csv"));
  auto metric = [&](const std::string& name) {
    for (const auto& m : r.metrics)
      if (m.name == name) return m.value;
    ADD_FAILURE() << "no metric " << name;
    return static_cast<double>(NAN);
  };
  EXPECT_EQ(metric("steps"), 2000.0);
  // 1 cm/s is far below the ~8 cm/s a JKR pair of these spheres needs to separate
  // again: the pair ends stuck, one contact, nearly at rest (e = 0.5 damps the ringing).
  EXPECT_EQ(metric("final_contacts"), 1.0);
  const double m = 4.0 / 3.0 * 3.14159265358979323846 * std::pow(29e-6, 3) * 1730;
  const double ke0 = m * 0.005 * 0.005;  // two particles at 5 mm/s
  EXPECT_LT(metric("final_kinetic_energy"), 1e-3 * ke0);
  // The energy series: contacts 0 before the touch (at 1e-5 s), 1 at the end.
  const results::Series* energy = nullptr;
  for (const auto& s : r.series)
    if (s.name == "energy") energy = &s;
  ASSERT_NE(energy, nullptr);
  EXPECT_EQ(energy->rows.front().back(), 0.0);
  EXPECT_EQ(energy->rows.back().back(), 1.0);
  fs::remove_all(out);
}

TEST(BuildJkr, JkrExampleRuns) {
  const fs::path example = fs::path(FBVV_SOURCE_DIR) / "examples/jkr_tio2_agglomerates.toml";
  io::Case c = io::load_case_file(example);
  EXPECT_EQ(c.contact.model, std::string("jkr"));
  c.simulation.end_time = 100 * c.simulation.time_step;  // shortened
  c.simulation.output_interval = 0;
  const fs::path out = fs::path(::testing::TempDir()) / "fbvv_jkr_example";
  fs::remove_all(out);
  RunOptions opt;
  opt.progress = false;
  EXPECT_NO_THROW(run_case(c, out, opt));
  fs::remove_all(out);
}

}  // namespace
}  // namespace fbvv::sim
