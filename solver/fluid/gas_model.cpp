// Validation of the gas properties and switches (see gas_model.hpp).
#include "solver/fluid/gas_model.hpp"

#include <cmath>

#include "common/error.hpp"

namespace fbvv::fluid {

void validate_gas(const GasProperties& gas) {
  if (!(gas.density > 0) || !std::isfinite(gas.density))
    throw InputError("gas: density must be finite and > 0 [kg/m^3]");
  if (!(gas.viscosity > 0) || !std::isfinite(gas.viscosity))
    throw InputError("gas: viscosity must be finite and > 0 [Pa s]");
}

void validate_physics(const GasPhysics& p, bool axisymmetric) {
  if (!std::isfinite(p.gravity_x) || !std::isfinite(p.gravity_y))
    throw InputError("gas physics: gravity_x and gravity_y must be finite [m/s^2]");
  if (axisymmetric && p.gravity && p.gravity_x != 0)
    throw InputError("gas physics: gravity_x (radial) must be 0 on an axisymmetric grid");
}

}  // namespace fbvv::fluid
