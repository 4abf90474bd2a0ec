// Surface roughness as micro-contacts (Kuwagi 2000 §2.3.3 assumption 5, Eq. 16-18;
// physics.md §1.5). A macroscopic contact is n_c micro-contacts, each a Kuczynski neck
// of curvature radius a (the particle radius for a smooth surface, the grain radius
// r_g for a rough one). The bridge strength scales with the total neck area
// sum A = n_c pi x^2, x^n ∝ a^m t (surface diffusion n = 7, m = 3; volume n = 5, m = 2):
//   F_c / F_c,ref = (n_c / n_c,ref) (a / a_ref)^{2 m / n}
// Kuwagi's cases (a_ref = 100 um, r_g = 10 um, surface diffusion):
//   1 smooth: n_c = 1, a = 100 um            -> 1
//   2 rough:  n_c = 3, a = 10 um             -> 3 10^{-6/7} = 0.416849 (printed 0.417)
//   3 rough:  n_c = 9, a = 10 um             -> 9 10^{-6/7} = 1.250546 (printed 1.25)
#pragma once
#include <cmath>

#include "solver/contact/kuczynski_neck_growth.hpp"
#include "solver/contact/parameter_check.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::contact {

enum class RoughnessCase { smooth, three_micro_contacts, nine_micro_contacts };

struct SurfaceRoughness {
  int micro_contacts = 1;            ///< n_c >= 1
  double curvature_radius = 100e-6;  ///< a [m] > 0 of each micro-contact neck
};

inline void validate(const SurfaceRoughness& r) {
  require_parameter(r.micro_contacts >= 1, "sintering.micro_contacts", r.micro_contacts,
                    "an integer >= 1");
  require_positive("sintering.curvature_radius", r.curvature_radius);
}

/// Kuwagi's three cases: smooth (a = particle radius) or rough with 3 or 9 micro-contacts
/// of the grain radius (Kuwagi: particle radius 100 um, grain radius 10 um).
inline SurfaceRoughness kuwagi_roughness(RoughnessCase c, double particle_radius = 100e-6,
                                         double grain_radius = 10e-6) {
  require_positive("sintering.particle_radius", particle_radius);
  require_positive("sintering.grain_radius", grain_radius);
  switch (c) {
    case RoughnessCase::smooth:
      return {1, particle_radius};
    case RoughnessCase::three_micro_contacts:
      return {3, grain_radius};
    case RoughnessCase::nine_micro_contacts:
      return {9, grain_radius};
  }
  return {1, particle_radius};
}

/// Total neck cross-section sum A = n_c pi x^2 [m^2] for micro-contact neck radius x.
inline double total_neck_area(const SurfaceRoughness& r, double neck_radius) {
  return r.micro_contacts * constants::pi * neck_radius * neck_radius;
}

/// F_c(r) / F_c(ref) at equal neck time and material: (n_c/n_ref) (a/a_ref)^{2m/n}.
inline double bridge_strength_ratio(
    const SurfaceRoughness& r, const SurfaceRoughness& ref,
    NeckGrowthMechanism mech = NeckGrowthMechanism::surface_diffusion) {
  validate(r);
  validate(ref);
  const double m = mech == NeckGrowthMechanism::surface_diffusion ? 3.0 : 2.0;
  const double n = kuczynski_exponent(mech);
  return static_cast<double>(r.micro_contacts) / ref.micro_contacts *
         std::pow(r.curvature_radius / ref.curvature_radius, 2.0 * m / n);
}

}  // namespace fbvv::contact
