// The fbvv subcommands. Each register_* adds a CLI11 subcommand with its options
// and returns a callback slot; main() runs the chosen one and maps exceptions to
// exit codes: 0 ok/accepted, 1 a check failed/rejected, 2 bad input or usage.
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

#include "results/results.hpp"

namespace fbvv::app {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failed = 1;
inline constexpr int exit_bad_input = 2;

/// A subcommand's body: returns its exit code; throws fbvv::InputError for bad input.
using CommandBody = std::function<int()>;

CommandBody register_run(CLI::App& app);
CommandBody register_verify(CLI::App& app);
CommandBody register_report(CLI::App& app);
CommandBody register_gate(CLI::App& app);
CommandBody register_bench(CLI::App& app);
CommandBody register_validate(CLI::App& app);

/// Prints a case result's verdict and metric table (value, unit, reference, tolerance).
void print_case_result(const results::CaseResult& r);

}  // namespace fbvv::app
