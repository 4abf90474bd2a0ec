// The [coarse_graining] table of a case file (docs/case-format.md, "Coarse graining";
// docs/decisions.md, "Coarse graining"): a factor l by which every DEM parcel is larger
// than the real particles it stands for (l^3 of them), and the rule of its cohesion.
// apply_coarse_graining turns the real sizes the case file gives into the parcels' sizes
// (the insertion's diameters x l) and the linear law's stiffnesses into the parcels'
// (x l: the same overlap per diameter at the same impact speed); Hertz-Mindlin with the
// same E, nu, e and mu is self-similar and unchanged.
#pragma once
#include "solver/io/case.hpp"
#include "solver/io/toml_reader.hpp"

namespace fbvv::io {

/// Reads [coarse_graining]: factor (>= 1, at most kMaxCoarseGraining) and cohesion
/// ("tensile_strength" | "bond_number"). Throws fbvv::InputError naming the key.
CoarseGraining read_coarse_graining(TableReader t);

inline constexpr double kMaxCoarseGraining = 1000;

/// Scales a case read with real sizes to its parcels (no-op at factor 1). Refuses
/// (InputError) what has no coarse-grained meaning here: explicit particles (their
/// positions are given for their own sizes) and [sintering] (a neck is a real particle
/// pair's).
void apply_coarse_graining(Case& c);

}  // namespace fbvv::io
