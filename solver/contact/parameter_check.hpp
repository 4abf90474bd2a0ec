// Parameter checks shared by the cohesion and sintering laws: each failed check
// throws fbvv::InputError naming the parameter, its value and what is allowed.
#pragma once
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "common/error.hpp"

namespace fbvv::contact {

/// Throws InputError("<name> = <value>: must be <allowed>") unless ok.
inline void require_parameter(bool ok, std::string_view name, double value,
                              std::string_view allowed) {
  if (ok) return;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  throw InputError(std::string(name) + " = " + buf + ": must be " + std::string(allowed));
}

/// Finite and > 0.
inline void require_positive(std::string_view name, double value) {
  require_parameter(std::isfinite(value) && value > 0.0, name, value, "finite and > 0");
}

/// Finite and >= 0.
inline void require_non_negative(std::string_view name, double value) {
  require_parameter(std::isfinite(value) && value >= 0.0, name, value, "finite and >= 0");
}

}  // namespace fbvv::contact
