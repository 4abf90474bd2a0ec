// Physical constants (SI).
#pragma once

namespace fbvv::constants {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double boltzmann = 1.380649e-23;    ///< k_B [J/K] (Kuwagi uses 1.38e-23)
inline constexpr double gas_constant = 8.314462618;  ///< R [J/(mol K)]
inline constexpr double standard_gravity = 9.80665;  ///< g [m/s^2]

}  // namespace fbvv::constants
