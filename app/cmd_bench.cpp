// `fbvv bench`: DEM throughput on the named benchmark cases (bench/bench_cases.hpp):
// particle-steps per second, neighbour-list rebuilds, contacts per particle, memory,
// with 1 and 2 threads. Results are written as info metrics (suite "bench") so the
// report shows them; nothing here is a pass/fail check.
#include <fmt/core.h>
#include <fnmatch.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <fstream>

#include "app/commands.hpp"
#include "bench/bench_cases.hpp"
#include "results/results.hpp"
#include "solver/core/error.hpp"

namespace fbvv::app {
namespace {

struct BenchOptions {
  std::vector<std::string> only;
  std::vector<int> threads{1, 2};
  std::size_t steps = 0;
  std::string output = "out/results/bench";
  bool list = false;
};

/// Resident set size now [bytes] (from /proc/self/statm).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

double peak_resident_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

results::Metric info(std::string name, double value, std::string unit, std::string d) {
  results::Metric m;
  m.name = std::move(name);
  m.value = value;
  m.unit = std::move(unit);
  m.comparison = results::Comparison::info;
  m.description = std::move(d);
  return m;
}

int run_bench(const BenchOptions& o) {
  const auto cases = bench::all_bench_cases();
  if (o.list) {
    for (const auto& c : cases) fmt::print("{:<18} {}\n", c.name, c.description);
    return exit_ok;
  }
  for (int t : o.threads)
    if (t < 1) throw InputError("--threads: thread counts must be >= 1");
  std::vector<const bench::BenchCase*> chosen;
  for (const auto& c : cases) {
    bool take = o.only.empty();
    for (const auto& p : o.only) take = take || fnmatch(p.c_str(), c.name.c_str(), 0) == 0;
    if (take) chosen.push_back(&c);
  }
  if (chosen.empty()) throw InputError("--case: no benchmark case matches (see fbvv bench --list)");

  results::Series scaling{"scaling", {"particles [1]", "threads [1]", "ns_per_particle_step [ns]"}, {}};
  fmt::print("{:<18} {:>7} {:>3} {:>9} {:>14} {:>9} {:>9} {:>11} {:>9}\n", "case", "N", "thr",
             "steps", "p-steps/s", "ns/p-step", "rebuilds", "contacts/p", "B/p");
  for (const auto* c : chosen) {
    results::CaseResult r;
    r.suite = "bench";
    r.case_id = c->name;
    r.title = "Benchmark " + c->name;
    r.description = c->description;
    for (int threads : o.threads) {
      const double rss0 = resident_bytes();
      dem::DemSystem sys = bench::prepare_bench_system(*c, threads);
      const double rss1 = resident_bytes();
      const std::size_t steps = o.steps ? o.steps : c->steps;
      const std::size_t n = sys.particles().size();
      const std::size_t rebuilds0 = sys.neighbors().rebuild_count();
      const auto t0 = std::chrono::steady_clock::now();
      sys.advance(steps);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = static_cast<double>(n) * steps / wall;
      const double rebuilds = static_cast<double>(sys.neighbors().rebuild_count() - rebuilds0);
      const double contacts = static_cast<double>(sys.contact_count()) / n;
      const double bytes = std::max(0.0, rss1 - rss0) / n;
      fmt::print("{:<18} {:>7} {:>3} {:>9} {:>14.4g} {:>9.1f} {:>9} {:>11.2f} {:>9.0f}\n", c->name, n,
                 threads, steps, rate, 1e9 / rate, rebuilds, contacts, bytes);
      std::fflush(stdout);
      const std::string t = fmt::format("_t{}", threads);
      r.metrics.push_back(info("particle_steps_per_s" + t, rate, "1/s", "particle-steps per second"));
      r.metrics.push_back(info("ns_per_particle_step" + t, 1e9 / rate, "ns", "cost per particle-step"));
      r.metrics.push_back(info("neighbor_rebuilds" + t, rebuilds, "1", "rebuilds in the timed steps"));
      r.metrics.push_back(info("contacts_per_particle" + t, contacts, "1", "touching contacts per particle"));
      r.metrics.push_back(info("bytes_per_particle" + t, bytes, "B", "resident memory of the system per particle"));
      r.metrics.push_back(info("particles", static_cast<double>(n), "1", "particles"));
      r.wall_time_s += wall;
      if (c->name.rfind("settled-3d", 0) == 0)
        scaling.rows.push_back({static_cast<double>(n), static_cast<double>(threads), 1e9 / rate});
    }
    // One `particles` metric per case.
    std::vector<results::Metric> unique;
    for (auto& m : r.metrics) {
      bool dup = false;
      for (auto& u : unique) dup = dup || u.name == m.name;
      if (!dup) unique.push_back(m);
    }
    r.metrics = unique;
    r.metrics.push_back(info("peak_resident_bytes", peak_resident_bytes(), "B", "process peak RSS so far"));
    r.provenance = results::current_provenance(results::sha256_hex(c->name), o.threads.back());
    results::write_case_result(r, std::filesystem::path(o.output) / c->name);
  }
  if (!scaling.rows.empty()) {
    results::CaseResult s;
    s.suite = "bench";
    s.case_id = "scaling-3d";
    s.title = "Cost per particle-step vs particle count (settled-3d)";
    s.description = "ns per particle-step for the 3D settled bed at 7k, 28k and 112k particles";
    double lo = INFINITY, hi = 0;
    for (const auto& row : scaling.rows)
      if (row[1] == 1) {
        lo = std::min(lo, row[2]);
        hi = std::max(hi, row[2]);
      }
    s.metrics.push_back(info("cost_spread_1thread", hi / lo - 1, "1",
                             "(max - min)/min of ns per particle-step over N, 1 thread"));
    s.series.push_back(scaling);
    s.plots.push_back({"scaling", "Cost per particle-step vs N (settled-3d)", "particles",
                       "ns per particle-step", true, false,
                       {{"scaling", "particles [1]", "ns_per_particle_step [ns]", "all runs", "points"}}});
    s.provenance = results::current_provenance(results::sha256_hex("scaling-3d"), o.threads.back());
    results::write_case_result(s, std::filesystem::path(o.output) / "scaling-3d");
  }
  fmt::print("results in {}\n", o.output);
  return exit_ok;
}

}  // namespace

CommandBody register_bench(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  auto* sub = app.add_subcommand(
      "bench",
      "DEM throughput on named benchmark cases (Kuwagi steel-shot beds): particle-steps per "
      "second, neighbour rebuilds, contacts per particle and memory, per thread count. "
      "Writes info metrics under -o for the report.");
  sub->add_option("--case", opts->only, "case names or shell patterns; repeatable; default all")
      ->delimiter(',');
  sub->add_option("--threads", opts->threads, "thread counts to run")->delimiter(',')->capture_default_str();
  sub->add_option("--steps", opts->steps, "timed steps (default: the case's own)");
  sub->add_option("-o,--output", opts->output, "results folder")->capture_default_str();
  sub->add_flag("--list", opts->list, "list the cases and exit");
  return [opts] { return run_bench(*opts); };
}

}  // namespace fbvv::app
