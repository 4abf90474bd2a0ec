// The van der Waals cohesion of a case ([cohesion]; S2 Table 3 Eq. 5-6): Hamaker
// constant given, or derived from a granular Bond number Bo_g of the reference pair
// (diameter cohesion.reference_diameter, or the Sauter mean of a weight-fraction PSD),
// h_min, h_max, walls cohesive or not. Shared by the laws that add it to their contact.
#pragma once
#include <optional>

#include "solver/contact/van_der_waals.hpp"

namespace fbvv::io {
struct Case;
}

namespace fbvv::laws {

/// nullopt when cohesion.model = "none".
std::optional<contact::VanDerWaalsParams> van_der_waals_params(const io::Case& c);

}  // namespace fbvv::laws
