// One-dimensional fixed-bed model of a cone frustum (see cone_fixed_bed.hpp): the
// integrals by composite Gauss-Legendre quadrature, u_ms by bracketed bisection.
#include "solver/analysis/cone_fixed_bed.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "common/error.hpp"

namespace fbvv::analysis {
namespace {

using constants::pi;

constexpr int kNodes = 20;  ///< Gauss-Legendre nodes per panel

struct GaussLegendre {
  std::array<double, kNodes> x{}, w{};  ///< nodes and weights on [-1, 1]
};

/// Nodes (roots of P_n by Newton from Tricomi's estimate) and weights 2/((1-x^2) P_n'^2).
GaussLegendre make_gauss_legendre() {
  GaussLegendre g;
  const int n = kNodes;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;  // P_0, P_1
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);  // P_n'(x)
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    g.x[i] = x;
    g.w[i] = 2.0 / ((1 - x * x) * dp * dp);
  }
  return g;
}

const GaussLegendre& gauss_legendre() {
  static const GaussLegendre g = make_gauss_legendre();
  return g;
}

/// ∫_a^b f by one Gauss-Legendre panel.
template <class F>
double panel_integral(double a, double b, F&& f) {
  const GaussLegendre& g = gauss_legendre();
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  double s = 0;
  for (int i = 0; i < kNodes; ++i) s += g.w[i] * f(c + h * g.x[i]);
  return h * s;
}

[[noreturn]] void bad(const std::string& what) {
  throw InputError("cone fixed bed: " + what);
}

void finite_positive(double x, const std::string& name, const char* unit) {
  if (!(x > 0) || !std::isfinite(x))
    bad(name + " must be finite and > 0 [" + unit + "], got " + std::to_string(x));
}

void validate(const ConeFixedBedInputs& in) {
  const ConeGeometry& g = in.geometry;
  finite_positive(g.inlet_radius, "geometry.inlet_radius", "m");
  if (!(g.top_radius > g.inlet_radius) || !std::isfinite(g.top_radius))
    bad("geometry.top_radius must be finite and > geometry.inlet_radius [m]");
  if (!(g.included_angle_deg >= 0 && g.included_angle_deg < 180))
    bad("geometry.included_angle_deg must lie in [0, 180) (0: a cylinder), got " +
        std::to_string(g.included_angle_deg));
  finite_positive(g.column_height, "geometry.column_height", "m");
  finite_positive(in.particle_diameter, "particle_diameter", "m");
  finite_positive(in.drag.viscosity, "drag.viscosity", "Pa s");
  finite_positive(in.drag.density, "drag.density", "kg/m^3");
  if (!(in.drag.shape_factor > 0 && in.drag.shape_factor <= 1))
    bad("drag.shape_factor (phi) must lie in (0, 1]");
  finite_positive(in.drag.drag_scale, "drag.drag_scale (xi)", "1");
  if (!(in.drag.switch_voidage > 0 && in.drag.switch_voidage <= 1))
    bad("drag.switch_voidage must lie in (0, 1]");
  if (!(in.particle_density > in.drag.density) || !std::isfinite(in.particle_density))
    bad("particle_density must be finite and exceed the gas density drag.density [kg/m^3]");
  finite_positive(in.gravity, "gravity", "m/s^2");
  const VoidageProfile& v = in.voidage;
  if (v.height.empty() || v.height.size() != v.voidage.size())
    bad("voidage.height and voidage.voidage must be non-empty and of equal length (got " +
        std::to_string(v.height.size()) + " and " + std::to_string(v.voidage.size()) + ")");
  for (std::size_t i = 0; i < v.height.size(); ++i) {
    const std::string at = fmt::format("[{}]", i);
    if (!(v.height[i] >= 0) || !std::isfinite(v.height[i]))
      bad("voidage.height" + at + " must be finite and >= 0 [m]");
    if (i > 0 && !(v.height[i] > v.height[i - 1]))
      bad("voidage.height" + at + " must exceed voidage.height[" + std::to_string(i - 1) +
          "] (strictly increasing)");
    if (!(v.voidage[i] > 0 && v.voidage[i] < 1))
      bad("voidage.voidage" + at + " must lie in (0, 1), got " + std::to_string(v.voidage[i]));
  }
}

}  // namespace

double VoidageProfile::at(double z) const {
  if (z <= height.front()) return voidage.front();
  if (z >= height.back()) return voidage.back();
  const auto it = std::upper_bound(height.begin(), height.end(), z);
  const std::size_t k =
      static_cast<std::size_t>(it - height.begin());  // height[k-1] <= z < height[k]
  const double s = (z - height[k - 1]) / (height[k] - height[k - 1]);
  return voidage[k - 1] + s * (voidage[k] - voidage[k - 1]);
}

ConeFixedBed::ConeFixedBed(ConeFixedBedInputs inputs) : in_(std::move(inputs)) {
  validate(in_);
}

namespace {
void check_height(double h0, const ConeGeometry& g) {
  if (!(h0 > 0 && h0 <= g.column_height))
    bad("bed height h0 must lie in (0, geometry.column_height = " +
        std::to_string(g.column_height) + "] [m], got " + std::to_string(h0));
}
void check_velocity(double u) {
  if (!(u >= 0) || !std::isfinite(u))
    bad("inlet superficial velocity u_in must be finite and >= 0 [m/s], got " + std::to_string(u));
}
}  // namespace

double ConeFixedBed::superficial_velocity(double u_in, double z) const {
  const double ratio = in_.geometry.inlet_radius / in_.geometry.radius_at_height(z);
  return u_in * ratio * ratio;
}

double ConeFixedBed::pressure_gradient(double u_in, double z) const {
  const double eps = in_.voidage.at(z);
  const double u = superficial_velocity(u_in, z);
  const double slip = u / eps;  // interstitial gas velocity, particles at rest
  const double d = in_.particle_diameter;
  const double beta_over_solids =
      in_.branch == FixedBedDrag::dense
          ? coupling::gidaspow_dense_beta_over_solids(eps, d, slip, in_.drag)
          : coupling::gidaspow_beta_over_solids(eps, d, slip, in_.drag);
  // -eps dp/dz = xi beta (U / eps),  beta = (1 - eps) beta_over_solids.
  return in_.drag.drag_scale * (1.0 - eps) * beta_over_solids * u / (eps * eps);
}

std::vector<double> ConeFixedBed::panels(double h0) const {
  const ConeGeometry& g = in_.geometry;
  const double hc = g.cone_height();  // +inf for a cylinder
  std::vector<double> breaks{0.0, h0};
  if (hc > 0 && hc < h0) breaks.push_back(hc);
  const VoidageProfile& v = in_.voidage;
  for (std::size_t i = 0; i < v.height.size(); ++i) {
    if (v.height[i] > 0 && v.height[i] < h0) breaks.push_back(v.height[i]);
    if (in_.branch == FixedBedDrag::switched && !in_.drag.smooth_blend && i > 0) {
      const double e0 = v.voidage[i - 1], e1 = v.voidage[i], es = in_.drag.switch_voidage;
      if ((e0 - es) * (e1 - es) < 0) {
        const double z = v.height[i - 1] + (es - e0) / (e1 - e0) * (v.height[i] - v.height[i - 1]);
        if (z > 0 && z < h0) breaks.push_back(z);
      }
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  // Within a stretch, panels no longer than r(a) / tan(theta): the pole of A_in/A at
  // z = -R_i / tan(theta) is then at least 3 half-lengths from the panel's centre.
  const double t = std::tan(g.half_angle());
  std::vector<double> ends{0.0};
  for (std::size_t k = 1; k < breaks.size(); ++k) {
    double a = breaks[k - 1];
    const double b = breaks[k];
    while (a < b) {
      const double length = (t > 0 && a < hc) ? g.radius_at_height(a) / t : b - a;
      const double next = (a + length >= b) ? b : a + length;
      ends.push_back(next);
      a = next;
    }
  }
  return ends;
}

template <class F>
double ConeFixedBed::integrate(double h0, F&& f) const {
  const std::vector<double> ends = panels(h0);
  double s = 0;
  for (std::size_t k = 1; k < ends.size(); ++k) s += panel_integral(ends[k - 1], ends[k], f);
  return s;
}

double ConeFixedBed::pressure_drop(double u_in, double h0) const {
  check_velocity(u_in);
  check_height(h0, in_.geometry);
  return integrate(h0, [&](double z) { return pressure_gradient(u_in, z); });
}

double ConeFixedBed::pressure_above(double u_in, double z, double h0) const {
  check_velocity(u_in);
  check_height(h0, in_.geometry);
  if (!(z >= 0 && z <= h0))
    bad("height z must lie in [0, h0 = " + std::to_string(h0) + "] [m], got " + std::to_string(z));
  const std::vector<double> ends = panels(h0);
  auto g = [&](double s) { return pressure_gradient(u_in, s); };
  double p = 0;
  for (std::size_t k = ends.size() - 1; k >= 1; --k) {
    if (ends[k] <= z) break;
    p += panel_integral(std::max(ends[k - 1], z), ends[k], g);
  }
  return p;
}

double ConeFixedBed::drag_force(double u_in, double h0) const {
  check_velocity(u_in);
  check_height(h0, in_.geometry);
  return integrate(
      h0, [&](double z) { return pressure_gradient(u_in, z) * in_.geometry.area_at_height(z); });
}

double ConeFixedBed::buoyant_weight(double h0) const {
  check_height(h0, in_.geometry);
  const double solids_volume = integrate(
      h0, [&](double z) { return (1.0 - in_.voidage.at(z)) * in_.geometry.area_at_height(z); });
  return (in_.particle_density - in_.drag.density) * in_.gravity * solids_volume;
}

FixedBedForces ConeFixedBed::forces(double u_in, double h0) const {
  FixedBedForces f;
  f.pressure_drop = pressure_drop(u_in, h0);
  f.drag_force = drag_force(u_in, h0);
  f.buoyant_weight = buoyant_weight(h0);
  // F_wall,z = -∫ p dA/dz dz with p(z) = ∫_z^h0 G: on panel k, p at a node z is the
  // integral over [z, end of panel k] plus the whole panels above.
  const ConeGeometry& g = in_.geometry;
  const double t = std::tan(g.half_angle()), hc = g.cone_height();
  const std::vector<double> ends = panels(h0);
  const std::size_t n = ends.size() - 1;
  auto grad = [&](double s) { return pressure_gradient(u_in, s); };
  std::vector<double> above(n + 1, 0.0);  // above[k] = ∫_{ends[k]}^{h0} G
  for (std::size_t k = n; k >= 1; --k)
    above[k - 1] = above[k] + panel_integral(ends[k - 1], ends[k], grad);
  double wall = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    if (!(t > 0) || ends[k - 1] >= hc) continue;  // vertical wall: no vertical force
    const double b = ends[k];
    wall += panel_integral(ends[k - 1], b, [&](double z) {
      const double p = panel_integral(z, b, grad) + above[k];
      const double area_slope = 2.0 * pi * g.radius_at_height(z) * t;  // dA/dz [m]
      return p * area_slope;
    });
  }
  f.wall_pressure_force = -wall;
  return f;
}

MinimumSpoutingVelocity ConeFixedBed::minimum_spouting_velocity(double h0) const {
  check_height(h0, in_.geometry);
  const double weight = buoyant_weight(h0);
  const double inlet_area = in_.geometry.area_at_height(0.0);
  auto root = [&](auto&& lift, const char* criterion) {
    // lift(U) - W' rises strictly from -W' at U = 0.
    double lo = 0, hi = 0.1;
    while (lift(hi) < weight) {
      lo = hi;
      hi *= 2;
      if (hi > 1e8)
        throw NumericalError(std::string("cone fixed bed: no u_ms below 1e8 m/s (") + criterion +
                             ")");
    }
    for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (lift(mid) < weight ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  MinimumSpoutingVelocity u;
  u.by_pressure_drop =
      root([&](double v) { return pressure_drop(v, h0) * inlet_area; }, "Delta P A_in = W'");
  u.by_drag_force = root([&](double v) { return drag_force(v, h0); }, "F_drag = W'");
  return u;
}

}  // namespace fbvv::analysis
