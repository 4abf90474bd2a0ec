// cone-wall: a sphere on the inside wall of a cone frustum (solver/core/frustum_surface.hpp,
// the [cone] vessel's wall; issue "Conical spouted bed", item 2). The frustum's surface
// is straight along a meridian, so in the meridional plane of a particle the wall is its
// tangent plane; off that plane it curves with radius r(s)/cos(theta) (here >= 5.8 mm,
// 58 sphere radii).
//
// 1. Impacts in the meridional plane (Kuwagi shot, linear springs, no gravity): the same
//    impact on the tangent plane at the contact point (a plane wall, the geometry the
//    plane-wall cases verify) gives the same rebound. A point of the meridional plane is
//    as far from the cone as from that plane, so the two runs differ by round-off only:
//    tolerance 1e-9 relative on the rebound velocity and spin vectors. The rebounds also
//    meet the closed forms of contact-tangential within that case's 1 %: normal rebound
//    e v_n; in gross sliding the impulse J = mu (1 + e) m v_n, so v_t' = v_t - mu (1+e) v_n
//    and w' = 5 mu (1 + e) v_n / (2 R).
// 2. An impact sliding along the hoop direction leaves the meridional plane: the wall
//    curves under the sphere by the angle it slides during the contact (v_t t_c / r ~
//    2e-3 rad here). Against the closed forms within the plane-wall cases' 1 %, and the
//    difference from the tangent plane reported.
// 3. Rolling and sliding down a meridian under gravity (gamma = 120 deg: the wall is
//    inclined at alpha = 90 - theta = 30 deg). Closed forms of a solid sphere on an
//    incline: rolling without slip (mu >= (2/7) tan alpha) a = (5/7) g sin alpha;
//    sliding (mu < (2/7) tan alpha) a = g (sin alpha - mu cos alpha) and the spin grows as
//    dw/dt = 5 mu g cos alpha / (2 R); normal force N = m g cos alpha throughout. The
//    tangential spring starts from zero, so the rolling start has a short transient: the
//    plane-wall rolling case's 1 % tolerance on the distance and velocity after 40 ms,
//    and 1e-3 on N (its damped oscillation about m g cos alpha decays in a few contact
//    times). The sphere must stay in its meridional plane: azimuth drift <= 1e-9 rad.
// 4. Resting at an arbitrary azimuth (200 deg) with gravity along the wall's inward
//    normal: the static overlap m g / k_n and the contact point (centre - (R - delta) n on
//    the exact nearest point of the cone) after the dashpot has damped the approach;
//    tolerance 1e-6 relative (the residual oscillation after 400 contact times at e = 0.5
//    is below 1e-12).
#include <fmt/core.h>

#include <cmath>

#include "solver/core/constants.hpp"
#include "solver/sim/build_system.hpp"
#include "verification/common/binary_impact.hpp"
#include "verification/metric_helpers.hpp"
#include "verification/registry.hpp"

namespace fbvv::verification {
namespace {

using constants::pi;
constexpr double kR = 100e-6, kRho = 7800, kKn = 800;  // Kuwagi steel shot
constexpr double kConeRadius = 5e-3, kConeLength = 20e-3;

io::Material steel() {
  return {kRho, 8e10, 0.28};
}

io::ContactSettings linear(double mu, double e) {
  io::ContactSettings s;
  s.normal_stiffness = kKn;
  s.tangential_stiffness = 2.0 / 7.0 * kKn;
  s.restitution = e;
  s.tangential_restitution = 1.0;
  s.friction = mu;
  return s;
}

/// The test cone: axis +y through the origin, radius 5 mm at y = 0, half-angle theta.
struct TestCone {
  double theta;
  Vec3 radial(double phi) const { return {std::cos(phi), 0, std::sin(phi)}; }
  Vec3 hoop(double phi) const { return {-std::sin(phi), 0, std::cos(phi)}; }
  /// The inward normal at azimuth phi.
  Vec3 normal(double phi) const {
    return -std::cos(theta) * radial(phi) + std::sin(theta) * Vec3::UnitY();
  }
  /// Up the meridian, along the wall.
  Vec3 up(double phi) const {
    return std::sin(theta) * radial(phi) + std::cos(theta) * Vec3::UnitY();
  }
  Vec3 surface(double s, double phi) const {
    return (kConeRadius + s * std::tan(theta)) * radial(phi) + s * Vec3::UnitY();
  }
  io::WallSpec wall() const {
    io::WallSpec w;
    w.name = "cone";
    w.frustum =
        FrustumSurface{Vec3::Zero(), Vec3::UnitY(), kConeRadius, std::tan(theta), kConeLength};
    return w;
  }
};

io::WallSpec plane(const Vec3& point, const Vec3& normal) {
  io::WallSpec w;
  w.name = "tangent_plane";
  w.point = point;
  w.normal = normal;
  return w;
}

struct Rebound {
  Vec3 v, w;
};

Rebound impact(const io::ContactSettings& cs, const io::WallSpec& wall, const Vec3& start,
               const Vec3& velocity, double dt) {
  io::Case c = impact_case(cs, steel(), dt);
  c.walls.push_back(wall);
  c.particles.list.push_back({start, velocity, Vec3::Zero(), kR, false});
  const ImpactMeasurement m = run_binary_impact(c, 1.0);
  return {m.velocity_after[0], m.angular_velocity_after[0]};
}

double relative_difference(const Vec3& a, const Vec3& b, double scale) {
  return (a - b).norm() / scale;
}

results::CaseResult run(const Context&) {
  results::CaseResult r;
  r.title = "A sphere on the inside wall of a cone frustum";
  r.description =
      "Kuwagi steel shot (R = 100 um, k_n = 800 N/m) on a frustum of base radius 5 mm: "
      "impacts in the meridional plane against the same impact on the tangent plane and the "
      "closed forms; an impact sliding along the hoop; rolling and sliding down a 30 deg "
      "wall (gamma = 120 deg) against the incline closed forms; a sphere resting at azimuth "
      "200 deg.";
  const double m = 4.0 / 3.0 * pi * kR * kR * kR * kRho;
  const double t_n = pi * std::sqrt(m / kKn);
  const double dt = t_n / 200;
  const double g = 9.81;

  // 1-2. Impacts (half-angle 15 deg: the S2 vessel's default).
  {
    const TestCone cone{15.0 * pi / 180};
    const double phi = 0.7, s0 = 8e-3, vn = 0.2, e = 0.9, mu = 0.1;
    const Vec3 n = cone.normal(phi), contact = cone.surface(s0, phi);
    const Vec3 start = contact + (kR + 20.41 * vn * dt) * n;
    struct Shot {
      std::string tag;
      Vec3 tangent;
      double vt;
      double mu;
    };
    const std::vector<Shot> shots = {{"meridian_slide", cone.up(phi), 0.6, mu},
                                     {"meridian_stick", cone.up(phi), 0.1, INFINITY},
                                     {"hoop_slide", cone.hoop(phi), 0.6, mu}};
    for (const Shot& shot : shots) {
      const Vec3 v0 = -vn * n + shot.vt * shot.tangent;
      const io::ContactSettings cs = linear(shot.mu, e);
      const Rebound on_cone = impact(cs, cone.wall(), start, v0, dt);
      const Rebound on_plane = impact(cs, plane(contact, n), start, v0, dt);
      const double v_scale = v0.norm(), w_scale = v0.norm() / kR;
      const bool meridian = shot.tag.rfind("meridian", 0) == 0;
      const double dv = relative_difference(on_cone.v, on_plane.v, v_scale);
      const double dw = relative_difference(on_cone.w, on_plane.w, w_scale);
      if (meridian) {
        r.metrics.push_back(at_most("plane_difference_v_" + shot.tag, dv, 1e-9, "1",
                                    "|v'_cone - v'_plane| / |v0|: the tangent plane's rebound"));
        r.metrics.push_back(at_most("plane_difference_w_" + shot.tag, dw, 1e-9, "1",
                                    "|w'_cone - w'_plane| R / |v0|: the tangent plane's spin"));
      } else {
        r.metrics.push_back(info("plane_difference_v_" + shot.tag, dv, "1",
                                 "|v'_cone - v'_plane| / |v0| (the wall curves under the sphere)"));
      }
      // The normal rebound: e v_n (along the normal of the contact point).
      r.metrics.push_back(within_rel("rebound_normal_" + shot.tag, on_cone.v.dot(n), e * vn, 1e-2,
                                     "m/s", "normal rebound velocity vs e v_n (1 %)"));
      if (std::isfinite(shot.mu)) {
        // Gross sliding: J = mu (1 + e) m v_n against the motion; v_t' = v_t - J/m.
        const double vt_exact = shot.vt - shot.mu * (1 + e) * vn;
        const double spin_exact = 2.5 * shot.mu * (1 + e) * vn / kR;
        r.metrics.push_back(within_rel("rebound_tangential_" + shot.tag,
                                       on_cone.v.dot(shot.tangent), vt_exact, 1e-2, "m/s",
                                       "tangential rebound vs v_t - mu (1+e) v_n (1 %)"));
        r.metrics.push_back(within_rel("rebound_spin_" + shot.tag, on_cone.w.norm(), spin_exact,
                                       1e-2, "rad/s", "spin vs 5 mu (1+e) v_n / (2 R) (1 %)"));
      }
    }
  }

  // 3. Rolling and sliding down a 30 deg wall.
  const TestCone wide{60.0 * pi / 180};
  const double alpha = pi / 2 - wide.theta;
  for (const bool rolling : {true, false}) {
    const double mu = rolling ? 0.5 : 0.05;  // (2/7) tan 30 deg = 0.165
    const double phi = pi / 6, s0 = 10e-3;
    const Vec3 n = wide.normal(phi), down = -wide.up(phi);
    const double delta0 = m * g * std::cos(alpha) / kKn;
    io::Case c = impact_case(linear(mu, 0.5), steel(), t_n / 100);
    c.simulation.gravity = Vec3(0, -g, 0);
    c.walls.push_back(wide.wall());
    c.particles.list.push_back(
        {wide.surface(s0, phi) + (kR - delta0) * n, Vec3::Zero(), Vec3::Zero(), kR, false});
    dem::DemSystem sys = sim::build_dem_system(c);
    const auto& p = sys.particles();
    const Vec3 x0 = p.position[0];
    const double t_end = 0.04;
    const auto steps = static_cast<std::size_t>(std::llround(t_end / c.simulation.time_step));
    double normal_sum = 0, max_azimuth_drift = 0;
    std::size_t normal_count = 0;
    for (std::size_t k = 0; k < steps; ++k) {
      sys.step();
      if (sys.time() > 0.01) {  // past the start-up transient
        normal_sum += sys.wall_load(0).dot(n);
        ++normal_count;
      }
      const Vec3 q = p.position[0];
      max_azimuth_drift = std::max(max_azimuth_drift, std::abs(std::atan2(q.z(), q.x()) - phi));
    }
    const double t = sys.time();
    const double a =
        rolling ? 5.0 / 7.0 * g * std::sin(alpha) : g * (std::sin(alpha) - mu * std::cos(alpha));
    const std::string tag = rolling ? "rolling" : "sliding";
    r.metrics.push_back(within_rel(tag + "_distance", (p.position[0] - x0).dot(down),
                                   0.5 * a * t * t, 1e-2, "m",
                                   rolling ? "distance down the wall vs (5/14) g sin(alpha) t^2"
                                           : "distance vs (g/2)(sin alpha - mu cos alpha) t^2"));
    r.metrics.push_back(within_rel(tag + "_velocity", p.velocity[0].dot(down), a * t, 1e-2, "m/s",
                                   "velocity down the wall vs the closed form (1 %)"));
    if (!rolling)
      r.metrics.push_back(within_rel("sliding_spin", p.angular_velocity[0].norm(),
                                     2.5 * mu * g * std::cos(alpha) * t / kR, 1e-2, "rad/s",
                                     "spin vs 5 mu g cos(alpha) t / (2 R) (1 %)"));
    r.metrics.push_back(within_rel(
        tag + "_normal_force", normal_sum / static_cast<double>(normal_count),
        m * g * std::cos(alpha), 1e-3, "N", "mean normal force (10-40 ms) vs m g cos(alpha)"));
    r.metrics.push_back(at_most(tag + "_azimuth_drift", max_azimuth_drift, 1e-9, "rad",
                                "the sphere stays in its meridional plane"));
  }

  // 4. Resting at azimuth 200 deg, gravity along the inward normal.
  {
    const TestCone cone{15.0 * pi / 180};
    const double phi = 200.0 * pi / 180, s0 = 5e-3;
    const Vec3 n = cone.normal(phi);
    io::Case c = impact_case(linear(0.5, 0.5), steel(), t_n / 100);
    c.simulation.gravity = -g * n;
    c.walls.push_back(cone.wall());
    c.particles.list.push_back(
        {cone.surface(s0, phi) + 1.02 * kR * n, Vec3::Zero(), Vec3::Zero(), kR, false});
    dem::DemSystem sys = sim::build_dem_system(c);
    sys.advance(static_cast<std::size_t>(400 * 100));  // 400 contact times
    const auto& p = sys.particles();
    const double delta = m * g / kKn;
    const Vec3 expected = cone.surface(s0, phi) + (kR - delta) * n;
    r.metrics.push_back(within_rel("resting_normal_force", sys.wall_load(0).dot(n), m * g, 1e-6,
                                   "N", "static wall force vs m g"));
    r.metrics.push_back(within_rel("resting_overlap",
                                   kR - sys.walls().walls[0].distance(p.position[0], sys.time()),
                                   delta, 1e-6, "m", "static overlap vs m g / k_n"));
    r.metrics.push_back(at_most("resting_position_error", (p.position[0] - expected).norm() / kR,
                                1e-6, "1",
                                "|x - (contact point + (R - delta) n)| / R: the nearest point"));
  }
  return r;
}

FBVV_VERIFICATION_CASE("cone-wall", "A sphere on the inside wall of a cone frustum", run);

}  // namespace
}  // namespace fbvv::verification
