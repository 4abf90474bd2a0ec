// Unit tests: the variants side by side with the committed campaign
// (validation/variant_comparison.cpp) on synthetic campaign results: a judged statement
// that comes to pass moves toward the paper and one that comes to fail away; otherwise the
// error against the paper decides (smaller: toward, larger: away, equal: unchanged; a
// non-finite value is an infinite error); a reported-only statement (reference 1) moves
// as its error does; metrics without a paper value are not compared; seed ensembles on
// both sides give a Welch test of the per-seed errors (resolved or within the spread);
// known disagreements are marked; the side-by-side result and its folder reading.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "results/metric_builders.hpp"
#include "validation/statement_metrics.hpp"
#include "validation/variant_comparison.hpp"

namespace fbvv::validation {
namespace {

namespace fs = std::filesystem;
using results::Metric;
using ::testing::HasSubstr;

Metric with_samples(Metric m, std::vector<double> s) {
  double sum = 0;
  for (double x : s) sum += x;
  m.value = sum / static_cast<double>(s.size());
  m.samples = std::move(s);
  return m;
}

Metric paper_value(const std::string& name, double value, double paper) {
  return beside_paper(name, value, paper, "1", "a number beside the paper's");
}

results::CaseResult result(const std::string& case_id, std::vector<Metric> metrics) {
  results::CaseResult r;
  r.suite = "validation/synthetic";
  r.case_id = case_id;
  r.title = case_id;
  r.metrics = std::move(metrics);
  r.provenance = results::current_provenance(case_id, 1);
  return r;
}

results::CaseResult committed_result() {
  return result("t", {
                         paper_statement(true, "stmt_gained", false, "s"),
                         paper_statement(true, "stmt_lost", true, "s"),
                         paper_statement(true, "stmt_same", true, "s"),
                         paper_statement(false, "stmt_reported", false, "s"),
                         results::within_rel("judged_closer", 1.08, 1.0, 0.1, "1", "j"),
                         paper_value("count_toward", 40, 100),
                         paper_value("count_away", 90, 100),
                         paper_value("count_same", 70, 100),
                         paper_value("was_nan", NAN, 1),
                         results::info("no_paper_value", 3, "1", "ours only"),
                         paper_value("missing_in_variant", 1, 2),
                         with_samples(paper_value("seeded_resolved", 0, 10), {1.0, 1.1, 0.9}),
                         with_samples(paper_value("seeded_noisy", 0, 10), {1.0, 5.0, 9.0}),
                     });
}

results::CaseResult variant_result(const std::string& case_id) {
  return result(case_id, {
                             paper_statement(true, "stmt_gained", true, "s"),
                             paper_statement(true, "stmt_lost", false, "s"),
                             paper_statement(true, "stmt_same", true, "s"),
                             paper_statement(false, "stmt_reported", true, "s"),
                             results::within_rel("judged_closer", 1.02, 1.0, 0.1, "1", "j"),
                             paper_value("count_toward", 70, 100),
                             paper_value("count_away", 50, 100),
                             paper_value("count_same", 130, 100),  // |130 - 100| = |70 - 100|
                             paper_value("was_nan", 5, 1),
                             results::info("no_paper_value", 4, "1", "ours only"),
                             with_samples(paper_value("seeded_resolved", 0, 10), {9.0, 9.1, 8.9}),
                             with_samples(paper_value("seeded_noisy", 0, 10), {2.0, 6.0, 10.0}),
                         });
}

const MetricMove& row(const std::vector<MetricMove>& moves, const std::string& name) {
  for (const auto& m : moves)
    if (m.metric == name) return m;
  throw std::runtime_error("no row " + name);
}

TEST(VariantComparison, AStatementReportedOnlyStillCarriesThePapersValue) {
  const Metric reported = paper_statement(false, "s", false, "d");
  EXPECT_EQ(reported.comparison, results::Comparison::info);
  EXPECT_EQ(reported.verdict(), results::Verdict::info);
  ASSERT_TRUE(reported.reference);
  EXPECT_EQ(*reported.reference, 1.0);
  const Metric judged = paper_statement(true, "s", false, "d");
  EXPECT_EQ(judged.verdict(), results::Verdict::fail);
  EXPECT_EQ(*judged.reference, 1.0);
}

TEST(VariantComparison, EachMetricWithAPaperValueMovesTowardAwayOrNot) {
  const auto moves =
      compare_with_committed(committed_result(), variant_result("t-variant-v"),
                             [](const std::string& m) { return m == "stmt_gained"; });
  // Only the metrics with a reference, in the committed order.
  ASSERT_EQ(moves.size(), 12u);
  EXPECT_EQ(moves.front().metric, "stmt_gained");
  for (const auto& m : moves) EXPECT_NE(m.metric, "no_paper_value");
  auto expect = [&](const std::string& name, VariantMove move, bool verdict_changed) {
    SCOPED_TRACE(name);
    const auto& m = row(moves, name);
    EXPECT_EQ(to_string(m.move), to_string(move));
    EXPECT_EQ(m.verdict_changed, verdict_changed);
  };
  expect("stmt_gained", VariantMove::toward, true);
  expect("stmt_lost", VariantMove::away, true);
  expect("stmt_same", VariantMove::unchanged, false);
  expect("stmt_reported", VariantMove::toward, false);  // not judged: its error 1 -> 0
  expect("judged_closer", VariantMove::toward, false);  // both pass, error 0.08 -> 0.02
  expect("count_toward", VariantMove::toward, false);
  expect("count_away", VariantMove::away, false);
  expect("count_same", VariantMove::unchanged, false);
  expect("was_nan", VariantMove::toward, false);  // an infinite error becomes 4
  expect("missing_in_variant", VariantMove::missing, false);
  EXPECT_FALSE(row(moves, "missing_in_variant").variant);
  EXPECT_TRUE(row(moves, "stmt_gained").known_disagreement);
  EXPECT_FALSE(row(moves, "stmt_lost").known_disagreement);
  // Seed ensembles: errors {9, 8.9, 9.1} -> {1, 0.9, 1.1} are resolved; {9, 5, 1} ->
  // {8, 4, 0} (mean error 5 -> 4) are within the seed spread.
  const auto& resolved = row(moves, "seeded_resolved");
  EXPECT_EQ(resolved.move, VariantMove::toward);
  ASSERT_TRUE(resolved.resolved);
  EXPECT_TRUE(*resolved.resolved);
  EXPECT_LT(*resolved.welch_p, 1e-4);
  const auto& noisy = row(moves, "seeded_noisy");
  EXPECT_EQ(noisy.move, VariantMove::toward);
  ASSERT_TRUE(noisy.resolved);
  EXPECT_FALSE(*noisy.resolved);
  EXPECT_GT(*noisy.welch_p, 0.5);
  EXPECT_FALSE(row(moves, "count_toward").resolved) << "no samples: no test";

  const MoveCounts n = count_moves(moves);
  EXPECT_EQ(n.toward, 7);
  EXPECT_EQ(n.away, 2);
  EXPECT_EQ(n.unchanged, 2);
  EXPECT_EQ(n.missing, 1);
  EXPECT_EQ(n.gained, 1);
  EXPECT_EQ(n.lost, 1);
  EXPECT_EQ(n.toward_resolved, 1);
  EXPECT_EQ(n.away_resolved, 0);
}

TEST(VariantComparison, TheSameResultMovesNothing) {
  const auto c = committed_result();
  const MoveCounts n = count_moves(compare_with_committed(c, c));
  EXPECT_EQ(n.toward, 0);
  EXPECT_EQ(n.away, 0);
  EXPECT_EQ(n.unchanged, 12);
}

CampaignDefinition synthetic_campaign() {
  CampaignDefinition d;
  d.name = "synthetic";
  d.title = "Synthetic";
  d.tiers.push_back(CampaignTier{"t", "tier t", io::TomlValue(toml::table{}), {}, {}, {}});
  for (const char* id : {"better", "unrun"}) {
    CampaignVariant v;
    v.id = id;
    v.title = std::string("title of ") + id;
    v.description = std::string("description of ") + id;
    d.variants.push_back(v);
  }
  return d;
}

TEST(VariantComparison, TheSideBySideResultHasASummaryAndATablePerVariantRun) {
  const auto d = synthetic_campaign();
  const auto r = variants_side_by_side(
      d, d.tier("t"), committed_result(),
      {{&d.variants[0], variant_result("t-variant-better")}, {&d.variants[1], std::nullopt}});
  EXPECT_EQ(r.suite, "validation/synthetic");
  EXPECT_EQ(r.case_id, "t-variants");
  EXPECT_THAT(r.description, HasSubstr("never the committed campaign"));
  ASSERT_EQ(r.tables.size(), 2u);
  const auto& summary = r.tables[0];
  EXPECT_EQ(summary.name, "variants_summary");
  ASSERT_EQ(summary.rows.size(), 2u);
  EXPECT_EQ(summary.rows[0], (std::vector<std::string>{"better", "title of better", "7", "2", "2",
                                                       "1", "1", "1 / 0"}));
  EXPECT_EQ(summary.rows[1][2], "not run");
  EXPECT_THAT(summary.note, HasSubstr("Not run yet: unrun"));
  const auto& detail = r.tables[1];
  EXPECT_EQ(detail.name, "variant_better");
  EXPECT_EQ(detail.rows.size(), 12u);
  EXPECT_EQ(detail.rows[0], (std::vector<std::string>{"stmt_gained", "1", "0 fail", "1 pass",
                                                      "toward (now passes)", ""}));
  EXPECT_EQ(detail.rows[1][4], "away (now fails)");
  const auto seeded = detail.rows[11];
  EXPECT_EQ(seeded[2], "5 (3 seeds)");
  EXPECT_EQ(seeded[4], "toward, within the seed spread");
  EXPECT_THAT(seeded[5], HasSubstr("Welch p = "));
  EXPECT_EQ(detail.note, "description of better");
  // Counts as info metrics: never judged, so the comparison passes whatever moved.
  ASSERT_EQ(r.metrics.size(), 3u);
  EXPECT_EQ(r.metrics[0].name, "better_toward");
  EXPECT_EQ(r.metrics[0].value, 7);
  EXPECT_EQ(r.metrics[1].value, 2);
  for (const auto& m : r.metrics) EXPECT_EQ(m.comparison, results::Comparison::info);
  EXPECT_EQ(r.verdict(), results::Verdict::pass);
  // No variant run: nothing to compare.
  try {
    variants_side_by_side(d, d.tier("t"), committed_result(), {{&d.variants[1], std::nullopt}});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no variant has a campaign result"));
    EXPECT_THAT(e.what(), HasSubstr("--variant"));
  }
}

TEST(VariantComparison, CompareVariantsReadsTheTiersFolders) {
  const fs::path root = fs::temp_directory_path() / "fbvv-test-variant-comparison";
  fs::remove_all(root);
  const auto d = synthetic_campaign();
  try {
    compare_variants(d, d.tier("t"), root);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no committed campaign result"));
    EXPECT_THAT(e.what(), HasSubstr("fbvv validate synthetic --tier t"));
  }
  results::write_case_result(committed_result(), root / "t" / "campaign");
  EXPECT_THROW(compare_variants(d, d.tier("t"), root), InputError);  // no variant run
  results::write_case_result(variant_result("t-variant-better"),
                             root / "t-variant-better" / "campaign");
  const auto r = compare_variants(d, d.tier("t"), root);
  ASSERT_EQ(r.tables.size(), 2u);
  EXPECT_EQ(r.tables[0].rows[0][2], "7");
  EXPECT_EQ(r.tables[0].rows[1][2], "not run");
  CampaignDefinition none = d;
  none.variants.clear();
  EXPECT_THROW(compare_variants(none, none.tier("t"), root), InputError);
  fs::remove_all(root);
}

}  // namespace
}  // namespace fbvv::validation
