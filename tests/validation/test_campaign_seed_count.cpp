// set_seed_count (`fbvv validate --seeds N`): a tier's own seeds are kept in order and
// extended after the largest; a tier without seeds gets 1 .. N; N outside [1, 1000] is
// an error naming the option and the allowed range.
#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "validation/campaign.hpp"

namespace fbvv::validation {
namespace {

TEST(CampaignSeedCount, ExtendsAfterTheLargestOwnSeed) {
  CampaignTier t;
  t.seeds = {25, 24};
  set_seed_count(t, 4);
  EXPECT_EQ(t.seeds, (std::vector<std::int64_t>{25, 24, 26, 27}));
  set_seed_count(t, 1);
  EXPECT_EQ(t.seeds, (std::vector<std::int64_t>{25}));
}

TEST(CampaignSeedCount, ATierWithoutSeedsGetsOneToN) {
  CampaignTier t;
  set_seed_count(t, 3);
  EXPECT_EQ(t.seeds, (std::vector<std::int64_t>{1, 2, 3}));
}

TEST(CampaignSeedCount, OutOfRangeIsNamed) {
  CampaignTier t;
  t.seeds = {24};
  for (int n : {0, -2, max_seed_count + 1}) {
    try {
      set_seed_count(t, n);
      ADD_FAILURE() << "accepted --seeds " << n;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--seeds"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("1 .. 1000"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(t.seeds, (std::vector<std::int64_t>{24}));  // unchanged by a refused N
}

}  // namespace
}  // namespace fbvv::validation
