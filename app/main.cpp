// fbvv: the command line of the verification and validation harness.
#include <fmt/core.h>

#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/interrupt_cleanup.hpp"
#include "common/error.hpp"
#include "fbvv/build_info.hpp"
#include "solver/io/did_you_mean.hpp"

namespace {

/// The first argument that is not an option must name a subcommand: says which are
/// valid (CLI11 alone would only say "A subcommand is required").
bool check_subcommand_name(int argc, char** argv, const CLI::App& app) {
  std::vector<std::string> names;
  std::string list;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(sub->get_name());
    list += (list.empty() ? "" : ", ") + sub->get_name();
  }
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--") break;
    if (!a.empty() && a[0] == '-') continue;  // --help, --version
    for (const auto& n : names)
      if (a == n) return true;
    const auto near = fbvv::io::nearest_candidate(a, names);
    fmt::print(stderr,
               "fbvv: error: unknown subcommand '{}'{}; valid subcommands: {} (see fbvv --help)\n",
               a, near ? " (did you mean '" + *near + "'?)" : std::string(), list);
    return false;
  }
  if (argc == 1) {
    fmt::print(stderr, "fbvv: error: name a subcommand: {} (see fbvv --help)\n", list);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fbvv::app;
  install_interrupt_cleanup();
  CLI::App app{
      "fbvv — verification and validation harness for cohesive fluidized-bed CFD-DEM.\n"
      "Exit codes: 0 ok/accepted, 1 a check failed/rejected, 2 bad input or usage (also a\n"
      "problem with a path you gave); interrupted by SIGINT/SIGTERM: the staging folders\n"
      "are removed and the process ends by the signal (the shell reports 130/143)."};
  app.set_version_flag("--version", std::string("fbvv ") + fbvv::build_info::version + " (" +
                                        fbvv::build_info::git_commit + ")");
  app.require_subcommand(1);
  std::map<CLI::App*, CommandBody> bodies;
  auto add = [&](CommandBody (*reg)(CLI::App&)) {
    const auto before = app.get_subcommands({}).size();
    CommandBody body = reg(app);
    auto subs = app.get_subcommands({});
    if (subs.size() > before) bodies[subs.back()] = std::move(body);
  };
  add(register_run);
  add(register_verify);
  add(register_validate);
  add(register_report);
  add(register_gate);
  add(register_bench);

  if (!check_subcommand_name(argc, argv, app)) return exit_bad_input;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_bad_input;
  }
  try {
    for (auto& [sub, body] : bodies)
      if (sub->parsed()) {
        const int code = body();
        wait_if_interrupted();
        return code;
      }
  } catch (const fbvv::InputError& e) {
    wait_if_interrupted();
    fmt::print(stderr, "fbvv: error: {}\n", e.what());
    return exit_bad_input;
  } catch (const std::filesystem::filesystem_error& e) {
    wait_if_interrupted();
    // The paths fbvv works on are the user's: a filesystem failure is bad input.
    fmt::print(stderr, "fbvv: error: {}\n", e.what());
    return exit_bad_input;
  } catch (const fbvv::NumericalError& e) {
    wait_if_interrupted();
    fmt::print(stderr, "fbvv: numerical failure: {}\n", e.what());
    return exit_failed;
  } catch (const std::exception& e) {
    wait_if_interrupted();
    fmt::print(stderr, "fbvv: internal error: {}\n", e.what());
    return exit_failed;
  }
  return exit_bad_input;
}
