// Unit tests: campaign variants (validation/campaign.cpp, docs/validation.md "Variants"):
// reading [[variant]] tables (the good form, and each malformed one named by its key and
// line), the order of the overrides (tier, case, variant unset/set/tier_set, seed last),
// the variant's own results folder and campaign result, the unknown-variant error, the
// Slurm pass-through, and the committed kuwagi2000 variants: every variant of every
// tier and case is a valid case that changes the key it says.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "solver/io/case_file.hpp"
#include "tests/solver/io/case_text.hpp"
#include "validation/campaign.hpp"
#include "validation/slurm_scripts.hpp"

namespace fbvv::validation {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kSource(FBVV_SOURCE_DIR);

results::CaseResult count_variant_runs(const AnalysisInput& in) {
  results::CaseResult r;
  r.title = "tiny variants";
  r.description = "tiny";
  r.metrics.push_back(results::info("runs", static_cast<double>(in.runs.size()), "1", "runs"));
  r.metrics.push_back(
      results::info("is_variant", in.variant != nullptr ? 1.0 : 0.0, "1", "analysis saw it"));
  return r;
}
FBVV_VALIDATION_CAMPAIGN("tiny-variant-campaign", count_variant_runs);

const char* const kCampaign = R"(name = "tiny-variant-campaign"
title = "tiny"
base_case = "base.toml"
[[case]]
id = "a"
title = "A"
[case.set]
"simulation.end_time" = 3e-3
"simulation.seed" = 7
[[tier]]
id = "t"
description = "tiny"
[tier.set]
"simulation.end_time" = 2e-3
"simulation.output_interval" = 1e-3
[[tier]]
id = "seeded"
description = "two seeds"
seeds = [11, 12]
[tier.set]
"simulation.output_interval" = 1e-3
[[tier]]
id = "bare"
description = "no overrides"
)";

/// A campaign folder with the tiny campaign and `variants` appended to it.
fs::path write_campaign(const std::string& name, const std::string& variants) {
  const fs::path dir = fs::temp_directory_path() / ("fbvv-test-variants-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "base.toml") << io::testing::k2DCase;
  std::ofstream(dir / "campaign.toml") << kCampaign << variants;
  return dir;
}

const std::string kGoodVariants = R"(
[[variant]]
id = "longer"
title = "Longer"
description = "what it changes"
unset = ["simulation.output_interval"]
[variant.set]
"simulation.end_time" = 4e-3
"simulation.seed" = 8
[variant.tier_set.t]
"particles.random.count" = 20
[[variant]]
id = "gravity_off"
title = "No gravity"
description = "d"
unset = ["simulation.gravity"]
)";

TEST(CampaignVariants, AreReadWithTheirOverrides) {
  const auto d = load_campaign(write_campaign("good", kGoodVariants));
  ASSERT_EQ(d.variants.size(), 2u);
  const CampaignVariant& v = d.variant("longer");
  EXPECT_EQ(v.title, "Longer");
  EXPECT_EQ(v.description, "what it changes");
  EXPECT_EQ(v.unset, (std::vector<std::string>{"simulation.output_interval"}));
  EXPECT_EQ(v.overrides.as_table().size(), 2u);
  ASSERT_EQ(v.tier_overrides.count("t"), 1u);
  EXPECT_EQ(v.tier_overrides.at("t").as_table().size(), 1u);
  EXPECT_TRUE(d.variant("gravity_off").overrides.as_table().empty());
  fs::remove_all(d.folder);
}

TEST(CampaignVariants, TheVariantComesAfterTheTierAndTheCaseAndTheSeedLast) {
  const auto d = load_campaign(write_campaign("order", kGoodVariants));
  const CampaignVariant& v = d.variant("longer");
  const CampaignCase& a = d.cases.front();
  // Without the variant: the case's end time wins over the tier's.
  const auto plain = io::load_case_string(case_text(d, d.tier("t"), a), "a.toml");
  EXPECT_EQ(plain.simulation.end_time, 3e-3);
  EXPECT_EQ(plain.simulation.seed, 7u);
  EXPECT_EQ(plain.name, "tiny-variant-campaign-t-a");
  // With it: the variant's wins over both, its tier_set applies in its tier only, the
  // key it unsets (set by the tier) is gone, and the name carries the variant.
  const std::string text = case_text(d, d.tier("t"), a, std::nullopt, &v);
  const auto k = io::load_case_string(text, "a.toml");
  EXPECT_EQ(k.simulation.end_time, 4e-3);
  EXPECT_EQ(k.simulation.seed, 8u);
  EXPECT_EQ(k.particles.random->count, 20u);
  EXPECT_EQ(k.name, "tiny-variant-campaign-t-variant-longer-a");
  const io::TomlValue doc = io::parse_toml(text, "a.toml");
  EXPECT_EQ(doc.as_table().at("simulation").as_table().count("output_interval"), 0u);
  EXPECT_THAT(text, HasSubstr("then variant 'longer'"));
  // A seed run: the seed is set last, over the case's and the variant's seeds; the
  // tier_set of tier t does not apply to tier "seeded".
  const auto s = io::load_case_string(case_text(d, d.tier("seeded"), a, 12, &v), "a.toml");
  EXPECT_EQ(s.simulation.seed, 12u);
  EXPECT_EQ(s.particles.random->count, 50u);
  EXPECT_EQ(s.name, "tiny-variant-campaign-seeded-variant-longer-a-s12");
  // Unsetting a key the case does not hold is an error naming the variant and the key:
  // tier "bare" does not set simulation.output_interval.
  try {
    case_text(d, d.tier("bare"), a, std::nullopt, &d.variant("longer"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("[variant longer]"));
    EXPECT_THAT(e.what(), HasSubstr("simulation.output_interval"));
    EXPECT_THAT(e.what(), HasSubstr("not in the case"));
  }
  fs::remove_all(d.folder);
}

TEST(CampaignVariants, UnknownVariantListsTheCampaignsVariants) {
  const auto d = load_campaign(write_campaign("unknown", kGoodVariants));
  try {
    d.variant("faster");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown variant 'faster'"));
    EXPECT_THAT(e.what(), HasSubstr("allowed: longer, gravity_off"));
  }
  const auto none = load_campaign(write_campaign("none", ""));
  EXPECT_THAT(
      [&] {
        try {
          none.variant("x");
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("defines no [[variant]]"));
  fs::remove_all(d.folder);
  fs::remove_all(none.folder);
}

struct BadVariant {
  std::string label, toml, key, what;
  std::string at = {};  ///< text on the line the error must name (empty: any line)
};

/// "campaign.toml:<line>" of the first line of the campaign holding `needle`.
std::string line_of(const std::string& variants, const std::string& needle) {
  const std::string text = std::string(kCampaign) + variants;
  const auto pos = text.find(needle);
  return "campaign.toml:" + std::to_string(1 + std::count(text.begin(), text.begin() + pos, '\n'));
}

TEST(CampaignVariants, EachMalformedVariantIsNamedByItsKeyAndLine) {
  const std::string head = "\n[[variant]]\nid = \"v\"\ntitle = \"T\"\ndescription = \"D\"\n";
  const std::vector<BadVariant> bad = {
      {"unknown key", head + "sett = 1\n[variant.set]\n\"a.b\" = 1\n", "sett", "", "sett ="},
      {"duplicate id",
       head + "[variant.set]\n\"a.b\" = 1\n" + head + "[variant.set]\n\"a.c\" = 1\n", "variant",
       "defined twice"},
      {"empty set", head + "[variant.set]\n", "variant[0].set", "is empty"},
      {"nothing changed", head, "set", "changes nothing"},
      {"id with a slash",
       "\n[[variant]]\nid = \"a/b\"\ntitle = \"T\"\ndescription = \"D\"\n[variant.set]\n\"a.b\" "
       "= 1\n",
       "id", "not a plain name", "a/b"},
      {"id with a space",
       "\n[[variant]]\nid = \"a b\"\ntitle = \"T\"\ndescription = \"D\"\n[variant.set]\n\"a.b\" "
       "= 1\n",
       "id", "not a plain name"},
      {"id starting with a dot",
       "\n[[variant]]\nid = \".v\"\ntitle = \"T\"\ndescription = \"D\"\n[variant.set]\n\"a.b\" "
       "= 1\n",
       "id", "not a plain name"},
      {"no description", "\n[[variant]]\nid = \"v\"\ntitle = \"T\"\n[variant.set]\n\"a.b\" = 1\n",
       "description", "which choice of the paper"},
      {"set not a table", head + "set = 3\n", "variant[0].set", "expected a table"},
      {"bad dotted key", head + "[variant.set]\n\"a..b\" = 1\n", "variant[0].set",
       "not a dotted case key"},
      {"unset empty", head + "unset = []\n", "unset", "non-empty array"},
      {"unset not a string", head + "unset = [3]\n", "variant[0].unset", "a string", "[3]"},
      {"unset twice", head + "unset = [\"a.b\", \"a.b\"]\n", "variant[0].unset", "listed twice"},
      {"unset and set", head + "unset = [\"a.b\"]\n[variant.set]\n\"a.b\" = 1\n",
       "variant[0].unset", "both removed"},
      {"tier_set of an unknown tier",
       head + "[variant.set]\n\"a.b\" = 1\n[variant.tier_set.huge]\n\"a.c\" = 1\n",
       "variant[0].tier_set.huge", "allowed: t, seeded, bare"},
      {"tier_set empty", head + "[variant.set]\n\"a.b\" = 1\n[variant.tier_set.t]\n",
       "variant[0].tier_set.t", "is empty"},
  };
  for (const auto& b : bad) {
    SCOPED_TRACE(b.label);
    const fs::path dir = write_campaign("bad", b.toml);
    try {
      load_campaign(dir);
      ADD_FAILURE() << "expected an InputError";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("campaign.toml:"));
      EXPECT_THAT(e.what(), HasSubstr(b.key));
      EXPECT_THAT(e.what(), HasSubstr(b.what));
      if (!b.at.empty()) EXPECT_THAT(e.what(), HasSubstr(line_of(b.toml, b.at)));
    }
    fs::remove_all(dir);
  }
}

TEST(CampaignVariants, ATierIdCannotLookLikeAVariantFolder) {
  const fs::path dir =
      write_campaign("tierid", "[[tier]]\nid = \"t-variant-x\"\ndescription = \"d\"\n");
  try {
    load_campaign(dir);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'-variant'"));
    EXPECT_THAT(e.what(), HasSubstr("id"));
  }
  fs::remove_all(dir);
}

TEST(CampaignVariants, AVariantRunsIntoItsOwnFolderAndResumes) {
  const fs::path dir = write_campaign("run", kGoodVariants);
  const auto d = load_campaign(dir);
  const CampaignVariant& v = d.variant("longer");
  EXPECT_EQ(variant_folder(d.tier("t")), "t");
  EXPECT_EQ(variant_folder(d.tier("t"), &v), "t-variant-longer");
  EXPECT_EQ(variants_comparison_folder(d.tier("t")), "t-variants");
  CampaignRunOptions o;
  o.output = dir / "out";
  o.progress = false;
  o.variant = &v;
  auto out = run_campaign(d, "t", o);
  ASSERT_TRUE(out.analysed());
  EXPECT_EQ(out.cases_run, 1);
  EXPECT_TRUE(fs::exists(dir / "out" / "t-variant-longer" / "a" / "metrics.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "t-variant-longer" / "campaign" / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "t")) << "the variant wrote the committed tier's folder";
  const auto r = results::read_case_result(dir / "out" / "t-variant-longer" / "campaign");
  EXPECT_EQ(r.suite, "validation/tiny-variant-campaign");
  EXPECT_EQ(r.case_id, "t-variant-longer");
  EXPECT_THAT(r.title, HasSubstr("variant longer: Longer"));
  EXPECT_THAT(r.description, HasSubstr("not the committed campaign"));
  EXPECT_THAT(r.description, HasSubstr("what it changes"));
  EXPECT_THAT(r.description, HasSubstr("simulation.output_interval removed"));
  EXPECT_THAT(r.description, HasSubstr("particles.random.count = 20 (this tier)"));
  EXPECT_EQ(r.metrics.at(1).value, 1.0);  // the analysis was told the variant
  const auto run = results::read_case_result(dir / "out" / "t-variant-longer" / "a");
  EXPECT_EQ(run.suite, "validation/tiny-variant-campaign/t-variant-longer");
  // Resumable as the committed tier: complete runs are skipped.
  out = run_campaign(d, "t", o);
  EXPECT_EQ(out.cases_run, 0);
  EXPECT_EQ(out.cases_skipped, 1);
  // A variant that cannot apply to a tier (it unsets a key tier "bare" lacks) is refused
  // before anything is created.
  o.output = dir / "refused";
  EXPECT_THROW(run_campaign(d, "bare", o), InputError);
  EXPECT_FALSE(fs::exists(dir / "refused"));
  o.output = dir / "out";
  // The committed tier beside it runs on its own, into its own folder.
  o.variant = nullptr;
  out = run_campaign(d, "t", o);
  EXPECT_EQ(out.cases_run, 1);
  EXPECT_EQ(results::read_case_result(dir / "out" / "t" / "campaign").case_id, "t");
  EXPECT_EQ(results::read_case_result(dir / "out" / "t" / "campaign").metrics.at(1).value, 0.0);
  fs::remove_all(dir);
}

TEST(CampaignVariants, TheSlurmScriptsPassTheVariantThrough) {
  const fs::path dir = write_campaign("slurm", kGoodVariants);
  const auto d = load_campaign(dir);
  SlurmOptions so;
  so.fbvv_exe = "/bin/fbvv";
  so.campaigns = dir.parent_path();
  so.output = dir / "out";
  so.dir = dir / "slurm";
  so.variant = "longer";
  const auto scripts = slurm_scripts(d, d.tier("t"), so);
  for (const char* name : {"array.sbatch", "analysis.sbatch"}) {
    SCOPED_TRACE(name);
    EXPECT_THAT(scripts.at(name), HasSubstr(" --variant 'longer'"));
    EXPECT_THAT(scripts.at(name), HasSubstr("fbvv-tiny-variant-campaign-t-variant-longer"));
  }
  so.variant.clear();
  EXPECT_THAT(slurm_scripts(d, d.tier("t"), so).at("array.sbatch"),
              ::testing::Not(HasSubstr("--variant")));
  fs::remove_all(dir);
}

TEST(CampaignVariants, Kuwagi2000EveryVariantOfEveryTierAndCaseIsAValidCase) {
  const auto d = load_campaign(kSource / "validation" / "kuwagi2000");
  std::vector<std::string> ids;
  for (const auto& v : d.variants) ids.push_back(v.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"nozzles-uniform", "nozzles-wide", "nozzles-near-walls",
                                           "voidage-layer", "mapping-cic", "necks-unbreakable",
                                           "k15-catch-up"}));
  for (const auto& t : d.tiers)
    for (const auto& c : d.cases) {
      const auto base = io::load_case_string(case_text(d, t, c), "base.toml");
      for (const auto& v : d.variants) {
        SCOPED_TRACE(t.id + "/" + c.id + "/" + v.id);
        io::Case k;
        ASSERT_NO_THROW(
            k = io::load_case_string(case_text(d, t, c, std::nullopt, &v), v.id + ".toml"));
        EXPECT_EQ(k.name, "kuwagi2000-" + t.id + "-variant-" + v.id + "-" + c.id);
        // What each variant changes, and that the rest is the committed case.
        const int nx = k.gas.cells_x;
        if (v.id == "nozzles-uniform")
          EXPECT_TRUE(k.gas.inlet.nozzle_cells.empty());
        else if (v.id == "nozzles-wide")
          EXPECT_EQ(k.gas.inlet.nozzle_cells.size(), 3 * base.gas.inlet.nozzle_cells.size());
        else if (v.id == "nozzles-near-walls")
          EXPECT_EQ(k.gas.inlet.nozzle_cells.front(), 1);
        else
          EXPECT_EQ(k.gas.inlet.nozzle_cells, base.gas.inlet.nozzle_cells);
        EXPECT_EQ(nx, base.gas.cells_x);
        EXPECT_EQ(k.gas.inlet.superficial_velocity, base.gas.inlet.superficial_velocity);
        EXPECT_EQ(k.gas.voidage_conversion != base.gas.voidage_conversion, v.id == "voidage-layer");
        EXPECT_EQ(k.gas.mapping != base.gas.mapping, v.id == "mapping-cic");
        EXPECT_EQ(k.sintering.clock_catch_up != base.sintering.clock_catch_up,
                  v.id == "k15-catch-up");
        if (v.id == "necks-unbreakable") {
          EXPECT_EQ(k.sintering.tensile_strength, 1e6 * base.sintering.tensile_strength);
          EXPECT_EQ(k.sintering.shear_strength, 1e6 * base.sintering.shear_strength);
        } else {
          EXPECT_EQ(k.sintering.tensile_strength, base.sintering.tensile_strength);
        }
        EXPECT_EQ(k.simulation.end_time, base.simulation.end_time);
        EXPECT_EQ(k.particles.random->count, base.particles.random->count);
      }
    }
  // The nozzle layouts per tier: the committed ones three cells wide, and moved.
  const auto k = io::load_case_string(
      case_text(d, d.tier("standard"), d.cases[0], std::nullopt, &d.variant("nozzles-wide")), "w");
  EXPECT_EQ(k.gas.inlet.nozzle_cells, (std::vector<int>{2, 3, 4, 9, 10, 11, 16, 17, 18}));
  const auto s = io::load_case_string(
      case_text(d, d.tier("smoke"), d.cases[0], std::nullopt, &d.variant("nozzles-wide")), "s");
  EXPECT_EQ(s.gas.inlet.nozzle_cells, (std::vector<int>{2, 3, 4}));
  const auto n = io::load_case_string(
      case_text(d, d.tier("full"), d.cases[0], std::nullopt, &d.variant("nozzles-near-walls")),
      "n");
  EXPECT_EQ(n.gas.inlet.nozzle_cells, (std::vector<int>{1, 10, 19}));
}

}  // namespace
}  // namespace fbvv::validation
