// Unit tests: [sintering] / [cohesion] case settings wired into the DEM system
// (solver/sim/build_system.cpp): the law pair chosen, its parameters, and the example
// bed examples/kuwagi_sintering_2d.toml sintering only after its start time.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include "solver/core/constants.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"

namespace fbvv::sim {
namespace {

const std::string kCase = R"(name = "wiring"
[simulation]
time_step = 1e-6
end_time = 1e-3
[domain]
min = [0.0, 0.0, 0.0]
max = [0.01, 0.01, 0.01]
[material]
density = 7800.0
youngs_modulus = 8e10
[contact]
normal_stiffness = 800.0
restitution = 0.9
friction = inf
[[particles.list]]
position = [0.005, 0.005, 0.005]
radius = 1e-4
)";

TEST(BuildSintering, NoTablesKeepTheLinearLaw) {
  const auto laws = make_contact_laws(io::load_case_string(kCase, "case.toml"));
  EXPECT_TRUE(std::holds_alternative<dem::LawPair<contact::LinearSpringDashpot>>(laws));
}

TEST(BuildSintering, SinteringTableSelectsTheSinteringLaw) {
  const std::string text = kCase +
                           "[sintering]\nstart_time = 0.05\nroughness = \"nine_micro_contacts\"\n"
                           "grain_radius = 5e-6\nclock = \"exact\"\nk15_catch_up = true\n";
  const auto laws = make_contact_laws(io::load_case_string(text, "case.toml"));
  ASSERT_TRUE(std::holds_alternative<dem::SinteringLaws>(laws));
  const auto& law = std::get<dem::SinteringLaws>(laws);
  const auto& p = law.particle.bridge().params();
  EXPECT_EQ(p.sintering_start_time, 0.05);
  EXPECT_EQ(p.roughness.micro_contacts, 9);
  EXPECT_EQ(p.roughness.curvature_radius, 5e-6);
  EXPECT_EQ(p.clock.coefficient, contact::HertzTimeCoefficient::exact);
  EXPECT_TRUE(p.clock.catch_up);
  EXPECT_EQ(p.youngs_modulus, 8e10);  // from [material]
  EXPECT_EQ(law.particle.spring_params().normal_stiffness, 800.0);
  EXPECT_EQ(law.particle.range(), 0.0);  // no cohesion: contact only
}

TEST(BuildSintering, BondNumberGivesTheHamakerConstantAndTheRange) {
  const std::string text = kCase +
                           "[cohesion]\nmodel = \"van_der_waals\"\nbond_number = 10.0\n"
                           "reference_diameter = 2e-4\nh_max = 5e-6\n";
  const auto laws = make_contact_laws(io::load_case_string(text, "case.toml"));
  ASSERT_TRUE(std::holds_alternative<dem::SinteringLaws>(laws));
  const auto& law = std::get<dem::SinteringLaws>(laws);
  // Independent: Bo m g = H (d/4) / (6 h_min^2), m = rho pi d^3 / 6, g = 9.81 (default).
  const double d = 2e-4, h_min = 0.5e-9;
  const double m = 7800.0 * constants::pi * d * d * d / 6.0;
  const double h_expected = 10.0 * m * 9.81 * 6.0 * h_min * h_min / (0.25 * d);
  ASSERT_TRUE(law.particle.van_der_waals().has_value());
  EXPECT_NEAR(law.particle.van_der_waals()->params().hamaker_constant / h_expected, 1.0, 1e-12);
  EXPECT_EQ(law.particle.range(), 5e-6);
  EXPECT_EQ(law.wall.range(), 0.0);  // walls_cohesive = false (S2)
  // Cohesion alone: the bridge never forms.
  EXPECT_TRUE(std::isinf(law.particle.bridge().params().sintering_start_time));
}

std::size_t bonded_pairs(const dem::DemSystem& sys) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < sys.neighbors().pair_count(); ++k)
    n += sys.neighbors().state(k).neck.bonded;
  return n;
}

TEST(BuildSintering, ExampleBedSintersOnlyAfterItsStartTime) {
  const io::Case c =
      io::load_case_file(std::string(FBVV_SOURCE_DIR) + "/examples/kuwagi_sintering_2d.toml");
  dem::DemSystem sys = build_dem_system(c);
  sys.advance(49000);  // t = 0.049 s < start_time = 0.05 s
  EXPECT_EQ(bonded_pairs(sys), 0u);
  sys.advance(11000);  // t = 0.06 s: the bed is coming to rest
  // About 100 shots touch a neighbour by then (measured 166 bonded pairs); a neck
  // forms at every touching contact after the start, so well over 50 are bonded.
  EXPECT_GT(bonded_pairs(sys), 50u);
  std::size_t wall_bonds = 0;
  for (const auto& st : sys.walls().state) wall_bonds += st.neck.bonded;
  EXPECT_GT(wall_bonds, 0u);  // the floor sinters too (BridgePartner::wall)
}

}  // namespace
}  // namespace fbvv::sim
