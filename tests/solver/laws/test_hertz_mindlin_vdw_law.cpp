// The Hertz-Mindlin + van der Waals unit (solver/laws/hertz_mindlin_vdw_law.hpp): its
// force against the closed forms (Hertz K delta^1.5 minus H R*/(6 h_min^2) when
// touching; -H R*/(6 gap^2) within h_max; nothing beyond), a DEM pair pulled together
// by the attraction coming to rest at the static balance K delta^1.5 = H R*/(6 h_min^2),
// and a case file selecting the unit.
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "solver/dem/dem_system.hpp"
#include "solver/io/case_file.hpp"
#include "solver/laws/registry.hpp"

namespace fbvv::laws {
namespace {

static_assert(ContactLawUnit<HertzMindlinVdwLaw>);

constexpr double kYoung = 1e8, kNu = 0.3, kRadius = 29e-6, kDensity = 1730;
constexpr double kHamaker = 1e-19, kHmin = 0.4e-9, kHmax = 1e-6;

HertzMindlinVdw model(double e) {
  contact::HertzMindlinParams p;
  p.effective_youngs_modulus = contact::effective_youngs_modulus(kYoung, kNu, kYoung, kNu);
  p.effective_shear_modulus = contact::effective_shear_modulus(kYoung, kNu, kYoung, kNu);
  p.restitution = e;
  p.friction = 0.5;
  contact::VanDerWaalsParams v;
  v.hamaker_constant = kHamaker;
  v.min_separation = kHmin;
  v.cutoff_separation = kHmax;
  return {contact::HertzMindlin(p), contact::VanDerWaals(v)};
}

double reduced_radius() {
  return 0.5 * kRadius;
}
double hertz_k() {
  return 4.0 / 3.0 * contact::effective_youngs_modulus(kYoung, kNu, kYoung, kNu) *
         std::sqrt(reduced_radius());
}
double max_attraction() {
  return kHamaker * reduced_radius() / (6.0 * kHmin * kHmin);
}

contact::ContactGeometry at_rest(double overlap) {
  contact::ContactGeometry g;
  g.normal = Vec3::UnitX();
  g.overlap = overlap;
  g.relative_velocity = g.relative_velocity_half = Vec3::Zero();
  g.reduced_radius = reduced_radius();
  g.reduced_mass = 1e-10;
  g.particle_mass = 2e-10;
  return g;
}

TEST(HertzMindlinVdwLaw, TouchingForceIsHertzMinusTheClippedAttraction) {
  const auto m = model(0.9);
  PairState s;
  for (double delta : {1e-9, 1e-8, 1e-7}) {
    auto g = at_rest(delta);
    const auto f = HertzMindlinVdwLaw::force(m, {}, g, s, 0, 1e-8);
    const double expected = hertz_k() * std::pow(delta, 1.5) - max_attraction();
    EXPECT_NEAR(f.normal_force, expected,
                1e-12 * std::abs(hertz_k() * std::pow(delta, 1.5)) + 1e-12 * max_attraction());
    EXPECT_TRUE(s.in_contact);
  }
}

TEST(HertzMindlinVdwLaw, AttractsWithinTheCutoffOnlyAndEndsTheContact) {
  const auto m = model(0.9);
  PairState s;
  s.in_contact = true;
  s.tangential_spring = Vec3(0, 1e-9, 0);
  for (double gap : {kHmin / 2, 2 * kHmin, 1e-7, kHmax}) {
    auto g = at_rest(-gap);
    ASSERT_TRUE(HertzMindlinVdwLaw::interacts(m, -gap, reduced_radius(), s));
    const auto f = HertzMindlinVdwLaw::force(m, {}, g, s, 0, 1e-8);
    const double h = std::max(gap, kHmin);
    EXPECT_DOUBLE_EQ(f.normal_force, -kHamaker * reduced_radius() / (6 * h * h));
    EXPECT_DOUBLE_EQ(f.force.x(), kHamaker * reduced_radius() / (6 * h * h));  // towards j
    EXPECT_FALSE(s.in_contact);
    EXPECT_EQ(s.tangential_spring, Vec3::Zero());
  }
  EXPECT_FALSE(HertzMindlinVdwLaw::interacts(m, -1.0001 * kHmax, reduced_radius(), s));
  EXPECT_EQ(HertzMindlinVdwLaw::range(m), kHmax);
}

TEST(HertzMindlinVdwLaw, APairPulledTogetherComesToRestAtTheStaticBalance) {
  // Two free spheres 2 nm apart attract (closing in ~3 us), collide and stick; the
  // damped contact settles where the elastic force carries the attraction at h_min:
  // K delta^1.5 = H R*/(6 h_min^2). The balance is static (no dt error); 200 us are
  // ~29 periods of the oscillation about it, so the residual decays far below 1e-6.
  dem::ParticleStore p;
  p.add(Vec3(0, 0, 0), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  p.add(Vec3(2 * kRadius + 2e-9, 0, 0), Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, false);
  dem::DemSettings set;
  set.time_step = 1e-8;
  set.threads = 1;
  dem::DemSystem sys(std::move(p), {}, LawPair<HertzMindlinVdw>{model(0.5), model(0.5)}, set);
  sys.advance(20000);
  const auto& q = sys.particles();
  const double overlap = 2 * kRadius - (q.position[1] - q.position[0]).norm();
  const double expected = std::pow(max_attraction() / hertz_k(), 2.0 / 3.0);
  EXPECT_NEAR(overlap / expected, 1.0, 1e-6);
  EXPECT_LT((q.velocity[1] - q.velocity[0]).norm(), 1e-9);
}

TEST(HertzMindlinVdwLaw, ACaseWithHertzMindlinAndCohesionRunsThisUnit) {
  const auto c = io::load_case_string(R"(name = "hm-vdw"
[simulation]
dimension = 3
time_step = 1e-8
end_time = 1e-7
gravity = [0, 0, 0]
[domain]
min = [0, 0, 0]
max = [1e-3, 1e-3, 1e-3]
[material]
density = 1730
youngs_modulus = 1e8
poisson_ratio = 0.3
[contact]
model = "hertz_mindlin"
restitution = 0.5
friction = 0.5
[cohesion]
model = "van_der_waals"
hamaker_constant = 1e-19
h_min = 0.4e-9
h_max = 1e-6
[[particles.list]]
position = [0.4e-3, 0.5e-3, 0.5e-3]
radius = 29e-6
[[particles.list]]
position = [0.6e-3, 0.5e-3, 0.5e-3]
radius = 29e-6
)",
                                      "hm-vdw.toml");
  const ContactLaws laws = make_contact_laws(c);
  ASSERT_TRUE(std::holds_alternative<LawPair<HertzMindlinVdw>>(laws));
  const auto& l = std::get<LawPair<HertzMindlinVdw>>(laws);
  EXPECT_EQ(l.particle.range(), 1e-6);
  EXPECT_EQ(l.wall.range(), 0.0);  // walls attract only with cohesion.walls_cohesive
  EXPECT_TRUE(forms_agglomerates(c));
}

}  // namespace
}  // namespace fbvv::laws
