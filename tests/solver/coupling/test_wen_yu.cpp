// Wen–Yu particle drag (Kuwagi Eq. 31–33): Stokes and Newton limits of a single
// sphere, and the voidage correction eps^-4.65 on C_D.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/coupling/wen_yu.hpp"

using namespace fbvv::coupling;
using fbvv::constants::pi;

namespace {
constexpr double mu = 2.29e-5, rho = 9.67e-2, d = 200e-6;
}

TEST(WenYu, StokesLimitOfAnIsolatedSphere) {
  const double slip = 1e-16 * mu / (rho * d);  // Re = 1e-16
  EXPECT_NEAR(wen_yu_particle_coefficient(1.0, d, slip, mu, rho) / (3 * pi * mu * d), 1.0, 1e-11);
  EXPECT_NEAR(wen_yu_particle_coefficient(1.0, d, 0.0, mu, rho), 3 * pi * mu * d, 1e-20);
}

TEST(WenYu, NewtonRegimeOfAnIsolatedSphere) {
  const double slip = 2000.0 * mu / (rho * d);  // Re = 2000
  const double force = wen_yu_particle_coefficient(1.0, d, slip, mu, rho) * slip;
  const double newton = 0.44 * 0.5 * rho * slip * slip * pi * d * d / 4.0;
  EXPECT_NEAR(force, newton, 1e-12 * newton);
}

TEST(WenYu, VoidageCorrectionAtFixedReynoldsNumber) {
  // F = (pi/8) eps^-4.65 C_D(Re) rho eps^2 U^2 d^2 with Re = rho eps d U / mu: at fixed
  // Re the slip scales as 1/eps, so F(eps) / F(1) = eps^-4.65 eps^2 eps^-2 = eps^-4.65.
  for (double re : {0.5, 20.0, 400.0, 5000.0}) {
    const double eps = 0.85;
    const double u1 = re * mu / (rho * d), ue = u1 / eps;
    const double f1 = wen_yu_particle_coefficient(1.0, d, u1, mu, rho) * u1;
    const double fe = wen_yu_particle_coefficient(eps, d, ue, mu, rho) * ue;
    EXPECT_NEAR(fe / f1, std::pow(eps, -4.65), 1e-12 * fe / f1) << re;
  }
}

TEST(WenYu, ReynoldsNumberIncludesTheVoidage) {
  EXPECT_NEAR(wen_yu_reynolds(0.9, d, 1.0, mu, rho), rho * 0.9 * d / mu, 1e-12);
}
