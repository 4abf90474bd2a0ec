// Unit tests: the Delta P windows and defluidization time of one kuwagi2000 run
// (validation/kuwagi2000/pressure_drop_windows.hpp), on a synthetic trace sampled every
// 1 ms: Delta P = 700 Pa +- A alternating sample by sample, A = 100 Pa before 0.2 s and
// 10 Pa after. Reference by hand: a window of n = 20 such samples has mean 700 and
// standard deviation A sqrt(n / (n - 1)); with windows of 0.02 s from 0.05 s, t_s =
// 0.1 s, the bubbling reference is 100 sqrt(20/19), and the first window from which every
// later one stays below half of it starts at 0.2 s.
#include "validation/kuwagi2000/pressure_drop_windows.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

namespace fbvv::validation::kuwagi2000 {
namespace {

results::Series trace(double quiet_from, double end = 0.2995) {
  results::Series s{"pressure_drop", {"t [s]", "pressure_drop [Pa]"}, {}};
  for (int k = 0; k * 1e-3 <= end; ++k) {
    const double t = k * 1e-3;
    const double a = t < quiet_from - 1e-12 ? 100.0 : 10.0;
    s.rows.push_back({t, 700.0 + (k % 2 ? a : -a)});
  }
  return s;
}

TEST(Kuwagi2000PressureDropWindows, WindowMeanAndStandardDeviation) {
  const auto w = windows(trace(0.2), 1, 0.05, 0.1, 0.02);
  ASSERT_EQ(w.size(), 2u);  // [0.05, 0.07), [0.07, 0.09); [0.09, 0.11) passes 0.1
  EXPECT_NEAR(w[0].t_mid, 0.06, 1e-12);
  EXPECT_NEAR(w[0].mean, 700.0, 1e-9);
  EXPECT_NEAR(w[0].std, 100.0 * std::sqrt(20.0 / 19.0), 1e-9);
}

TEST(Kuwagi2000PressureDropWindows, DefluidizationTimeWhereTheFluctuationStaysLow) {
  const DpRun d = dp_run(trace(0.2), 1, "case3", 0.05, 0.1, 0.02);
  ASSERT_EQ(d.after.size(), 9u);  // 0.10 ... 0.26: the last window ends at 0.28 <= 0.2995
  EXPECT_NEAR(d.after.front().t_mid, 0.11, 1e-12);
  EXPECT_EQ(d.all.size(), 12u);
  EXPECT_NEAR(d.ref_std, 100.0 * std::sqrt(20.0 / 19.0), 1e-9);
  EXPECT_NEAR(d.mean_after, 700.0, 1e-9);
  EXPECT_TRUE(d.defluidized);
  EXPECT_NEAR(d.t_defl, 0.2, 1e-9);
  EXPECT_NEAR(d.after[5].std, 10.0 * std::sqrt(20.0 / 19.0), 1e-9);  // [0.20, 0.22)
}

TEST(Kuwagi2000PressureDropWindows, NeverQuietReportsTheEndTime) {
  const DpRun d = dp_run(trace(1.0), 1, "control", 0.05, 0.1, 0.02);
  EXPECT_FALSE(d.defluidized);
  EXPECT_NEAR(d.t_defl, 0.299, 1e-12);  // the last sample
}

TEST(Kuwagi2000PressureDropWindows, TooFewWindowsAfterSinteringNameTheRun) {
  try {
    dp_run(trace(0.2, 0.17), 1, "case2-s7", 0.05, 0.1, 0.02);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case2-s7 has 3 Delta P windows"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fbvv::validation::kuwagi2000
