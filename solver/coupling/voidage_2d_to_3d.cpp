// 2D area fraction to 3D voidage (see voidage_2d_to_3d.hpp).
#include "solver/coupling/voidage_2d_to_3d.hpp"

#include <cmath>

#include "common/error.hpp"
#include "solver/core/constants.hpp"

namespace fbvv::coupling {
namespace {
void check_eps_2d(double eps_2d) {
  if (!(eps_2d >= 0 && eps_2d <= 1))
    throw InputError("voidage conversion: eps_2d must lie in [0, 1], got " +
                     std::to_string(eps_2d));
}
void check_layer(double eps_3d) {
  if (eps_3d < 0)
    throw InputError("voidage conversion: layer_thickness too small for the particles (eps_3d = " +
                     std::to_string(eps_3d) + ")");
}
}  // namespace

Voidage2DTo3D voidage_conversion_from_string(const std::string& s, const std::string& key) {
  if (s == "hoomans") return Voidage2DTo3D::hoomans;
  if (s == "layer") return Voidage2DTo3D::layer;
  throw InputError(key + ": unknown voidage conversion '" + s + "' (allowed: hoomans, layer)");
}

double hoomans_voidage(double eps_2d) {
  check_eps_2d(eps_2d);
  return 1.0 - 2.0 / std::sqrt(constants::pi * std::sqrt(3.0)) * std::pow(1.0 - eps_2d, 1.5);
}

double layer_voidage(double eps_2d, double d, double delta) {
  check_eps_2d(eps_2d);
  if (!(d > 0) || !std::isfinite(d))
    throw InputError("voidage conversion: particle diameter must be > 0");
  if (!(delta > 0) || !std::isfinite(delta))
    throw InputError("voidage conversion: layer_thickness must be > 0");
  const double eps = 1.0 - 2.0 * d / (3.0 * delta) * (1.0 - eps_2d);
  check_layer(eps);
  return eps;
}

double layer_voidage_from_volume(double particle_volume, double cell_area, double delta) {
  if (!(particle_volume >= 0)) throw InputError("voidage conversion: particle volume must be >= 0");
  if (!(cell_area > 0)) throw InputError("voidage conversion: cell area must be > 0");
  if (!(delta > 0) || !std::isfinite(delta))
    throw InputError("voidage conversion: layer_thickness must be > 0");
  const double eps = 1.0 - particle_volume / (cell_area * delta);
  check_layer(eps);
  return eps;
}

double voidage_3d(Voidage2DTo3D method, double eps_2d, double d, double delta) {
  return method == Voidage2DTo3D::hoomans ? hoomans_voidage(eps_2d)
                                          : layer_voidage(eps_2d, d, delta);
}

}  // namespace fbvv::coupling
