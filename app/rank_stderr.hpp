// The rank prefix on every line a rank writes to stderr under `mpirun -np N` (N > 1):
// the campaign's lines and each run's own progress line ("[rank 1/2] fbvv run ...").
// Standard error (fd 2) is redirected into a pipe whose lines a thread copies to the
// original stderr with the prefix (a line already carrying it is copied as it is); the
// destructor, or the interrupt cleanup before it ends the process, forwards what is left
// and puts the original stderr back.
#pragma once
#include <mutex>
#include <string>
#include <thread>

namespace fbvv::app {

class RankPrefixedStderr {
 public:
  explicit RankPrefixedStderr(std::string prefix);
  ~RankPrefixedStderr();
  RankPrefixedStderr(const RankPrefixedStderr&) = delete;
  RankPrefixedStderr& operator=(const RankPrefixedStderr&) = delete;
  /// Forwards what was written so far and restores stderr (idempotent, any thread).
  void stop() noexcept;

 private:
  void pump() noexcept;
  std::string prefix_;
  int original_ = -1, read_end_ = -1;
  std::thread pump_;
  std::once_flag stopped_;
};

/// stop() of the active RankPrefixedStderr, if any (the interrupt cleanup's last step
/// before it ends the process, so its line is not lost in the pipe).
void stop_rank_prefixed_stderr() noexcept;

}  // namespace fbvv::app
