// Hysteresis area and bubbling onset of a velocity ramp (see the header).
#include "solver/analysis/ramp_hysteresis.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace fbvv::analysis {
namespace {

void check_curve(const std::vector<double>& u, const std::vector<double>& y, const char* what) {
  if (u.size() != y.size() || u.size() < 2)
    throw InputError(std::string("ramp hysteresis: the ") + what +
                     " needs as many values as velocities, at least two");
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (!std::isfinite(u[k]) || !std::isfinite(y[k]))
      throw InputError(std::string("ramp hysteresis: the ") + what + " has a non-finite value");
    if (k > 0 && !(u[k] > u[k - 1]))
      throw InputError(std::string("ramp hysteresis: the ") + what + "'s velocities must increase");
  }
}

/// The piecewise-linear curve through (u, y) at x (inside [u.front(), u.back()]).
double at(const std::vector<double>& u, const std::vector<double>& y, double x) {
  const auto it = std::upper_bound(u.begin(), u.end(), x);
  if (it == u.begin()) return y.front();
  if (it == u.end()) return y.back();
  const std::size_t k = static_cast<std::size_t>(it - u.begin());
  const double s = (x - u[k - 1]) / (u[k] - u[k - 1]);
  return y[k - 1] + s * (y[k] - y[k - 1]);
}

}  // namespace

double hysteresis_area(const PressureCurve& up, const PressureCurve& down) {
  // The down branch runs from the top level down: order both by velocity.
  auto sorted = [](const PressureCurve& c) {
    std::vector<std::size_t> i(c.velocity.size());
    for (std::size_t k = 0; k < i.size(); ++k) i[k] = k;
    std::sort(i.begin(), i.end(),
              [&](std::size_t a, std::size_t b) { return c.velocity[a] < c.velocity[b]; });
    PressureCurve s;
    for (std::size_t k : i) {
      s.velocity.push_back(c.velocity[k]);
      s.pressure_drop.push_back(c.pressure_drop[k]);
    }
    return s;
  };
  if (up.velocity.size() != up.pressure_drop.size() ||
      down.velocity.size() != down.pressure_drop.size())
    throw InputError("ramp hysteresis: each branch needs as many values as velocities");
  const PressureCurve a = sorted(up), b = sorted(down);
  check_curve(a.velocity, a.pressure_drop, "fluidization branch");
  check_curve(b.velocity, b.pressure_drop, "defluidization branch");
  const double lo = std::max(a.velocity.front(), b.velocity.front());
  const double hi = std::min(a.velocity.back(), b.velocity.back());
  if (!(hi > lo)) throw InputError("ramp hysteresis: the two branches share no velocity span");
  std::vector<double> x = {lo, hi};
  for (const auto* c : {&a, &b})
    for (double u : c->velocity)
      if (u > lo && u < hi) x.push_back(u);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  double area = 0;
  for (std::size_t k = 1; k < x.size(); ++k) {
    const double d0 =
        at(a.velocity, a.pressure_drop, x[k - 1]) - at(b.velocity, b.pressure_drop, x[k - 1]);
    const double d1 = at(a.velocity, a.pressure_drop, x[k]) - at(b.velocity, b.pressure_drop, x[k]);
    area += 0.5 * (d0 + d1) * (x[k] - x[k - 1]);
  }
  return area;
}

std::optional<double> bubbling_onset(const std::vector<double>& velocity,
                                     const std::vector<double>& fluctuation, double threshold) {
  if (velocity.size() != fluctuation.size())
    throw InputError("bubbling onset: one fluctuation per velocity is needed");
  for (std::size_t k = 0; k < velocity.size(); ++k) {
    if (!std::isfinite(velocity[k]) || !std::isfinite(fluctuation[k]))
      throw InputError("bubbling onset: a velocity or fluctuation is not finite");
    if (k > 0 && !(velocity[k] > velocity[k - 1]))
      throw InputError("bubbling onset: the velocities must increase");
  }
  for (std::size_t k = 0; k < velocity.size(); ++k) {
    if (fluctuation[k] >= threshold) {
      if (k == 0) return velocity[0];
      const double s = (threshold - fluctuation[k - 1]) / (fluctuation[k] - fluctuation[k - 1]);
      return velocity[k - 1] + s * (velocity[k] - velocity[k - 1]);
    }
  }
  return std::nullopt;
}

}  // namespace fbvv::analysis
