// The checker every validation of a Case raises its errors through: each names the
// TOML key and, for cases read from a file, its line (with did-you-mean hints where
// given). Shared by io/case_validation.cpp and the contact-law units (solver/laws/).
#pragma once
#include <fmt/core.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solver/io/case.hpp"
#include "solver/io/toml_reader.hpp"

namespace fbvv::io {

namespace detail {
inline constexpr double kSmallestParticleSize = 1e-9;  ///< [m]
inline constexpr double kLargestParticleSize = 1e3;    ///< [m]

inline std::string num(double x) {
  return fmt::format("{:.6g}", x);
}
inline std::string vec(const Vec3& v) {
  return fmt::format("[{:.6g}, {:.6g}, {:.6g}]", v[0], v[1], v[2]);
}
inline bool finite(const Vec3& v) {
  return v.allFinite();
}
}  // namespace detail

/// Raises errors that name the TOML key and, for cases read from a file, its line.
class Checker {
  // (num, vec, finite: the number and vector formats of every message)
 public:
  Checker(const Case& c, const SourceMap* sources) : c_(c), sources_(sources) {}

  [[noreturn]] void fail(const std::string& key, std::string what,
                         const std::vector<std::string>& also = {},
                         const std::vector<std::string>& hints = {}) const {
    if (sources_ == nullptr) {
      const std::string origin = !c_.source_path.empty() ? c_.source_path
                                 : c_.name.empty()       ? std::string("case (built in code)")
                                                         : fmt::format("case \"{}\"", c_.name);
      throw InputError(input_error_message(origin, key, what, {}, hints));
    }
    std::vector<ErrorPoint> points;
    std::string shown_key = key;
    const auto at = sources_->locate(key);
    if (at.entry != nullptr) {
      if (at.exact && !at.entry->written_key.empty()) shown_key = at.entry->written_key;
      points.push_back({at.entry->node, at.exact ? "here" : "in this table"});
    }
    if (!at.exact) what += " (the key is not in the file: this is its default value)";
    for (const auto& k : also) {
      const auto other = sources_->locate(k);
      if (other.entry != nullptr) points.push_back({other.entry->node, "and " + k + " here"});
    }
    throw InputError(input_error_message(sources_->origin(), shown_key, what, points, hints));
  }

  void require(bool ok, const std::string& key, const std::string& what) const {
    if (!ok) fail(key, what);
  }
  void positive(double x, const std::string& key, const std::string& what) const {
    require(std::isfinite(x) && x > 0, key,
            fmt::format("{} must be a finite number > 0, found {}", what, detail::num(x)));
  }
  /// A particle radius or diameter [m] within the range the contact laws and the
  /// double-precision masses represent (below a nanometre a sphere's mass underflows
  /// toward zero long before any continuum contact law applies).
  void particle_size(double x, const std::string& key, const std::string& what) const {
    positive(x, key, what);
    require(x >= detail::kSmallestParticleSize && x <= detail::kLargestParticleSize, key,
            fmt::format("{} is {} m, outside the range this solver handles; allowed: {} m to "
                        "{} m",
                        what, detail::num(x), detail::num(detail::kSmallestParticleSize),
                        detail::num(detail::kLargestParticleSize)));
  }
  void finite_vec(const Vec3& v, const std::string& key) const {
    require(detail::finite(v), key,
            fmt::format("components must be finite, found {}", detail::vec(v)));
  }
  /// 2D cases are one layer in the x–y plane: z components must vanish.
  void planar(const Vec3& v, const std::string& key, const std::string& what) const {
    if (c_.simulation.dimension == 2 && v[2] != 0.0)
      fail(key, fmt::format("{} has z component {} in a 2D case (simulation.dimension = 2: "
                            "particles move in the x-y plane, every z component must be 0)",
                            what, detail::num(v[2])));
  }
  /// n = x / dt must be a whole number of steps (to rounding of the decimal inputs).
  void whole_steps(double x, const std::string& key) const {
    const double n = x / c_.simulation.time_step;
    if (std::abs(n - std::round(n)) > 1e-9 + 1e-12 * n)
      fail(key,
           fmt::format("{} s is not a whole number of time steps: {} / simulation.time_step "
                       "= {:.10g} steps; allowed: an integer multiple of time_step = {} s",
                       detail::num(x), detail::num(x), n, detail::num(c_.simulation.time_step)));
  }

 private:
  const Case& c_;
  const SourceMap* sources_;
};

}  // namespace fbvv::io
