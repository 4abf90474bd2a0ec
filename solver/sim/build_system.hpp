// Turns a validated Case into a ready-to-run DEM system: contact laws chosen once,
// explicit particles, seeded random insertion, walls and the periodic box.
#pragma once
#include "solver/dem/dem_system.hpp"
#include "solver/io/case.hpp"
#include "solver/laws/registry.hpp"

namespace fbvv::sim {

/// The contact-law pair for a case (the registered law unit that selects it).
using laws::make_contact_laws;

/// Builds the system; throws InputError if the random insertion cannot place every
/// particle without overlap.
dem::DemSystem build_dem_system(const io::Case& c);

}  // namespace fbvv::sim
