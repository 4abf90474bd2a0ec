// Unit tests: validation campaigns (validation/campaign.cpp, reference_values.cpp):
// dotted overrides, case generation, and the committed kuwagi2000 campaign — every case
// of every tier generates a case file that loads and validates, and the reference data
// reads back with the paper's numbers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "solver/io/case_file.hpp"
#include "tests/solver/io/case_text.hpp"
#include "validation/campaign.hpp"
#include "validation/reference_values.hpp"

namespace fbvv::validation {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kSource(FBVV_SOURCE_DIR);

TEST(Campaign, SetDottedCreatesTablesAndReplacesValues) {
  io::TomlValue doc = io::parse_toml("a = 1\n[b]\nc = 2\n", "doc");
  set_dotted(doc, "b.c", io::TomlValue(5), "test");
  set_dotted(doc, "x.y.z", io::TomlValue("s"), "test");
  EXPECT_EQ(toml::find<int>(doc, "b", "c"), 5);
  EXPECT_EQ(toml::find<std::string>(doc, "x", "y", "z"), "s");
  try {
    set_dotted(doc, "a.q", io::TomlValue(1), "campaign.toml [case c]");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("campaign.toml [case c]"));
    EXPECT_THAT(e.what(), HasSubstr("a.q"));
  }
  EXPECT_THROW(set_dotted(doc, "b..c", io::TomlValue(1), "t"), InputError);
}

TEST(Campaign, Kuwagi2000EveryTierAndCaseIsAValidCase) {
  const auto d = load_campaign(kSource / "validation" / "kuwagi2000");
  EXPECT_EQ(d.name, "kuwagi2000");
  ASSERT_EQ(d.cases.size(), 4u);
  std::vector<std::string> tiers;
  for (const auto& t : d.tiers) tiers.push_back(t.id);
  EXPECT_EQ(tiers, (std::vector<std::string>{"smoke", "standard", "full"}));
  for (const auto& t : d.tiers)
    for (const auto& c : d.cases) {
      SCOPED_TRACE(t.id + "/" + c.id);
      const std::string text = case_text(d, t, c);
      io::Case k;
      ASSERT_NO_THROW(k = io::load_case_string(text, t.id + "-" + c.id + ".toml"));
      EXPECT_EQ(k.name, "kuwagi2000-" + t.id + "-" + c.id);
      EXPECT_TRUE(k.gas.enabled);
      EXPECT_EQ(k.sintering.enabled, c.id != "control");
      if (t.id != "smoke") {
        EXPECT_EQ(k.particles.random->count, 7000u);  // Table 1
        EXPECT_EQ(k.gas.cells_x, 21);
        EXPECT_EQ(k.gas.cells_y, 82);
        EXPECT_EQ(k.gas.inlet.nozzle_cells, (std::vector<int>{3, 10, 17}));
        EXPECT_EQ(k.sintering.start_time, 0.5);
      }
      // The analysis parameters are present.
      for (const char* p :
           {"sintering_start", "bubbling_from", "analysis_time", "window", "judge_paper"})
        EXPECT_TRUE(t.params.count(p)) << p;
    }
  const auto& c2 = d.cases[1];
  const auto k2 = io::load_case_string(case_text(d, d.tier("standard"), c2), "c2.toml");
  EXPECT_EQ(k2.sintering.roughness, io::SinteringRoughness::three_micro_contacts);
  EXPECT_EQ(k2.sintering.grain_radius, 10e-6);
  EXPECT_EQ(k2.simulation.end_time, 1.21);
  EXPECT_THROW(d.tier("huge"), InputError);
}

// A tiny campaign (a 1 ms 2D DEM case, two cases) whose analysis counts its runs.
results::CaseResult count_runs(const AnalysisInput& in) {
  results::CaseResult r;
  r.title = "tiny";
  r.metrics.push_back(results::info("runs", static_cast<double>(in.runs.size()), "1", "runs"));
  return r;
}
FBVV_VALIDATION_CAMPAIGN("tiny-test-campaign", count_runs);

CampaignDefinition tiny_campaign(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "base.toml") << io::testing::k2DCase;
  std::ofstream(dir / "campaign.toml") << R"(name = "tiny-test-campaign"
title = "tiny"
base_case = "base.toml"
[[case]]
id = "a"
title = "A"
[[case]]
id = "b"
title = "B"
[case.set]
"simulation.seed" = 7
[[tier]]
id = "t"
description = "tiny"
)";
  return load_campaign(dir);
}

TEST(Campaign, TheCaseTextDoesNotDependOnWhereTheCampaignFolderIs) {
  // A run made from another checkout (or on another machine of an mpirun) is the same
  // run: its case text, and so its completeness, must not name the folder.
  const fs::path root = fs::temp_directory_path() / "fbvv-test-campaign-moved";
  fs::remove_all(root);
  const CampaignDefinition a = tiny_campaign(root / "one");
  const CampaignDefinition b = tiny_campaign(root / "elsewhere" / "two");
  for (std::size_t k = 0; k < a.cases.size(); ++k) {
    const std::string ta = case_text(a, a.tier("t"), a.cases[k], 3);
    EXPECT_EQ(ta, case_text(b, b.tier("t"), b.cases[k], 3));
    EXPECT_EQ(ta.find(root.string()), std::string::npos) << ta.substr(0, 200);
    EXPECT_NE(ta.find("tiny-test-campaign/base.toml"), std::string::npos);
  }
  fs::remove_all(root);
}

TEST(Campaign, SelectedCasesRunAndTheAnalysisWaitsForAll) {
  const fs::path dir = fs::temp_directory_path() / "fbvv-test-campaign-select";
  fs::remove_all(dir);
  const auto d = tiny_campaign(dir / "def");
  CampaignRunOptions o;
  o.output = dir / "out";
  o.progress = false;
  o.only_cases = {"a"};
  auto out = run_campaign(d, "t", o);
  EXPECT_EQ(out.cases_run, 1);
  EXPECT_EQ(out.pending, (std::vector<std::string>{"b"}));
  EXPECT_FALSE(out.analysed());
  EXPECT_FALSE(fs::exists(dir / "out" / "t" / "campaign"));
  o.only_cases = {"b"};
  out = run_campaign(d, "t", o);  // a is complete: now the analysis runs
  EXPECT_EQ(out.cases_run, 1);
  EXPECT_TRUE(out.analysed());
  ASSERT_EQ(out.result.metrics.size(), 1u);
  EXPECT_EQ(out.result.metrics[0].value, 2.0);
  o.only_cases.clear();
  out = run_campaign(d, "t", o);  // everything complete: nothing runs
  EXPECT_EQ(out.cases_run, 0);
  EXPECT_EQ(out.cases_skipped, 2);
  o.only_cases = {"c"};
  try {
    run_campaign(d, "t", o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown case 'c'"));
    EXPECT_THAT(e.what(), HasSubstr("allowed: a, b"));
  }
  fs::remove_all(dir);
}

TEST(Campaign, ATierRunsItsOwnCasesOncePerSeed) {
  const fs::path dir = fs::temp_directory_path() / "fbvv-test-campaign-seeds";
  fs::remove_all(dir);
  auto d = tiny_campaign(dir / "def");
  std::ofstream(dir / "def" / "campaign.toml", std::ios::app) << R"([[tier]]
id = "seeded"
description = "case b only, two seeds"
cases = ["b"]
seeds = [3, 4]
)";
  d = load_campaign(dir / "def");
  const CampaignTier& t = d.tier("seeded");
  const auto runs = d.runs(t);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].id, "b-s3");
  EXPECT_EQ(runs[1].id, "b-s4");
  // The tier's seed is set last: it wins over the case's own simulation.seed = 7.
  const auto k = io::load_case_string(case_text(d, t, *runs[1].c, runs[1].seed), "b.toml");
  EXPECT_EQ(k.simulation.seed, 4u);
  EXPECT_EQ(k.name, "tiny-test-campaign-seeded-b-s4");
  CampaignRunOptions o;
  o.output = dir / "out";
  o.progress = false;
  o.only_cases = {"b-s3"};  // one run of a case
  auto out = run_campaign(d, "seeded", o);
  EXPECT_EQ(out.cases_run, 1);
  EXPECT_EQ(out.pending, (std::vector<std::string>{"b-s4"}));
  o.only_cases = {"b"};  // a case: every seed of it (b-s3 is complete)
  out = run_campaign(d, "seeded", o);
  EXPECT_EQ(out.cases_run, 1);
  EXPECT_EQ(out.cases_skipped, 1);
  EXPECT_TRUE(out.analysed());
  EXPECT_EQ(out.result.metrics[0].value, 2.0);
  EXPECT_FALSE(fs::exists(dir / "out" / "seeded" / "a"));
  o.only_cases = {"a"};  // not a case of this tier
  EXPECT_THROW(run_campaign(d, "seeded", o), InputError);
  fs::remove_all(dir);
}

TEST(Campaign, ATierNamingAnUnknownCaseOrABadSeedIsRefused) {
  const fs::path dir = fs::temp_directory_path() / "fbvv-test-campaign-badtier";
  fs::remove_all(dir);
  tiny_campaign(dir);
  const std::string base = [&] {
    std::ifstream in(dir / "campaign.toml");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  for (const auto& [tier, what] : std::vector<std::pair<std::string, std::string>>{
           {"cases = [\"zz\"]", "expected the id of a [[case]] (a, b)"},
           {"cases = [\"a\", \"a\"]", "listed twice"},
           {"cases = []", "at least one case id"},
           {"seeds = [-1]", "integer seed >= 0"},
           {"seeds = [1.5]", "integer seed >= 0"},
           {"seeds = []", "non-empty array"}}) {
    SCOPED_TRACE(tier);
    std::ofstream(dir / "campaign.toml") << base << "[[tier]]\nid = \"bad\"\ndescription = \"d\"\n"
                                         << tier << "\n";
    try {
      load_campaign(dir);
      FAIL() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(what));
      EXPECT_THAT(e.what(), HasSubstr("campaign.toml"));
    }
  }
  fs::remove_all(dir);
}

TEST(Campaign, AFifoOrAFolderAsCampaignDefinitionIsRefusedWithoutBlocking) {
  const fs::path dir = fs::temp_directory_path() / "fbvv-test-campaign-fifo";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_EQ(::mkfifo((dir / "campaign.toml").c_str(), 0600), 0);
  try {
    load_campaign(dir);  // opening a FIFO for reading would wait for a writer forever
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("campaign.toml"));
    EXPECT_THAT(e.what(), HasSubstr("FIFO"));
  }
  fs::remove(dir / "campaign.toml");
  fs::create_directories(dir / "campaign.toml");
  EXPECT_THROW(load_campaign(dir), InputError);
  fs::remove_all(dir);
}

TEST(Campaign, MissingCampaignIsNamed) {
  try {
    load_campaign(kSource / "validation" / "no-such-campaign");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no-such-campaign"));
  }
}

TEST(ReferenceValues, Kuwagi2000HoldsThePapersNumbers) {
  const auto r =
      load_reference_values(kSource / "reference_data" / "kuwagi2000" / "quantities.toml");
  EXPECT_EQ(r.value("contact_points_total", 0), 7635);
  EXPECT_EQ(r.value("contact_points_total", 1), 2262);
  EXPECT_EQ(r.value("contact_points_total", 2), 7883);
  EXPECT_EQ(r.value("contact_points_physical_only", 1), 580);
  EXPECT_EQ(r.value("true_agglomerates", 0), 164);
  EXPECT_EQ(r.value("mean_bonds_per_particle", 2), 1.81);
  EXPECT_EQ(r.value("analysis_time"), 1.21);
  // The printed fractions agree with the printed counts to their digits.
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(r.value("physical_fraction", k),
                r.value("contact_points_physical_only", k) / r.value("contact_points_total", k),
                6e-4);
  EXPECT_THROW(r.value("contact_points_total", 3), InputError);
  EXPECT_THROW(r.value("nothing"), InputError);
}

}  // namespace
}  // namespace fbvv::validation
