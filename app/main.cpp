// fbvv: the command line of the verification and validation harness.
#include <fmt/core.h>

#include <exception>
#include <map>
#include <string>

#include "app/commands.hpp"
#include "fbvv/build_info.hpp"
#include "solver/core/error.hpp"

int main(int argc, char** argv) {
  using namespace fbvv::app;
  CLI::App app{
      "fbvv — verification and validation harness for cohesive fluidized-bed CFD-DEM.\n"
      "Exit codes: 0 ok/accepted, 1 a check failed/rejected, 2 bad input or usage."};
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_bad_input;
  }
  try {
    for (auto& [sub, body] : bodies)
      if (sub->parsed()) return body();
  } catch (const fbvv::InputError& e) {
    fmt::print(stderr, "fbvv: error: {}\n", e.what());
    return exit_bad_input;
  } catch (const fbvv::NumericalError& e) {
    fmt::print(stderr, "fbvv: numerical failure: {}\n", e.what());
    return exit_failed;
  } catch (const std::exception& e) {
    fmt::print(stderr, "fbvv: internal error: {}\n", e.what());
    return exit_failed;
  }
  return exit_bad_input;
}
