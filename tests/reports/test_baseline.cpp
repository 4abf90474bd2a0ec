// The baseline file: round trip (non-finite values included), strict reading, and
// atomic writing.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "report_fixtures.hpp"
#include "reports/baseline.hpp"

namespace fbvv::report {
namespace {

using testing::metric;
using testing::ScratchDir;
using testing::simple_case;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;

TEST(Baseline, RoundTripKeepsEveryMetric) {
  ScratchDir tmp;
  auto c1 = simple_case("verification", "a",
                        {metric("x", 0.1, 0.1, 1e-6, "m"), metric("y", 1e-300, 0.0, 1.0)});
  auto c2 = simple_case("validation/kuwagi2000", "case1", {metric("z", 3.0, 3.0, 0.0)});
  c2.metrics[0].value = std::nan("");  // recorded only with --force, but must survive
  const Baseline b = baseline_from({c1, c2});
  ASSERT_EQ(b.metrics.size(), 3u);
  EXPECT_TRUE(b.provenance.contains("verification/a"));
  EXPECT_TRUE(b.provenance.contains("validation/kuwagi2000/case1"));
  const auto file = tmp.path() / "sub" / "baseline.json";
  write_baseline(b, file);
  const Baseline r = read_baseline(file);
  EXPECT_EQ(r.created_utc, b.created_utc);
  EXPECT_EQ(r.metrics.at("verification/a/x").value, 0.1);
  EXPECT_EQ(r.metrics.at("verification/a/x").unit, "m");
  EXPECT_EQ(r.metrics.at("verification/a/y").value, 1e-300);
  EXPECT_TRUE(std::isnan(r.metrics.at("validation/kuwagi2000/case1/z").value));
  EXPECT_NE(slurp(file).find("\"value\": \"nan\""), std::string::npos);
  EXPECT_NE(slurp(file).find("\"schema\": \"fbvv-baseline/1\""), std::string::npos);
  // Only the baseline itself is left in the folder: the staged file was renamed.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(file.parent_path())) ++entries;
  EXPECT_EQ(entries, 1u);
}

std::string read_error(const std::string& json) {
  ScratchDir tmp;
  spit(tmp.path() / "b.json", json);
  try {
    read_baseline(tmp.path() / "b.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Baseline, StrictReadingNamesTheKey) {
  const std::string head = R"({"schema": "fbvv-baseline/1", "created_utc": "x", "provenance": {},)";
  EXPECT_EQ(read_error(head + R"("metrics": {"s/c/m": {"value": 1, "unit": "1"}}})"), "no error");
  EXPECT_NE(read_error(head + R"("metrics": {"s/c/m": {"value": "1", "unit": "1"}}})")
                .find("key 'metrics.s/c/m.value'"),
            std::string::npos);
  EXPECT_NE(read_error(head + R"("metrics": {"s/c/m": {"unit": "1"}}})")
                .find("key 'metrics.s/c/m.value': missing"),
            std::string::npos);
  EXPECT_NE(read_error(head + R"("metrics": {"s/c/m": {"value": 1, "unit": "1", "tol": 2}}})")
                .find("key 'metrics.s/c/m.tol': unknown key"),
            std::string::npos);
  EXPECT_NE(read_error(head + R"("metrics": {"sc": {"value": 1, "unit": "1"}}})")
                .find("<suite>/<case>/<metric>"),
            std::string::npos);
  EXPECT_NE(read_error(head + R"("metrics": {}, "extra": 1})").find("key 'extra': unknown key"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"schema": "fbvv-results/1", "created_utc": "x", "provenance": {},
                           "metrics": {}})")
                .find("key 'schema'"),
            std::string::npos);
  EXPECT_NE(read_error(R"({"schema": "fbvv-baseline/1"})").find("missing"), std::string::npos);
  EXPECT_NE(read_error("{not json").find("not valid JSON"), std::string::npos);
  EXPECT_THROW(read_baseline("/nonexistent/baseline.json"), InputError);
}

TEST(Baseline, LoadCandidateRejectsEmptyAndDuplicateCases) {
  ScratchDir tmp;
  EXPECT_THROW(load_candidate(tmp.path()), InputError);
  const auto c = simple_case("verification", "a", {metric("x", 1, 1, 0)});
  results::write_case_result(c, tmp.path() / "one");
  EXPECT_EQ(load_candidate(tmp.path()).size(), 1u);
  results::write_case_result(c, tmp.path() / "copy");
  try {
    load_candidate(tmp.path());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two results of the same case 'verification/a'"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace fbvv::report
