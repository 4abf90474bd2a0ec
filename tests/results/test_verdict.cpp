// Verdict rules of results/results.hpp: the comparison kinds at and beyond their
// tolerance, NaN/inf always failing, info never judged, empty cases failing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "results/results.hpp"

namespace fbvv::results {
namespace {

Metric make(Comparison c, double value, double reference, double tol_abs, double tol_rel) {
  Metric m;
  m.name = "m";
  m.comparison = c;
  m.value = value;
  m.reference = reference;
  m.tol_abs = tol_abs;
  m.tol_rel = tol_rel;
  return m;
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

TEST(Verdict, AllowedIsLargerOfAbsoluteAndRelative) {
  EXPECT_DOUBLE_EQ(make(Comparison::within, 0, 10.0, 0.5, 0.01).allowed(), 0.5);
  EXPECT_DOUBLE_EQ(make(Comparison::within, 0, -100.0, 0.5, 0.01).allowed(), 1.0);
  Metric no_ref = make(Comparison::within, 0, 1, 0.5, 0.1);
  no_ref.reference.reset();
  EXPECT_EQ(no_ref.allowed(), 0.0);
}

TEST(Verdict, WithinIsTwoSidedAndInclusive) {
  // tol_abs = 0.25 is exact in binary, so the boundary cases are exact.
  EXPECT_EQ(make(Comparison::within, 1.25, 1.0, 0.25, 0).verdict(), Verdict::pass);
  EXPECT_EQ(make(Comparison::within, 0.75, 1.0, 0.25, 0).verdict(), Verdict::pass);
  EXPECT_EQ(make(Comparison::within, 1.2500001, 1.0, 0.25, 0).verdict(), Verdict::fail);
  EXPECT_EQ(make(Comparison::within, 0.7499999, 1.0, 0.25, 0).verdict(), Verdict::fail);
  EXPECT_EQ(make(Comparison::within, 1.0, 1.0, 0, 0).verdict(), Verdict::pass);
}

TEST(Verdict, UpperAndLowerAreOneSided) {
  EXPECT_EQ(make(Comparison::upper, -1e9, 0.0, 1e-8, 0).verdict(), Verdict::pass);
  EXPECT_EQ(make(Comparison::upper, 1e-8, 0.0, 1e-8, 0).verdict(), Verdict::pass);
  EXPECT_EQ(make(Comparison::upper, 2e-8, 0.0, 1e-8, 0).verdict(), Verdict::fail);
  EXPECT_EQ(make(Comparison::lower, 1e9, 1.0, 0.5, 0).verdict(), Verdict::pass);
  EXPECT_EQ(make(Comparison::lower, 0.5, 1.0, 0.5, 0).verdict(), Verdict::pass);
  EXPECT_EQ(make(Comparison::lower, 0.4, 1.0, 0.5, 0).verdict(), Verdict::fail);
}

TEST(Verdict, NonFiniteValuesReferencesAndTolerancesFail) {
  for (Comparison c : {Comparison::within, Comparison::upper, Comparison::lower}) {
    EXPECT_EQ(make(c, nan, 0.0, 1e300, 0).verdict(), Verdict::fail);
    EXPECT_EQ(make(c, inf, 0.0, 1e300, 0).verdict(), Verdict::fail);
    EXPECT_EQ(make(c, -inf, 0.0, 1e300, 0).verdict(), Verdict::fail);
    EXPECT_EQ(make(c, 0.0, nan, 1e300, 0).verdict(), Verdict::fail);
    EXPECT_EQ(make(c, 0.0, inf, 1e300, 0).verdict(), Verdict::fail);
    EXPECT_EQ(make(c, 0.0, 0.0, nan, 0).verdict(), Verdict::fail);
    EXPECT_EQ(make(c, 0.0, 0.0, inf, 0).verdict(), Verdict::fail);
    EXPECT_EQ(make(c, 0.0, 0.0, 0, nan).verdict(), Verdict::fail);
  }
}

TEST(Verdict, NegativeToleranceOrMissingReferenceFail) {
  EXPECT_EQ(make(Comparison::within, 1.0, 1.0, -1.0, 0).verdict(), Verdict::fail);
  EXPECT_EQ(make(Comparison::within, 1.0, 1.0, 0, -1.0).verdict(), Verdict::fail);
  Metric m = make(Comparison::upper, 0.0, 0.0, 1.0, 0);
  m.reference.reset();
  EXPECT_EQ(m.verdict(), Verdict::fail);
}

TEST(Verdict, InfoIsNeverJudged) {
  Metric m = make(Comparison::info, nan, 0, 0, 0);
  m.reference.reset();
  EXPECT_EQ(m.verdict(), Verdict::info);
  EXPECT_EQ(make(Comparison::info, 5.0, 0.0, 0, 0).verdict(), Verdict::info);
}

TEST(Verdict, CaseFailsWithoutMetricsOrWithOneFailure) {
  CaseResult r;
  EXPECT_EQ(r.verdict(), Verdict::fail);
  r.metrics.push_back(make(Comparison::info, 1.0, 0, 0, 0));
  EXPECT_EQ(r.verdict(), Verdict::pass);
  r.metrics.push_back(make(Comparison::within, 1.0, 1.0, 0, 0));
  EXPECT_EQ(r.verdict(), Verdict::pass);
  r.metrics.push_back(make(Comparison::within, nan, 1.0, 0, 0));
  EXPECT_EQ(r.verdict(), Verdict::fail);
}

TEST(Verdict, EnumNamesRoundTrip) {
  for (Comparison c : {Comparison::within, Comparison::upper, Comparison::lower, Comparison::info})
    EXPECT_EQ(comparison_from_string(to_string(c)), c);
  EXPECT_EQ(to_string(Verdict::pass), "pass");
  EXPECT_EQ(to_string(Verdict::fail), "fail");
  EXPECT_EQ(to_string(Verdict::info), "info");
  EXPECT_THROW(comparison_from_string("Within"), InputError);
  EXPECT_THROW(comparison_from_string(""), InputError);
}

}  // namespace
}  // namespace fbvv::results
