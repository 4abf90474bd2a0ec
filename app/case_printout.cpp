// The metric table of one case result on stdout (fbvv verify, fbvv validate).
#include <fmt/core.h>

#include <cmath>

#include "app/commands.hpp"

namespace fbvv::app {
namespace {

std::string format_value(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : fmt::format("{}", v);
}

}  // namespace

void print_case_result(const results::CaseResult& r) {
  fmt::print("== {} — {}: {} ({:.2f} s)\n", r.case_id, r.title, results::to_string(r.verdict()),
             r.wall_time_s);
  for (const auto& m : r.metrics) {
    const std::string ref = m.reference ? format_value(*m.reference) : "-";
    fmt::print("   {:<5} {:<42} {:>13} {:<6} ref {:>13} tol {}\n", results::to_string(m.verdict()),
               m.name, format_value(m.value), m.unit, ref,
               m.comparison == results::Comparison::info ? "-" : format_value(m.allowed()));
  }
}

}  // namespace fbvv::app
