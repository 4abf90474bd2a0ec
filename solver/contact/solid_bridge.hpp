// Solid-bridge (sintering neck) contact law (Kuwagi 2000 §2.3.3, Eq. 5, 7-20;
// physics.md §1.5), composed with the linear spring–dashpot (K34-K37):
//  - a neck forms at every contact once the simulated time passes the sintering start
//    (assumption 2) and grows by Kuczynski surface diffusion (K5, K7), or volume
//    diffusion as an option (K6), on n_c micro-contacts of curvature radius a (K16-18);
//  - the neck clock runs at the Hertz/Hooke ratio during a collision's deformation
//    period (K9-K14, neck_collision_clock.hpp), with the K15 catch-up as an option;
//  - while bonded the contact is the bulk linear spring–dashpot in repulsion AND
//    attraction (assumption 1): F_n = k delta + eta v_n for either sign of delta, so a
//    bonded pair stays in contact at negative overlap; the tangential spring carries
//    the shear without a Coulomb cap (assumption 7 makes mu infinite anyway);
//  - the bridge strength is F_c = sigma_neck sum A, sum A = n_c pi x^2 (K8, K16-18); it
//    breaks when the tension -F_n >= sigma_neck sum A (K19) or |F_t| >= tau_neck sum A
//    (K20), checked every step on the force of that step; on rupture t_neck resets to 0
//    and the contact continues as an ordinary spring–dashpot contact if still touching
//    (where a new neck starts growing from zero), or ends if not.
// No extra constant attraction is added: F_c is the strength of the bridge, whose force
// is the spring's tension (docs/decisions.md, "Sintering").
#pragma once
#include <cmath>

#include "solver/contact/contact_geometry.hpp"
#include "solver/contact/coulomb_limit.hpp"
#include "solver/contact/hertz_mindlin.hpp"
#include "solver/contact/iron_surface_diffusivity.hpp"
#include "solver/contact/kuczynski_neck_growth.hpp"
#include "solver/contact/linear_spring_dashpot.hpp"
#include "solver/contact/neck_collision_clock.hpp"
#include "solver/contact/parameter_check.hpp"
#include "solver/contact/surface_roughness.hpp"

namespace fbvv::contact {

/// Where D in K5/K6 comes from: iron's Arrhenius law K7 (surface diffusion only) or a
/// given constant.
enum class DiffusivityModel { iron_arrhenius, given };

/// Partner of the particle in a bridge (selects K13's diameter and the Hertz E*).
enum class BridgePartner { particle, wall };

enum class NeckRupture { none, tensile, shear };

/// Parameters of the law; defaults are Kuwagi 2000 Table 1 and §2.3 (Case 1, smooth).
struct SolidBridgeParams {
  double sintering_start_time = 0.5;     ///< necks form after this simulated time [s] (K §2.4)
  double temperature = 1273.0;           ///< T [K]
  double surface_tension = 1.72;         ///< gamma_s [N/m]
  double lattice_constant = 2.89e-10;    ///< delta [m]
  double boltzmann_constant = 1.38e-23;  ///< k_B [J/K] (Table 1's value)
  double tensile_strength = 4.0e6;       ///< sigma_neck [Pa]
  double shear_strength = 1.6e7;         ///< tau_neck [Pa]
  NeckGrowthMechanism mechanism = NeckGrowthMechanism::surface_diffusion;
  DiffusivityModel diffusivity_model = DiffusivityModel::iron_arrhenius;
  double diffusivity = 0;                 ///< D [m^2/s] when diffusivity_model == given
  IronSurfaceDiffusivityParams iron;      ///< K7 constants
  SurfaceRoughness roughness;             ///< n_c, a (default smooth, a = 100 um)
  NeckClockParams clock;                  ///< K9-K15 options
  double youngs_modulus = 8.0e10;         ///< E of the particles [Pa] (K13, Hertz time)
  double poisson_ratio = 0.28;            ///< nu of the particles
  double wall_youngs_modulus = INFINITY;  ///< E of the wall [Pa] (inf: rigid)
  double wall_poisson_ratio = 0.28;       ///< nu of the wall
};

inline void validate(const SolidBridgeParams& p) {
  require_parameter(!std::isnan(p.sintering_start_time) && p.sintering_start_time >= 0.0,
                    "sintering.start_time", p.sintering_start_time, ">= 0 (inf: never)");
  require_positive("sintering.temperature", p.temperature);
  require_positive("sintering.surface_tension", p.surface_tension);
  require_positive("sintering.lattice_constant", p.lattice_constant);
  require_positive("sintering.boltzmann_constant", p.boltzmann_constant);
  require_positive("sintering.tensile_strength", p.tensile_strength);
  require_positive("sintering.shear_strength", p.shear_strength);
  if (p.diffusivity_model == DiffusivityModel::given) {
    require_positive("sintering.diffusivity", p.diffusivity);
  } else {
    require_parameter(p.mechanism == NeckGrowthMechanism::surface_diffusion,
                      "sintering.mechanism (volume diffusion)", 5,
                      "surface diffusion with diffusivity_model = iron_arrhenius (K7 is a "
                      "surface diffusivity); give sintering.diffusivity for volume diffusion");
    validate(p.iron);
  }
  validate(p.roughness);
  require_positive("sintering.youngs_modulus", p.youngs_modulus);
  require_parameter(p.poisson_ratio >= 0.0 && p.poisson_ratio < 0.5, "sintering.poisson_ratio",
                    p.poisson_ratio, "in [0, 0.5)");
  require_parameter(p.wall_youngs_modulus > 0.0, "sintering.wall_youngs_modulus",
                    p.wall_youngs_modulus, "> 0 (inf: rigid wall)");
  require_parameter(p.wall_poisson_ratio >= 0.0 && p.wall_poisson_ratio < 0.5,
                    "sintering.wall_poisson_ratio", p.wall_poisson_ratio, "in [0, 0.5)");
}

/// The diffusivity the law uses [m^2/s].
inline double bridge_diffusivity(const SolidBridgeParams& p) {
  return p.diffusivity_model == DiffusivityModel::given
             ? p.diffusivity
             : iron_surface_diffusivity(p.temperature, p.iron);
}

/// K5/K6 parameters of one micro-contact neck.
inline KuczynskiParams kuczynski_params(const SolidBridgeParams& p) {
  KuczynskiParams k;
  k.surface_tension = p.surface_tension;
  k.lattice_constant = p.lattice_constant;
  k.diffusivity = bridge_diffusivity(p);
  k.curvature_radius = p.roughness.curvature_radius;
  k.temperature = p.temperature;
  k.boltzmann_constant = p.boltzmann_constant;
  return k;
}

/// Per-contact neck state (lives in the contact table with the tangential spring).
struct NeckState {
  double neck_time = 0;       ///< t_neck [s], clock-corrected (K9)
  double real_neck_time = 0;  ///< neck age in simulated time [s] (K15 target)
  double neck_radius = 0;     ///< x_neck of one micro-contact [m]
  bool bonded = false;        ///< a neck holds the pair (also at negative overlap)
  bool touching = false;      ///< overlap > 0 at the last evaluation
  CollisionClockState clock;  ///< K9-K15 collision clock
  int ruptures = 0;           ///< neck ruptures at this contact so far

  /// True while the contact must be kept (touching, or held by a neck).
  bool active() const { return touching || bonded; }
  void reset_neck() {
    neck_time = real_neck_time = neck_radius = 0;
    bonded = false;
  }
};

struct SolidBridgeForce {
  ContactForce contact;                     ///< force on i
  NeckRupture rupture = NeckRupture::none;  ///< the neck broke in this step
};

class SolidBridge {
 public:
  SolidBridge(const SolidBridgeParams& p, const LinearSpringDashpotParams& spring,
              BridgePartner partner = BridgePartner::particle)
      : p_((validate(p), p)),
        spring_(spring),
        growth_(kuczynski_params(p), p.mechanism),
        partner_(partner) {
    require_positive("contact.normal_stiffness", spring.normal_stiffness);
    require_non_negative("contact.tangential_stiffness", spring.tangential_stiffness);
    e_star_ = partner == BridgePartner::particle
                  ? effective_youngs_modulus(p.youngs_modulus, p.poisson_ratio, p.youngs_modulus,
                                             p.poisson_ratio)
                  : effective_youngs_modulus(p.youngs_modulus, p.poisson_ratio,
                                             p.wall_youngs_modulus, p.wall_poisson_ratio);
  }

  const SolidBridgeParams& params() const { return p_; }
  const LinearSpringDashpot& spring() const { return spring_; }
  const KuczynskiNeckGrowth& growth() const { return growth_; }

  /// x_neck for neck time t [m].
  double neck_radius(double neck_time) const { return growth_.radius(neck_time); }
  /// sum A = n_c pi x^2 [m^2].
  double neck_area(double neck_radius) const { return total_neck_area(p_.roughness, neck_radius); }
  /// F_c = sigma_neck sum A [N] (K8, K16-18): the normal (tensile) strength.
  double tensile_strength(double neck_radius) const {
    return p_.tensile_strength * neck_area(neck_radius);
  }
  /// tau_neck sum A [N] (K20): the shear strength.
  double shear_strength(double neck_radius) const {
    return p_.shear_strength * neck_area(neck_radius);
  }

  /// t_d,Hertz and t_d,Hooke of a collision starting with normal approach speed v [m/s].
  CollisionDurations collision_durations(const ContactGeometry& g, double v) const {
    const double d =
        partner_ == BridgePartner::particle ? 4.0 * g.reduced_radius : 2.0 * g.reduced_radius;
    const double alpha = kuwagi_alpha(p_.youngs_modulus, p_.poisson_ratio, d);
    const double k_hertz = hertz_constant(e_star_, g.reduced_radius);
    CollisionDurations out = contact::collision_durations(
        p_.clock.coefficient, g.particle_mass, g.reduced_mass, alpha, k_hertz,
        spring_.params().normal_stiffness, spring_.normal_damping(g), v > 0.0 ? v : 1.0);
    if (!(v > 0.0)) out.hertz = INFINITY;  // no approach: the clock runs at rate 1
    return out;
  }

  /// One step of the contact ending at simulated time `time` [s] with step dt [s]:
  /// updates the neck (clock, radius, rupture) and the tangential spring, returns the
  /// force on i. Call it for every pair that is touching or has s.active().
  SolidBridgeForce evaluate(const ContactGeometry& g, Vec3& tangential_spring, NeckState& s,
                            double time, double dt) const {
    return evaluate(g, spring_.dashpots(g.reduced_mass, g.particle_mass), tangential_spring, s,
                    time, dt);
  }
  /// The same with the pair's dashpots given (computed once per type pair).
  SolidBridgeForce evaluate(const ContactGeometry& g, const Dashpots& eta, Vec3& tangential_spring,
                            NeckState& s, double time, double dt) const {
    const Vec3& n = g.normal;
    const double vn = g.relative_velocity.dot(n);  // > 0 approaching
    const bool touching = g.overlap > 0.0;

    // Collision clock: the contact-time interval [t_from, t_to] this step covers.
    double t_from = s.clock.collision_time;
    double t_to = t_from + dt;
    if (touching && !s.touching) {  // onset inside this step (force-free approach: exact)
      begin_collision(s.clock, collision_durations(g, vn));
      t_from = 0.0;
      t_to = vn > 0.0 ? std::min(dt, g.overlap / vn) : dt;
    } else if (!touching && s.touching) {  // overlap returned to zero inside this step
      const double since = vn < 0.0 ? std::min(dt, g.overlap / vn) : 0.0;
      end_deformation_at(s.clock, t_to - since);
    }
    s.clock.collision_time = t_to;
    s.touching = touching;

    SolidBridgeForce out;
    if (!touching && !s.bonded) {  // apart and no neck: the contact is over
      s.clock.deforming = false;
      tangential_spring.setZero();
      return out;
    }

    // Neck growth over the part of the interval after the sintering start.
    const double after_start = time - p_.sintering_start_time;
    if (after_start > 0.0 && touching) s.bonded = true;  // assumption 2
    if (s.bonded) {
      const double from = std::max(t_from, t_to - after_start);
      s.neck_time += neck_time_increment(s.clock, from, t_to);
      s.real_neck_time += t_to - from;
    }
    if (s.clock.deforming && t_to >= s.clock.deformation_end) {
      s.clock.deforming = false;
      if (p_.clock.catch_up && s.bonded) s.neck_time = s.real_neck_time;  // K15
    }
    s.neck_radius = s.bonded ? growth_.radius(s.neck_time) : 0.0;

    // Bulk spring–dashpot (both signs of the overlap while bonded).
    const auto& sp = spring_.params();
    const double fn = sp.normal_stiffness * g.overlap + eta.normal * vn;
    const Vec3 vt = g.relative_velocity - vn * n;
    const Vec3 vt_half = g.relative_velocity_half - g.relative_velocity_half.dot(n) * n;
    rotate_into_tangent_plane(tangential_spring, n);
    tangential_spring += vt_half * dt;
    Vec3 ft = -sp.tangential_stiffness * tangential_spring - eta.tangential * vt;

    if (s.bonded) {
      const double area = neck_area(s.neck_radius);
      const double tension = -fn;
      const double shear = ft.norm();
      if (tension > 0.0 && tension >= p_.tensile_strength * area) {
        out.rupture = NeckRupture::tensile;  // K19
      } else if (shear > 0.0 && shear >= p_.shear_strength * area) {
        out.rupture = NeckRupture::shear;  // K20
      }
      if (out.rupture == NeckRupture::none) {
        out.contact.normal_force = fn;
        out.contact.tangential_force = ft;
        out.contact.force = -fn * n + ft;
        return out;
      }
      s.reset_neck();
      ++s.ruptures;
      if (!touching) {  // broken in tension while apart: the contact ends
        s.clock.deforming = false;
        tangential_spring.setZero();
        return out;
      }
    }

    // Unbonded physical contact: the linear spring–dashpot with its Coulomb cap.
    out.contact.sliding = apply_coulomb_limit(ft, tangential_spring, sp.tangential_stiffness,
                                              sp.friction * std::abs(fn));
    out.contact.normal_force = fn;
    out.contact.tangential_force = ft;
    out.contact.force = -fn * n + ft;
    return out;
  }

 private:
  SolidBridgeParams p_;
  LinearSpringDashpot spring_;
  KuczynskiNeckGrowth growth_;
  BridgePartner partner_;
  double e_star_ = 0;  ///< E* of the pair for the exact Hertz time [Pa]
};

}  // namespace fbvv::contact
