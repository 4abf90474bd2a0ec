// Velocity schedules and per-level averaging (velocity_schedule.hpp).
#include "solver/coupling/velocity_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace fbvv::coupling {

VelocitySchedule::VelocitySchedule(std::vector<double> seq, int up, double settling, double window,
                                   bool c)
    : sequence_(std::move(seq)), up_count_(up), settling_(settling), window_(window), constant_(c) {
  if (!(settling >= 0) || !std::isfinite(settling))
    throw InputError("velocity schedule: settling_time must be finite and >= 0 [s]");
  if (!(window > 0) || !std::isfinite(window))
    throw InputError("velocity schedule: averaging window must be finite and > 0 [s]");
  for (double u : sequence_)
    if (!std::isfinite(u) || u < 0)
      throw InputError("velocity schedule: velocities must be finite and >= 0 [m/s]");
}

VelocitySchedule VelocitySchedule::constant(double velocity, double settling_time, double window) {
  return VelocitySchedule({velocity}, 1, settling_time, window, true);
}

VelocitySchedule VelocitySchedule::stepped_ramp(std::vector<double> up, double settling_time,
                                                double window) {
  if (up.size() < 2) throw InputError("velocity schedule: a ramp needs at least 2 levels");
  for (std::size_t k = 1; k < up.size(); ++k)
    if (!(up[k] > up[k - 1]))
      throw InputError("velocity schedule: ramp levels must be strictly increasing");
  std::vector<double> seq = up;
  for (int k = static_cast<int>(up.size()) - 2; k >= 0; --k) seq.push_back(up[k]);
  return VelocitySchedule(std::move(seq), static_cast<int>(up.size()), settling_time, window,
                          false);
}

int VelocitySchedule::level_at(double t) const {
  if (constant_ || t <= 0) return 0;
  const int k = static_cast<int>(std::floor(t / level_duration()));
  return std::min(k, level_count() - 1);
}

bool VelocitySchedule::averaging(double t) const {
  if (t < 0) return false;
  if (constant_) return t >= settling_;
  if (t >= total_duration()) return false;
  const double in_level = t - level_at(t) * level_duration();
  return in_level >= settling_;
}

LevelAverager::LevelAverager(const VelocitySchedule& s)
    : schedule_(&s),
      mean_(s.level_count(), 0.0),
      m2_(s.level_count(), 0.0),
      count_(s.level_count(), 0) {}

void LevelAverager::add(double t, double value) {
  if (!schedule_->averaging(t)) return;
  const int k = schedule_->level_at(t);
  ++count_[k];
  const double d = value - mean_[k];
  mean_[k] += d / count_[k];
  m2_[k] += d * (value - mean_[k]);
}

double LevelAverager::mean(int k) const {
  return count_[k] > 0 ? mean_[k] : std::numeric_limits<double>::quiet_NaN();
}

double LevelAverager::stddev(int k) const {
  return count_[k] > 1 ? std::sqrt(m2_[k] / (count_[k] - 1))
                       : std::numeric_limits<double>::quiet_NaN();
}

std::vector<int> LevelAverager::branch_levels(RampBranch b) const {
  std::vector<int> out;
  for (int k = 0; k < schedule_->level_count(); ++k)
    // The top level ends the up branch and starts the down branch: both carry it.
    if (schedule_->level_branch(k) == b ||
        (b == RampBranch::down && k + 1 < schedule_->level_count() &&
         schedule_->level_branch(k + 1) == RampBranch::down &&
         schedule_->level_branch(k) == RampBranch::up))
      out.push_back(k);
  return out;
}

void LevelAverager::branch(RampBranch b, std::vector<double>& velocity,
                           std::vector<double>& mean_out) const {
  velocity.clear();
  mean_out.clear();
  for (int k : branch_levels(b)) {
    velocity.push_back(schedule_->level_velocity(k));
    mean_out.push_back(mean(k));
  }
}

std::vector<double> LevelAverager::branch_stddev(RampBranch b) const {
  std::vector<double> out;
  for (int k : branch_levels(b)) out.push_back(stddev(k));
  return out;
}

}  // namespace fbvv::coupling
