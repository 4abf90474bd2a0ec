// Bed-scale correlations (see bed_correlations.hpp).
#include "solver/coupling/bed_correlations.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace fbvv::coupling {
namespace {
void positive(double x, const char* name) {
  if (!(x > 0) || !std::isfinite(x))
    throw InputError(std::string("bed correlation: ") + name + " must be finite and > 0");
}
void check_gas(const BedGas& gas) {
  positive(gas.viscosity, "gas viscosity");
  positive(gas.density, "gas density");
}
void check_voidage(double eps) {
  if (!(eps > 0 && eps < 1))
    throw InputError("bed correlation: voidage must lie in (0, 1), got " + std::to_string(eps));
}
void check_phi(double phi) {
  if (!(phi > 0 && phi <= 1))
    throw InputError("bed correlation: shape factor phi must lie in (0, 1]");
}
}  // namespace

double ergun_pressure_gradient(double eps, double d, double u, const BedGas& gas, double phi) {
  check_voidage(eps);
  positive(d, "particle diameter");
  check_gas(gas);
  check_phi(phi);
  if (!(u >= 0) || !std::isfinite(u))
    throw InputError("bed correlation: superficial velocity must be finite and >= 0");
  const double s = 1.0 - eps, e3 = eps * eps * eps, pd = phi * d;
  return 150.0 * s * s * gas.viscosity * u / (e3 * pd * pd) +
         1.75 * s * gas.density * u * u / (e3 * pd);
}

double archimedes_number(double d, double rho_p, const BedGas& gas, double g) {
  positive(d, "particle diameter");
  check_gas(gas);
  positive(g, "gravity g");
  if (!(rho_p > gas.density))
    throw InputError("bed correlation: particle density must exceed the gas density");
  return gas.density * (rho_p - gas.density) * g * d * d * d / (gas.viscosity * gas.viscosity);
}

double wen_yu_minimum_fluidization_reynolds(double ar) {
  if (!(ar >= 0) || !std::isfinite(ar))
    throw InputError("bed correlation: Archimedes number must be finite and >= 0");
  return std::sqrt(33.7 * 33.7 + 0.0408 * ar) - 33.7;
}

double wen_yu_minimum_fluidization_velocity(double d, double rho_p, const BedGas& gas, double g) {
  const double re = wen_yu_minimum_fluidization_reynolds(archimedes_number(d, rho_p, gas, g));
  return re * gas.viscosity / (gas.density * d);
}

double ergun_minimum_fluidization_velocity(double eps, double d, double rho_p, const BedGas& gas,
                                           double g, double phi) {
  check_voidage(eps);
  positive(d, "particle diameter");
  check_gas(gas);
  positive(g, "gravity g");
  check_phi(phi);
  if (!(rho_p > gas.density))
    throw InputError("bed correlation: particle density must exceed the gas density");
  // a U^2 + b U - c = 0 with Ergun's coefficients and c the buoyant bed weight.
  const double s = 1.0 - eps, e3 = eps * eps * eps, pd = phi * d;
  const double a = 1.75 * s * gas.density / (e3 * pd);
  const double b = 150.0 * s * s * gas.viscosity / (e3 * pd * pd);
  const double c = s * (rho_p - gas.density) * g;
  // Stable root of the quadratic (b > 0, c > 0): U = 2c / (b + sqrt(b^2 + 4ac)).
  return 2.0 * c / (b + std::sqrt(b * b + 4.0 * a * c));
}

}  // namespace fbvv::coupling
