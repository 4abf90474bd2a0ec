// xi(Bo_g) of S2 Fig. 2, linear in log10(Bo_g) (see drag_scale_factor.hpp).
#include "solver/coupling/drag_scale_factor.hpp"

#include <fmt/core.h>

#include <cmath>

#include "common/error.hpp"

namespace fbvv::coupling {

double drag_scale_factor(double bond_number, std::string_view key) {
  const auto lo = kDragScaleLowBond, hi = kDragScaleHighBond;
  if (!(bond_number >= lo.bond_number && bond_number <= hi.bond_number))
    throw InputError(fmt::format(
        "{} = {:.6g}: the drag scale factor xi(Bo_g) of S2 Fig. 2 is known only for Bo_g in "
        "[{:g}, {:g}] (xi = {:g} .. {:g}); allowed: {:g} <= Bo_g <= {:g} with gas.drag_scale = "
        "\"from_bond_number\", or give gas.drag_scale as a number",
        key, bond_number, lo.bond_number, hi.bond_number, lo.drag_scale, hi.drag_scale,
        lo.bond_number, hi.bond_number));
  const double t =
      std::log(bond_number / lo.bond_number) / std::log(hi.bond_number / lo.bond_number);
  return lo.drag_scale + t * (hi.drag_scale - lo.drag_scale);
}

}  // namespace fbvv::coupling
