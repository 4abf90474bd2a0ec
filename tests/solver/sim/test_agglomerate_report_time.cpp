// Unit tests: output.agglomerate_report_time (solver/sim/run_case.cpp): the final
// agglomerate report (distributions, bed snapshot) is taken at the first output at or
// after the report time, not at end_time; without the key, at end_time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"
#include "solver/io/case_file.hpp"
#include "solver/sim/run_case.hpp"

namespace fbvv::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Two shots falling onto a floor; agglomerate analysis on, outputs every 1 ms.
const std::string kCase = R"(name = "report-time"
[simulation]
dimension = 2
time_step = 1e-6
end_time = 4e-3
output_interval = 1e-3
gravity = [0.0, -9.81]
[domain]
min = [0.0, 0.0]
max = [0.01, 0.01]
[[walls]]
name = "floor"
point = [0.0, 0.0]
normal = [0.0, 1.0]
[material]
density = 7800.0
[contact]
normal_stiffness = 800.0
restitution = 0.9
friction = inf
[[particles.list]]
position = [0.003, 0.003]
diameter = 2e-4
[[particles.list]]
position = [0.006, 0.004]
diameter = 2e-4
[output]
agglomerates = true
)";

const results::Plot* plot(const results::CaseResult& r, const std::string& name) {
  for (const auto& p : r.plots)
    if (p.name == name) return &p;
  return nullptr;
}

double first_y(const results::CaseResult& r) {
  for (const auto& s : r.series)
    if (s.name == "bed_snapshot") return s.rows.at(0).at(1);
  ADD_FAILURE() << "no bed_snapshot series";
  return NAN;
}

results::CaseResult run(const std::string& text, const std::string& tag) {
  const fs::path out = fs::path(::testing::TempDir()) / ("fbvv_report_time_" + tag);
  fs::remove_all(out);
  RunOptions opt;
  opt.progress = false;
  return run_case(io::load_case_string(text, "case.toml"), out, opt);
}

TEST(AgglomerateReportTime, ReportTakenAtTheRequestedOutput) {
  const auto at_end = run(kCase, "end");
  const auto early = run(kCase + "agglomerate_report_time = 2e-3\n", "early");
  ASSERT_NE(plot(at_end, "bed_snapshot"), nullptr);
  ASSERT_NE(plot(early, "bed_snapshot"), nullptr);
  EXPECT_THAT(plot(at_end, "bed_snapshot")->title, HasSubstr("t = 0.004"));
  EXPECT_THAT(plot(early, "bed_snapshot")->title, HasSubstr("t = 0.002"));
  // Free fall from 3 mm: y(t) = 3 mm - g t^2 / 2 (no contact before 4 ms).
  EXPECT_NEAR(first_y(early), 3e-3 - 0.5 * 9.81 * 2e-3 * 2e-3, 1e-9);
  EXPECT_NEAR(first_y(at_end), 3e-3 - 0.5 * 9.81 * 4e-3 * 4e-3, 1e-9);
}

TEST(AgglomerateReportTime, NegativeTimeIsRejected) {
  EXPECT_THROW(io::load_case_string(kCase + "agglomerate_report_time = -1.0\n", "case.toml"),
               InputError);
}

}  // namespace
}  // namespace fbvv::sim
