// A metric's optional samples (per-seed values) in metrics.json: exact round trip, absent
// for deterministic metrics (files without them read unchanged), and strict reading and
// writing (at least 2, at most max_metric_samples, finite numbers only), every error
// naming the file, the key and the metric.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "results/metric_samples.hpp"
#include "results/results.hpp"
#include "sample_result.hpp"

namespace fbvv::results {
namespace {

using testing::sample_result;
using testing::ScratchDir;
using testing::slurp;
using testing::spit;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

CaseResult with_samples() {
  CaseResult r = sample_result();
  r.metrics[0].samples = {0.1, 0.30000000000000004, -2.5e-300, 1e300};
  return r;
}

TEST(MetricSamples, RoundTripIsExactAndAbsentForDeterministicMetrics) {
  ScratchDir tmp;
  write_case_result(with_samples(), tmp.path() / "case");
  const CaseResult r = read_case_result(tmp.path() / "case");
  EXPECT_EQ(r.metrics[0].samples, with_samples().metrics[0].samples);  // bit-exact doubles
  EXPECT_TRUE(r.metrics[1].samples.empty());
  const Json j = Json::parse(slurp(tmp.path() / "case" / "metrics.json"));
  EXPECT_TRUE(j.at("metrics")[0].contains("samples"));
  EXPECT_FALSE(j.at("metrics")[1].contains("samples"));  // files of deterministic cases unchanged
}

/// Writes the case with samples, edits metrics[0].samples, returns the reader's error.
template <class Edit>
std::string read_error_after(Edit edit) {
  ScratchDir tmp;
  const fs::path dir = tmp.path() / "case";
  write_case_result(with_samples(), dir);
  Json j = Json::parse(slurp(dir / "metrics.json"));
  edit(j.at("metrics")[0]);
  spit(dir / "metrics.json", j.dump(2));
  try {
    read_case_result(dir);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find((dir / "metrics.json").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("(metric 'restitution')"), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

bool has(const std::string& msg, const std::string& part) {
  return msg.find(part) != std::string::npos;
}

TEST(MetricSamples, StrictReadingNamesFileKeyAndMetric) {
  std::string msg = read_error_after([](Json& m) { m["samples"] = 0.5; });
  EXPECT_TRUE(has(msg, "key 'metrics[0].samples'") && has(msg, "expected an array")) << msg;
  msg = read_error_after([](Json& m) { m["samples"] = Json::array({0.5}); });
  EXPECT_TRUE(has(msg, "at least 2 values")) << msg;
  msg = read_error_after([](Json& m) { m["samples"] = Json::array(); });
  EXPECT_TRUE(has(msg, "empty samples array")) << msg;
  msg = read_error_after([](Json& m) { m["samples"] = Json::array({0.5, "nan", 0.7}); });
  EXPECT_TRUE(has(msg, "key 'metrics[0].samples[1]'") && has(msg, "finite numbers")) << msg;
  msg = read_error_after([](Json& m) { m["samples"] = Json::array({0.5, nullptr}); });
  EXPECT_TRUE(has(msg, "key 'metrics[0].samples[1]'")) << msg;
  msg = read_error_after([](Json& m) { m["samples"] = Json::array({0.5, Json::array({1})}); });
  EXPECT_TRUE(has(msg, "key 'metrics[0].samples[1]'")) << msg;
  msg = read_error_after([](Json& m) {
    m["samples"] = Json::array();
    for (std::size_t k = 0; k <= max_metric_samples; ++k) m["samples"].push_back(1.0);
  });
  EXPECT_TRUE(has(msg, "10001 samples exceed the limit of 10000")) << msg;
}

TEST(MetricSamples, NumbersBeyondADoubleAreRefusedByTheStrictParser) {
  ScratchDir tmp;
  const fs::path dir = tmp.path() / "case";
  write_case_result(with_samples(), dir);
  std::string text = slurp(dir / "metrics.json");
  const auto at = text.find("1e+300");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 6, "1e400");
  spit(dir / "metrics.json", text);
  try {
    read_case_result(dir);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "metrics[0].samples[3]")) << e.what();
  }
}

TEST(MetricSamples, WriterRefusesBadSamplesAndWritesNothing) {
  for (const std::vector<double>& bad :
       {std::vector<double>{1.0}, std::vector<double>{1.0, NAN}, std::vector<double>{INFINITY, 1.0},
        std::vector<double>(max_metric_samples + 1, 1.0)}) {
    ScratchDir tmp;
    CaseResult r = sample_result();
    r.metrics[2].samples = bad;
    try {
      write_case_result(r, tmp.path() / "case");
      ADD_FAILURE() << "written";
    } catch (const InputError& e) {
      EXPECT_TRUE(has(e.what(), "key 'metrics[2].samples")) << e.what();
      EXPECT_TRUE(has(e.what(), "(metric 'steps')")) << e.what();
    }
    EXPECT_FALSE(fs::exists(tmp.path() / "case"));
  }
}

}  // namespace
}  // namespace fbvv::results
