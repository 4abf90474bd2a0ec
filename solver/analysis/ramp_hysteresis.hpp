// What a velocity ramp's two branches show besides u_ms (S2 §4.2, Figs. 5, 7, 8, 10;
// docs/metrics.md, "Velocity ramps"): the hysteresis between the fluidization and
// defluidization curves and the onset of bubbling/spouting fluctuations.
//
//  hysteresis area A_h = integral over u of (dP_up(u) - dP_down(u)) du over the velocities
//    both branches span, each branch piecewise linear between its levels (the trapezoid
//    rule on the union of the levels: exact for such curves). > 0 when the fluidization
//    branch lies above (the cohesive bed's overshoot and its slower collapse) [Pa m/s].
//  bubbling onset u_mb: the lowest velocity of the fluidization branch where the standard
//    deviation of dP within a level's averaging window reaches a threshold (the project
//    takes 5 % of the bed weight per inlet area, docs/decisions.md "u_mb"), linear between
//    the levels; none if no level reaches it.
#pragma once
#include <optional>
#include <vector>

#include "solver/analysis/ums_extraction.hpp"

namespace fbvv::analysis {

/// InputError on mismatched sizes, non-finite values, velocities not increasing, or
/// branches that share less than two velocities' span.
double hysteresis_area(const PressureCurve& up, const PressureCurve& down);

/// `velocity` increasing, `fluctuation` the dP standard deviation per level [Pa];
/// InputError on mismatched sizes or non-finite values.
std::optional<double> bubbling_onset(const std::vector<double>& velocity,
                                     const std::vector<double>& fluctuation, double threshold);

}  // namespace fbvv::analysis
