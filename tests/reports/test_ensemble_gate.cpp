// The gate on seed ensembles, on synthetic ensembles whose answer is known by
// construction: n evenly spaced values rescaled to a chosen mean and standard deviation,
// so that with equal n and sd on both sides se = sd sqrt(2/n), the Welch degrees of
// freedom are exactly 2(n - 1) and Cohen's d is (shift / sd):
//  - equal ensembles pass (equivalent), under both tests;
//  - a shift of 2 sd with 10 seeds fails as different (t = 2 / sqrt(0.2) = 4.47 on 18
//    dof: p = 3e-4 < 0.05);
//  - fewer than 3 seeds on a side is inconclusive, even for identical values;
//  - a large margin with noisy seeds is equivalent; a small one with 3 seeds is neither;
//  - test "difference" fails a small but significant change that "equivalence" passes;
//  - deterministic metrics (no samples) keep their exact tolerances under a test rule;
//  - inconclusive rows reject unless allowed; the table prints p-values and effect size.
// Also: the acceptance file's `test` key and the baseline's samples.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "report_fixtures.hpp"
#include "reports/ensemble_gate.hpp"
#include "reports/gate.hpp"

namespace fbvv::report {
namespace {

using testing::metric;
using testing::ScratchDir;
using testing::simple_case;
using testing::slurp;
using testing::spit;

/// n values with exactly this mean and sample standard deviation (up to rounding).
std::vector<double> ensemble(double mean, double sd, int n) {
  std::vector<double> z(n);
  double m = 0, ss = 0;
  for (int k = 0; k < n; ++k) m += z[k] = k - 0.5 * (n - 1);
  m /= n;
  for (double v : z) ss += (v - m) * (v - m);
  const double s = std::sqrt(ss / (n - 1));
  for (double& v : z) v = mean + sd * (v - m) / s;
  return z;
}

TEST(EnsembleGate, SyntheticEnsemblesAreBuiltExactly) {
  const auto x = ensemble(3.0, 0.5, 7);
  const auto s = stats::summarize(x);
  EXPECT_NEAR(s.mean, 3.0, 1e-14);
  EXPECT_NEAR(s.sd, 0.5, 1e-14);
}

TEST(EnsembleGate, EqualEnsemblesPass) {
  const auto x = ensemble(10.0, 1.0, 5);
  for (EnsembleTest test : {EnsembleTest::equivalence, EnsembleTest::difference}) {
    const EnsembleJudgement j = judge_ensemble(test, x, x, 2.0);
    EXPECT_EQ(j.outcome, EnsembleOutcome::pass) << j.reason;
    // d = 0, se = sqrt(2/5), dof 8: TOST t = 2 / 0.632 = 3.16, p = 0.0067.
    EXPECT_NEAR(j.tost->t_lower, 2.0 / std::sqrt(0.4), 1e-12);
    EXPECT_NEAR(j.tost->dof, 8.0, 1e-9);
    EXPECT_LT(j.tost->p, 0.01);
    EXPECT_DOUBLE_EQ(j.welch->p_two_sided, 1.0);
    EXPECT_DOUBLE_EQ(j.cohens_d, 0.0);
  }
}

TEST(EnsembleGate, ShiftOfTwoSigmaWithTenSeedsFailsAsDifferent) {
  const auto base = ensemble(10.0, 1.0, 10);
  const auto cand = ensemble(12.0, 1.0, 10);
  const EnsembleJudgement j = judge_ensemble(EnsembleTest::equivalence, base, cand, 0.5);
  EXPECT_EQ(j.outcome, EnsembleOutcome::fail) << j.reason;
  EXPECT_NEAR(j.welch->t, 2.0 / std::sqrt(0.2), 1e-9);  // 4.472
  EXPECT_NEAR(j.welch->dof, 18.0, 1e-9);
  EXPECT_LT(j.welch->p_two_sided, 1e-3);  // t table: t_{0.9995,18} = 3.922 < 4.47
  EXPECT_NEAR(j.cohens_d, 2.0, 1e-12);
  EXPECT_NE(j.reason.find("different"), std::string::npos) << j.reason;
  EXPECT_NE(j.reason.find("Cohen's d = +2"), std::string::npos) << j.reason;
  EXPECT_NE(j.reason.find("seeds 10/10"), std::string::npos) << j.reason;
  // The same under the difference test.
  EXPECT_EQ(judge_ensemble(EnsembleTest::difference, base, cand, 0.5).outcome,
            EnsembleOutcome::fail);
  // With a margin larger than the shift's interval it is equivalent instead:
  // 90 % interval 2 +- 1.734 * 0.447 = [1.22, 2.78] inside +-3.
  EXPECT_EQ(judge_ensemble(EnsembleTest::equivalence, base, cand, 3.0).outcome,
            EnsembleOutcome::pass);
}

TEST(EnsembleGate, TooFewSeedsIsInconclusiveNeverASilentPass) {
  const auto three = ensemble(1.0, 0.1, 3);
  for (const auto& [b, c] :
       {std::pair{std::vector<double>{1.0, 1.0}, std::vector<double>{1.0, 1.0}},
        std::pair{three, std::vector<double>{1.0, 1.01}},
        std::pair{std::vector<double>{0.9, 1.1}, three}}) {
    for (EnsembleTest test : {EnsembleTest::equivalence, EnsembleTest::difference}) {
      const EnsembleJudgement j = judge_ensemble(test, b, c, 100.0);
      EXPECT_EQ(j.outcome, EnsembleOutcome::inconclusive);
      EXPECT_NE(j.reason.find("inconclusive: run more seeds (at least 3 on each side)"),
                std::string::npos)
          << j.reason;
      EXPECT_FALSE(j.welch.has_value());
    }
  }
  // Three each is enough to decide.
  EXPECT_EQ(judge_ensemble(EnsembleTest::equivalence, three, three, 1.0).outcome,
            EnsembleOutcome::pass);
}

TEST(EnsembleGate, BigToleranceWithNoisySeedsIsEquivalent) {
  // sd 1 (10 % of the mean), 5 seeds, a shift of 0.3: within +-3 (30 %) equivalent,
  // TOST t = (3 - 0.3) / 0.632 = 4.27 on 8 dof.
  const auto base = ensemble(10.0, 1.0, 5);
  const auto cand = ensemble(10.3, 1.0, 5);
  const EnsembleJudgement j = judge_ensemble(EnsembleTest::equivalence, base, cand, 3.0);
  EXPECT_EQ(j.outcome, EnsembleOutcome::pass) << j.reason;
  EXPECT_NEAR(j.tost->t_upper, (0.3 - 3.0) / std::sqrt(0.4), 1e-9);
  EXPECT_LT(j.tost->p, 0.005);  // t table: t_{0.995,8} = 3.355 < 4.27
  EXPECT_NE(j.reason.find("equivalent within ±3"), std::string::npos) << j.reason;
}

TEST(EnsembleGate, NeitherEquivalentNorDifferentIsInconclusive) {
  // sd 1, 3 seeds, shift 0.5, margin 0.5: se = 0.816 on 4 dof; TOST p = 0.5, Welch p = 0.57.
  const auto base = ensemble(10.0, 1.0, 3);
  const auto cand = ensemble(10.5, 1.0, 3);
  for (EnsembleTest test : {EnsembleTest::equivalence, EnsembleTest::difference}) {
    const EnsembleJudgement j = judge_ensemble(test, base, cand, 0.5);
    EXPECT_EQ(j.outcome, EnsembleOutcome::inconclusive) << j.reason;
    EXPECT_NEAR(j.tost->p, 0.5, 1e-9);
    EXPECT_GT(j.welch->p_two_sided, 0.5);
    EXPECT_NE(j.reason.find("inconclusive: run more seeds"), std::string::npos) << j.reason;
    EXPECT_NE(j.reason.find("Welch p = 0.5"), std::string::npos) << j.reason;
    EXPECT_NE(j.reason.find("TOST p = 0.5"), std::string::npos) << j.reason;
  }
  // A significant change still inside the margin under "equivalence": not equivalent
  // (the interval crosses the margin), not beyond it: inconclusive, not a failure.
  const auto tight = ensemble(10.0, 0.1, 6);
  const auto moved = ensemble(10.45, 0.1, 6);  // t = 7.8, 90 % interval [0.35, 0.55]
  EXPECT_EQ(judge_ensemble(EnsembleTest::equivalence, tight, moved, 0.5).outcome,
            EnsembleOutcome::inconclusive);
  // A zero margin cannot show equivalence.
  const EnsembleJudgement zero = judge_ensemble(EnsembleTest::equivalence, base, base, 0.0);
  EXPECT_EQ(zero.outcome, EnsembleOutcome::inconclusive);
  EXPECT_FALSE(zero.tost.has_value());
}

TEST(EnsembleGate, DifferenceTestFailsASmallButSignificantChange) {
  // sd 0.01, 10 seeds, shift 0.05 (t = 11): within +-0.5 equivalent, but a change.
  const auto base = ensemble(1.0, 0.01, 10);
  const auto cand = ensemble(1.05, 0.01, 10);
  EXPECT_EQ(judge_ensemble(EnsembleTest::equivalence, base, cand, 0.5).outcome,
            EnsembleOutcome::pass);
  const EnsembleJudgement j = judge_ensemble(EnsembleTest::difference, base, cand, 0.5);
  EXPECT_EQ(j.outcome, EnsembleOutcome::fail);
  EXPECT_NE(j.reason.find("a change is shown"), std::string::npos) << j.reason;
  EXPECT_THROW(judge_ensemble(EnsembleTest::exact, base, cand, 0.5), InputError);
}

TEST(EnsembleGate, SamplesBeyondADoublesRangeAreInconclusiveNotACrash) {
  const std::vector<double> huge = {1e308, -1e308, 1e308};
  const EnsembleJudgement j = judge_ensemble(EnsembleTest::equivalence, huge, huge, 1.0);
  EXPECT_EQ(j.outcome, EnsembleOutcome::inconclusive);
  EXPECT_NE(j.reason.find("overflows a double"), std::string::npos) << j.reason;
}

// --- through run_gate

results::Metric noisy(const std::string& name, const std::vector<double>& seeds) {
  results::Metric m = metric(name, stats::summarize(seeds).mean, 0.0, 0.0);
  m.comparison = results::Comparison::info;
  m.reference.reset();
  m.samples = seeds;
  return m;
}

std::vector<results::CaseResult> run_of(const std::vector<double>& u_ms,
                                        const std::vector<double>& overshoot, double steps) {
  results::Metric det = metric("steps", steps, 0.0, 0.0);
  det.comparison = results::Comparison::info;
  det.reference.reset();
  return {simple_case("validation/conical_ums", "standard",
                      {noisy("u_ms", u_ms), noisy("overshoot", overshoot), det})};
}

Acceptance ensemble_rules(EnsembleTest test = EnsembleTest::equivalence) {
  Acceptance a;
  AcceptanceRule r;
  r.pattern = "validation/conical_ums/*";
  r.tol_rel = 0.05;  // +-5 % of the baseline mean
  r.test = test;
  a.rules.push_back(r);
  return a;
}

const GateRow& row(const GateResult& g, const std::string& metric_name) {
  for (const auto& r : g.rows)
    if (r.key == "validation/conical_ums/standard/" + metric_name) return r;
  throw std::runtime_error("no row " + metric_name);
}

TEST(EnsembleGate, RunGateJudgesEnsemblesAndKeepsExactToleranceForDeterministicMetrics) {
  const auto base = baseline_from(run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.01, 5), 1000));
  // u_ms equal in distribution (another 5 seeds with the same mean and sd), overshoot
  // shifted by 20 % with 5 seeds, steps deterministic and unchanged.
  auto cand = run_of(ensemble(0.20, 0.002, 5), ensemble(0.6, 0.01, 5), 1000);
  GateResult g = run_gate(base, cand, ensemble_rules());
  EXPECT_EQ(row(g, "u_ms").status, GateStatus::pass) << row(g, "u_ms").reason;
  ASSERT_TRUE(row(g, "u_ms").ensemble.has_value());
  EXPECT_NEAR(*row(g, "u_ms").allowed, 0.01, 1e-15);  // 5 % of 0.20
  EXPECT_EQ(row(g, "overshoot").status, GateStatus::fail);
  EXPECT_EQ(row(g, "steps").status, GateStatus::pass);
  EXPECT_FALSE(row(g, "steps").ensemble.has_value());
  EXPECT_FALSE(g.accepted());
  const std::string text = format_gate_report(g);
  EXPECT_NE(text.find("equivalent within ±0.01: Welch p = 1, TOST p = "), std::string::npos)
      << text;
  EXPECT_NE(text.find("(equivalence, rule 1 (validation/conical_ums/*))"), std::string::npos)
      << text;
  EXPECT_NE(text.find("\nREJECTED: 1 of 3 metrics failed\n"), std::string::npos) << text;

  // The deterministic metric under the same rule: exact tolerance, 5 % of 1000.
  cand = run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.01, 5), 1049);
  EXPECT_TRUE(run_gate(base, cand, ensemble_rules()).accepted());
  cand = run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.01, 5), 1051);
  g = run_gate(base, cand, ensemble_rules());
  EXPECT_EQ(row(g, "steps").status, GateStatus::fail);
  EXPECT_NE(row(g, "steps").reason.find("exceeds the tolerance"), std::string::npos);

  // Samples without a test rule: the values (seed means) are compared exactly, as before.
  cand = run_of(ensemble(0.20, 0.002, 5), ensemble(0.5000001, 0.01, 5), 1000);
  g = run_gate(base, cand, Acceptance{});
  EXPECT_EQ(row(g, "overshoot").status, GateStatus::pass);
  EXPECT_FALSE(row(g, "overshoot").ensemble.has_value());
}

TEST(EnsembleGate, InconclusiveRowsRejectUnlessAllowed) {
  const auto base = baseline_from(run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.05, 3), 1000));
  // overshoot: sd 10 % of the mean, 3 seeds, margin 5 %: cannot be decided.
  const auto cand = run_of(ensemble(0.20, 0.002, 5), ensemble(0.51, 0.05, 3), 1000);
  GateResult g = run_gate(base, cand, ensemble_rules());
  EXPECT_EQ(row(g, "overshoot").status, GateStatus::inconclusive) << row(g, "overshoot").reason;
  EXPECT_EQ(g.failed, 0);
  EXPECT_EQ(g.inconclusive, 1);
  EXPECT_FALSE(g.accepted());
  std::string text = format_gate_report(g);
  EXPECT_NE(text.find("3 metrics: 2 pass, 0 failed, 0 new, 0 ignored, 0 known disagreements, 1 "
                      "inconclusive\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("REJECTED: 1 of 3 metrics inconclusive (run more seeds, or accept them "
                      "with --allow-inconclusive)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("inconclusive: run more seeds"), std::string::npos) << text;

  g = run_gate(base, cand, ensemble_rules(), {.allow_inconclusive = true});
  EXPECT_TRUE(g.accepted());
  text = format_gate_report(g);
  EXPECT_NE(text.find("ACCEPTED (3 metrics; 1 inconclusive, allowed by --allow-inconclusive)"),
            std::string::npos)
      << text;
  // --allow-inconclusive does not let a failure through.
  const auto worse = run_of(ensemble(0.25, 0.002, 5), ensemble(0.51, 0.05, 3), 1000);
  g = run_gate(base, worse, ensemble_rules(), {.allow_inconclusive = true});
  EXPECT_FALSE(g.accepted());
  EXPECT_NE(format_gate_report(g).find("REJECTED: 1 of 3 metrics failed, 1 inconclusive"),
            std::string::npos);
}

TEST(EnsembleGate, SamplesOnOneSideOnlyAreInconclusive) {
  auto single = run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.01, 5), 1000);
  single[0].metrics[0].samples.clear();  // u_ms from one seed
  const auto ens = run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.01, 5), 1000);
  GateResult g = run_gate(baseline_from(single), ens, ensemble_rules());
  EXPECT_EQ(row(g, "u_ms").status, GateStatus::inconclusive);
  EXPECT_NE(row(g, "u_ms").reason.find("the baseline carries no samples"), std::string::npos);
  g = run_gate(baseline_from(ens), single, ensemble_rules());
  EXPECT_EQ(row(g, "u_ms").status, GateStatus::inconclusive);
  EXPECT_NE(row(g, "u_ms").reason.find("the candidate carries no samples"), std::string::npos);
}

TEST(EnsembleGate, DifferenceRuleAndKnownDisagreementsUseTheEnsembles) {
  const auto base = baseline_from(run_of(ensemble(0.20, 0.0002, 8), ensemble(0.5, 0.01, 5), 1000));
  // u_ms moved by 1 % (inside the 5 % margin) with a tiny spread: a change is shown.
  const auto cand = run_of(ensemble(0.202, 0.0002, 8), ensemble(0.5, 0.01, 5), 1000);
  EXPECT_EQ(row(run_gate(base, cand, ensemble_rules()), "u_ms").status, GateStatus::pass);
  const GateResult g = run_gate(base, cand, ensemble_rules(EnsembleTest::difference));
  EXPECT_EQ(row(g, "u_ms").status, GateStatus::fail);

  // A known disagreement (the mean fails its own check): the ensembles bound its drift.
  auto judged = [](std::vector<results::CaseResult> run) {
    run[0].metrics[0].reference = 0.3;
    run[0].metrics[0].tol_rel = 0.1;
    run[0].metrics[0].comparison = results::Comparison::within;
    return run;
  };
  Acceptance known = ensemble_rules();
  known.rules[0].known_disagreement = true;
  known.rules[0].note = "u_ms below the experiment";
  const auto kb =
      baseline_from(judged(run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.01, 5), 1000)));
  GateResult k =
      run_gate(kb, judged(run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.01, 5), 1000)), known);
  EXPECT_EQ(row(k, "u_ms").status, GateStatus::known) << row(k, "u_ms").reason;
  EXPECT_TRUE(k.accepted());
  k = run_gate(kb, judged(run_of(ensemble(0.24, 0.002, 5), ensemble(0.5, 0.01, 5), 1000)), known);
  EXPECT_EQ(row(k, "u_ms").status, GateStatus::fail);
  EXPECT_NE(row(k, "u_ms").reason.find("but moved: different"), std::string::npos)
      << row(k, "u_ms").reason;
}

TEST(EnsembleGate, BaselineKeepsSamplesAndTheDiffShowsTheirChange) {
  ScratchDir tmp;
  const auto run = run_of(ensemble(0.20, 0.002, 5), ensemble(0.5, 0.01, 5), 1000);
  const Baseline b = baseline_from(run);
  write_baseline(b, tmp.path() / "b.json");
  const Baseline r = read_baseline(tmp.path() / "b.json");
  EXPECT_EQ(r.metrics.at("validation/conical_ums/standard/u_ms").samples,
            run[0].metrics[0].samples);
  EXPECT_TRUE(r.metrics.at("validation/conical_ums/standard/steps").samples.empty());
  const auto json = nlohmann::json::parse(slurp(tmp.path() / "b.json"));
  EXPECT_EQ(json["metrics"]["validation/conical_ums/standard/u_ms"]["samples"].size(), 5u);
  // A deterministic metric has no samples key: baselines of deterministic suites unchanged.
  EXPECT_FALSE(json["metrics"]["validation/conical_ums/standard/steps"].contains("samples"));

  // Same means, other seeds: the diff counts the change and says how many seeds.
  auto other = run;
  other[0].metrics[0].samples = ensemble(0.20, 0.003, 6);
  const std::string diff = format_baseline_diff(b, baseline_from(other));
  EXPECT_NE(diff.find("changed  validation/conical_ums/standard/u_ms"), std::string::npos) << diff;
  EXPECT_NE(diff.find("(6 seeds)"), std::string::npos) << diff;
  EXPECT_NE(diff.find("0 added, 0 removed, 1 changed, 2 unchanged"), std::string::npos) << diff;
}

std::string baseline_error(const std::string& entry) {
  ScratchDir tmp;
  spit(
      tmp.path() / "b.json",
      R"({"schema": "fbvv-baseline/1", "created_utc": "x", "provenance": {}, "metrics": {"s/c/m": )" +
          entry + "}}");
  try {
    read_baseline(tmp.path() / "b.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EnsembleGate, BaselineSamplesAreReadStrictly) {
  EXPECT_EQ(baseline_error(R"({"value": 1, "unit": "1"})"), "no error");  // old files unchanged
  EXPECT_EQ(baseline_error(R"({"value": 1, "unit": "1", "samples": [0.5, 1.5]})"), "no error");
  std::string e = baseline_error(R"({"value": 1, "unit": "1", "samples": [1]})");
  EXPECT_NE(e.find("b.json: key 'metrics.s/c/m.samples' (metric 's/c/m'): a metric's samples "
                   "need at least 2 values"),
            std::string::npos)
      << e;
  e = baseline_error(R"({"value": 1, "unit": "1", "samples": [1, "inf"]})");
  EXPECT_NE(e.find("key 'metrics.s/c/m.samples[1]'"), std::string::npos) << e;
  e = baseline_error(R"({"value": 1, "unit": "1", "samples": {"a": 1}})");
  EXPECT_NE(e.find("expected an array"), std::string::npos) << e;
}

// --- the acceptance file's `test`

std::string acceptance_error(const std::string& toml) {
  try {
    parse_acceptance(toml, "acceptance.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EnsembleGate, AcceptanceTestKey) {
  const Acceptance a = parse_acceptance(R"(
[[rule]]
pattern = "*/u_ms*"
tol_rel = 0.05
test = "equivalence"

[[rule]]
pattern = "*/overshoot"
tol_abs = 0.02
test = "difference"

[[rule]]
pattern = "*"
test = "exact"
)",
                                        "acceptance.toml");
  EXPECT_EQ(a.resolve("v/c/u_ms_sd").test, EnsembleTest::equivalence);
  EXPECT_EQ(a.resolve("v/c/overshoot").test, EnsembleTest::difference);
  EXPECT_EQ(a.resolve("v/c/steps").test, EnsembleTest::exact);
  EXPECT_EQ(Acceptance{}.resolve("v/c/steps").test, EnsembleTest::exact);

  EXPECT_NE(acceptance_error("[[rule]]\npattern = \"a\"\ntol_rel = 0.1\ntest = \"tost\"\n")
                .find("unknown test 'tost' (allowed: \"exact\", \"equivalence\", \"difference\")"),
            std::string::npos);
  EXPECT_NE(acceptance_error("[[rule]]\npattern = \"a\"\ntol_rel = 0.1\ntest = 1\n")
                .find("key 'test' in [[rule]] number 1 must be a string"),
            std::string::npos);
  EXPECT_NE(acceptance_error("[[rule]]\npattern = \"a\"\ntest = \"equivalence\"\n")
                .find("needs tol_abs or tol_rel in the same rule"),
            std::string::npos);
  EXPECT_NE(acceptance_error(
                "[[rule]]\npattern = \"a\"\ntol_abs = 1\nignore = true\ntest = \"difference\"\n")
                .find("contradict"),
            std::string::npos);
}

}  // namespace
}  // namespace fbvv::report
