// The granular Bond number of the conical-bed paper (S2 §3.1; physics.md §1.4) as the
// Hertz-Mindlin + van der Waals unit realises it: Bo_g = F_vdw,max / (m g), with
// F_vdw,max the attraction of two reference spheres of diameter d_ref at the clipped
// separation h_min (R* = d_ref/4) and m the mass of ONE reference sphere,
// rho pi d_ref^3 / 6. A case that gives cohesion.bond_number builds laws under which a
// pair of reference spheres at h_min (and touching: the force is clipped there) feels
// Bo_g m g, to rounding; with a weight-fraction PSD and no reference_diameter, d_ref is
// the PSD's Sauter mean d32 = 1 / sum(w_i/d_i).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include "solver/io/case_file.hpp"
#include "solver/io/size_distribution.hpp"
#include "solver/laws/registry.hpp"

namespace fbvv::laws {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string bond_case(double bond_number, const std::string& reference_line) {
  return R"(name = "bond-number"
[simulation]
time_step = 1e-8
end_time = 1e-7
gravity = [0.0, -9.81, 0.0]
[domain]
min = [0.0, 0.0, 0.0]
max = [1e-3, 1e-3, 1e-3]
[material]
density = 1730.0
youngs_modulus = 1.3e8
poisson_ratio = 0.33
[contact]
model = "hertz_mindlin"
restitution = 0.95
friction = 0.1
[cohesion]
model = "van_der_waals"
bond_number = )" +
         std::to_string(bond_number) + "\n" + reference_line + R"(
h_min = 0.5e-9
h_max = 15e-6
[particles.random]
count = 20
distribution = "weight_fractions"
class_diameters = [30e-6, 40e-6, 50e-6, 60e-6, 70e-6, 80e-6, 90e-6]
class_weight_fractions = [0.01, 0.045, 0.243, 0.42, 0.232, 0.04, 0.01]
)";
}

/// The attraction [N] between two spheres of diameter d at surface gap `gap` > 0.
double pair_attraction(const io::Case& c, double d, double gap) {
  const ContactLaws laws = make_contact_laws(c);
  const auto& l = std::get<LawPair<HertzMindlinVdw>>(laws);
  contact::ContactGeometry g;
  g.normal = Vec3::UnitX();
  g.overlap = -gap;
  g.relative_velocity = g.relative_velocity_half = Vec3::Zero();
  g.reduced_radius = d / 4;  // R* = R R / (R + R) = d/4
  const double m = c.material.density * kPi * d * d * d / 6;
  g.reduced_mass = m / 2;
  g.particle_mass = m;
  PairState s;
  const auto f = HertzMindlinVdwLaw::force(l.particle, {}, g, s, 0, c.simulation.time_step);
  return -f.normal_force;  // apart (gap > 0): the attraction alone, no contact force
}

TEST(GranularBondNumber, ReferencePairAtHminFeelsBondNumberTimesOneWeight) {
  for (double bo : {5.0, 15.0, 25.0, 50.0}) {
    const double d_ref = 58e-6;
    const io::Case c =
        io::load_case_string(bond_case(bo, "reference_diameter = 58e-6"), "bond.toml");
    ASSERT_TRUE(std::holds_alternative<LawPair<HertzMindlinVdw>>(make_contact_laws(c)));
    const double weight = 1730.0 * kPi * d_ref * d_ref * d_ref / 6 * 9.81;  // m g [N]
    EXPECT_NEAR(pair_attraction(c, d_ref, 0.5e-9), bo * weight, 1e-13 * bo * weight) << bo;
    // Closer than h_min the attraction is clipped at h_min: the same force.
    EXPECT_NEAR(pair_attraction(c, d_ref, 0.1e-9), bo * weight, 1e-13 * bo * weight) << bo;
    // Farther, it falls as 1/h^2 (not the Bond number any more).
    EXPECT_NEAR(pair_attraction(c, d_ref, 1e-9), bo * weight / 4, 1e-13 * bo * weight) << bo;
  }
}

TEST(GranularBondNumber, WithoutAReferenceDiameterTheSauterMeanOfThePsdIsTheReference) {
  const io::Case c = io::load_case_string(bond_case(25.0, ""), "bond.toml");
  // d32 = 1 / sum(w_i / d_i) of the table, by hand.
  const double d[] = {30e-6, 40e-6, 50e-6, 60e-6, 70e-6, 80e-6, 90e-6};
  const double w[] = {0.01, 0.045, 0.243, 0.42, 0.232, 0.04, 0.01};
  double inv = 0;
  for (int i = 0; i < 7; ++i) inv += w[i] / d[i];
  const double d32 = 1 / inv;
  EXPECT_NEAR(c.cohesion.reference_diameter, d32, 1e-15 * d32);
  EXPECT_NEAR(io::sauter_mean_diameter(*c.particles.random), d32, 1e-15 * d32);
  const double weight = 1730.0 * kPi * d32 * d32 * d32 / 6 * 9.81;
  EXPECT_NEAR(pair_attraction(c, d32, 0.5e-9), 25.0 * weight, 1e-13 * 25.0 * weight);
  // A case built in code may leave reference_diameter at 0 (absent): the laws take the
  // same Sauter mean.
  io::Case in_code = c;
  in_code.cohesion.reference_diameter = 0;
  EXPECT_EQ(pair_attraction(in_code, d32, 0.5e-9), pair_attraction(c, d32, 0.5e-9));
  // Every other pair uses the same effective H with its own R*: two 90 um spheres feel
  // (90/d32) times the reference force, their own Bond number is 25 (d32/90)^2.
  EXPECT_NEAR(pair_attraction(c, 90e-6, 0.5e-9), 25.0 * weight * 90e-6 / d32,
              1e-13 * 25.0 * weight);
}

}  // namespace
}  // namespace fbvv::laws
