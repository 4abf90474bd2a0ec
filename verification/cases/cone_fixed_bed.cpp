// cone-fixed-bed: the semi-analytic fixed-bed pressure drop of a cone frustum and its
// u_ms(h0) (solver/analysis/cone_fixed_bed.hpp, docs/cone-fixed-bed.md; issue item 10)
// against references written here, independently of the solver's code:
//
// With r(z) = R_i + z t (t = tan theta), R_h = r(h0), q = R_i / R_h and the dense
// (Ergun, phi d, xi) coefficients a = xi 150 (1-eps)^2 mu / (eps^3 (phi d)^2),
// b = xi 1.75 (1-eps) rho_g / (eps^3 phi d), the gradient is G = a U + b U^2 with
// U = U_in A_in/A, A_in/A = R_i^2 / r^2. For constant eps:
//
//   I1 = ∫_0^h0 A_in/A dz     = (R_i^2/t)(1/R_i - 1/R_h)        = h0 q
//   I2 = ∫_0^h0 (A_in/A)^2 dz = (R_i^4/(3t))(1/R_i^3 - 1/R_h^3) = h0 q (1 + q + q^2) / 3
//   Delta P  = a U_in I1 + b U_in^2 I2
//   F_drag   = ∫ G A dz = A_in (a U_in h0 + b U_in^2 I1)
//   F_wall,z = -∫_0^h0 (dA/dz) ∫_z^h0 G ds dz = -∫_0^h0 G(s) (A(s) - A_in) ds
//            = -(F_drag - Delta P A_in)        (order of integration swapped)
//   W'       = (1-eps)(rho_p - rho_g) g pi h0 (R_i^2 + R_i R_h + R_h^2) / 3
//
// (both I's written without the 1/t, so they hold at t -> 0: I1 = I2 = h0).
//
// (a) constant eps, included angles 20/30/45/60 deg, h0 = 1.2 ... 4.8 cm, U_in = 0.05, 0.37,
//     0.7 m/s: solver vs the closed forms. The solver's Gauss-Legendre panels keep the poles
//     of A_in/A outside a Bernstein ellipse rho >= 5.8 (quadrature error < 1e-30), so only
//     round-off of sums of <= 100 terms remains (~1e-14); the closed forms are stable
//     (q in (0, 1], no cancellation): tolerance 1e-12.
// (b) tabulated eps(z) (piecewise linear, seven nodes), dense branch at 30 and 60 deg, and
//     the switched Gidaspow law (dilute Wen-Yu branch above eps = 0.8, the profile crossing
//     it) at 30 deg: GSL qags (epsabs 0, epsrel 1e-11, on each piece between the table's
//     nodes and the switch crossing, where the integrand has kinks and a jump; qags on the
//     whole bed stops with a round-off error there) of the integrands built here
//     (own interpolation, own Ergun and Wen-Yu/C_D), the wall force as the nested integral
//     of the pressure on the wall (inner qags for p(z)). qags's own error estimates are
//     reported (largest relative estimate); tolerance 1e-10 = 10x the requested accuracy.
// (c) u_ms by both criteria: GSL Brent (rel 1e-15 on closed forms, 1e-13 on the qags
//     integrals) on the reference functions. The solver bisects to 1e-14 relative; an
//     error delta f in the lift moves the root by delta U / U <= delta f / f (the lift
//     grows at least linearly in U): tolerance 1e-12 (closed forms), 1e-10 (qags).
// (d) theta -> 0: at theta = 0 (a cylinder) Delta P = xi Ergun(phi d) h0 with the project's
//     ergun_pressure_gradient, F_drag = Delta P A_in, F_wall,z = 0, and at xi = 1 both u_ms
//     = the project's Ergun u_mf, for every h0: 1e-13 (20 identical terms times Gauss weights
//     summing to 2), u_ms 1e-12 (bisection). At theta = 1e-3 deg the relative fall of
//     Delta P against its first-order expansion (h0 t / R_i)(a + 2 b U)/(a + b U); the
//     second-order remainder is below (5/3)(h0 t/R_i) relative: tolerance 2 h0 t / R_i.
// (e) F_drag = Delta P A_in - F_wall,z to round-off over every configuration of (a) and (b):
//     the three integrals are computed separately (the wall one from the pressure on the
//     wall), each to round-off: 1e-12.
//
// Reported, not gated (validation comparisons, docs/cone-fixed-bed.md): u_ms(h0) with the
// paper's inputs (d32 = 58 um, phi = 0.82, xi = 0.2 and 0.3, rho_p = 1730, air at 300 K,
// eps = 1 - rho_b/rho_p from the bulk densities 233/230/226/223) in the default vessel
// (30 deg) beside S2 Table 7's experiment; the same at included angles 20/30/45/60 deg,
// xi = 0.25, the ratios u_ms(4.8)/u_ms(1.2) beside the experiment's 0.55/0.37, and the
// included angle at which each criterion gives that ratio (Brent on the solver's u_ms).
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "solver/analysis/cone_fixed_bed.hpp"
#include "solver/core/constants.hpp"
#include "solver/coupling/bed_correlations.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/reference/gsl_brent.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using constants::pi;

// S2's TiO2 agglomerates in air at 300 K.
constexpr double kD = 58e-6, kPhi = 0.82, kRhoP = 1730, kRhoG = 1.177, kMu = 1.846e-5;
constexpr double kG = constants::standard_gravity;
constexpr double kRi = 0.03;  // inlet radius [m]
const double kH0[] = {0.012, 0.024, 0.036, 0.048};
const double kBulk[] = {233, 230, 226, 223};            // S2 bulk densities [kg/m^3]
const double kExperiment[] = {0.37, 0.42, 0.50, 0.55};  // S2 Table 7 u_ms [m/s]
const double kAngles[] = {20, 30, 45, 60};

// ---------------------------------------------------------------- solver set-up
analysis::ConeFixedBedInputs inputs(double angle_deg, double xi, analysis::VoidageProfile eps,
                                    analysis::FixedBedDrag branch = analysis::FixedBedDrag::dense) {
  analysis::ConeFixedBedInputs in;
  in.geometry.included_angle_deg = angle_deg;
  in.particle_diameter = kD;
  in.particle_density = kRhoP;
  in.drag.viscosity = kMu;
  in.drag.density = kRhoG;
  in.drag.shape_factor = kPhi;
  in.drag.drag_scale = xi;
  in.branch = branch;
  in.voidage = std::move(eps);
  in.gravity = kG;
  return in;
}

// ---------------------------------------------------------------- references
/// The reference's own description of a bed.
struct RefBed {
  double t;  // tan(theta)
  double xi;
  bool switched;
  std::vector<double> zs, es;  // eps table (one point: constant)
};

double ref_eps(const RefBed& b, double z) {
  if (b.zs.size() == 1 || z <= b.zs.front()) return b.es.front();
  for (std::size_t i = 1; i < b.zs.size(); ++i)
    if (z <= b.zs[i])
      return b.es[i - 1] + (b.es[i] - b.es[i - 1]) * (z - b.zs[i - 1]) / (b.zs[i] - b.zs[i - 1]);
  return b.es.back();
}
double ref_viscous(double eps, double xi) {  // a [Pa s/m^2]
  const double pd = kPhi * kD;
  return xi * 150 * (1 - eps) * (1 - eps) * kMu / (eps * eps * eps * pd * pd);
}
double ref_inertial(double eps, double xi) {  // b [Pa s^2/m^3]
  return xi * 1.75 * (1 - eps) * kRhoG / (eps * eps * eps * kPhi * kD);
}
/// -dp/dz at superficial velocity u: Ergun (dense) or, above 0.8 on the switched law,
/// Wen-Yu: -eps dp/dz = xi eps_p (3/4) C_D eps rho |u_i| u_i / d eps^-2.65, u_i = u/eps,
/// C_D = 24/(eps Re)(1 + 0.15 (eps Re)^0.687), Re = rho u_i phi d / mu (eps Re < 1000 here).
/// `dense_piece`: the branch of the quadrature piece (decided at its midpoint, so that
/// rounding of the crossing cannot put a jump inside a piece).
double ref_gradient(const RefBed& b, double eps, double u, bool dense_piece) {
  if (!b.switched || dense_piece)
    return ref_viscous(eps, b.xi) * u + ref_inertial(eps, b.xi) * u * u;
  const double ui = u / eps;
  const double re_eps = eps * kRhoG * ui * kPhi * kD / kMu;
  // C_D u_i = 24 mu / (eps rho phi d) (1 + 0.15 (eps Re)^0.687): finite at U = 0.
  const double cd_ui =
      24.0 * kMu / (eps * kRhoG * kPhi * kD) * (1 + 0.15 * std::pow(re_eps, 0.687));
  const double beta = (1 - eps) * 0.75 * cd_ui * eps * kRhoG / kD * std::pow(eps, -2.65);
  return b.xi * beta * ui / eps;
}
double ref_radius(const RefBed& b, double z) {
  return kRi + z * b.t;
}
/// G at z on the quadrature piece whose midpoint is `mid`.
double ref_G(const RefBed& b, double u_in, double z, double mid) {
  const double s = kRi / ref_radius(b, z);
  return ref_gradient(b, ref_eps(b, z), u_in * s * s, ref_eps(b, mid) < 0.8);
}

/// GSL qags over [a, b], piece by piece between the bed's own breakpoints (the voidage
/// table's nodes and, for the switched law, where the table crosses 0.8), so that every
/// piece it sees is smooth.
struct Qags {
  std::vector<double> breaks;  ///< interior points where the integrand has a kink or jump
  double worst_estimate = 0;   ///< largest abserr / |result| seen
  /// f(z, midpoint of the piece).
  using Integrand = std::function<double(double, double)>;
  double piece(const Integrand& f, double a, double b) {
    const double mid = 0.5 * (a + b);
    const std::function<double(double)> g = [&](double z) { return f(z, mid); };
    gsl_set_error_handler_off();
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(2000);
    gsl_function fn;
    fn.function = [](double x, void* p) {
      return (*static_cast<const std::function<double(double)>*>(p))(x);
    };
    fn.params = const_cast<std::function<double(double)>*>(&g);
    double result = 0, abserr = 0;
    const int status = gsl_integration_qags(&fn, a, b, 0.0, 1e-11, 2000, w, &result, &abserr);
    gsl_integration_workspace_free(w);
    if (status != GSL_SUCCESS)
      throw NumericalError(std::string("GSL qags: ") + gsl_strerror(status) + " on [" +
                           std::to_string(a) + ", " + std::to_string(b) + "]");
    if (result != 0) worst_estimate = std::max(worst_estimate, abserr / std::abs(result));
    return result;
  }
  double operator()(const Integrand& f, double a, double b) {
    double s = 0, lo = a;
    for (double z : breaks)
      if (z > lo && z < b) {
        s += piece(f, lo, z);
        lo = z;
      }
    return s + (lo < b ? piece(f, lo, b) : 0.0);
  }
};

/// The breakpoints of a reference bed.
std::vector<double> ref_breaks(const RefBed& b) {
  std::vector<double> z;
  for (std::size_t i = 0; i < b.zs.size(); ++i) {
    if (i > 0 && b.switched && (b.es[i - 1] - 0.8) * (b.es[i] - 0.8) < 0)
      z.push_back(b.zs[i - 1] +
                  (0.8 - b.es[i - 1]) / (b.es[i] - b.es[i - 1]) * (b.zs[i] - b.zs[i - 1]));
    z.push_back(b.zs[i]);
  }
  std::sort(z.begin(), z.end());
  return z;
}

struct RefIntegrals {
  double dp, drag, wall, weight;
};

/// Closed forms (constant eps).
RefIntegrals closed_forms(const RefBed& b, double u, double h0) {
  const double eps = b.es.front(), a = ref_viscous(eps, b.xi), c = ref_inertial(eps, b.xi);
  const double rh = ref_radius(b, h0), q = kRi / rh, a_in = pi * kRi * kRi;
  const double i1 = h0 * q, i2 = h0 * q * (1 + q + q * q) / 3;
  RefIntegrals r;
  r.dp = a * u * i1 + c * u * u * i2;
  r.drag = a_in * (a * u * h0 + c * u * u * i1);
  r.wall = -(r.drag - r.dp * a_in);
  r.weight = (1 - eps) * (kRhoP - kRhoG) * kG * pi * h0 * (kRi * kRi + kRi * rh + rh * rh) / 3;
  return r;
}
double closed_dp(const RefBed& b, double u, double h0) {
  return closed_forms(b, u, h0).dp;
}
double closed_drag(const RefBed& b, double u, double h0) {
  return closed_forms(b, u, h0).drag;
}

double qags_dp(Qags& qags, const RefBed& b, double u, double h0) {
  return qags([&](double z, double mid) { return ref_G(b, u, z, mid); }, 0, h0);
}
double qags_drag(Qags& qags, const RefBed& b, double u, double h0) {
  return qags(
      [&](double z, double mid) {
        const double r = ref_radius(b, z);
        return ref_G(b, u, z, mid) * pi * r * r;
      },
      0, h0);
}
/// Nested: -∫ p(z) dA/dz dz, p(z) = ∫_z^h0 G.
RefIntegrals qags_forces(Qags& qags, const RefBed& b, double u, double h0) {
  RefIntegrals r;
  r.dp = qags_dp(qags, b, u, h0);
  r.drag = qags_drag(qags, b, u, h0);
  r.wall = -qags(
      [&](double z, double) {
        const double p = qags([&](double s, double mid) { return ref_G(b, u, s, mid); }, z, h0);
        return p * 2 * pi * ref_radius(b, z) * b.t;
      },
      0, h0);
  r.weight = (kRhoP - kRhoG) * kG *
             qags(
                 [&](double z, double) {
                   const double rr = ref_radius(b, z);
                   return (1 - ref_eps(b, z)) * pi * rr * rr;
                 },
                 0, h0);
  return r;
}

double tan_half(double angle_deg) {
  return std::tan(0.5 * angle_deg * pi / 180);
}

struct Worst {
  double dp = 0, drag = 0, wall = 0, weight = 0, ums = 0, identity = 0;
  void compare(const analysis::FixedBedForces& f, const RefIntegrals& r) {
    dp = std::max(dp, rel_error(f.pressure_drop, r.dp));
    drag = std::max(drag, rel_error(f.drag_force, r.drag));
    wall = std::max(wall, rel_error(f.wall_pressure_force, r.wall));
    weight = std::max(weight, rel_error(f.buoyant_weight, r.weight));
    const double a_in = pi * kRi * kRi;
    identity =
        std::max(identity, std::abs(f.drag_force - f.pressure_drop * a_in + f.wall_pressure_force) /
                               f.drag_force);
  }
};

double bulk_voidage(double bulk_density) {
  return 1.0 - bulk_density / kRhoP;
}

/// Metric suffix: "02_h12" for xi = 0.2, h0 = 1.2 cm.
std::string fmt_tag(const char* xi, double h0) {
  return std::string(xi) + "_h" + std::to_string(std::lround(h0 * 1000));
}

// ---------------------------------------------------------------- (a), (c) constant eps
void constant_voidage(results::CaseResult& res, double& identity) {
  const double eps = bulk_voidage(230), xi = 0.25;
  Worst w;
  for (double angle : kAngles) {
    const analysis::ConeFixedBed bed(inputs(angle, xi, analysis::VoidageProfile::uniform(eps)));
    const RefBed ref{tan_half(angle), xi, false, {0.0}, {eps}};
    for (double h0 : kH0) {
      for (double u : {0.05, 0.37, 0.7}) w.compare(bed.forces(u, h0), closed_forms(ref, u, h0));
      const analysis::MinimumSpoutingVelocity ums = bed.minimum_spouting_velocity(h0);
      const double weight = closed_forms(ref, 0, h0).weight, a_in = pi * kRi * kRi;
      const double u_dp =
          brent_root([&](double u) { return closed_dp(ref, u, h0) * a_in - weight; }, 0, 10);
      const double u_drag =
          brent_root([&](double u) { return closed_drag(ref, u, h0) - weight; }, 0, 10);
      w.ums = std::max(
          {w.ums, rel_error(ums.by_pressure_drop, u_dp), rel_error(ums.by_drag_force, u_drag)});
    }
  }
  identity = std::max(identity, w.identity);
  const std::string where =
      "constant eps = 1 - 230/1730, xi = 0.25, 20/30/45/60 deg, h0 = "
      "1.2-4.8 cm, U_in = 0.05/0.37/0.7 m/s";
  res.metrics.push_back(at_most("uniform_dp_error", w.dp, 1e-12, "1",
                                "max |Delta P - closed form| / closed form; " + where));
  res.metrics.push_back(at_most("uniform_drag_error", w.drag, 1e-12, "1",
                                "max rel. error of F_drag = A_in (a U h0 + b U^2 I1); " + where));
  res.metrics.push_back(at_most("uniform_wall_force_error", w.wall, 1e-12, "1",
                                "max rel. error of F_wall,z (solver: pressure on the wall) against "
                                "-(F_drag - Delta P A_in) in closed form; " +
                                    where));
  res.metrics.push_back(at_most("uniform_weight_error", w.weight, 1e-12, "1",
                                "max rel. error of W' against the frustum volume; " + where));
  res.metrics.push_back(at_most("uniform_ums_error", w.ums, 1e-12, "1",
                                "max rel. error of u_ms (both criteria) against GSL Brent on "
                                "the closed forms; " +
                                    where));
}

// ---------------------------------------------------------------- (b), (c) tabulated eps
void tabulated_voidage(results::CaseResult& res, double& identity) {
  const std::vector<double> zs{0.0, 0.004, 0.010, 0.018, 0.028, 0.038, 0.048};
  struct Variant {
    std::string tag, label;
    double angle;
    bool switched;
    std::vector<double> es;
  };
  const Variant variants[] = {
      {"dense_30deg",
       "dense branch, 30 deg",
       30,
       false,
       {0.840, 0.852, 0.861, 0.866, 0.870, 0.874, 0.880}},
      {"dense_60deg",
       "dense branch, 60 deg",
       60,
       false,
       {0.840, 0.852, 0.861, 0.866, 0.870, 0.874, 0.880}},
      {"switched_30deg",
       "switched Gidaspow (eps crosses 0.8), 30 deg",
       30,
       true,
       {0.740, 0.770, 0.795, 0.815, 0.840, 0.860, 0.880}},
  };
  const double xi = 0.25, a_in = pi * kRi * kRi;
  Qags qags;
  for (const Variant& v : variants) {
    const analysis::ConeFixedBed bed(
        inputs(v.angle, xi, {zs, v.es},
               v.switched ? analysis::FixedBedDrag::switched : analysis::FixedBedDrag::dense));
    const RefBed ref{tan_half(v.angle), xi, v.switched, zs, v.es};
    qags.breaks = ref_breaks(ref);
    Worst w;
    for (double h0 : {0.024, 0.048})
      for (double u : {0.05, 0.37, 0.7})
        w.compare(bed.forces(u, h0), qags_forces(qags, ref, u, h0));
    for (double h0 : {0.024, 0.048}) {
      const analysis::MinimumSpoutingVelocity ums = bed.minimum_spouting_velocity(h0);
      const double weight = qags_forces(qags, ref, 0, h0).weight;
      const double u_dp = brent_root(
          [&](double u) { return qags_dp(qags, ref, u, h0) * a_in - weight; }, 0, 10, 1e-13);
      const double u_drag =
          brent_root([&](double u) { return qags_drag(qags, ref, u, h0) - weight; }, 0, 10, 1e-13);
      w.ums = std::max(
          {w.ums, rel_error(ums.by_pressure_drop, u_dp), rel_error(ums.by_drag_force, u_drag)});
    }
    identity = std::max(identity, w.identity);
    const std::string where = "tabulated eps(z), " + v.label + ", h0 = 2.4/4.8 cm";
    const double worst = std::max({w.dp, w.drag, w.weight});
    res.metrics.push_back(at_most("profile_integral_error_" + v.tag, worst, 1e-10, "1",
                                  "max rel. error of Delta P, F_drag, W' against GSL qags "
                                  "(epsrel 1e-11); " +
                                      where));
    res.metrics.push_back(at_most("profile_wall_force_error_" + v.tag, w.wall, 1e-10, "1",
                                  "max rel. error of F_wall,z against nested GSL qags of the "
                                  "pressure on the wall; " +
                                      where));
    res.metrics.push_back(at_most("profile_ums_error_" + v.tag, w.ums, 1e-10, "1",
                                  "max rel. error of u_ms (both criteria) against GSL Brent on "
                                  "the qags integrals; " +
                                      where));
  }
  res.metrics.push_back(info("profile_qags_error_estimate", qags.worst_estimate, "1",
                             "largest relative error estimate GSL qags returned"));
}

// ---------------------------------------------------------------- (d) theta -> 0
void cylinder_limit(results::CaseResult& res) {
  const double eps = bulk_voidage(230), xi = 0.25, a_in = pi * kRi * kRi;
  const coupling::BedGas gas{kMu, kRhoG};
  const analysis::ConeFixedBed cyl(inputs(0, xi, analysis::VoidageProfile::uniform(eps)));
  const analysis::ConeFixedBed cyl1(inputs(0, 1.0, analysis::VoidageProfile::uniform(eps)));
  const double u_mf = coupling::ergun_minimum_fluidization_velocity(eps, kD, kRhoP, gas, kG, kPhi);
  double dp_err = 0, drag_err = 0, wall = 0, ums_err = 0;
  for (double h0 : kH0) {
    for (double u : {0.05, 0.37, 0.7}) {
      const analysis::FixedBedForces f = cyl.forces(u, h0);
      const double dp = xi * coupling::ergun_pressure_gradient(eps, kD, u, gas, kPhi) * h0;
      dp_err = std::max(dp_err, rel_error(f.pressure_drop, dp));
      drag_err = std::max(drag_err, rel_error(f.drag_force, f.pressure_drop * a_in));
      wall = std::max(wall, std::abs(f.wall_pressure_force));
    }
    const analysis::MinimumSpoutingVelocity u = cyl1.minimum_spouting_velocity(h0);
    ums_err =
        std::max({ums_err, rel_error(u.by_pressure_drop, u_mf), rel_error(u.by_drag_force, u_mf)});
  }
  res.metrics.push_back(at_most("cylinder_dp_error", dp_err, 1e-13, "1",
                                "theta = 0: max |Delta P - xi Ergun(phi d) h0| / (xi Ergun h0)"));
  res.metrics.push_back(at_most("cylinder_drag_error", drag_err, 1e-13, "1",
                                "theta = 0: max |F_drag - Delta P A_in| / (Delta P A_in)"));
  res.metrics.push_back(at_most("cylinder_wall_force", wall, 0.0, "N",
                                "theta = 0: max |F_wall,z| (a vertical wall carries nothing)"));
  res.metrics.push_back(at_most("cylinder_ums_error", ums_err, 1e-12, "1",
                                "theta = 0, xi = 1: max rel. error of both u_ms against the "
                                "project's Ergun u_mf, every h0"));
  // Small angle against the first-order expansion.
  const double angle = 1e-3, t = tan_half(angle), h0 = 0.048, u = 0.37;
  const analysis::ConeFixedBed cone(inputs(angle, xi, analysis::VoidageProfile::uniform(eps)));
  const double dp0 = cyl.pressure_drop(u, h0), fall = (dp0 - cone.pressure_drop(u, h0)) / dp0;
  const double a = ref_viscous(eps, xi) * u, b = ref_inertial(eps, xi) * u * u;
  const double first_order = h0 * t / kRi * (a + 2 * b) / (a + b);
  res.metrics.push_back(at_most("small_angle_first_order_error", rel_error(fall, first_order),
                                2 * h0 * t / kRi, "1",
                                "1e-3 deg, h0 = 4.8 cm, U = 0.37 m/s: relative fall of Delta P "
                                "from the cylinder vs (h0 t/R_i)(a + 2b)/(a + b); bound "
                                "2 h0 t/R_i (second-order remainder)"));
}

// ---------------------------------------------------------------- reported series
void paper_inputs(results::CaseResult& res) {
  results::Series s{"ums_paper_inputs",
                    {"h0 [cm]", "eps [1]", "experiment [m/s]", "dP xi 0.2 [m/s]",
                     "drag xi 0.2 [m/s]", "dP xi 0.3 [m/s]", "drag xi 0.3 [m/s]",
                     "switched dP xi 0.2 [m/s]", "switched dP xi 0.3 [m/s]"},
                    {}};
  const ConeGeometry vessel;  // the default vessel
  for (int k = 0; k < 4; ++k) {
    const double eps = bulk_voidage(kBulk[k]), h0 = kH0[k];
    std::vector<double> row{h0 * 100, eps, kExperiment[k]};
    double sw[2];
    for (int x = 0; x < 2; ++x) {
      const double xi = x == 0 ? 0.2 : 0.3;
      const analysis::ConeFixedBed bed(
          inputs(vessel.included_angle_deg, xi, analysis::VoidageProfile::uniform(eps)));
      const analysis::MinimumSpoutingVelocity u = bed.minimum_spouting_velocity(h0);
      row.push_back(u.by_pressure_drop);
      row.push_back(u.by_drag_force);
      const analysis::ConeFixedBed swb(inputs(vessel.included_angle_deg, xi,
                                              analysis::VoidageProfile::uniform(eps),
                                              analysis::FixedBedDrag::switched));
      sw[x] = swb.minimum_spouting_velocity(h0).by_pressure_drop;
      const std::string tag = fmt_tag(x == 0 ? "02" : "03", h0);
      res.metrics.push_back(info("paper_ums_dp_xi" + tag, u.by_pressure_drop, "m/s",
                                 "u_ms (Delta P A_in = W'), paper inputs, default vessel"));
      res.metrics.push_back(info("paper_ums_drag_xi" + tag, u.by_drag_force, "m/s",
                                 "u_ms (F_drag = W'), paper inputs, default vessel"));
    }
    row.push_back(sw[0]);
    row.push_back(sw[1]);
    s.rows.push_back(row);
  }
  res.series.push_back(std::move(s));
  res.plots.push_back(
      {"ums_paper_inputs",
       "Semi-analytic u_ms(h0), paper inputs, 30 deg cone, beside S2 Table 7",
       "static bed height h0 [cm]",
       "u_ms [m/s]",
       false,
       false,
       {{"ums_paper_inputs", "h0 [cm]", "experiment [m/s]", "experiment (S2 Table 7)", "points"},
        {"ums_paper_inputs", "h0 [cm]", "dP xi 0.2 [m/s]", "dP A_in = W', xi 0.2", "linespoints"},
        {"ums_paper_inputs", "h0 [cm]", "drag xi 0.2 [m/s]", "F_drag = W', xi 0.2", "linespoints"},
        {"ums_paper_inputs", "h0 [cm]", "dP xi 0.3 [m/s]", "dP A_in = W', xi 0.3", "linespoints"},
        {"ums_paper_inputs", "h0 [cm]", "drag xi 0.3 [m/s]", "F_drag = W', xi 0.3",
         "linespoints"}}});
}

void cone_angles(results::CaseResult& res) {
  results::Series s{"ums_cone_angle", {"h0 [cm]"}, {}};
  for (double angle : kAngles) {
    const std::string a = std::to_string(static_cast<int>(angle));
    s.columns.push_back("dP " + a + " deg [m/s]");
    s.columns.push_back("drag " + a + " deg [m/s]");
  }
  for (int k = 0; k < 4; ++k) s.rows.push_back({kH0[k] * 100});
  for (double angle : kAngles) {
    double first[2] = {0, 0}, last[2] = {0, 0};
    for (int k = 0; k < 4; ++k) {
      const analysis::ConeFixedBed bed(
          inputs(angle, 0.25, analysis::VoidageProfile::uniform(bulk_voidage(kBulk[k]))));
      const analysis::MinimumSpoutingVelocity u = bed.minimum_spouting_velocity(kH0[k]);
      s.rows[k].push_back(u.by_pressure_drop);
      s.rows[k].push_back(u.by_drag_force);
      if (k == 0) first[0] = u.by_pressure_drop, first[1] = u.by_drag_force;
      if (k == 3) last[0] = u.by_pressure_drop, last[1] = u.by_drag_force;
      if (k == 3) {
        const analysis::FixedBedForces f = bed.forces(u.by_pressure_drop, kH0[k]);
        res.metrics.push_back(
            info("angle" + std::to_string(static_cast<int>(angle)) + "_wall_share_h48",
                 -f.wall_pressure_force / f.drag_force, "1",
                 "-F_wall,z / F_drag at u_ms (Delta P A_in = W'), h0 = 4.8 cm, xi = 0.25: the part "
                 "of the lift on the bed that Delta P A_in does not show (the gas pushes the wall "
                 "down)"));
      }
    }
    const std::string a = std::to_string(static_cast<int>(angle));
    res.metrics.push_back(info("angle" + a + "_ums_ratio_dp", last[0] / first[0], "1",
                               "u_ms(4.8 cm)/u_ms(1.2 cm), Delta P A_in = W', xi = 0.25, " + a +
                                   " deg (experiment 0.55/0.37 = 1.486)"));
    res.metrics.push_back(info(
        "angle" + a + "_ums_ratio_drag", last[1] / first[1], "1",
        "u_ms(4.8 cm)/u_ms(1.2 cm), F_drag = W', xi = 0.25, " + a + " deg (experiment 1.486)"));
  }
  // The included angle at which each criterion gives the experiment's ratio.
  auto ratio = [&](double angle, bool by_drag) {
    double u[2];
    for (int k : {0, 3}) {
      const analysis::ConeFixedBed bed(
          inputs(angle, 0.25, analysis::VoidageProfile::uniform(bulk_voidage(kBulk[k]))));
      const analysis::MinimumSpoutingVelocity m = bed.minimum_spouting_velocity(kH0[k]);
      u[k == 0 ? 0 : 1] = by_drag ? m.by_drag_force : m.by_pressure_drop;
    }
    return u[1] / u[0];
  };
  const double target = kExperiment[3] / kExperiment[0];
  for (bool by_drag : {false, true})
    res.metrics.push_back(info(
        by_drag ? "angle_matching_ratio_drag" : "angle_matching_ratio_dp",
        brent_root([&](double a) { return ratio(a, by_drag) - target; }, 0.0, 60.0, 1e-10), "deg",
        std::string("included angle at which u_ms(4.8)/u_ms(1.2) = 0.55/0.37 (") +
            (by_drag ? "F_drag = W'" : "Delta P A_in = W'") + ", xi = 0.25)"));
  res.series.push_back(std::move(s));
  results::Plot p{"ums_cone_angle",
                  "Semi-analytic u_ms(h0) (Delta P A_in = W', xi = 0.25) by included angle",
                  "static bed height h0 [cm]",
                  "u_ms [m/s]",
                  false,
                  false,
                  {}};
  for (double angle : kAngles) {
    const std::string a = std::to_string(static_cast<int>(angle));
    p.lines.push_back(
        {"ums_cone_angle", "h0 [cm]", "dP " + a + " deg [m/s]", a + " deg", "linespoints"});
  }
  res.plots.push_back(std::move(p));
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "Cone fixed bed: semi-analytic Delta P, forces and u_ms(h0)";
  r.description =
      "One-dimensional fixed-bed model of the cone frustum (Gidaspow dense/switched, phi, xi) "
      "against closed forms (constant eps), GSL qags (tabulated eps) and GSL Brent (u_ms); the "
      "cylinder limit against Ergun; F_drag = Delta P A_in - F_wall,z. u_ms(h0) with the "
      "paper's inputs and by cone angle reported beside S2 Table 7.";
  double identity = 0;
  constant_voidage(r, identity);
  tabulated_voidage(r, identity);
  r.metrics.push_back(at_most("force_identity_error", identity, 1e-12, "1",
                              "max |F_drag - Delta P A_in + F_wall,z| / F_drag over every "
                              "configuration of the constant and tabulated checks"));
  cylinder_limit(r);
  paper_inputs(r);
  cone_angles(r);
  return r;
}

FBVV_VERIFICATION_CASE("cone-fixed-bed",
                       "Cone fixed bed: Delta P, F_drag, F_wall, u_ms vs closed forms and GSL",
                       run);

}  // namespace
}  // namespace fbvv::verification
