// [coarse_graining] and the parcel scaling (see coarse_graining_section.hpp).
#include "solver/io/coarse_graining_section.hpp"

#include <fmt/core.h>

#include <cmath>

#include "common/error.hpp"

namespace fbvv::io {

CoarseGraining read_coarse_graining(TableReader t) {
  CoarseGraining g;
  g.factor =
      t.required_number("factor", "the coarse-graining factor l (parcel / particle diameter)");
  if (!(std::isfinite(g.factor) && g.factor >= 1 && g.factor <= kMaxCoarseGraining))
    t.fail("factor", fmt::format("found {:.6g}; allowed: 1 <= l <= {:.6g} (1: no coarse graining)",
                                 g.factor, kMaxCoarseGraining));
  const std::string rule =
      t.choice("cohesion", {"tensile_strength", "bond_number"}, "tensile_strength");
  g.cohesion =
      rule == "tensile_strength" ? CoarseCohesion::tensile_strength : CoarseCohesion::bond_number;
  t.finish();
  return g;
}

void apply_coarse_graining(Case& c) {
  const double l = c.coarse_graining.factor;
  if (l == 1.0) return;
  if (!c.particles.list.empty())
    throw InputError(fmt::format(
        "coarse_graining.factor: {:.6g} with [[particles.list]] entries; coarse graining "
        "applies to [particles.random] (give the real particles' sizes there), not to "
        "explicit particles placed at their own sizes",
        l));
  if (c.sintering.enabled)
    throw InputError(
        "coarse_graining.factor: not available with [sintering] (a solid bridge is a real "
        "particle pair's neck; a parcel pair has no such neck)");
  if (auto& r = c.particles.random) {
    r->diameter *= l;
    r->diameter_std *= l;
    r->diameter_min *= l;
    r->diameter_max *= l;
    for (double& d : r->class_diameters) d *= l;
  }
  c.contact.normal_stiffness *= l;
  c.contact.tangential_stiffness *= l;
}

}  // namespace fbvv::io
