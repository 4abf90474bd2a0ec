// How many OpenMP threads a run uses while it runs: at most the number it was given
// (simulation.threads / --threads; 0 = every core this process may run on), and
// fewer while other programs keep the machine's cores busy. A thread that waits at a
// barrier for a partner the kernel has not scheduled costs a time slice per barrier,
// and a DEM step has several: on a loaded machine two threads run many times slower
// than one. Results do not depend on the thread count (the force loop gathers in a
// fixed order), so the budget may change at any step.
//
// The measure: over the last interval, the cores the other programs kept busy =
// (busy time of all cores, /proc/stat) - (this process's CPU time); the threads =
// the cores left (of those this process may use), rounded, within [1, requested]. Read at most
// every `interval` seconds of wall time, the first after 0.1 s (a read costs ~20 us).
#pragma once
#include <cstdint>

namespace fbvv {

class ThreadBudget {
 public:
  /// requested: the most threads to use (0: the cores this process may run on);
  /// adaptive = false keeps `requested` fixed (benchmarks).
  explicit ThreadBudget(int requested, bool adaptive = true, double interval_s = 0.5);

  /// The threads to use now: re-measures when the interval has passed and sets the
  /// OpenMP default (omp_set_num_threads) when the answer changes.
  int update();
  int threads() const { return threads_; }
  int requested() const { return requested_; }

  /// Cores this process may run on (sched_getaffinity; at least 1).
  static int available_cores();

  /// The decision: `own_cores` this process may use of `online` cores on the machine,
  /// `machine_busy` cores busy in all and `own_busy` of them this process's over the
  /// last interval; the threads to use, within [1, requested].
  static int threads_for(int requested, int own_cores, double online, double machine_busy,
                         double own_busy);

 private:
  struct Sample {
    double wall = 0;          ///< [s]
    double own_cpu = 0;       ///< this process's CPU time [s]
    std::uint64_t busy = 0;   ///< all cores' busy ticks
    std::uint64_t total = 0;  ///< all cores' ticks
    bool valid = false;
  };
  static Sample sample();
  void apply(int threads);

  int requested_ = 1;
  bool adaptive_ = true;
  double interval_ = 0.5;
  int cores_ = 1;
  int threads_ = 1;
  Sample last_;
  bool measured_ = false;  ///< the first look (after 0.1 s) was taken
};

}  // namespace fbvv
