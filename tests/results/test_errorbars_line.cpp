// Plot lines of style "errorbars" (a seed ensemble's mean with its interval): the error
// column round-trips, is required by the style and refused for the other styles, on
// writing and on reading, naming the key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/error.hpp"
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

CaseResult with_bars(std::string style, std::string error) {
  CaseResult r = sample_result();
  PlotLine l{"trajectory", "t [s]", "x [m]", "x", std::move(style), "", "", ""};
  l.error = std::move(error);
  r.plots.push_back({"bars", "x with its interval", "", "", false, false, {l}});
  return r;
}

std::string write_error(const CaseResult& r) {
  ScratchDir tmp;
  try {
    write_case_result(r, tmp.path() / "case");
  } catch (const InputError& e) {
    EXPECT_FALSE(fs::exists(tmp.path() / "case"));
    return e.what();
  }
  return "no error";
}

TEST(ErrorbarsLine, RoundTripsAndIsCheckedBothWays) {
  ScratchDir tmp;
  write_case_result(with_bars("errorbars", "v [m/s]"), tmp.path() / "case");
  const CaseResult r = read_case_result(tmp.path() / "case");
  EXPECT_EQ(r.plots.back().lines[0].style, "errorbars");
  EXPECT_EQ(r.plots.back().lines[0].error, "v [m/s]");
  EXPECT_EQ(r.plots[0].lines[0].error, "");
  EXPECT_FALSE(Json::parse(slurp(tmp.path() / "case" / "metrics.json"))
                   .at("plots")[0]
                   .at("lines")[0]
                   .contains("error"));  // other styles write no error key

  EXPECT_NE(
      write_error(with_bars("errorbars", "")).find(".error': error bars need an error column"),
      std::string::npos);
  EXPECT_NE(write_error(with_bars("errorbars", "w [m/s]")).find("(got 'w [m/s]')"),
            std::string::npos);
  EXPECT_NE(write_error(with_bars("points", "v [m/s]")).find("error is for style 'errorbars' only"),
            std::string::npos);
  EXPECT_NE(write_error(with_bars("bars", "v [m/s]"))
                .find("(allowed: lines, points, linespoints, circles, map, errorbars)"),
            std::string::npos);

  // Reading: an error column the series lacks is refused, naming the key.
  const fs::path json = tmp.path() / "case" / "metrics.json";
  std::string text = slurp(json);
  const std::string from = "\"error\": \"v [m/s]\"";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, from.size(), "\"error\": \"q\"");
  spit(json, text);
  try {
    read_case_result(tmp.path() / "case");
    ADD_FAILURE() << "accepted error bars without their column";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lines[0].error'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fbvv::results
