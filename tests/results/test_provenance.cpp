// current_provenance: build fields from the generated build_info, host, UTC date.
#include <gtest/gtest.h>

#include <regex>

#include "fbvv/build_info.hpp"
#include "results/results.hpp"

namespace fbvv::results {
namespace {

TEST(Provenance, CarriesBuildInfoHostAndUtcDate) {
  const Provenance p = current_provenance("abc123", 3);
  EXPECT_EQ(p.git_commit, build_info::git_commit);
  EXPECT_EQ(p.compiler, build_info::compiler);
  EXPECT_EQ(p.cxx_flags, build_info::cxx_flags);
  EXPECT_EQ(p.build_type, build_info::build_type);
  EXPECT_EQ(p.fbvv_version, build_info::version);
  EXPECT_EQ(p.case_sha256, "abc123");
  EXPECT_EQ(p.threads, 3);
  EXPECT_FALSE(p.host.empty());
  EXPECT_TRUE(std::regex_match(p.date_utc, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")))
      << p.date_utc;
}

}  // namespace
}  // namespace fbvv::results
