// Validation of the drag-law parameters (kuwagi_drag.hpp, gidaspow_drag.hpp).
#include <cmath>
#include <string>

#include "common/error.hpp"
#include "solver/coupling/gidaspow_drag.hpp"
#include "solver/coupling/kuwagi_drag.hpp"

namespace fbvv::coupling {
namespace {
void positive(double x, const char* law, const char* name, const char* unit) {
  if (!(x > 0) || !std::isfinite(x))
    throw InputError(std::string(law) + ": " + name + " must be finite and > 0 [" + unit + "]");
}
void switch_voidage(double x, const char* law) {
  if (!(x > 0 && x <= 1))
    throw InputError(std::string(law) + ": switch_voidage must lie in (0, 1]");
}
}  // namespace

void validate(const KuwagiDragParams& p) {
  positive(p.viscosity, "Kuwagi drag", "viscosity", "Pa s");
  positive(p.density, "Kuwagi drag", "density", "kg/m^3");
  switch_voidage(p.switch_voidage, "Kuwagi drag");
}

void validate(const GidaspowParams& p) {
  positive(p.viscosity, "Gidaspow drag", "viscosity", "Pa s");
  positive(p.density, "Gidaspow drag", "density", "kg/m^3");
  if (!(p.shape_factor > 0 && p.shape_factor <= 1))
    throw InputError("Gidaspow drag: shape_factor (phi) must lie in (0, 1]");
  positive(p.drag_scale, "Gidaspow drag", "drag_scale (xi)", "1");
  switch_voidage(p.switch_voidage, "Gidaspow drag");
}

}  // namespace fbvv::coupling
