// Van der Waals (Hamaker) cohesion between spheres and between a sphere and a wall
// (S2 Table 3 Eq. 5-6, Table 5; physics.md §1.4), in the close-approach (Derjaguin)
// form of the Hamaker sphere–sphere interaction:
//   F_vdw = H R* / (6 h^2),   h = max(gap, h_min),   F_vdw = 0 for gap > h_max,
// with R* = R_i R_j / (R_i + R_j) (wall: R* = R_i). For two equal spheres of radius R
// this is the printed particle–particle H R / (12 h^2); for a wall it is the printed
// particle–wall H R / (6 h^2) (docs/decisions.md, "Cohesion (van der Waals, JKR)").
// S2 sets the particle–wall force to zero (non-cohesive walls): wall_cohesion = false.
//
// The granular Bond number Bo_g = F_vdw,max / (m g) of S2 is defined for two reference
// spheres of diameter d_ref (the Sauter mean diameter) touching (h = h_min), so
// F_vdw,max = H d_ref / (24 h_min^2) and m = rho pi d_ref^3 / 6; the project takes
// Bo_g as the input and derives the effective Hamaker constant from it.
#pragma once
#include <cmath>
#include <cstddef>
#include <span>

#include "solver/contact/contact_geometry.hpp"
#include "solver/contact/parameter_check.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::contact {

struct VanDerWaalsParams {
  double hamaker_constant = 1.2e-19;  ///< H [J] (S2 Table 5), >= 0
  double min_separation = 0.5e-9;     ///< h_min [m] (S2 Table 5), > 0
  double cutoff_separation = 15e-6;   ///< h_max [m] (S2 Table 5), > h_min
  bool wall_cohesion = false;         ///< particle–wall vdW on (S2: off)
};

/// Throws InputError naming the first invalid parameter.
inline void validate(const VanDerWaalsParams& p) {
  require_non_negative("van_der_waals.hamaker_constant", p.hamaker_constant);
  require_positive("van_der_waals.min_separation", p.min_separation);
  require_parameter(std::isfinite(p.cutoff_separation) && p.cutoff_separation > p.min_separation,
                    "van_der_waals.cutoff_separation", p.cutoff_separation,
                    "finite and > van_der_waals.min_separation");
}

class VanDerWaals {
 public:
  explicit VanDerWaals(const VanDerWaalsParams& p) : p_(p) { validate(p_); }

  const VanDerWaalsParams& params() const { return p_; }

  /// Attraction magnitude [N] at surface gap `gap` [m] (= -overlap; gap <= h_min is
  /// clipped to h_min, so touching contacts feel the maximum force).
  double attraction(double reduced_radius, double gap) const {
    if (gap > p_.cutoff_separation) return 0.0;
    const double h = gap > p_.min_separation ? gap : p_.min_separation;
    return p_.hamaker_constant * reduced_radius / (6.0 * h * h);
  }

  /// Largest attraction (at h <= h_min) for a pair of reduced radius R* [N].
  double max_attraction(double reduced_radius) const {
    return attraction(reduced_radius, p_.min_separation);
  }

  /// True while the pair is within the cut-off (the neighbour search must keep pairs
  /// with gap <= h_max, not only touching ones).
  bool in_range(double gap) const { return gap <= p_.cutoff_separation; }

  /// Force on particle i from its partner j (attractive, along +n).
  ContactForce evaluate(const ContactGeometry& g) const { return force(g, true); }
  /// Force on a particle from a wall: zero unless wall_cohesion.
  ContactForce evaluate_wall(const ContactGeometry& g) const { return force(g, p_.wall_cohesion); }

 private:
  ContactForce force(const ContactGeometry& g, bool on) const {
    ContactForce out;
    if (!on) return out;
    const double f = attraction(g.reduced_radius, -g.overlap);
    out.normal_force = -f;  // signed, > 0 repulsive
    out.force = f * g.normal;
    return out;
  }
  VanDerWaalsParams p_;
};

/// Mass of a sphere of diameter d [m] and density rho [kg/m^3] [kg].
inline double sphere_mass(double diameter, double density) {
  return density * constants::pi * diameter * diameter * diameter / 6.0;
}

/// Sauter mean diameter d_32 = 1 / sum(w_k / d_k) of a size distribution given as
/// class diameters d_k [m] with mass (weight) fractions w_k (normalised here) [m].
inline double sauter_mean_diameter(std::span<const double> diameters,
                                   std::span<const double> mass_fractions) {
  require_parameter(!diameters.empty() && diameters.size() == mass_fractions.size(),
                    "size_distribution.class_fractions", static_cast<double>(mass_fractions.size()),
                    "one fraction per class diameter (non-empty)");
  double w_sum = 0, w_over_d = 0;
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    require_positive("size_distribution.class_diameters", diameters[k]);
    require_non_negative("size_distribution.class_fractions", mass_fractions[k]);
    w_sum += mass_fractions[k];
    w_over_d += mass_fractions[k] / diameters[k];
  }
  require_positive("size_distribution.class_fractions (sum)", w_sum);
  return w_sum / w_over_d;
}

/// Bo_g = F_vdw,max / (m g) for two reference spheres of diameter d_ref touching:
/// F_vdw,max = H (d_ref/4) / (6 h_min^2).
inline double granular_bond_number(double hamaker_constant, double reference_diameter,
                                   double density, double gravity, double min_separation) {
  require_non_negative("van_der_waals.hamaker_constant", hamaker_constant);
  require_positive("van_der_waals.reference_diameter", reference_diameter);
  require_positive("material.density", density);
  require_positive("gravity", gravity);
  require_positive("van_der_waals.min_separation", min_separation);
  const double f_max =
      hamaker_constant * (0.25 * reference_diameter) / (6.0 * min_separation * min_separation);
  return f_max / (sphere_mass(reference_diameter, density) * gravity);
}

/// Inverse of granular_bond_number: the effective Hamaker constant [J] that gives the
/// reference pair the Bond number bo.
inline double hamaker_from_granular_bond_number(double bond_number, double reference_diameter,
                                                double density, double gravity,
                                                double min_separation) {
  require_non_negative("van_der_waals.bond_number", bond_number);
  require_positive("van_der_waals.reference_diameter", reference_diameter);
  require_positive("material.density", density);
  require_positive("gravity", gravity);
  require_positive("van_der_waals.min_separation", min_separation);
  const double f_max = bond_number * sphere_mass(reference_diameter, density) * gravity;
  return f_max * 6.0 * min_separation * min_separation / (0.25 * reference_diameter);
}

}  // namespace fbvv::contact
