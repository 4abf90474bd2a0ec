// The contact-law registration point (solver/laws/registry.hpp): every registered unit
// satisfies the unit concept, the case-file dispatch picks the one unit that runs a
// case, and the keys of other models are refused naming the model they belong to.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "common/error.hpp"
#include "solver/io/case_file.hpp"
#include "solver/laws/registry.hpp"

namespace fbvv::laws {
namespace {

using ::testing::HasSubstr;

static_assert(ContactLawUnit<LinearSpringDashpotLaw>);
static_assert(ContactLawUnit<HertzMindlinLaw>);
static_assert(ContactLawUnit<SinteringLaw>);
static_assert(ContactLawUnit<JkrLaw>);
static_assert(std::is_same_v<UnitOf<contact::HertzMindlin>, HertzMindlinLaw>);
static_assert(std::variant_size_v<ContactLaws> == RegisteredLaws::size);

std::string case_text(const std::string& contact, const std::string& extra = "") {
  return R"(name = "registry"
[simulation]
dimension = 3
time_step = 1e-7
end_time = 1e-6
[domain]
min = [0, 0, 0]
max = [0.01, 0.01, 0.01]
[material]
density = 2500
youngs_modulus = 1e8
poisson_ratio = 0.3
[contact]
restitution = 0.9
friction = 0.3
)" + contact +
         R"(
[[particles.list]]
position = [0.004, 0.005, 0.005]
radius = 0.0005
[[particles.list]]
position = [0.006, 0.005, 0.005]
radius = 0.0005
)" + extra;
}

TEST(LawRegistry, ContactModelsInRegistrationOrder) {
  EXPECT_EQ(contact_model_names(), (std::vector<std::string>{"linear", "hertz_mindlin", "jkr"}));
}

TEST(LawRegistry, EachCaseRunsTheOneUnitThatSelectsIt) {
  const auto linear = io::load_case_string(case_text("normal_stiffness = 1000"), "c.toml");
  EXPECT_TRUE(
      std::holds_alternative<LawPair<contact::LinearSpringDashpot>>(make_contact_laws(linear)));
  EXPECT_FALSE(forms_agglomerates(linear));
  const auto hertz = io::load_case_string(case_text("model = \"hertz_mindlin\""), "c.toml");
  EXPECT_TRUE(std::holds_alternative<LawPair<contact::HertzMindlin>>(make_contact_laws(hertz)));
  const auto jkr =
      io::load_case_string(case_text("model = \"jkr\"\nsurface_energy = 0.01"), "c.toml");
  EXPECT_TRUE(std::holds_alternative<LawPair<contact::JkrDem>>(make_contact_laws(jkr)));
  EXPECT_TRUE(forms_agglomerates(jkr));
  const auto cohesive = io::load_case_string(
      case_text("normal_stiffness = 1000",
                "[cohesion]\nmodel = \"van_der_waals\"\nhamaker_constant = 1e-19\n"),
      "c.toml");
  EXPECT_TRUE(
      std::holds_alternative<LawPair<contact::SinteringLinear>>(make_contact_laws(cohesive)));
  EXPECT_TRUE(forms_agglomerates(cohesive));
}

TEST(LawRegistry, AnotherModelsKeyIsRefusedNamingItsModel) {
  try {
    io::load_case_string(case_text("model = \"hertz_mindlin\"\nnormal_stiffness = 1000"), "c.toml");
    FAIL() << "normal_stiffness accepted under hertz_mindlin";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("contact.normal_stiffness"));
    EXPECT_THAT(e.what(), HasSubstr("contact.model = \"linear\""));
  }
  try {
    io::load_case_string(case_text("normal_stiffness = 1000\nsurface_energy = 0.01"), "c.toml");
    FAIL() << "surface_energy accepted under linear";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("contact.surface_energy"));
    EXPECT_THAT(e.what(), HasSubstr("contact.model = \"jkr\""));
  }
}

TEST(LawRegistry, CohesionWithJkrIsRefusedNamingTheModelsThatTakeIt) {
  try {
    io::load_case_string(
        case_text("model = \"jkr\"\nsurface_energy = 0.01",
                  "[cohesion]\nmodel = \"van_der_waals\"\nhamaker_constant = 1e-19\n"),
        "c.toml");
    FAIL() << "van der Waals cohesion accepted (and ignored) under jkr";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cohesion.model"));
    EXPECT_THAT(e.what(), HasSubstr("\"linear\""));
  }
}

TEST(LawRegistry, AnUnknownModelListsTheRegisteredOnes) {
  try {
    io::load_case_string(case_text("model = \"dmt\""), "c.toml");
    FAIL() << "an unregistered model was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("contact.model"));
    EXPECT_THAT(e.what(), HasSubstr("hertz_mindlin"));
  }
}

}  // namespace
}  // namespace fbvv::laws
