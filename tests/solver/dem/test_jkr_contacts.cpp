// Unit tests: JKR adhesive contacts in DEM runs (solver/dem/dem_system.hpp with
// LawPair<JkrDem>): sticking, quasi-static pull-off at 1.5 pi w R*, hysteresis at
// negative overlap down to delta_c (across neighbour-list rebuilds), energy, walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/dem/dem_system.hpp"

namespace fbvv::dem {
namespace {

constexpr double kPi = 3.14159265358979323846;
// TiO2-like agglomerates (S2 Table 5): d = 58 um, rho = 1730 kg/m^3, E = 1.3e8 Pa,
// nu = 0.33; surface energy Gamma = 0.05 J/m^2 (w = 0.1 J/m^2).
constexpr double kRadius = 29e-6;
constexpr double kDensity = 1730;
constexpr double kE = 1.3e8, kNu = 0.33;
constexpr double kGamma = 0.05;
constexpr double kRStar = 0.5 * kRadius;

contact::JkrDemParams params(double gamma, double e, bool wall = false) {
  contact::JkrDemParams p;
  const double e_other = wall ? INFINITY : kE;
  p.jkr = {contact::effective_youngs_modulus(kE, kNu, e_other, kNu), gamma,
           contact::JkrEnergyConvention::surface_energy};
  p.effective_shear_modulus = contact::effective_shear_modulus(kE, kNu, e_other, kNu);
  p.restitution = e;
  p.friction = 0.3;
  return p;
}

/// Cohesive particles; the wall is cohesive only when asked (default: Hertz, w = 0).
JkrLaws jkr_laws(double e, bool cohesive_wall = false) {
  return {contact::JkrDem(params(kGamma, e)),
          contact::JkrDem(params(cohesive_wall ? kGamma : 0.0, e, true))};
}

DemSettings box_settings(double dt) {
  DemSettings s;
  s.time_step = dt;
  s.box.min = Vec3(0, 0, 0);
  s.box.max = Vec3(1e-3, 1e-3, 1e-3);
  return s;
}

/// Two equal spheres on the x axis with surface gap `gap` (< 0: overlap) [m], the
/// first moving at +v/2 and the second at -v/2 (or fixed, for displacement control).
ParticleStore pair(double gap, double v, bool fixed = false) {
  ParticleStore p;
  const double c = 5e-4, half = kRadius + 0.5 * gap;
  p.add(Vec3(c - half, c, c), Vec3(0.5 * v, 0, 0), Vec3::Zero(), kRadius, kDensity, fixed);
  p.add(Vec3(c + half, c, c), Vec3(-0.5 * v, 0, 0), Vec3::Zero(), kRadius, kDensity, fixed);
  return p;
}

double overlap_of(const DemSystem& sys) {
  const auto& x = sys.particles().position;
  return 2 * kRadius - (x[1] - x[0]).norm();
}

const contact::JkrDem& reference_dem_law() {
  static const contact::JkrDem law(params(kGamma, 1.0));
  return law;
}
const contact::Jkr& reference_law() {
  return reference_dem_law().jkr();
}

/// A pair joined slowly, settled, then pulled apart by a load on each particle rising
/// linearly to 1.2 f_po over `ramp_time` [s], until the contact breaks.
struct PullOff {
  double overlap_settled = NAN;   ///< overlap before the pull [m]
  double force_settled = NAN;     ///< contact normal force before the pull [N]
  double speed_settled = NAN;     ///< relative speed before the pull [m/s]
  double max_elastic = 0;         ///< largest JKR (elastic) tension in contact [N]
  double max_tension = 0;         ///< largest total (JKR + dashpot) tension [N]
  double load_at_break = NAN;     ///< load on each particle when the contact broke [N]
  double overlap_at_break = NAN;  ///< [m]
};

PullOff pull_apart(double ramp_time) {
  const contact::Jkr& jkr = reference_law();
  const double f_po = jkr.pull_off_force(kRStar);
  const double dt = 5e-8;  // Hertz collision at 1 m/s: 1.8e-6 s; JKR oscillation: 5e-6 s
  DemSystem sys(pair(1e-8, 2e-3), {}, jkr_laws(0.5), box_settings(dt));
  sys.advance(8000);  // 0.4 ms: jump-in at delta = 0, ringing damped out (e = 0.5)
  PullOff r;
  if (sys.neighbors().pair_count() != 1 || !sys.neighbors().state(0).jkr.in_contact) return r;
  r.overlap_settled = overlap_of(sys);
  r.force_settled = sys.pair_force(0).normal_force;
  r.speed_settled = (sys.particles().velocity[1] - sys.particles().velocity[0]).norm();
  const double rate = 1.2 * f_po / ramp_time;
  const double t0 = sys.time();
  contact::JkrState held;
  held.in_contact = true;
  const auto steps = static_cast<int>(2 * ramp_time / dt);
  for (int s = 0; s < steps && std::isnan(r.load_at_break); ++s) {
    const double load = rate * (sys.time() + dt - t0);  // the load acting at the step's end
    sys.particles().external_force[0] = Vec3(-load, 0, 0);
    sys.particles().external_force[1] = Vec3(load, 0, 0);
    sys.step();
    if (sys.neighbors().state(0).jkr.in_contact) {
      r.max_tension = std::max(r.max_tension, -sys.pair_force(0).normal_force);
      r.max_elastic = std::max(r.max_elastic, -jkr.normal_force(overlap_of(sys), kRStar, held));
    } else {
      r.load_at_break = load;
      r.overlap_at_break = overlap_of(sys);
    }
  }
  return r;
}

// (a) Two spheres brought together slowly stick at the zero-load overlap; pulled apart
// quasi-statically they separate at the pull-off force 1.5 pi w R* (Gamma = 0.05 J/m^2,
// w = 2 Gamma: 6.833e-6 N).
TEST(JkrContacts, SlowlyJoinedPairSticksAndPullsOffAtTheJkrForce) {
  const contact::Jkr& jkr = reference_law();
  const double f_po = jkr.pull_off_force(kRStar);
  ASSERT_NEAR(f_po, 1.5 * kPi * (2 * kGamma) * kRStar, 1e-18);
  // Ramps to 1.2 f_po in 2 ms and 8 ms: 400 and 1600 periods of the contact's small
  // oscillation (5 us).
  const PullOff fast = pull_apart(2e-3);
  const PullOff slow = pull_apart(8e-3);
  ASSERT_FALSE(std::isnan(fast.load_at_break)) << "the pair never separated";
  ASSERT_FALSE(std::isnan(slow.load_at_break)) << "the pair never separated";

  // Stuck at the zero-load equilibrium delta_0 = a_0^2 / (3 R*), at rest.
  const double a0 = jkr.zero_load_contact_radius(kRStar);
  const double delta0 = a0 * a0 / (3 * kRStar);
  EXPECT_NEAR(slow.overlap_settled / delta0, 1.0, 1e-6);
  EXPECT_LT(std::abs(slow.force_settled), 1e-6 * f_po);
  EXPECT_LT(slow.speed_settled, 1e-7);

  // The contact went through the load-controlled pull-off point: its JKR tension
  // peaked at f_po (F(a) is flat there, so sampling it at the DEM steps errs by
  // O(step^2): measured 5e-10 of f_po). The dashpot adds eta |v_n| on the run-away
  // after that point (measured 0.19 % and 0.44 %).
  EXPECT_NEAR(slow.max_elastic / f_po, 1.0, 1e-6);
  EXPECT_NEAR(fast.max_elastic / f_po, 1.0, 1e-6);
  EXPECT_GT(slow.max_tension, f_po);
  EXPECT_LT(slow.max_tension / f_po - 1, 0.01);
  EXPECT_LT(slow.overlap_at_break, jkr.separation_overlap(kRStar));

  // The load the pair carried until it broke exceeds f_po by the ramp's delay past the
  // saddle-node at f_po, which scales as rate^(2/3): 1.05 % and 0.41 % measured, ratio
  // 2.55 for 4^(2/3) = 2.52. Extrapolated to a zero rate (Richardson with exponent 2/3)
  // the DEM pull-off force is f_po: measured -8.7e-5 relative; the tolerance 1e-3 leaves
  // room for the next-order term and the load's step quantisation (3e-5 of f_po).
  const double e_fast = fast.load_at_break / f_po - 1;
  const double e_slow = slow.load_at_break / f_po - 1;
  EXPECT_GT(e_slow, 0.0);
  EXPECT_GT(e_fast / e_slow, 2.2);
  EXPECT_LT(e_fast / e_slow, 2.9);
  const double q = std::pow(4.0, 2.0 / 3.0);
  const double quasi_static = (q * slow.load_at_break - fast.load_at_break) / (q - 1);
  const double rel = quasi_static / f_po - 1;
  EXPECT_LT(std::abs(rel), 1e-3) << "extrapolated pull-off " << quasi_static << " N";
  RecordProperty("pull_off_quasi_static_rel_error", std::to_string(rel));
  RecordProperty("pull_off_load_excess_slow", std::to_string(e_slow));
  RecordProperty("pull_off_max_elastic_rel_error", std::to_string(slow.max_elastic / f_po - 1));
}

// (b) Displacement control (both particles fixed, one driven at constant speed): the
// contact formed on touching persists at negative overlap, carrying the JKR force,
// down to delta_c; it breaks in the first step below delta_c, its state resets, and it
// does not re-form at negative overlap. The skin (1 nm) is far below |delta_c| (48 nm),
// so the pair survives many neighbour-list rebuilds only through PairState::active().
TEST(JkrContacts, HysteresisHoldsToTheSeparationOverlapThenResets) {
  const contact::Jkr& jkr = reference_law();
  const double dc = jkr.separation_overlap(kRStar);
  const double dt = 1e-8, v = 1e-3;  // 1e-11 m per step
  DemSettings s = box_settings(dt);
  s.skin = 1e-9;
  DemSystem sys(pair(-2e-8, 0.0, true), {}, jkr_laws(1.0), s);  // touching: formed at t = 0
  ASSERT_TRUE(sys.neighbors().state(0).jkr.in_contact);
  sys.particles().velocity[1] = sys.particles().velocity_predicted[1] = Vec3(v, 0, 0);
  contact::JkrState ref;
  ref.in_contact = true;
  const std::size_t rebuilds0 = sys.neighbors().rebuild_count();
  double last_held = NAN, first_broken = NAN;
  int checked = 0;
  for (int step = 0; step < 10000 && std::isnan(first_broken); ++step) {
    sys.step();
    const double delta = overlap_of(sys);
    ASSERT_EQ(sys.neighbors().pair_count(), 1u) << "the held pair left the list";
    const PairState& st = sys.neighbors().state(0);
    if (st.jkr.in_contact) {
      last_held = delta;
      if (delta < 0 && ++checked % 100 == 0) {  // the JKR force, e = 1 (no dashpot)
        const double f = jkr.normal_force(delta, kRStar, ref);
        EXPECT_NEAR(sys.pair_force(0).normal_force, f, 1e-9 * jkr.pull_off_force(kRStar));
        EXPECT_LT(f, 0.0);
      }
    } else {
      first_broken = delta;
      EXPECT_FALSE(st.active());
      EXPECT_EQ(st.tangential_spring.norm(), 0.0);
      EXPECT_EQ(sys.pair_force(0).force.norm(), 0.0);
    }
  }
  ASSERT_FALSE(std::isnan(first_broken));
  EXPECT_GE(last_held, dc);
  EXPECT_LT(first_broken, dc);
  EXPECT_LT(last_held - first_broken, 1.01 * v * dt);  // broke within one step of delta_c
  EXPECT_GT(sys.neighbors().rebuild_count() - rebuilds0, 50u);
  EXPECT_GT(checked, 1000);

  // Back towards the partner: no force at negative overlap until touching again (the
  // broken pair beyond the skin leaves the list and re-enters it on approach).
  sys.particles().velocity[1] = sys.particles().velocity_predicted[1] = Vec3(-v, 0, 0);
  bool reformed_apart = false, left_list = false;
  while (overlap_of(sys) < 1e-10) {
    sys.step();
    const double delta = overlap_of(sys);
    if (sys.neighbors().pair_count() == 0) {
      left_list = true;
      continue;
    }
    if (delta <= 0 && sys.neighbors().state(0).jkr.in_contact) reformed_apart = true;
    if (delta <= 0) {
      EXPECT_EQ(sys.pair_force(0).normal_force, 0.0);
    }
  }
  EXPECT_TRUE(left_list);
  EXPECT_FALSE(reformed_apart);
  ASSERT_EQ(sys.neighbors().pair_count(), 1u);
  EXPECT_TRUE(sys.neighbors().state(0).jkr.in_contact);  // formed on touching
}

// Without dashpots the contact force derives from the contact's stored energy: a slow
// pair sticks after the jump-in (it cannot reach delta_c below 8 cm/s) and oscillates
// with kinetic + elastic-and-surface energy conserved to O(dt^2): the largest deviation
// is 2.7e-5 of |U(0)| at dt = 1e-8 s (measured 1.1e-4, 2.7e-5, 6.7e-6 at dt = 2, 1,
// 0.5e-8 s).
TEST(JkrContacts, UndampedStuckPairConservesEnergy) {
  const double dt = 1e-8;
  DemSystem sys(pair(1e-9, 0.02), {}, jkr_laws(1.0), box_settings(dt));
  while (!sys.neighbors().state(0).jkr.in_contact) sys.step();
  sys.step();
  const double e0 = sys.energy().total();
  // Energy scale of the contact: |U(delta = 0)| = 2.8e-13 J, released at the jump-in.
  const double e_jump = std::abs(reference_dem_law().potential(0.0, kRStar));
  double drift = 0, min_overlap = INFINITY;
  for (int s = 0; s < 50000; ++s) {  // 0.5 ms, ~100 oscillations
    sys.step();
    drift = std::max(drift, std::abs(sys.energy().total() - e0));
    min_overlap = std::min(min_overlap, overlap_of(sys));
  }
  EXPECT_TRUE(sys.neighbors().state(0).jkr.in_contact);
  EXPECT_LT(min_overlap, 0.0);  // it swings into tension at negative overlap
  EXPECT_LT(drift, 1e-4 * e_jump) << "drift " << drift << " J";
  RecordProperty("undamped_energy_drift_rel", std::to_string(drift / e_jump));
}

// Walls are non-cohesive by default: a slow particle rebounds from the (Hertz) wall,
// while it sticks to a cohesive one.
TEST(JkrContacts, WallsAreNonCohesiveUnlessAsked) {
  for (bool cohesive : {false, true}) {
    ParticleStore p;
    p.add(Vec3(5e-4, kRadius + 1e-9, 5e-4), Vec3(0, -0.01, 0), Vec3::Zero(), kRadius, kDensity,
          false);
    std::vector<Wall> walls = {{"floor", Vec3::Zero(), Vec3::UnitY(), Vec3::Zero()}};
    DemSystem sys(p, walls, jkr_laws(0.9, cohesive), box_settings(1e-8));
    sys.advance(50000);  // 0.5 ms
    const double gap = sys.particles().position[0].y() - kRadius;
    if (cohesive) {
      EXPECT_TRUE(sys.walls().state[0].jkr.in_contact);
      EXPECT_LT(std::abs(gap), 1e-7);
    } else {
      EXPECT_FALSE(sys.walls().state[0].jkr.in_contact);
      EXPECT_GT(sys.particles().velocity[0].y(), 0.0);  // rebounded (e = 0.9)
      EXPECT_GT(gap, 1e-6);
    }
  }
}

}  // namespace
}  // namespace fbvv::dem
