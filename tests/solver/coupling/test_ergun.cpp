// Ergun interphase force (Kuwagi Eq. 29): its viscous (Blake–Kozeny) and inertial
// (Burke–Plummer) limits, and the fixed-bed pressure gradient f/eps.
#include <gtest/gtest.h>

#include "solver/coupling/bed_correlations.hpp"
#include "solver/coupling/ergun.hpp"

using namespace fbvv::coupling;

namespace {
constexpr double mu = 2.29e-5, rho = 9.67e-2, d = 200e-6;
}

TEST(Ergun, ViscousLimitIsBlakeKozeny) {
  for (double eps : {0.4, 0.55, 0.79}) {
    const double beta0 = ergun_beta(eps, d, 0.0, mu, rho);
    EXPECT_NEAR(beta0, 150.0 * (1 - eps) * (1 - eps) * mu / (eps * d * d), 1e-12 * beta0);
  }
}

TEST(Ergun, InertialPartIsLinearInSlip) {
  const double eps = 0.45;
  const double b1 = ergun_beta(eps, d, 1.0, mu, rho) - ergun_beta(eps, d, 0.0, mu, rho);
  const double b3 = ergun_beta(eps, d, 3.0, mu, rho) - ergun_beta(eps, d, 0.0, mu, rho);
  EXPECT_NEAR(b1, 1.75 * (1 - eps) * rho / d, 1e-12 * b1);
  EXPECT_NEAR(b3, 3.0 * b1, 1e-12 * b3);
}

TEST(Ergun, ForceOverVoidageIsTheErgunPressureGradient) {
  // -eps dp/dx = f for a fixed bed: f/eps at interstitial u equals Ergun's
  // -dp/dx at superficial U = eps u.
  for (double eps : {0.38, 0.5, 0.7})
    for (double u : {0.01, 0.3, 2.0}) {
      const double f = ergun_beta(eps, d, u, mu, rho) * u;
      const double g = ergun_pressure_gradient(eps, d, eps * u, BedGas{mu, rho});
      EXPECT_NEAR(f / eps, g, 1e-12 * g);
    }
}
