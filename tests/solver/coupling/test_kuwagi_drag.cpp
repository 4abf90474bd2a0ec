// Kuwagi's fluid–particle force (Eq. 29–33): the effective buoyancy of Eq. 30, the
// dense/dilute switch at eps = 0.8, and parameter checks.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"
#include "solver/coupling/kuwagi_drag.hpp"

using namespace fbvv::coupling;
using fbvv::constants::pi;

namespace {
const KuwagiDragParams gas{2.29e-5, 9.67e-2, 0.8};
constexpr double d = 200e-6;
}  // namespace

TEST(KuwagiDrag, EffectiveBuoyancyIsAnIdentityForConsistentVoidage) {
  // n particles in a cell of volume V with eps = 1 - n V_p / V: the share of the
  // Ergun force plus the buoyancy of the pressure gradient -f/eps is f V/(eps n).
  const double vp = pi * d * d * d / 6, n = 40, V = 0.5e-9;  // eps = 0.665
  const double eps = 1.0 - n * vp / V;
  ASSERT_LT(eps, 0.8);
  const double slip = 0.12;
  const double f = ergun_beta(eps, d, slip, gas.viscosity, gas.density) * slip;
  const double share_plus_buoyancy = f * V / n + vp * f / eps;
  const double c = kuwagi_dense_particle_coefficient(eps, d, slip, static_cast<int>(n), V, gas);
  EXPECT_NEAR(c * slip, share_plus_buoyancy, 1e-12 * share_plus_buoyancy);
  // The gas feels -f: n particles carry f V / eps, i.e. the bed's drag plus buoyancy.
  EXPECT_NEAR(n * c * slip, f * V / eps, 1e-12 * f * V);
  EXPECT_EQ(kuwagi_dense_gas_beta(eps, d, slip, gas),
            ergun_beta(eps, d, slip, gas.viscosity, gas.density));
}

TEST(KuwagiDrag, SwitchAtPointEight) {
  EXPECT_TRUE(kuwagi_is_dense(0.79999, gas));
  EXPECT_FALSE(kuwagi_is_dense(0.8, gas));
  EXPECT_FALSE(kuwagi_is_dense(1.0, gas));
  EXPECT_EQ(kuwagi_dilute_particle_coefficient(0.9, d, 0.3, gas),
            wen_yu_particle_coefficient(0.9, d, 0.3, gas.viscosity, gas.density));
}

TEST(KuwagiDrag, TheTwoBranchesDisagreeAtTheSwitch) {
  // Per-particle force in a cell at eps = 0.8 from either branch (n V_p = 0.2 V):
  // Ergun with buoyancy vs Wen–Yu without. The paper's switch is discontinuous;
  // the jump is measured in the drag-limits case; here both branches at Re -> 0
  // against their closed forms, 150 (1-eps) mu V_p / (eps^2 d^2) and
  // 3 pi mu d eps^-3.65, and the sign of the jump.
  const double vp = pi * d * d * d / 6, eps = 0.8, V = 5 * vp / 0.2 * 10;  // n = 50
  const int n = 50;
  const double dense = kuwagi_dense_particle_coefficient(eps, d, 1e-9, n, V, gas);
  const double dilute = kuwagi_dilute_particle_coefficient(eps, d, 1e-9, gas);
  const double dense_exact = 150.0 * 0.2 * gas.viscosity * vp / (eps * eps * d * d);
  const double dilute_exact = 3 * pi * gas.viscosity * d * std::pow(eps, -3.65);
  EXPECT_NEAR(dense, dense_exact, 1e-6 * dense_exact);  // slip 1e-9: inertia negligible
  EXPECT_NEAR(dilute, dilute_exact, 1e-6 * dilute_exact);
  EXPECT_GT(dense / dilute, 1.0);
}

TEST(KuwagiDrag, BadParameters) {
  EXPECT_NO_THROW(validate(gas));
  auto bad = gas;
  bad.viscosity = 0;
  EXPECT_THROW(validate(bad), fbvv::InputError);
  bad = gas;
  bad.density = NAN;
  EXPECT_THROW(validate(bad), fbvv::InputError);
  bad = gas;
  bad.switch_voidage = 1.2;
  try {
    validate(bad);
    FAIL();
  } catch (const fbvv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("switch_voidage"), std::string::npos);
  }
}
