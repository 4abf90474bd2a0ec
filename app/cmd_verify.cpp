// `fbvv verify`: runs the registered verification cases and writes their results.
#include <fmt/core.h>

#include <fnmatch.h>
#include <chrono>
#include <cmath>

#include "app/commands.hpp"
#include "common/error.hpp"
#include "fbvv/build_info.hpp"
#include "results/atomic_dir.hpp"
#include "results/results.hpp"
#include "verification/registry.hpp"

namespace fbvv::app {
namespace {

struct VerifyOptions {
  std::vector<std::string> only;
  std::string output = "out/results/verification";
  bool list = false;
};

bool selected(const std::string& id, const std::vector<std::string>& patterns) {
  if (patterns.empty()) return true;
  for (const auto& p : patterns)
    if (fnmatch(p.c_str(), id.c_str(), 0) == 0) return true;
  return false;
}

int run_verify(const VerifyOptions& o) {
  const auto& cases = verification::all_cases();
  if (o.list) {
    for (const auto& c : cases) fmt::print("{:<22} {}\n", c.id, c.title);
    return exit_ok;
  }
  std::vector<const verification::CaseInfo*> chosen;
  for (const auto& c : cases)
    if (selected(c.id, o.only)) chosen.push_back(&c);
  if (chosen.empty()) {
    std::string ids;
    for (const auto& c : cases) ids += " " + c.id;
    throw InputError("--only: no verification case matches; known cases:" + ids);
  }
  const std::filesystem::path root(o.output);
  int failed = 0;
  for (const auto* c : chosen) {
    const auto dir = root / c->id;
    const auto start = std::chrono::steady_clock::now();
    results::CaseResult r;
    try {
      r = c->run(verification::Context{dir});
    } catch (const results::Interrupted&) {
      throw;  // a signal stops the whole command, not just this case
    } catch (const std::exception& e) {
      // A case that throws has failed: record it so the report and the gate see it.
      r = results::CaseResult{};
      r.title = c->title;
      r.description = std::string("the case stopped with an error: ") + e.what();
      results::Metric m;
      m.name = "case_completed";
      m.value = 0;
      m.reference = 1;
      m.unit = "1";
      m.description = r.description;
      r.metrics.push_back(m);
      fmt::print(stderr, "fbvv verify: {}: {}\n", c->id, e.what());
    }
    r.suite = "verification";
    r.case_id = c->id;
    if (r.title.empty()) r.title = c->title;
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.provenance =
        results::current_provenance(results::sha256_hex(c->id + "@" + build_info::git_commit), 1);
    results::write_case_result(r, dir);
    print_case_result(r);
    if (r.verdict() == results::Verdict::fail) ++failed;
  }
  fmt::print("\nverification: {} of {} cases passed; results in {}\n", chosen.size() - failed,
             chosen.size(), root.string());
  return failed ? exit_failed : exit_ok;
}

}  // namespace

CommandBody register_verify(CLI::App& app) {
  auto opts = std::make_shared<VerifyOptions>();
  auto* sub = app.add_subcommand(
      "verify",
      "Run verification cases (solver vs closed forms and SUNDIALS/GSL references) and write "
      "their metrics, series and figure definitions. Exit 1 if any check fails.");
  sub->add_option("--only", opts->only,
                  "case ids or shell patterns (e.g. 'contact-*'); repeatable; default all")
      ->delimiter(',');
  sub->add_option("-o,--output", opts->output, "results folder (one subfolder per case)")
      ->capture_default_str();
  sub->add_flag("--list", opts->list, "list the cases and exit");
  return [opts] { return run_verify(*opts); };
}

}  // namespace fbvv::app
