// The work queue that shares a campaign tier's runs among processes (docs/validation.md
// "Across cores and machines"): each process asks for one run at a time and runs it;
// when none is left it says so, and the one process that analyses waits until every
// process has finished before it runs the analysis. The serial queue (one process)
// hands out every run in campaign order; the MPI queue (app/mpi_run_queue.hpp) asks
// rank 0's dispatcher, whose bookkeeping is RunDispatcher below (no MPI in it, so it is
// unit-tested without mpirun).
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fbvv::validation {

/// What run_campaign asks of the processes sharing a tier.
class RunQueue {
 public:
  virtual ~RunQueue() = default;
  /// The index (0 .. count-1, into the tier's selected runs, in campaign order) of the
  /// next run this process runs, or nullopt when none is left for it. Every process
  /// passes the same count; each index is handed out once across all processes.
  virtual std::optional<std::size_t> next(std::size_t count) = 0;
  /// Called once this process's next() returned nullopt: waits (without spinning a core)
  /// until every process has finished its runs; true for the one process that then
  /// decides whether the tier is complete and runs the analysis.
  virtual bool wait_for_all() = 0;
  /// Prefix of this process's progress lines ("[rank 1/2] "; empty for one process).
  virtual std::string log_prefix() const { return {}; }
};

/// One process: every run in order, and this process analyses.
class SerialRunQueue final : public RunQueue {
 public:
  std::optional<std::size_t> next(std::size_t count) override;
  bool wait_for_all() override { return true; }

 private:
  std::size_t next_ = 0;
};

/// Rank 0's bookkeeping of a shared queue of `count` runs among `ranks` processes
/// (rank 0 included): hands out each index once, in order; a rank that asks when none
/// is left, or that reports a failure, has finished. After a failure no further run
/// is handed out (as a serial campaign stops at its first failing run); runs under way
/// finish. Not thread-safe: the caller serialises (MpiRunQueue holds a mutex).
class RunDispatcher {
 public:
  explicit RunDispatcher(int ranks);
  /// The next index for `rank`, or nullopt (the rank has then finished). If two ranks
  /// disagree on the number of runs (they were given different arguments), nothing more
  /// is handed out and error() says so.
  std::optional<std::size_t> next(int rank, std::size_t count);
  /// `rank` stopped on an error (or before it asked for a run): it has finished, and
  /// no further run is handed out.
  void failed(int rank);
  /// Every rank has finished (asked when none was left, or failed).
  bool all_finished() const;
  /// Every rank but rank 0 has finished: rank 0's dispatcher thread can stop serving.
  bool others_finished() const;
  bool finished(int rank) const { return finished_.at(static_cast<std::size_t>(rank)); }
  bool stopped() const { return stopped_; }
  /// Non-empty when the ranks disagreed on the number of runs.
  const std::string& error() const { return error_; }
  /// Which rank ran each handed-out index, in order handed out (for tests and logs).
  const std::vector<int>& owners() const { return owners_; }

 private:
  std::vector<bool> finished_;
  std::optional<std::size_t> count_;
  std::size_t next_ = 0;
  bool stopped_ = false;
  std::string error_;
  std::vector<int> owners_;
};

}  // namespace fbvv::validation
