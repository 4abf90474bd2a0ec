// Unit tests: sintering (solid bridge) and van der Waals contacts in DEM runs
// (solver/dem/dem_system.hpp with LawPair<SinteringLinear>; Kuwagi 2000 Eq. 5, 7, 19).
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <optional>

#include "solver/core/constants.hpp"
#include "solver/core/random.hpp"
#include "solver/dem/dem_system.hpp"

namespace fbvv::dem {
namespace {

constexpr double kRadius = 100e-6;  // Kuwagi's particle radius [m]
constexpr double kDensity = 7800;   // steel [kg/m^3]
constexpr double kStiffness = 800;  // Kuwagi's softened k [N/m]

contact::LinearSpringDashpotParams spring() {
  contact::LinearSpringDashpotParams p;
  p.normal_stiffness = kStiffness;
  p.tangential_stiffness = 2.0 / 7.0 * kStiffness;
  p.restitution = 0.5;
  p.tangential_restitution = 0.5;
  p.friction = 0.3;
  return p;
}

SinteringLaws sintering_laws(const contact::SolidBridgeParams& b,
                             std::optional<contact::VanDerWaalsParams> vdw = std::nullopt) {
  return {contact::SinteringLinear(b, spring(), contact::BridgePartner::particle, vdw),
          contact::SinteringLinear(b, spring(), contact::BridgePartner::wall, vdw)};
}

DemSettings box_settings(int dim, double l) {
  DemSettings s;
  s.dimension = dim;
  s.time_step = 1e-6;
  s.box.min = Vec3(0, 0, dim == 2 ? -1e-3 : 0);
  s.box.max = Vec3(l, l, dim == 2 ? 1e-3 : l);
  return s;
}

/// Two equal spheres on the x axis with surface gap `gap` (< 0: overlap) [m].
ParticleStore pair_at_gap(double gap) {
  ParticleStore p;
  const double c = 5e-3, half = kRadius + 0.5 * gap;
  p.add(Vec3(c - half, c, c), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  p.add(Vec3(c + half, c, c), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  return p;
}

/// Independent Kuczynski reference (K5 with iron's K7 gamma-Fe diffusivity at T):
/// x = (56 gamma_s delta^4 D_s a^3 t / (k_B T))^{1/7}.
double kuczynski_reference(double neck_time, double temperature) {
  const double d_s = 5.2e-2 * std::exp(-2.21e5 / (constants::gas_constant * temperature));
  const double c =
      56.0 * 1.72 * std::pow(2.89e-10, 4) * d_s * std::pow(100e-6, 3) / (1.38e-23 * temperature);
  return std::pow(c * neck_time, 1.0 / 7.0);
}

TEST(SinteringContacts, PressedPairSintersAfterStartAndNeckFollowsKuczynski) {
  contact::SolidBridgeParams b;
  b.sintering_start_time = 0.05;
  ParticleStore p = pair_at_gap(-1e-7);
  const double push = 1e-5;  // [N] keeps the pair pressed together
  p.external_force[0] = Vec3(push, 0, 0);
  p.external_force[1] = Vec3(-push, 0, 0);
  DemSystem sys(p, {}, sintering_laws(b), box_settings(3, 0.01));
  sys.advance(49000);  // t = 0.049 s: before the start no neck
  ASSERT_EQ(sys.neighbors().pair_count(), 1u);
  EXPECT_FALSE(sys.neighbors().state(0).neck.bonded);
  EXPECT_EQ(sys.neighbors().state(0).neck.neck_radius, 0.0);
  sys.advance(11000);  // t = 0.06 s
  const auto& neck = sys.neighbors().state(0).neck;
  ASSERT_TRUE(neck.bonded);
  // The pair has been touching since t = 0 at zero approach speed, so the collision
  // clock runs at rate 1 (K10 capped) and t_neck = t - t_start. The time accumulates
  // 60000 additions of dt: relative error ~1e-12, so x (∝ t^{1/7}) matches to 1e-9.
  const double t_neck = sys.time() - 0.05;
  EXPECT_NEAR(neck.neck_time / t_neck, 1.0, 1e-9);
  EXPECT_NEAR(neck.neck_radius / kuczynski_reference(t_neck, 1273.0), 1.0, 1e-9);
  EXPECT_GT(neck.neck_radius, 1e-6);  // order of Kuwagi's microns after 10 ms
}

TEST(SinteringContacts, BondedPairPulledApartBreaksAtTensileStrength) {
  contact::SolidBridgeParams b;
  b.sintering_start_time = 0.0;
  ParticleStore p = pair_at_gap(-1e-8);
  // Pressed (overlap > 0 throughout): an unloaded bonded pair would sit at zero
  // overlap and restart the collision clock at each re-touch.
  const double push = 1e-5;  // [N]
  p.external_force[0] = Vec3(push, 0, 0);
  p.external_force[1] = Vec3(-push, 0, 0);
  DemSystem sys(p, {}, sintering_laws(b), box_settings(3, 0.01));
  sys.advance(10000);  // t = 0.01 s: a neck of ~2 um
  ASSERT_TRUE(sys.neighbors().state(0).neck.bonded);
  const contact::SolidBridge bridge(b, spring());
  const double ramp = 0.05;  // pulling force rate per particle [N/s]: quasi-static
  double last_tension = 0, last_strength = 0;
  bool broke = false;
  for (int s = 0; s < 20000 && !broke; ++s) {
    const double f = ramp * (sys.time() - 0.01) - push;
    sys.particles().external_force[0] = Vec3(-f, 0, 0);
    sys.particles().external_force[1] = Vec3(f, 0, 0);
    const auto& st = sys.neighbors().state(0);
    last_tension = -sys.pair_force(0).normal_force;
    last_strength = bridge.tensile_strength(st.neck.neck_radius);
    sys.step();
    broke = sys.neighbors().state(0).neck.ruptures == 1;
  }
  ASSERT_TRUE(broke);
  EXPECT_FALSE(sys.neighbors().state(0).neck.bonded);
  // The last bonded step carried a tension below F_c = sigma pi x^2 (K19 not met) ...
  EXPECT_LT(last_tension, last_strength);
  // ... and within one ramp step (0.05 N/s x 1 us = 5e-8 N, ~1e-3 of F_c ~ 5e-5 N)
  // plus the quasi-static lag of the damped spring, 1 %, of it: the neck broke when
  // the tension reached F_c, not earlier.
  EXPECT_GT(last_tension, 0.99 * last_strength);
}

TEST(SinteringContacts, BondedHistorySurvivesRebuildsBeyondTheSearchReach) {
  contact::SolidBridgeParams b;
  b.sintering_start_time = 0.0;
  b.tensile_strength = 1e12;  // unbreakable in this test
  b.shear_strength = 1e12;
  ParticleStore p = pair_at_gap(-1e-8);
  p.velocity[0] = p.velocity[1] = Vec3(0, 0.2, 0);  // drift: forces rebuilds
  p.external_force[0] = Vec3(1e-5, 0, 0);           // pressed while the neck forms (see above)
  p.external_force[1] = Vec3(-1e-5, 0, 0);
  DemSystem sys(p, {}, sintering_laws(b), box_settings(3, 0.01));
  sys.advance(1000);
  ASSERT_TRUE(sys.neighbors().state(0).neck.bonded);
  const double pull = 0.05;  // [N]: stretch F/k = 62.5 um > skin (20 um)
  sys.particles().external_force[0] = Vec3(-pull, 0, 0);
  sys.particles().external_force[1] = Vec3(pull, 0, 0);
  const std::size_t rebuilds = sys.neighbors().rebuild_count();
  sys.advance(15000);
  EXPECT_GT(sys.neighbors().rebuild_count(), rebuilds + 5);
  ASSERT_EQ(sys.neighbors().pair_count(), 1u);
  const auto& st = sys.neighbors().state(0);
  EXPECT_TRUE(st.neck.bonded);
  EXPECT_EQ(st.neck.ruptures, 0);
  EXPECT_NEAR(st.neck.neck_time / sys.time(), 1.0, 1e-9);  // clock never restarted
  // The bond holds in tension: static equilibrium gap = F / k. The damped oscillation
  // (e = 0.5, period ~2.8e-5 s) has decayed by exp(-500) after 15 ms: 1e-9 relative.
  const Vec3 d = sys.particles().position[1] - sys.particles().position[0];
  EXPECT_NEAR((d.norm() - 2 * kRadius) / (pull / kStiffness), 1.0, 1e-9);
}

TEST(SinteringContacts, VanDerWaalsActsUpToHmaxThroughTheNeighbourRange) {
  contact::SolidBridgeParams b;
  b.sintering_start_time = INFINITY;  // cohesion only
  contact::VanDerWaalsParams v;
  v.hamaker_constant = 1.2e-19;
  v.min_separation = 0.5e-9;
  v.cutoff_separation = 15e-6;
  for (double gap : {10e-6, 16e-6}) {
    DemSettings s = box_settings(3, 0.01);
    s.skin = 1e-6;  // smaller than the gap: only the law's range brings the pair in
    DemSystem sys(pair_at_gap(gap), {}, sintering_laws(b, v), s);
    if (gap > v.cutoff_separation) {
      EXPECT_EQ(sys.particles().force[0].norm(), 0.0);
      continue;
    }
    ASSERT_EQ(sys.neighbors().pair_count(), 1u);
    // Independent Derjaguin form H R* / (6 h^2), R* = R/2, attractive (+x on particle 0).
    const double expected = 1.2e-19 * (0.5 * kRadius) / (6 * gap * gap);
    EXPECT_NEAR(sys.particles().force[0].x() / expected, 1.0, 1e-12);
    EXPECT_NEAR(sys.particles().force[1].x() / expected, -1.0, 1e-12);
  }
}

/// A settling 2D bed with necks forming, run with 1 and 2 threads.
std::vector<Vec3> bed_positions(int threads, std::size_t* bonded) {
  contact::SolidBridgeParams b;
  b.sintering_start_time = 0.0;
  contact::VanDerWaalsParams v;
  v.hamaker_constant = 1e-17;
  v.cutoff_separation = 5e-6;
  ParticleStore p;
  Random rng(7);
  for (int i = 0; i < 150; ++i)
    p.add(Vec3(3e-4 + 2.2e-4 * (i % 15), 3e-4 + 2.2e-4 * (i / 15), 0),
          Vec3(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), 0), Vec3::Zero(), kRadius,
          kDensity, false);
  DemSettings s = box_settings(2, 4e-3);
  s.gravity = Vec3(0, -9.81, 0);
  s.threads = threads;
  s.adaptive_threads = false;  // the thread count under test, also on a busy machine
  s.parallel_threshold = 0;    // parallel loops even for this small system
  Wall floor{"floor", Vec3(0, 1e-4, 0), Vec3::UnitY(), Vec3::Zero()};
  DemSystem sys(p, {floor}, sintering_laws(b, v), s);
  sys.advance(6000);
  *bonded = 0;
  for (std::size_t k = 0; k < sys.neighbors().pair_count(); ++k)
    *bonded += sys.neighbors().state(k).neck.bonded;
  return sys.particles().position;
}

TEST(SinteringContacts, ResultsDoNotDependOnThreadCount) {
  const int threads_before = omp_get_max_threads();
  std::size_t bonded1 = 0, bonded2 = 0;
  const auto x1 = bed_positions(1, &bonded1);
  const auto x2 = bed_positions(2, &bonded2);
  EXPECT_GT(bonded1, 10u);  // necks did form
  EXPECT_EQ(bonded1, bonded2);
  ASSERT_EQ(x1.size(), x2.size());
  for (std::size_t i = 0; i < x1.size(); ++i) EXPECT_EQ(x1[i], x2[i]) << "particle " << i;
  omp_set_num_threads(threads_before);
}

}  // namespace
}  // namespace fbvv::dem
