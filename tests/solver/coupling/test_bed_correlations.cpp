// Bed correlations: Wen & Yu u_mf (formula and its small-Ar limit), Ergun u_mf as the
// root of the fixed-bed balance, Archimedes number, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/coupling/bed_correlations.hpp"

using namespace fbvv::coupling;

namespace {
const BedGas kuwagi_gas{2.29e-5, 9.67e-2};
constexpr double g = 9.81;
}  // namespace

TEST(BedCorrelations, ArchimedesNumberOfTheKuwagiShot) {
  const double ar = archimedes_number(200e-6, 7800, kuwagi_gas, g);
  EXPECT_NEAR(ar, 9.67e-2 * (7800 - 9.67e-2) * g * 8e-12 / (2.29e-5 * 2.29e-5), 1e-9 * ar);
  EXPECT_NEAR(ar, 112.9, 0.1);
}

TEST(BedCorrelations, WenYuMinimumFluidization) {
  EXPECT_EQ(wen_yu_minimum_fluidization_reynolds(0.0), 0.0);
  // Small Ar: Re_mf -> 0.0408 Ar / (2 * 33.7) = Ar / 1651.96 (first order in Ar).
  const double ar = 1e-3;
  EXPECT_NEAR(wen_yu_minimum_fluidization_reynolds(ar) / (0.0408 * ar / 67.4), 1.0, 1e-6);
  const double re = wen_yu_minimum_fluidization_reynolds(1e5);
  EXPECT_NEAR(re, std::sqrt(33.7 * 33.7 + 4080.0) - 33.7, 1e-12);
  const double umf = wen_yu_minimum_fluidization_velocity(200e-6, 7800, kuwagi_gas, g);
  EXPECT_NEAR(umf * kuwagi_gas.density * 200e-6 / kuwagi_gas.viscosity,
              wen_yu_minimum_fluidization_reynolds(archimedes_number(200e-6, 7800, kuwagi_gas, g)),
              1e-14);
}

TEST(BedCorrelations, ErgunMinimumFluidizationBalancesTheBedWeight) {
  for (double eps : {0.4, 0.45, 0.86}) {
    const double u =
        ergun_minimum_fluidization_velocity(eps, 58e-6, 1730, {1.846e-5, 1.177}, g, 0.82);
    const double weight = (1 - eps) * (1730 - 1.177) * g;
    EXPECT_NEAR(ergun_pressure_gradient(eps, 58e-6, u, {1.846e-5, 1.177}, 0.82), weight,
                1e-12 * weight);
  }
}

TEST(BedCorrelations, BadInput) {
  EXPECT_THROW(ergun_pressure_gradient(1.0, 1e-4, 0.1, kuwagi_gas), fbvv::InputError);
  EXPECT_THROW(ergun_pressure_gradient(0.4, -1e-4, 0.1, kuwagi_gas), fbvv::InputError);
  EXPECT_THROW(ergun_pressure_gradient(0.4, 1e-4, -0.1, kuwagi_gas), fbvv::InputError);
  EXPECT_THROW(ergun_pressure_gradient(0.4, 1e-4, 0.1, {0.0, 1.0}), fbvv::InputError);
  EXPECT_THROW(ergun_pressure_gradient(0.4, 1e-4, 0.1, kuwagi_gas, 1.5), fbvv::InputError);
  EXPECT_THROW(archimedes_number(1e-4, 0.01, kuwagi_gas, g), fbvv::InputError);
  EXPECT_THROW(wen_yu_minimum_fluidization_reynolds(-1), fbvv::InputError);
  EXPECT_THROW(ergun_minimum_fluidization_velocity(0.4, 1e-4, 2000, kuwagi_gas, 0.0),
               fbvv::InputError);
}
