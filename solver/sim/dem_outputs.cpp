// Wall-force series and contact statistics of a run (see dem_outputs.hpp).
#include "solver/sim/dem_outputs.hpp"

#include <fmt/core.h>

#include "results/metric_builders.hpp"

namespace fbvv::sim {

WallForceTotals wall_force_totals(const dem::DemSystem& sys, std::size_t w, const Vec3& up) {
  const Vec3& on_particles = sys.wall_load(w);  // the wall's force on the particles
  const dem::Wall& wall = sys.walls().walls[w];
  WallForceTotals t;
  t.vertical = on_particles.dot(up);
  if (wall.frustum) {
    // A curved wall has no one normal: the sums of the contacts' normal forces and of
    // their tangential force magnitudes (|n x F_t|).
    const std::size_t n = sys.particles().size();
    for (const std::uint32_t i : sys.wall_candidates(w)) {
      if (i >= n) continue;
      const dem::PairForce& f = sys.wall_force(w, i);
      t.normal += f.normal_force;
      t.tangential += f.n_cross_ft.norm();
    }
    return t;
  }
  const Vec3& n = wall.normal;
  t.normal = on_particles.dot(n);
  t.tangential = (on_particles - t.normal * n).norm();
  return t;
}

DemOutputs::DemOutputs(const io::Case& c, const dem::DemSystem& sys)
    : statistics_on_(c.output.contact_statistics) {
  // Vertical: against gravity; without gravity, +y (the default gravity's axis).
  const double g = c.simulation.gravity.norm();
  if (g > 0) up_ = -c.simulation.gravity / g;
  wall_forces_.name = "wall_forces";
  wall_forces_.columns.push_back("t [s]");
  const auto& walls = sys.walls().walls;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const std::string label = walls[w].name.empty() ? fmt::format("wall_{}", w) : walls[w].name;
    wall_labels_.push_back(label);
    for (const char* part : {"normal", "tangential", "vertical"})
      wall_forces_.columns.push_back(fmt::format("{}_{} [N]", label, part));
  }
  after_step(sys);
}

void DemOutputs::record(const dem::DemSystem& sys) {
  if (wall_labels_.empty()) return;
  std::vector<double> row{sys.time()};
  for (std::size_t w = 0; w < wall_labels_.size(); ++w) {
    const WallForceTotals t = wall_force_totals(sys, w, up_);
    row.insert(row.end(), {t.normal, t.tangential, t.vertical});
  }
  wall_forces_.rows.push_back(std::move(row));
}

results::Series contact_series(const std::vector<dem::ContactRecord>& records) {
  results::Series s{
      "contacts",
      {"wall [1]", "a [1]", "b [1]", "t_start [s]", "duration [s]", "steps [1]", "peak_overlap [m]",
       "peak_normal_force [N]", "impact_normal_velocity [m/s]", "impact_tangential_velocity [m/s]",
       "impact_contact_point_tangential_velocity [m/s]", "impact_angular_velocity [rad/s]",
       "rebound_normal_velocity [m/s]", "rebound_tangential_velocity [m/s]",
       "rebound_contact_point_tangential_velocity [m/s]", "rebound_angular_velocity [rad/s]",
       "restitution [1]"},
      {}};
  const std::size_t n = std::min(records.size(), kMaxContactRows);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& r = records[k];
    s.rows.push_back({r.wall ? 1.0 : 0.0, static_cast<double>(r.a), static_cast<double>(r.b),
                      r.t_start, r.duration, static_cast<double>(r.steps), r.peak_overlap,
                      r.peak_normal_force, r.impact_normal_velocity, r.impact_tangential_velocity,
                      r.impact_contact_point_tangential_velocity, r.impact_angular_velocity,
                      r.rebound_normal_velocity, r.rebound_tangential_velocity,
                      r.rebound_contact_point_tangential_velocity, r.rebound_angular_velocity,
                      r.restitution()});
  }
  return s;
}

void DemOutputs::add_results(results::CaseResult& r) const {
  using results::info;
  if (!wall_labels_.empty()) {
    r.series.push_back(wall_forces_);
    results::Plot plot{"wall_forces",
                       "Normal force of the particles on each wall",
                       "t [s]",
                       "normal force [N]",
                       false,
                       false,
                       {}};
    for (const auto& label : wall_labels_)
      plot.lines.push_back({"wall_forces", "t [s]", label + "_normal [N]", label, "lines"});
    r.plots.push_back(std::move(plot));
  }
  if (!statistics_on_) return;
  const auto& done = statistics_.completed();
  r.metrics.push_back(info("contacts_completed",
                           static_cast<double>(done.size() + statistics_.not_recorded()), "1",
                           "contacts that started and ended during the run"));
  r.metrics.push_back(info("contacts_in_progress", static_cast<double>(statistics_.in_progress()),
                           "1",
                           "contacts still touching at end_time (not in the contacts series)"));
  r.metrics.push_back(info("contacts_touching_at_start",
                           static_cast<double>(statistics_.unobserved_starts()), "1",
                           "contacts touching at t = 0: start unknown, not recorded"));
  r.metrics.push_back(info("contacts_not_recorded", static_cast<double>(statistics_.not_recorded()),
                           "1", "completed contacts beyond the contacts series' row limit"));
  r.series.push_back(contact_series(done));
  if (done.empty()) return;
  const dem::ContactRecord& c = done.front();
  const std::string who = c.wall ? fmt::format("particle {} on wall {}", c.a, c.b)
                                 : fmt::format("particles {} and {}", c.a, c.b);
  auto first = [&](const char* name, double value, const char* unit, const char* what) {
    r.metrics.push_back(info(fmt::format("first_contact_{}", name), value, unit,
                             fmt::format("{} ({})", what, who)));
  };
  first("start_time", c.t_start, "s", "start of the first completed contact");
  first("duration", c.duration, "s", "duration of the first completed contact");
  first("peak_overlap", c.peak_overlap, "m", "peak overlap of the first completed contact");
  first("peak_normal_force", c.peak_normal_force, "N",
        "peak normal force of the first completed contact");
  first("impact_normal_velocity", c.impact_normal_velocity, "m/s",
        "approach speed of the first completed contact");
  first("impact_tangential_velocity", c.impact_tangential_velocity, "m/s",
        "tangential impact velocity of the first completed contact");
  first("rebound_normal_velocity", c.rebound_normal_velocity, "m/s",
        "separation speed of the first completed contact");
  first("rebound_tangential_velocity", c.rebound_tangential_velocity, "m/s",
        "tangential rebound velocity (along the impact's) of the first completed contact");
  first("rebound_contact_point_tangential_velocity", c.rebound_contact_point_tangential_velocity,
        "m/s", "contact-point tangential rebound velocity of the first completed contact");
  first("rebound_angular_velocity", c.rebound_angular_velocity, "rad/s",
        "rebound spin w.(n x t) of the first completed contact");
  first("restitution", c.restitution(), "1",
        "normal restitution (rebound / impact normal velocity) of the first completed contact");
}

}  // namespace fbvv::sim
