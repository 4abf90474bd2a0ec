// u_ms / u_mf extraction from a pressure-drop curve (see ums_extraction.hpp).
#include "solver/analysis/ums_extraction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <fmt/core.h>

#include "common/error.hpp"

namespace fbvv::analysis {
namespace {

/// Points sorted by velocity (stable, so equal velocities keep their order).
PressureCurve sorted(const PressureCurve& c, const char* what, std::size_t min_size) {
  if (c.velocity.size() != c.pressure_drop.size())
    throw InputError(std::string(what) + ": velocity and pressure_drop differ in length");
  if (c.velocity.size() < min_size)
    throw InputError(std::string(what) + ": needs at least " + std::to_string(min_size) +
                     " points, got " + std::to_string(c.velocity.size()));
  for (std::size_t k = 0; k < c.velocity.size(); ++k)
    if (!std::isfinite(c.velocity[k]) || !std::isfinite(c.pressure_drop[k]))
      throw InputError(std::string(what) + ": point " + std::to_string(k) + " is not finite");
  std::vector<std::size_t> idx(c.velocity.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::size_t a, std::size_t b) { return c.velocity[a] < c.velocity[b]; });
  PressureCurve out;
  for (auto k : idx) {
    out.velocity.push_back(c.velocity[k]);
    out.pressure_drop.push_back(c.pressure_drop[k]);
  }
  return out;
}

struct LineFit {
  double a = 0, b = 0, sse = 0;
  bool ok = false;
};

LineFit fit_line(const std::vector<double>& u, const std::vector<double>& p, int n,
                 bool through_origin) {
  LineFit f;
  if (through_origin) {
    double suu = 0, sup = 0;
    for (int k = 0; k < n; ++k) suu += u[k] * u[k], sup += u[k] * p[k];
    if (!(suu > 0)) return f;
    f.b = sup / suu;
  } else {
    double mu = 0, mp = 0;
    for (int k = 0; k < n; ++k) mu += u[k], mp += p[k];
    mu /= n;
    mp /= n;
    double suu = 0, sup = 0;
    for (int k = 0; k < n; ++k) suu += (u[k] - mu) * (u[k] - mu), sup += (u[k] - mu) * (p[k] - mp);
    if (!(suu > 0)) return f;
    f.b = sup / suu;
    f.a = mp - f.b * mu;
  }
  for (int k = 0; k < n; ++k) f.sse += std::pow(p[k] - f.a - f.b * u[k], 2);
  f.ok = true;
  return f;
}

}  // namespace

DefluidizationResult extract_defluidization(const PressureCurve& curve,
                                            const DefluidizationOptions& opt) {
  const int min_line = opt.through_origin ? std::max(1, opt.min_points) : opt.min_points;
  if (opt.min_points < (opt.through_origin ? 1 : 2))
    throw InputError("u_ms extraction: min_points must be >= 2 (>= 1 through the origin)");
  const PressureCurve c = sorted(curve, "u_ms extraction (defluidization)",
                                 static_cast<std::size_t>(min_line + opt.min_points));
  const int n = static_cast<int>(c.velocity.size());
  DefluidizationResult best;
  double best_sse = std::numeric_limits<double>::infinity();
  for (int split = min_line; split <= n - opt.min_points; ++split) {
    const LineFit line = fit_line(c.velocity, c.pressure_drop, split, opt.through_origin);
    if (!line.ok) continue;
    double mean = 0;
    for (int k = split; k < n; ++k) mean += c.pressure_drop[k];
    mean /= (n - split);
    double sse = line.sse;
    for (int k = split; k < n; ++k) sse += std::pow(c.pressure_drop[k] - mean, 2);
    if (sse < best_sse) {
      best_sse = sse;
      best.plateau = mean;
      best.slope = line.b;
      best.intercept = line.a;
      best.fixed_bed_points = split;
    }
  }
  if (!std::isfinite(best_sse))
    throw InputError("u_ms extraction: the fixed-bed part has no velocity spread to fit a line");
  if (!(best.slope > 0))
    throw InputError("u_ms extraction: the fixed-bed line does not rise with velocity (slope " +
                     std::to_string(best.slope) + " Pa s/m); not a defluidization curve");
  best.u_ms = (best.plateau - best.intercept) / best.slope;
  best.rms_residual = std::sqrt(best_sse / n);
  // The two lines may meet outside the velocities sampled (a curve that never left the
  // fixed bed, or never reached it): that is an extrapolation, not a measurement.
  const double u_lo = c.velocity.front(), u_hi = c.velocity.back();
  if (!(best.u_ms >= u_lo && best.u_ms <= u_hi))
    throw InputError(fmt::format(
        "u_ms extraction: the fixed-bed line and the plateau meet at {:.6g} m/s, outside the "
        "sampled velocities [{:.6g}, {:.6g}] m/s; the curve does not bracket the transition "
        "(extend the velocity ramp)",
        best.u_ms, u_lo, u_hi));
  return best;
}

FluidizationResult extract_fluidization_peak(const PressureCurve& curve) {
  const PressureCurve c = sorted(curve, "u_ms extraction (fluidization)", 3);
  const auto& u = c.velocity;
  const auto& p = c.pressure_drop;
  const int n = static_cast<int>(u.size());
  FluidizationResult r;
  r.peak_index = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
  r.u_peak = u[r.peak_index];
  r.peak = p[r.peak_index];
  const int k = r.peak_index;
  if (k > 0 && k < n - 1) {
    // Parabola through (u[k-1], p[k-1]), (u[k], p[k]), (u[k+1], p[k+1]) by divided
    // differences: p = p0 + d1 (u - u0) + d2 (u - u0)(u - u1).
    const double u0 = u[k - 1], u1 = u[k], u2 = u[k + 1];
    if (u1 > u0 && u2 > u1) {
      const double d01 = (p[k] - p[k - 1]) / (u1 - u0);
      const double d12 = (p[k + 1] - p[k]) / (u2 - u1);
      const double d2 = (d12 - d01) / (u2 - u0);
      if (d2 < 0) {
        const double uv = 0.5 * (u0 + u1) - d01 / (2.0 * d2);
        r.u_peak = uv;
        r.peak = p[k - 1] + d01 * (uv - u0) + d2 * (uv - u0) * (uv - u1);
        r.interpolated = true;
      }
    }
  }
  return r;
}

double pressure_overshoot(const FluidizationResult& f, const DefluidizationResult& d) {
  if (!(d.plateau > 0)) throw InputError("u_ms extraction: the plateau pressure drop must be > 0");
  return f.peak / d.plateau - 1.0;
}

}  // namespace fbvv::analysis
