// Series CSV reading: the row limit is exact (max_rows rows read, one more refused).
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "results/series_csv.hpp"

namespace fbvv::results {
namespace {

std::string csv_with_rows(std::size_t n) {
  std::string text = "t [s],x [m]\n";
  for (std::size_t i = 0; i < n; ++i) text += std::to_string(i) + ",0.5\n";
  return text;
}

TEST(SeriesCsv, ReadsUpToTheRowLimit) {
  const auto rows = parse_series_csv(csv_with_rows(10), {"t [s]", "x [m]"}, "s.csv", 10);
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[9][0], 9.0);
}

TEST(SeriesCsv, OneRowOverTheLimitIsRefusedNamingFileAndLimit) {
  try {
    parse_series_csv(csv_with_rows(11), {"t [s]", "x [m]"}, "s.csv", 10);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.csv: more than 10 rows, the limit of a series (line 12)");
  }
}

}  // namespace
}  // namespace fbvv::results
