// Unit tests: iron surface diffusivity (Kuwagi K7) with the alpha/gamma switch.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/contact/iron_surface_diffusivity.hpp"

namespace fbvv::contact {
namespace {

const double kR = 8.314462618;

TEST(IronSurfaceDiffusivity, GammaIronAtTheKuwagiTemperature) {
  EXPECT_NEAR(iron_surface_diffusivity(1273.0), 5.2e-2 * std::exp(-2.21e5 / (kR * 1273.0)), 1e-24);
  EXPECT_EQ(iron_phase(1273.0), IronPhase::gamma);
  // About 4.4e-11 m^2/s.
  EXPECT_GT(iron_surface_diffusivity(1273.0), 4e-11);
  EXPECT_LT(iron_surface_diffusivity(1273.0), 5e-11);
}

TEST(IronSurfaceDiffusivity, BothSidesOfTheSwitch) {
  const double below = 1180.0 * (1 - 1e-9), above = 1180.0 * (1 + 1e-9);
  EXPECT_EQ(iron_phase(below), IronPhase::alpha);
  EXPECT_EQ(iron_phase(1180.0), IronPhase::gamma);
  EXPECT_EQ(iron_phase(above), IronPhase::gamma);
  EXPECT_NEAR(iron_surface_diffusivity(below), 2.4 * std::exp(-2.42e5 / (kR * below)), 1e-25);
  EXPECT_NEAR(iron_surface_diffusivity(above), 5.2e-2 * std::exp(-2.21e5 / (kR * above)), 1e-25);
  // Discontinuous: D_s drops about five-fold just above 1180 K.
  const double jump = iron_surface_diffusivity(below) / iron_surface_diffusivity(above);
  EXPECT_NEAR(jump, 2.4 / 5.2e-2 * std::exp(-(2.42e5 - 2.21e5) / (kR * 1180.0)), 1e-6 * jump);
  EXPECT_GT(jump, 5.0);
  EXPECT_LT(jump, 6.0);
}

TEST(IronSurfaceDiffusivity, ArrheniusSlopeInEachPhase) {
  // d ln D / d(1/T) = -E/R within a phase (central difference; exact for ln D linear in 1/T).
  auto slope = [](double t1, double t2) {
    return (std::log(iron_surface_diffusivity(t2)) - std::log(iron_surface_diffusivity(t1))) /
           (1 / t2 - 1 / t1);
  };
  EXPECT_NEAR(slope(900, 1100), -2.42e5 / kR, 1e-8 * 2.42e5 / kR);
  EXPECT_NEAR(slope(1200, 1400), -2.21e5 / kR, 1e-8 * 2.21e5 / kR);
}

TEST(IronSurfaceDiffusivity, CustomParameters) {
  IronSurfaceDiffusivityParams p;
  p.transition_temperature = 1185.0;
  EXPECT_EQ(iron_phase(1182.0, p), IronPhase::alpha);
  EXPECT_EQ(iron_phase(1182.0), IronPhase::gamma);
}

TEST(IronSurfaceDiffusivity, RejectsBadInput) {
  try {
    iron_surface_diffusivity(0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sintering.temperature"), std::string::npos);
  }
  EXPECT_THROW(iron_surface_diffusivity(NAN), InputError);
  IronSurfaceDiffusivityParams p;
  p.gamma_frequency_factor = -1;
  try {
    validate(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sintering.iron.gamma_frequency_factor"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace fbvv::contact
