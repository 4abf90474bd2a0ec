// A progress line for long runs: fraction done, rate and ETA, on stderr at most
// every `interval` seconds (rewritten in place on a terminal, one line per report
// otherwise, so logs stay readable).
#pragma once
#include <chrono>
#include <string>

namespace fbvv::sim {

class ProgressLine {
 public:
  ProgressLine(std::string label, double total, std::string unit, double interval_s = 2.0);
  /// Reports `done` (in the same unit as total); prints when the interval has passed.
  void update(double done, const std::string& extra = "");
  /// Prints the final line (always) and a newline.
  void finish(const std::string& extra = "");
  /// Ends the line at `done` after a failure ("stopped", no ETA).
  void stop(double done);
  double elapsed_s() const;

 private:
  void print(double done, const std::string& extra, bool final);
  std::string label_, unit_;
  double total_;
  double interval_s_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
  double last_done_ = 0;
};

/// "1:02:03" / "4:05" style duration.
std::string format_duration(double seconds);

}  // namespace fbvv::sim
