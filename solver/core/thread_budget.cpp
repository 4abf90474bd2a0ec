// Thread budget of a run on a shared machine (see thread_budget.hpp).
#include "solver/core/thread_budget.hpp"

#include <omp.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fbvv {
namespace {

double seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int ThreadBudget::available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1, omp_get_num_procs());
}

ThreadBudget::ThreadBudget(int requested, bool adaptive, double interval_s)
    : adaptive_(adaptive), interval_(interval_s), cores_(available_cores()) {
  // 0: the OpenMP default (OMP_NUM_THREADS, else the cores), within this process's cores.
  requested_ = requested > 0 ? requested : std::min(omp_get_max_threads(), cores_);
  threads_ = requested_;
  omp_set_num_threads(threads_);
  if (adaptive_ && requested_ > 1) last_ = sample();
}

ThreadBudget::Sample ThreadBudget::sample() {
  Sample s;
  s.wall = seconds(CLOCK_MONOTONIC);
  s.own_cpu = seconds(CLOCK_PROCESS_CPUTIME_ID);
  std::FILE* f = std::fopen("/proc/stat", "r");
  if (f == nullptr) return s;
  unsigned long long v[10] = {};
  const int got = std::fscanf(f, "cpu %llu %llu %llu %llu %llu %llu %llu %llu %llu %llu", &v[0],
                              &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9]);
  std::fclose(f);
  if (got < 4) return s;
  // user nice system idle iowait irq softirq steal guest guest_nice; guest time is
  // already inside user, idle and iowait are the idle time.
  const unsigned long long idle = v[3] + (got > 4 ? v[4] : 0);
  unsigned long long total = 0;
  for (int k = 0; k < std::min(got, 8); ++k) total += v[k];
  s.total = total;
  s.busy = total - idle;
  s.valid = true;
  return s;
}

void ThreadBudget::apply(int threads) {
  if (threads == threads_) return;
  threads_ = threads;
  omp_set_num_threads(threads_);
}

int ThreadBudget::threads_for(int requested, int own_cores, double online, double machine_busy,
                              double own_busy) {
  const double others = std::max(0.0, machine_busy - own_busy);
  const double free = std::min(static_cast<double>(own_cores), online - others);
  return std::clamp(static_cast<int>(std::floor(free + 0.25)), 1, std::max(1, requested));
}

int ThreadBudget::update() {
  if (!adaptive_ || requested_ <= 1) return threads_;
  const double now = seconds(CLOCK_MONOTONIC);
  // The first look comes after 0.1 s (a run that starts on a busy machine should not
  // spend its first interval oversubscribed), later ones every interval.
  const double wait = measured_ ? interval_ : std::min(interval_, 0.1);
  if (now - last_.wall < wait) return threads_;
  measured_ = true;
  const Sample s = sample();
  if (s.valid && last_.valid && s.total > last_.total) {
    const double wall = s.wall - last_.wall;
    const double ticks = static_cast<double>(s.total - last_.total);
    // Busy cores of the whole machine, and of this process, over the interval.
    const double online = static_cast<double>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
    const double machine = online * static_cast<double>(s.busy - last_.busy) / ticks;
    const double own = wall > 0 ? (s.own_cpu - last_.own_cpu) / wall : 0.0;
    apply(threads_for(requested_, cores_, online, machine, own));
  }
  last_ = s;
  return threads_;
}

}  // namespace fbvv
