// Inlet superficial-velocity schedules and the time averaging of a signal per level.
//
//  constant       one level u for ever (settling time and window still mark when to
//                 average)
//  stepped ramp   levels u_1 < ... < u_n up (fluidization branch) then the same levels
//                 back down (defluidization branch; the top level is held once, so the
//                 sequence is u_1 .. u_n, u_{n-1} .. u_1). Each level is held for a
//                 settling time followed by an averaging window; a signal (the bed
//                 pressure drop) sampled in the window is averaged into one point of the
//                 branch's curve (S2 §3.3: ramp 0 -> 0.7 m/s and back).
// Level k occupies [k T, (k + 1) T), T = settling + window.
#pragma once
#include <vector>

namespace fbvv::coupling {

enum class RampBranch { up, down };

class VelocitySchedule {
 public:
  static VelocitySchedule constant(double velocity, double settling_time, double window);
  /// Throws fbvv::InputError unless the levels are finite, >= 0 and strictly
  /// increasing, and settling_time >= 0, window > 0.
  static VelocitySchedule stepped_ramp(std::vector<double> levels_up, double settling_time,
                                       double window);

  int level_count() const { return static_cast<int>(sequence_.size()); }
  double level_velocity(int k) const { return sequence_[k]; }
  RampBranch level_branch(int k) const { return k < up_count_ ? RampBranch::up : RampBranch::down; }
  double level_duration() const { return settling_ + window_; }
  double total_duration() const { return level_count() * level_duration(); }
  /// Level at time t (the last one for t >= total_duration; constant: always 0).
  int level_at(double t) const;
  double velocity(double t) const { return sequence_[level_at(t)]; }
  /// True in the averaging window of the level at t (and never after the end).
  bool averaging(double t) const;

 private:
  VelocitySchedule(std::vector<double> seq, int up, double settling, double window, bool c);
  std::vector<double> sequence_;
  int up_count_;
  double settling_, window_;
  bool constant_;
};

/// Averages samples taken in the schedule's averaging windows, one mean per level.
class LevelAverager {
 public:
  explicit LevelAverager(const VelocitySchedule& schedule);
  /// Adds a sample at time t (ignored outside an averaging window).
  void add(double t, double value);
  int samples(int level) const { return count_[level]; }
  double mean(int level) const;  ///< NaN without samples
  /// Sample standard deviation within the level's window (NaN with fewer than 2 samples).
  double stddev(int level) const;
  /// (velocity, mean) of the levels of one branch, in schedule order; the top level of
  /// a ramp belongs to both branches.
  void branch(RampBranch b, std::vector<double>& velocity, std::vector<double>& mean) const;
  /// The same levels' standard deviations.
  std::vector<double> branch_stddev(RampBranch b) const;

 private:
  std::vector<int> branch_levels(RampBranch b) const;
  const VelocitySchedule* schedule_;
  std::vector<double> mean_, m2_;  ///< Welford's running mean and sum of squared deviations
  std::vector<int> count_;
};

}  // namespace fbvv::coupling
