// Kuczynski neck growth (Kuwagi 2000 Eq. 5, 6 and 14; physics.md §1.5). Neck radius x
// after neck-growth time t for a contact of curvature radius a:
//   surface diffusion (K5): x^7 = 56 gamma_s delta^4 D_s a^3 t / (k_B T) = C_s t
//   volume diffusion  (K6): x^5 = 10 gamma_s delta^3 D_v a^2 t / (k_B T) = C_v t
// so x = (C t)^{1/n} (n = 7 or 5), its inverse t = x^n / C, the growth rate
// dx/dt = C / (n x^{n-1}), and the rescaling from a known neck (K14):
// x(t) = x_0 (t / t_0)^{1/n}.
#pragma once
#include <cmath>

#include "solver/contact/parameter_check.hpp"

namespace fbvv::contact {

enum class NeckGrowthMechanism { surface_diffusion, volume_diffusion };

/// Exponent n of x^n = C t: 7 (surface diffusion) or 5 (volume diffusion).
inline constexpr int kuczynski_exponent(NeckGrowthMechanism m) {
  return m == NeckGrowthMechanism::surface_diffusion ? 7 : 5;
}

/// Material and state parameters of K5/K6 (Kuwagi Table 1 defaults).
struct KuczynskiParams {
  double surface_tension = 1.72;         ///< gamma_s [N/m]
  double lattice_constant = 2.89e-10;    ///< delta [m]
  double diffusivity = 0;                ///< D_s (K5) or D_v (K6) [m^2/s] > 0
  double curvature_radius = 100e-6;      ///< a [m] (particle radius or grain radius)
  double temperature = 1273.0;           ///< T [K]
  double boltzmann_constant = 1.38e-23;  ///< k_B [J/K] (Table 1 value)
};

inline void validate(const KuczynskiParams& p) {
  require_positive("sintering.surface_tension", p.surface_tension);
  require_positive("sintering.lattice_constant", p.lattice_constant);
  require_positive("sintering.diffusivity", p.diffusivity);
  require_positive("sintering.curvature_radius", p.curvature_radius);
  require_positive("sintering.temperature", p.temperature);
  require_positive("sintering.boltzmann_constant", p.boltzmann_constant);
}

/// C_s of K5 [m^7/s]: x^7 = C_s t.
inline double kuczynski_surface_rate_constant(const KuczynskiParams& p) {
  const double d2 = p.lattice_constant * p.lattice_constant;
  const double a = p.curvature_radius;
  return 56.0 * p.surface_tension * d2 * d2 * p.diffusivity * a * a * a /
         (p.boltzmann_constant * p.temperature);
}

/// C_v of K6 [m^5/s]: x^5 = C_v t.
inline double kuczynski_volume_rate_constant(const KuczynskiParams& p) {
  const double d = p.lattice_constant;
  const double a = p.curvature_radius;
  return 10.0 * p.surface_tension * d * d * d * p.diffusivity * a * a /
         (p.boltzmann_constant * p.temperature);
}

inline double kuczynski_rate_constant(const KuczynskiParams& p, NeckGrowthMechanism m) {
  return m == NeckGrowthMechanism::surface_diffusion ? kuczynski_surface_rate_constant(p)
                                                     : kuczynski_volume_rate_constant(p);
}

/// Neck radius x = (C t)^{1/n} [m] for neck time t >= 0 [s].
inline double neck_radius_from_time(double rate_constant, int exponent, double neck_time) {
  return neck_time > 0.0 ? std::pow(rate_constant * neck_time, 1.0 / exponent) : 0.0;
}
/// Neck time t = x^n / C [s] that grows a neck of radius x [m].
inline double neck_time_from_radius(double rate_constant, int exponent, double neck_radius) {
  return std::pow(neck_radius, exponent) / rate_constant;
}
/// dx/dt = C / (n x^{n-1}) [m/s] (the ODE whose solution is x^n = C t).
inline double neck_growth_rate(double rate_constant, int exponent, double neck_radius) {
  return rate_constant / (exponent * std::pow(neck_radius, exponent - 1));
}
/// K14: x(t) = x_0 (t / t_0)^{1/n} from a neck x_0 grown in t_0.
inline double kuczynski_rescale(double x0, double t0, double t, int exponent) {
  return x0 * std::pow(t / t0, 1.0 / exponent);
}

/// K5: surface-diffusion neck radius [m] after neck time t [s].
inline double kuczynski_surface_radius(const KuczynskiParams& p, double neck_time) {
  return neck_radius_from_time(kuczynski_surface_rate_constant(p), 7, neck_time);
}
/// Inverse of K5: neck time [s] for neck radius x [m].
inline double kuczynski_surface_time(const KuczynskiParams& p, double neck_radius) {
  return neck_time_from_radius(kuczynski_surface_rate_constant(p), 7, neck_radius);
}
/// K6: volume-diffusion neck radius [m] after neck time t [s].
inline double kuczynski_volume_radius(const KuczynskiParams& p, double neck_time) {
  return neck_radius_from_time(kuczynski_volume_rate_constant(p), 5, neck_time);
}
/// Inverse of K6.
inline double kuczynski_volume_time(const KuczynskiParams& p, double neck_radius) {
  return neck_time_from_radius(kuczynski_volume_rate_constant(p), 5, neck_radius);
}

/// Precomputed neck-growth law for the force loop (one pow per evaluation).
class KuczynskiNeckGrowth {
 public:
  KuczynskiNeckGrowth(const KuczynskiParams& p, NeckGrowthMechanism m)
      : exponent_(kuczynski_exponent(m)) {
    validate(p);
    rate_constant_ = kuczynski_rate_constant(p, m);
  }
  double radius(double neck_time) const {
    return neck_radius_from_time(rate_constant_, exponent_, neck_time);
  }
  double time(double neck_radius) const {
    return neck_time_from_radius(rate_constant_, exponent_, neck_radius);
  }
  double rate_constant() const { return rate_constant_; }  ///< C [m^n/s]
  int exponent() const { return exponent_; }

 private:
  int exponent_;
  double rate_constant_ = 0;
};

}  // namespace fbvv::contact
