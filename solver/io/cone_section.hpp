// The [cone] table of a case file (docs/case-format.md, "Cone"): the conical vessel of
// the spouted-bed paper (S2 Fig. 1; docs/decisions.md, "Cone geometry") and the walls it
// adds to the DEM: the distributor plane, the frustum, the cylindrical column above it,
// an optional lid, and, for a sector of the cone, two frictionless planes through the
// axis. Every key is read, typed and range-checked here, with errors that name the key.
#pragma once
#include <vector>

#include "solver/io/case.hpp"
#include "solver/io/case_checker.hpp"
#include "solver/io/toml_reader.hpp"

namespace fbvv::io {

/// Reads [cone]; the checks that need the rest of the case are in check_cone.
ConeVessel read_cone(TableReader t);

/// The vessel's walls, in this order: "distributor" (y = base_height, normal +y),
/// "cone" (the frustum), "column" (the cylinder above it, when the column is taller
/// than the cone), "lid" (y = top, normal -y, when lid = true), and "sector_start" /
/// "sector_end" (planes through the axis at azimuth 0 and sector_angle, measured from +x
/// towards +z) for a sector. The sector planes are frictionless and non-cohesive; the
/// others carry wall_friction and wall_cohesive.
std::vector<WallSpec> vessel_walls(const ConeVessel& v);

/// The range and consistency checks of a case with [cone] (3D, diameters, angle, column
/// height, sector angle, the domain box holding the vessel).
void check_cone(const Case& c, const Checker& ck);

}  // namespace fbvv::io
