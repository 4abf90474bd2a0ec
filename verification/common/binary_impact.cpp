// Binary collision harness (see binary_impact.hpp).
#include "verification/common/binary_impact.hpp"

#include <cmath>

#include "common/error.hpp"
#include "solver/dem/impact_interpolation.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/build_system.hpp"

namespace fbvv::verification {

io::Case impact_case(const io::ContactSettings& contact, const io::Material& material, double dt) {
  io::Case c;
  c.name = "binary-impact";
  c.simulation.dimension = 3;
  c.simulation.time_step = dt;
  c.simulation.end_time = 1.0;
  c.simulation.gravity = Vec3::Zero();
  c.domain.min = Vec3(-1, -1, -1);
  c.domain.max = Vec3(1, 1, 1);
  c.contact = contact;
  c.material = material;
  return c;
}

namespace {
struct StepState {
  double t = 0;
  double overlap = 0;
  double overlap_rate = 0;  // d(overlap)/dt
  double normal_force = 0;
  Vec3 v[2], w[2], a[2], alpha[2];
};
}  // namespace

ImpactMeasurement run_binary_impact(const io::Case& c, double max_time) {
  dem::DemSystem sys = sim::build_dem_system(c);
  const auto& p = sys.particles();
  const bool with_wall = p.size() == 1;
  if (with_wall && sys.walls().walls.empty())
    throw InputError("binary impact: one particle needs a wall");
  const std::size_t n_bodies = with_wall ? 1 : 2;

  auto observe = [&]() {
    StepState s;
    s.t = sys.time();
    if (with_wall) {
      const auto& w = sys.walls().walls[0];
      const WallPoint at = w.nearest(p.position[0], s.t);
      s.overlap = p.radius[0] - at.distance;
      s.overlap_rate = -(p.velocity[0] - w.velocity).dot(at.normal);
      s.normal_force = sys.wall_force(0, 0).normal_force;
    } else {
      const Vec3 d = sys.settings().box.separation(p.position[0], p.position[1]);
      const Vec3 n = d.normalized();
      s.overlap = p.radius[0] + p.radius[1] - d.norm();
      s.overlap_rate = (p.velocity[0] - p.velocity[1]).dot(n);
      s.normal_force = sys.neighbors().pair_count() > 0 ? sys.pair_force(0).normal_force : 0.0;
    }
    for (std::size_t b = 0; b < n_bodies; ++b) {
      s.v[b] = p.velocity[b];
      s.w[b] = p.angular_velocity[b];
      s.a[b] = p.force[b] * p.inverse_mass[b];
      s.alpha[b] = p.torque[b] * p.inverse_inertia[b];
    }
    return s;
  };

  ImpactMeasurement m;
  const double dt = c.simulation.time_step;
  StepState prev = observe(), prev2 = prev;
  bool started = false;
  std::size_t peak_index = 0;
  std::vector<double> overlaps;
  while (sys.time() < max_time) {
    sys.step();
    const StepState cur = observe();
    if (!started && cur.overlap > 0) {
      started = true;
      // Free flight before contact: gap linear in time.
      m.t_start = dem::contact_start_time(prev.t, prev.overlap, cur.overlap, dt);
    }
    if (started) {
      if (cur.overlap > 0) {
        ++m.steps_in_contact;
        overlaps.push_back(cur.overlap);
        if (cur.overlap >= overlaps[peak_index]) peak_index = overlaps.size() - 1;
        m.max_normal_force = std::max(m.max_normal_force, cur.normal_force);
        m.samples.push_back({cur.t - m.t_start, cur.overlap, cur.normal_force});
      } else {
        // Separation between prev (touching) and cur: continue the overlap from prev.
        const double s = dem::separation_offset(prev2.overlap, prev.overlap, prev.overlap_rate, dt,
                                                m.steps_in_contact);
        m.t_end = prev.t + s;
        for (std::size_t b = 0; b < n_bodies; ++b) {
          m.velocity_after[b] = prev.v[b] + s * prev.a[b];
          m.angular_velocity_after[b] = prev.w[b] + s * prev.alpha[b];
        }
        m.separated = true;
        m.samples.push_back({m.t_end - m.t_start, 0.0, 0.0});
        break;
      }
    }
    prev2 = prev;
    prev = cur;
  }
  if (!overlaps.empty()) {
    m.max_overlap = overlaps[peak_index];
    if (peak_index > 0 && peak_index + 1 < overlaps.size())  // parabola through the peak
      m.max_overlap = dem::parabolic_peak(overlaps[peak_index - 1], overlaps[peak_index],
                                          overlaps[peak_index + 1]);
  }
  return m;
}

double observed_order(const std::vector<double>& h, const std::vector<double>& err) {
  const std::size_t n = h.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = std::log(h[k]), y = std::log(err[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace fbvv::verification
