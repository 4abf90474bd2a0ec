// Unit tests: campaign case ids name folders of the tier (<tier>/<id>/), beside the
// analysis (<tier>/campaign/) and the staging folders (.fbvv-staging-<pid>): an id that
// cannot be such a folder is rejected when the campaign is read, naming the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "tests/solver/io/case_text.hpp"
#include "validation/campaign.hpp"

namespace fbvv::validation {
namespace {

namespace fs = std::filesystem;

void expect_rejected_id(const std::string& id) {
  SCOPED_TRACE(id);
  const fs::path dir = fs::temp_directory_path() / "fbvv-test-campaign-case-ids";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "base.toml") << io::testing::k2DCase;
  std::ofstream(dir / "campaign.toml") << "name = \"ids\"\ntitle = \"ids\"\nbase_case = "
                                          "\"base.toml\"\n[[case]]\nid = \""
                                       << id
                                       << "\"\ntitle = \"x\"\n[[tier]]\nid = \"t\"\ndescription "
                                          "= \"t\"\n";
  try {
    load_campaign(dir);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("id"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(CampaignCaseIds, IdsThatCannotBeCaseFoldersAreRejected) {
  for (const char* id : {"campaign", "a/b", ".fbvv-staging-12", ".hidden", ""})
    expect_rejected_id(id);
}

}  // namespace
}  // namespace fbvv::validation
