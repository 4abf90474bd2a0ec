// The drag scale factor xi(Bo_g) of the conical spouted-bed paper (S2 §3.1 and Fig. 2;
// physics.md §3.2): the factor on the Gidaspow drag (S2-T2(4-8)) that S2 estimated
// from the granular Bond number, xi = 0.3 at Bo_g = 5 and 0.2 at Bo_g = 50. The text
// gives only these two values; between them xi is interpolated linearly in log10(Bo_g),
//   xi(Bo_g) = 0.3 - 0.1 log10(Bo_g / 5),
// (the paper's Bond numbers 5, 15, 25, 50 are spaced roughly evenly in log Bo_g, and a
// law linear in log Bo_g is the least-assuming monotone curve through two points a
// decade apart). Outside [5, 50] there is no data, and xi is refused, not extrapolated.
// Bo_g is the paper's (the Bond number of its Table 7, cohesion.bond_number), not a
// coarse-grained parcel's.
#pragma once
#include <string_view>

namespace fbvv::coupling {

/// The points of S2 Fig. 2 as the text states them.
struct DragScalePoint {
  double bond_number;  ///< Bo_g [1]
  double drag_scale;   ///< xi [1]
};
inline constexpr DragScalePoint kDragScaleLowBond{5.0, 0.3};
inline constexpr DragScalePoint kDragScaleHighBond{50.0, 0.2};

/// xi(Bo_g) [1], linear in log10(Bo_g) between the two points of Fig. 2. Throws
/// fbvv::InputError naming `key` (the key that holds Bo_g) when Bo_g lies outside
/// [5, 50] or is not finite.
double drag_scale_factor(double bond_number, std::string_view key = "cohesion.bond_number");

}  // namespace fbvv::coupling
