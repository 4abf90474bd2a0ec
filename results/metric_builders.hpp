// Builders for the metric kinds of the results schema (docs/metrics.md): a value
// judged against a reference with a relative or absolute tolerance, an error bound,
// or a number reported for information only.
#pragma once
#include <cmath>
#include <string>

#include "results/results.hpp"

namespace fbvv::results {

/// A metric judged two-sided against a reference with a relative tolerance.
inline Metric within_rel(std::string name, double value, double reference, double tol_rel,
                         std::string unit, std::string description) {
  Metric m;
  m.name = std::move(name);
  m.value = value;
  m.reference = reference;
  m.tol_rel = tol_rel;
  m.unit = std::move(unit);
  m.description = std::move(description);
  return m;
}

/// A metric judged two-sided against a reference with an absolute tolerance.
inline Metric within_abs(std::string name, double value, double reference, double tol_abs,
                         std::string unit, std::string description) {
  Metric m =
      within_rel(std::move(name), value, reference, 0.0, std::move(unit), std::move(description));
  m.tol_abs = tol_abs;
  return m;
}

/// An error metric that must not exceed `bound` (reference 0, comparison upper).
inline Metric at_most(std::string name, double value, double bound, std::string unit,
                      std::string description) {
  Metric m;
  m.name = std::move(name);
  m.value = value;
  m.reference = 0.0;
  m.tol_abs = bound;
  m.comparison = Comparison::upper;
  m.unit = std::move(unit);
  m.description = std::move(description);
  return m;
}

/// A number reported for information, never judged.
inline Metric info(std::string name, double value, std::string unit, std::string description) {
  Metric m;
  m.name = std::move(name);
  m.value = value;
  m.comparison = Comparison::info;
  m.unit = std::move(unit);
  m.description = std::move(description);
  return m;
}

inline double rel_error(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

}  // namespace fbvv::results
