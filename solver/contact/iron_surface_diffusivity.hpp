// Surface diffusivity of iron (Matsumura, as quoted by Kuwagi 2000 Eq. 7a-7c;
// physics.md §1.5): an Arrhenius law with the alpha/gamma phase switch,
//   D_s = D_0 exp(-E_s / (R T))
//   T <  1180 K (alpha-Fe): D_0 = 2.4 m^2/s,    E_s = 2.42e5 J/mol
//   T >= 1180 K (gamma-Fe): D_0 = 5.2e-2 m^2/s, E_s = 2.21e5 J/mol
// The switch is discontinuous on purpose (D_s falls about 5.4-fold just above the
// transition); the paper leaves T = 1180 K itself open, the project assigns it to
// gamma-Fe (docs/decisions.md, "Sintering").
#pragma once
#include <cmath>

#include "solver/contact/parameter_check.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::contact {

enum class IronPhase { alpha, gamma };

struct IronSurfaceDiffusivityParams {
  double alpha_frequency_factor = 2.4;            ///< D_0 of alpha-Fe [m^2/s]
  double alpha_activation_energy = 2.42e5;        ///< E_s of alpha-Fe [J/mol]
  double gamma_frequency_factor = 5.2e-2;         ///< D_0 of gamma-Fe [m^2/s]
  double gamma_activation_energy = 2.21e5;        ///< E_s of gamma-Fe [J/mol]
  double transition_temperature = 1180.0;         ///< alpha/gamma switch [K]
  double gas_constant = constants::gas_constant;  ///< R [J/(mol K)] (not given by the paper)
};

inline void validate(const IronSurfaceDiffusivityParams& p) {
  require_positive("sintering.iron.alpha_frequency_factor", p.alpha_frequency_factor);
  require_non_negative("sintering.iron.alpha_activation_energy", p.alpha_activation_energy);
  require_positive("sintering.iron.gamma_frequency_factor", p.gamma_frequency_factor);
  require_non_negative("sintering.iron.gamma_activation_energy", p.gamma_activation_energy);
  require_positive("sintering.iron.transition_temperature", p.transition_temperature);
  require_positive("sintering.iron.gas_constant", p.gas_constant);
}

/// Phase that sets the diffusivity at temperature T [K]: alpha below the transition,
/// gamma at and above it.
inline IronPhase iron_phase(double temperature, const IronSurfaceDiffusivityParams& p = {}) {
  return temperature < p.transition_temperature ? IronPhase::alpha : IronPhase::gamma;
}

/// D_s(T) [m^2/s] (K7). Throws InputError for T not finite and > 0.
inline double iron_surface_diffusivity(double temperature,
                                       const IronSurfaceDiffusivityParams& p = {}) {
  require_positive("sintering.temperature", temperature);
  const bool alpha = iron_phase(temperature, p) == IronPhase::alpha;
  const double d0 = alpha ? p.alpha_frequency_factor : p.gamma_frequency_factor;
  const double e = alpha ? p.alpha_activation_energy : p.gamma_activation_energy;
  return d0 * std::exp(-e / (p.gas_constant * temperature));
}

}  // namespace fbvv::contact
