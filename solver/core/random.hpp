// Deterministic random numbers: a 64-bit Mersenne Twister with our own mappings to
// uniform and normal variates, so a seed gives the same numbers with any standard
// library (std:: distributions are implementation-defined).
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

#include "solver/core/constants.hpp"

namespace fbvv {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal (Box–Muller, both variates used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = 0;
    while (u1 <= 0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2 * constants::pi * u2);
    has_spare_ = true;
    return r * std::cos(2 * constants::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace fbvv
