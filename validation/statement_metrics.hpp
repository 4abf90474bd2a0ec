// Metric builders shared by the campaign analyses: a statement of a paper as a 0/1
// metric (judged only in the tiers that reproduce the paper's setup) and a number shown
// beside the paper's (reported, not judged).
#pragma once
#include <fmt/core.h>

#include <string>

#include "results/metric_builders.hpp"

namespace fbvv::validation {

/// 1 if the paper's statement holds. Judged (reference 1) when `judged`; otherwise
/// reported only (a reduced tier's bed is not the paper's), still with the paper's
/// value 1 as its reference, so that a comparison of campaign variants
/// (variant_comparison.hpp) sees a statement that comes to hold move toward the paper.
inline results::Metric paper_statement(bool judged, std::string name, bool holds,
                                       std::string description) {
  if (!judged) {
    results::Metric m =
        results::info(std::move(name), holds ? 1.0 : 0.0, "1",
                      std::move(description) + " (1 = holds; not judged in this tier)");
    m.reference = 1.0;
    return m;
  }
  return results::within_abs(std::move(name), holds ? 1.0 : 0.0, 1.0, 0.5, "1",
                             std::move(description) + " (1 = holds)");
}

/// A value shown beside the paper's number (its reference, also named in the
/// description), not judged.
inline results::Metric beside_paper(std::string name, double value, double paper, std::string unit,
                                    std::string description) {
  results::Metric m =
      results::info(std::move(name), value, std::move(unit),
                    std::move(description) + fmt::format(" (reference: {:g})", paper));
  m.reference = paper;
  return m;
}

}  // namespace fbvv::validation
