// One-dimensional fixed-bed model of a cone (solver/analysis/cone_fixed_bed.hpp): the
// cylinder limit against Ergun written out here, the small-angle limit, monotonicity in
// U_in and h0, the force identity, the pressure profile, the voidage table, the two drag
// branches, a bed reaching above the cone, and input errors naming the argument.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "solver/analysis/cone_fixed_bed.hpp"

using namespace fbvv;
using namespace fbvv::analysis;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// TiO2 agglomerates in air (S2): d32 = 58 um, phi = 0.82, xi = 0.25, eps = 1 - 230/1730.
ConeFixedBedInputs paper_bed(double included_angle_deg) {
  ConeFixedBedInputs in;
  in.geometry.included_angle_deg = included_angle_deg;
  in.particle_diameter = 58e-6;
  in.particle_density = 1730;
  in.drag.viscosity = 1.846e-5;
  in.drag.density = 1.177;
  in.drag.shape_factor = 0.82;
  in.drag.drag_scale = 0.25;
  in.voidage = VoidageProfile::uniform(1.0 - 230.0 / 1730.0);
  in.gravity = 9.81;
  return in;
}

/// xi Ergun(phi d) written out: -dp/dz at superficial velocity u.
double ergun_gradient(const ConeFixedBedInputs& in, double eps, double u) {
  const double pd = in.drag.shape_factor * in.particle_diameter, s = 1 - eps;
  return in.drag.drag_scale * (150 * s * s * in.drag.viscosity * u / (eps * eps * eps * pd * pd) +
                               1.75 * s * in.drag.density * u * u / (eps * eps * eps * pd));
}

template <class F>
void expect_input_error_naming(F&& f, const std::string& name) {
  try {
    f();
    FAIL() << "no InputError for " << name;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(ConeFixedBed, CylinderIsErgunTimesHeight) {
  const ConeFixedBedInputs in = paper_bed(0.0);
  const ConeFixedBed bed(in);
  const double eps = in.voidage.voidage[0], area = kPi * 0.03 * 0.03;
  for (double h0 : {0.012, 0.048})
    for (double u : {0.01, 0.3, 0.7}) {
      const FixedBedForces f = bed.forces(u, h0);
      const double dp = ergun_gradient(in, eps, u) * h0;
      EXPECT_NEAR(f.pressure_drop / dp, 1.0, 1e-13);
      EXPECT_NEAR(f.drag_force / (dp * area), 1.0, 1e-13);
      EXPECT_EQ(f.wall_pressure_force, 0.0);
      const double w = (1 - eps) * (in.particle_density - in.drag.density) * in.gravity * area * h0;
      EXPECT_NEAR(f.buoyant_weight / w, 1.0, 1e-13);
    }
  // u_ms of a cylinder: the root of xi Ergun(U) = (1 - eps)(rho_p - rho_g) g, for any h0.
  const double pd = in.drag.shape_factor * in.particle_diameter, s = 1 - eps, e3 = eps * eps * eps;
  const double a = 0.25 * 1.75 * s * in.drag.density / (e3 * pd);
  const double b = 0.25 * 150 * s * s * in.drag.viscosity / (e3 * pd * pd);
  const double c = s * (in.particle_density - in.drag.density) * in.gravity;
  const double u_mf = (-b + std::sqrt(b * b + 4 * a * c)) / (2 * a);
  for (double h0 : {0.012, 0.048}) {
    const MinimumSpoutingVelocity u = bed.minimum_spouting_velocity(h0);
    EXPECT_NEAR(u.by_pressure_drop / u_mf, 1.0, 1e-12);
    EXPECT_NEAR(u.by_drag_force / u_mf, 1.0, 1e-12);
  }
}

TEST(ConeFixedBed, SmallAngleApproachesTheCylinder) {
  const ConeFixedBed cylinder(paper_bed(0.0)), cone(paper_bed(1e-6));
  const double dp0 = cylinder.pressure_drop(0.4, 0.048), dp = cone.pressure_drop(0.4, 0.048);
  // First order: Delta P falls by at most 2 h0 tan(theta) / R_i (relative).
  const double bound = 2 * 0.048 * std::tan(0.5e-6 * kPi / 180) / 0.03;
  EXPECT_LT(dp, dp0);
  EXPECT_LT((dp0 - dp) / dp0, bound);
  EXPECT_GT((dp0 - dp) / dp0, 0.1 * bound);
  EXPECT_LT(cone.forces(0.4, 0.048).wall_pressure_force, 0.0);
}

TEST(ConeFixedBed, IncreasesWithVelocityAndHeight) {
  const ConeFixedBed bed(paper_bed(30.0));
  double last_dp = 0, last_drag = 0, last_wall = 0;
  for (double u : {0.05, 0.1, 0.2, 0.4, 0.7}) {
    const FixedBedForces f = bed.forces(u, 0.036);
    EXPECT_GT(f.pressure_drop, last_dp);
    EXPECT_GT(f.drag_force, last_drag);
    EXPECT_LT(f.wall_pressure_force, last_wall);  // more negative
    last_dp = f.pressure_drop;
    last_drag = f.drag_force;
    last_wall = f.wall_pressure_force;
  }
  double last_u_dp = 0, last_u_drag = 0, last_w = 0;
  last_dp = 0;
  for (double h0 : {0.012, 0.024, 0.036, 0.048}) {
    const MinimumSpoutingVelocity u = bed.minimum_spouting_velocity(h0);
    EXPECT_GT(u.by_pressure_drop, last_u_dp);  // the cone widens: u_ms grows with h0
    EXPECT_GT(u.by_drag_force, last_u_drag);
    EXPECT_LT(u.by_drag_force, u.by_pressure_drop);  // F_drag > Delta P A_in in a cone
    EXPECT_GT(bed.pressure_drop(0.4, h0), last_dp);
    EXPECT_GT(bed.buoyant_weight(h0), last_w);
    last_u_dp = u.by_pressure_drop;
    last_u_drag = u.by_drag_force;
    last_dp = bed.pressure_drop(0.4, h0);
    last_w = bed.buoyant_weight(h0);
  }
}

TEST(ConeFixedBed, UmsSatisfiesItsCriterion) {
  const ConeFixedBed bed(paper_bed(45.0));
  const double a_in = kPi * 0.03 * 0.03, h0 = 0.024;
  const MinimumSpoutingVelocity u = bed.minimum_spouting_velocity(h0);
  const double w = bed.buoyant_weight(h0);
  EXPECT_NEAR(bed.pressure_drop(u.by_pressure_drop, h0) * a_in / w, 1.0, 1e-13);
  EXPECT_NEAR(bed.drag_force(u.by_drag_force, h0) / w, 1.0, 1e-13);
}

TEST(ConeFixedBed, ForceIdentityAndPressureProfile) {
  ConeFixedBedInputs in = paper_bed(60.0);
  in.voidage = {{0.0, 0.01, 0.03, 0.05}, {0.84, 0.86, 0.87, 0.89}};
  const ConeFixedBed bed(in);
  const double a_in = kPi * 0.03 * 0.03, h0 = 0.048;
  for (double u : {0.1, 0.5}) {
    const FixedBedForces f = bed.forces(u, h0);
    EXPECT_NEAR((f.pressure_drop * a_in - f.wall_pressure_force) / f.drag_force, 1.0, 1e-13);
    EXPECT_NEAR(bed.pressure_above(u, 0.0, h0) / f.pressure_drop, 1.0, 1e-14);
    EXPECT_EQ(bed.pressure_above(u, h0, h0), 0.0);
    double last = f.pressure_drop;
    for (double z : {0.005, 0.01, 0.02, 0.04, 0.047}) {
      const double p = bed.pressure_above(u, z, h0);
      EXPECT_LT(p, last);
      EXPECT_GT(p, 0.0);
      last = p;
    }
  }
}

TEST(ConeFixedBed, BedAboveTheConeLoadsOnlyTheInclinedWall) {
  // 90 deg: H_c = 3 cm; the bed reaches 4.8 cm, the last 1.8 cm in the cylinder.
  const ConeFixedBed bed(paper_bed(90.0));
  const double hc = 0.03, a_in = kPi * 0.03 * 0.03, a_top = kPi * 0.06 * 0.06;
  const FixedBedForces f = bed.forces(0.5, 0.048), fc = bed.forces(0.5, hc);
  EXPECT_NEAR((f.pressure_drop * a_in - f.wall_pressure_force) / f.drag_force, 1.0, 1e-13);
  // The cylinder part adds G_top (h0 - H_c) to Delta P and its pressure acts on the cone's
  // whole wall: F_wall grows by p_extra (A_top - A_in).
  const double extra = bed.pressure_gradient(0.5, 0.04) * (0.048 - hc);
  EXPECT_NEAR((f.pressure_drop - fc.pressure_drop) / extra, 1.0, 1e-12);
  EXPECT_NEAR((fc.wall_pressure_force - f.wall_pressure_force) / (extra * (a_top - a_in)), 1.0,
              1e-12);
}

TEST(ConeFixedBed, VoidageTableInterpolatesAndClamps) {
  const VoidageProfile v{{0.01, 0.02, 0.04}, {0.8, 0.9, 0.86}};
  EXPECT_EQ(v.at(0.0), 0.8);
  EXPECT_EQ(v.at(0.01), 0.8);
  EXPECT_NEAR(v.at(0.015), 0.85, 1e-15);
  EXPECT_NEAR(v.at(0.03), 0.88, 1e-15);
  EXPECT_EQ(v.at(0.04), 0.86);
  EXPECT_EQ(v.at(0.1), 0.86);
  EXPECT_EQ(VoidageProfile::uniform(0.7).at(0.3), 0.7);
}

TEST(ConeFixedBed, SwitchedBranchIsDenseBelowTheSwitchOnly) {
  ConeFixedBedInputs in = paper_bed(30.0);
  in.voidage = VoidageProfile::uniform(0.6);
  ConeFixedBedInputs sw = in;
  sw.branch = FixedBedDrag::switched;
  EXPECT_DOUBLE_EQ(ConeFixedBed(in).pressure_drop(0.01, 0.024),
                   ConeFixedBed(sw).pressure_drop(0.01, 0.024));
  // Above the switch, in a cylinder: Wen-Yu as Gidaspow's dilute branch writes it,
  // -eps dp/dz = xi eps_p (3/4) C_D eps rho u_i^2 / d eps^-2.65 with u_i = U/eps,
  // C_D = 24/(eps Re)(1 + 0.15 (eps Re)^0.687), Re = rho u_i phi d / mu.
  for (double eps : {0.87, 0.95}) {
    ConeFixedBedInputs cyl = paper_bed(0.0);
    cyl.branch = FixedBedDrag::switched;
    const double u = 0.3, ui = u / eps;
    cyl.voidage = VoidageProfile::uniform(eps);
    const double re_eps = eps * cyl.drag.density * ui * 0.82 * 58e-6 / cyl.drag.viscosity;
    const double cd = 24 / re_eps * (1 + 0.15 * std::pow(re_eps, 0.687));
    const double g = 0.25 * (1 - eps) * 0.75 * cd * eps * cyl.drag.density * ui * ui / 58e-6 *
                     std::pow(eps, -2.65) / eps;
    EXPECT_NEAR(ConeFixedBed(cyl).pressure_drop(u, 0.024) / (g * 0.024), 1.0, 1e-13);
    // The dense branch is within 0.5 % of it at 0.87 (the branches cross near there at
    // this slip) and half of it at 0.95 (Stokes limit: dense/dilute =
    // (150/18)(1 - eps) eps^1.65 / phi = 0.47).
    cyl.branch = FixedBedDrag::dense;
    const double ratio = ConeFixedBed(cyl).pressure_drop(u, 0.024) / (g * 0.024);
    if (eps > 0.9) {
      EXPECT_LT(ratio, 0.6);
    } else {
      EXPECT_NEAR(ratio, 1.0, 0.005);
    }
  }
  // A profile crossing the switch: still monotone in U, identity to round-off.
  sw.voidage = {{0.0, 0.048}, {0.75, 0.88}};
  const ConeFixedBed bed(sw);
  const FixedBedForces f = bed.forces(0.3, 0.048);
  EXPECT_NEAR((f.pressure_drop * kPi * 9e-4 - f.wall_pressure_force) / f.drag_force, 1.0, 1e-13);
  EXPECT_GT(bed.pressure_drop(0.31, 0.048), f.pressure_drop);
}

TEST(ConeFixedBed, BadInputNamesTheArgument) {
  auto with = [](auto edit) {
    ConeFixedBedInputs in = paper_bed(30.0);
    edit(in);
    return in;
  };
  expect_input_error_naming(
      [&] { ConeFixedBed b(with([](auto& in) { in.particle_diameter = 0; })); },
      "particle_diameter");
  expect_input_error_naming(
      [&] { ConeFixedBed b(with([](auto& in) { in.particle_density = 1.0; })); },
      "particle_density");
  expect_input_error_naming(
      [&] { ConeFixedBed b(with([](auto& in) { in.drag.shape_factor = 1.2; })); },
      "drag.shape_factor");
  expect_input_error_naming(
      [&] { ConeFixedBed b(with([](auto& in) { in.drag.drag_scale = -0.2; })); },
      "drag.drag_scale");
  expect_input_error_naming(
      [&] { ConeFixedBed b(with([](auto& in) { in.drag.viscosity = NAN; })); }, "drag.viscosity");
  expect_input_error_naming(
      [&] { ConeFixedBed b(with([](auto& in) { in.geometry.included_angle_deg = 180; })); },
      "geometry.included_angle_deg");
  expect_input_error_naming(
      [&] { ConeFixedBed b(with([](auto& in) { in.geometry.top_radius = 0.02; })); },
      "geometry.top_radius");
  expect_input_error_naming([&] { ConeFixedBed b(with([](auto& in) { in.gravity = 0; })); },
                            "gravity");
  expect_input_error_naming(
      [&] {
        ConeFixedBed b(with([](auto& in) { in.voidage = {{0.0, 0.02, 0.02}, {0.8, 0.8, 0.8}}; }));
      },
      "voidage.height[2]");
  expect_input_error_naming(
      [&] {
        ConeFixedBed b(with([](auto& in) { in.voidage = {{0.0, 0.02}, {0.8, 1.0}}; }));
      },
      "voidage.voidage[1]");
  expect_input_error_naming(
      [&] {
        ConeFixedBed b(with([](auto& in) { in.voidage = {{0.0, 0.02}, {0.8}}; }));
      },
      "voidage.height");
  const ConeFixedBed bed(paper_bed(30.0));
  expect_input_error_naming([&] { (void)bed.pressure_drop(0.3, 0.0); }, "h0");
  expect_input_error_naming([&] { (void)bed.pressure_drop(0.3, 1.0); }, "h0");
  expect_input_error_naming([&] { (void)bed.forces(-0.1, 0.02); }, "u_in");
  expect_input_error_naming([&] { (void)bed.pressure_above(0.3, 0.03, 0.02); }, "height z");
  expect_input_error_naming([&] { (void)bed.minimum_spouting_velocity(-1); }, "h0");
}
