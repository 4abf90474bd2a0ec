// Coarse-grained van der Waals cohesion (docs/decisions.md, "Coarse graining"): a case
// with [coarse_graining] factor l holds parcels l times the real diameters; the pair of
// reference parcels at h_min feels l^2 (cohesion = "tensile_strength", the default) or
// l^3 ("bond_number") times the real reference pair's Bo_g m g, so the parcel Bond number
// F / (m_parcel g) is Bo_g / l or Bo_g; the Bond number's reference diameter stays the
// real Sauter mean.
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

std::string case_text(double l, const std::string& rule) {
  return R"(name = "cg-cohesion"
[simulation]
time_step = 5e-8
end_time = 1e-6
gravity = [0.0, -9.81, 0.0]
[domain]
min = [0.0, 0.0, 0.0]
max = [0.02, 0.02, 0.02]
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
bond_number = 25
[particles.random]
count = 20
distribution = "weight_fractions"
class_diameters = [30e-6, 40e-6, 50e-6, 60e-6, 70e-6, 80e-6, 90e-6]
class_weight_fractions = [0.01, 0.045, 0.243, 0.42, 0.232, 0.04, 0.01]
[coarse_graining]
factor = )" +
         std::to_string(l) + "\ncohesion = \"" + rule + "\"\n";
}

/// The attraction [N] of two spheres of diameter d at gap h.
double attraction(const io::Case& c, double d, double h) {
  const ContactLaws laws = make_contact_laws(c);
  const auto& l = std::get<LawPair<HertzMindlinVdw>>(laws);
  contact::ContactGeometry g;
  g.normal = Vec3::UnitX();
  g.overlap = -h;
  g.relative_velocity = g.relative_velocity_half = Vec3::Zero();
  g.reduced_radius = d / 4;
  const double m = c.material.density * kPi * d * d * d / 6;
  g.reduced_mass = m / 2;
  g.particle_mass = m;
  PairState s;
  return -HertzMindlinVdwLaw::force(l.particle, {}, g, s, 0, c.simulation.time_step).normal_force;
}

TEST(CoarseGrainedCohesion, ParcelAttractionScalesAsTheRuleSays) {
  const io::Case real = io::load_case_string(case_text(1, "tensile_strength"), "c.toml");
  const double d32 = real.cohesion.reference_diameter;
  ASSERT_NEAR(d32,
              1.0 / (0.01 / 30e-6 + 0.045 / 40e-6 + 0.243 / 50e-6 + 0.42 / 60e-6 + 0.232 / 70e-6 +
                     0.04 / 80e-6 + 0.01 / 90e-6),
              1e-18);
  const double f_real = attraction(real, d32, 0.5e-9);
  const double weight = 1730.0 * kPi * d32 * d32 * d32 / 6 * 9.81;
  EXPECT_NEAR(f_real / weight, 25.0, 25.0 * 1e-12);
  for (double l : {2.0, 4.0, 10.0}) {
    for (const char* rule : {"tensile_strength", "bond_number"}) {
      const io::Case c = io::load_case_string(case_text(l, rule), "c.toml");
      EXPECT_DOUBLE_EQ(c.cohesion.reference_diameter, d32) << "d_ref is the real Sauter mean";
      EXPECT_DOUBLE_EQ(c.particles.random->class_diameters[0], 30e-6 * l) << "parcel sizes";
      const bool tensile = std::string(rule) == "tensile_strength";
      const double power = tensile ? 2 : 3;
      const double f = attraction(c, l * d32, 0.5e-9);
      EXPECT_NEAR(f / f_real, std::pow(l, power), 1e-12 * std::pow(l, power)) << rule << l;
      const double bond_parcel = f / (std::pow(l, 3) * weight);
      EXPECT_NEAR(bond_parcel, tensile ? 25.0 / l : 25.0, 1e-10) << rule << l;
    }
  }
}

}  // namespace
}  // namespace fbvv::laws
