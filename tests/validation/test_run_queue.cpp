// Unit tests: the work queue that shares a tier's runs among processes
// (validation/run_queue.hpp) without mpirun: rank 0's dispatcher bookkeeping (each run
// handed out once, in order; a failure stops the handing out; ranks that disagree on the
// tier are caught), and run_campaign driven by a queue as two ranks would drive it (each
// runs only what it was handed, only the analysing rank writes campaign/, and the runs'
// metrics are those of a serial run). The MPI transport itself is tested under
// `mpirun -np 2` by the CTest test validation.mpi-queue (tests/validation/mpi_queue_check.cmake).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <utility>

#include "results/metric_builders.hpp"
#include "tests/solver/io/case_text.hpp"
#include "validation/campaign.hpp"
#include "validation/run_queue.hpp"

namespace fbvv::validation {
namespace {

namespace fs = std::filesystem;

TEST(RunDispatcher, HandsOutEachRunOnceInOrderWhoeverAsks) {
  RunDispatcher d(3);
  EXPECT_EQ(d.next(2, 4), std::optional<std::size_t>(0));
  EXPECT_EQ(d.next(0, 4), std::optional<std::size_t>(1));
  EXPECT_EQ(d.next(2, 4), std::optional<std::size_t>(2));
  EXPECT_EQ(d.next(1, 4), std::optional<std::size_t>(3));
  EXPECT_FALSE(d.all_finished());
  EXPECT_EQ(d.next(0, 4), std::nullopt);  // none left: rank 0 has finished
  EXPECT_TRUE(d.finished(0));
  EXPECT_FALSE(d.others_finished());
  EXPECT_EQ(d.next(1, 4), std::nullopt);
  EXPECT_FALSE(d.others_finished());  // rank 2 still runs index 2
  EXPECT_EQ(d.next(2, 4), std::nullopt);
  EXPECT_TRUE(d.others_finished());
  EXPECT_TRUE(d.all_finished());
  EXPECT_EQ(d.owners(), (std::vector<int>{2, 0, 2, 1}));
  EXPECT_TRUE(d.error().empty());
  EXPECT_FALSE(d.stopped());
}

TEST(RunDispatcher, MoreRanksThanRunsFinishAtTheirFirstRequest) {
  RunDispatcher d(3);
  EXPECT_EQ(d.next(1, 1), std::optional<std::size_t>(0));
  EXPECT_EQ(d.next(2, 1), std::nullopt);
  EXPECT_EQ(d.next(0, 1), std::nullopt);
  EXPECT_FALSE(d.all_finished());
  EXPECT_EQ(d.next(1, 1), std::nullopt);
  EXPECT_TRUE(d.all_finished());
}

TEST(RunDispatcher, AFailureStopsTheHandingOutAndCountsTheRankFinished) {
  RunDispatcher d(2);
  EXPECT_EQ(d.next(0, 5), std::optional<std::size_t>(0));
  EXPECT_EQ(d.next(1, 5), std::optional<std::size_t>(1));
  d.failed(1);  // rank 1's run 1 threw
  EXPECT_TRUE(d.stopped());
  EXPECT_TRUE(d.others_finished());
  EXPECT_EQ(d.next(0, 5), std::nullopt);  // rank 0 ends after its run under way
  EXPECT_TRUE(d.all_finished());
  EXPECT_EQ(d.owners().size(), 2u);
}

TEST(RunDispatcher, RanksThatDisagreeOnTheTierGetNothingMore) {
  RunDispatcher d(2);
  EXPECT_EQ(d.next(0, 3), std::optional<std::size_t>(0));
  EXPECT_EQ(d.next(1, 2), std::nullopt);  // other arguments: another number of runs
  EXPECT_NE(d.error().find("rank 1 sees 2 runs in the tier where an earlier rank saw 3"),
            std::string::npos)
      << d.error();
  EXPECT_EQ(d.next(0, 3), std::nullopt);
  EXPECT_TRUE(d.all_finished());
}

TEST(RunDispatcher, OneRankIsTheSerialOrder) {
  RunDispatcher d(1);
  SerialRunQueue s;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(d.next(0, 3), std::optional<std::size_t>(k));
    EXPECT_EQ(s.next(3), std::optional<std::size_t>(k));
  }
  EXPECT_EQ(d.next(0, 3), std::nullopt);
  EXPECT_EQ(s.next(3), std::nullopt);
  EXPECT_TRUE(d.others_finished());  // no other rank: nothing to serve
  EXPECT_TRUE(s.wait_for_all());
}

/// A rank of a two-rank job: hands out its share of the indexes (what rank 0's
/// dispatcher gave it), records that wait_for_all() came after the last next().
class ShareQueue final : public RunQueue {
 public:
  /// `taken`: an index this rank had already been handed (its first next() returns it).
  ShareQueue(RunDispatcher& d, int rank, std::optional<std::size_t> taken = std::nullopt)
      : d_(d), rank_(rank), taken_(taken) {}
  std::optional<std::size_t> next(std::size_t count) override {
    EXPECT_FALSE(waited_);
    if (taken_) return std::exchange(taken_, std::nullopt);
    const auto i = d_.next(rank_, count);
    if (!i) asked_after_end_ = true;
    return i;
  }
  bool wait_for_all() override {
    EXPECT_TRUE(asked_after_end_) << "wait_for_all before the queue was empty";
    waited_ = true;
    return rank_ == 0;
  }
  std::string log_prefix() const override { return "[rank " + std::to_string(rank_) + "/2] "; }

 private:
  RunDispatcher& d_;
  int rank_;
  std::optional<std::size_t> taken_;
  bool waited_ = false, asked_after_end_ = false;
};

results::CaseResult count_queued_runs(const AnalysisInput& in) {
  results::CaseResult r;
  r.title = "queued";
  r.metrics.push_back(results::info("runs", static_cast<double>(in.runs.size()), "1", "runs"));
  return r;
}
FBVV_VALIDATION_CAMPAIGN("queue-test-campaign", count_queued_runs);

CampaignDefinition queue_campaign(const fs::path& dir) {
  fs::create_directories(dir);
  std::ofstream(dir / "base.toml") << io::testing::k2DCase;
  std::ofstream(dir / "campaign.toml") << R"(name = "queue-test-campaign"
title = "three runs"
base_case = "base.toml"
[[case]]
id = "a"
title = "A"
[[case]]
id = "b"
title = "B"
[[tier]]
id = "t"
description = "case a once, case b with two seeds"
seeds = [3, 4]
)";
  return load_campaign(dir);
}

TEST(CampaignQueue, EachRankRunsItsShareAndOnlyRankZeroAnalyses) {
  const fs::path dir = fs::temp_directory_path() / "fbvv-test-campaign-queue";
  fs::remove_all(dir);
  const auto d = queue_campaign(dir / "def");
  ASSERT_EQ(d.runs(d.tier("t")).size(), 4u);  // a-s3 a-s4 b-s3 b-s4
  RunDispatcher dispatcher(2);
  // Rank 0 took index 0 and runs it for a long time; meanwhile rank 1 takes 1, 2 and 3
  // and ends (it asks again and is told none is left); then rank 0 ends and analyses.
  ASSERT_EQ(dispatcher.next(0, 4), std::optional<std::size_t>(0));
  CampaignRunOptions o;
  o.output = dir / "out";
  o.progress = false;
  ShareQueue rank1(dispatcher, 1);
  o.queue = &rank1;
  const auto out1 = run_campaign(d, "t", o);
  EXPECT_EQ(out1.cases_run, 3);
  EXPECT_TRUE(out1.analysis_left);
  EXPECT_FALSE(out1.analysed());
  EXPECT_FALSE(fs::exists(dir / "out" / "t" / "campaign")) << "rank 1 wrote the analysis";
  EXPECT_FALSE(fs::exists(dir / "out" / "t" / "a-s3")) << "rank 1 ran rank 0's run";
  EXPECT_EQ(dispatcher.owners(), (std::vector<int>{0, 1, 1, 1}));
  // Rank 0's own first request was the one above (index 0): its queue returns that, then
  // asks the dispatcher again and is told none is left.
  ShareQueue rank0(dispatcher, 0, 0);
  o.queue = &rank0;
  const auto out0 = run_campaign(d, "t", o);
  EXPECT_EQ(out0.cases_run, 1);
  EXPECT_TRUE(out0.analysed());
  ASSERT_EQ(out0.result.metrics.size(), 1u);
  EXPECT_EQ(out0.result.metrics[0].value, 4.0);  // every run, whichever rank ran it
  ASSERT_TRUE(fs::exists(dir / "out" / "t" / "campaign" / "metrics.json"));
  EXPECT_TRUE(dispatcher.all_finished());

  // The same runs serially, in another folder: every run's metrics are the same (but
  // the throughput, particle_steps_per_second).
  CampaignRunOptions serial;
  serial.output = dir / "serial";
  serial.progress = false;
  const auto all = run_campaign(d, "t", serial);
  EXPECT_EQ(all.cases_run, 4);
  ASSERT_TRUE(all.analysed());
  for (const auto& r : d.runs(d.tier("t"))) {
    SCOPED_TRACE(r.id);
    const auto a = results::read_case_result(dir / "out" / "t" / r.id);
    const auto b = results::read_case_result(dir / "serial" / "t" / r.id);
    ASSERT_EQ(a.metrics.size(), b.metrics.size());
    for (std::size_t k = 0; k < a.metrics.size(); ++k) {
      EXPECT_EQ(a.metrics[k].name, b.metrics[k].name);
      // The throughput measures the machine at that moment, not the run.
      if (a.metrics[k].name.ends_with("_per_second")) continue;
      EXPECT_EQ(a.metrics[k].value, b.metrics[k].value) << a.metrics[k].name;
    }
  }
  fs::remove_all(dir);
}

TEST(CampaignQueue, ARankTakesACompleteRunAndSkipsIt) {
  const fs::path dir = fs::temp_directory_path() / "fbvv-test-campaign-queue-skip";
  fs::remove_all(dir);
  const auto d = queue_campaign(dir / "def");
  CampaignRunOptions o;
  o.output = dir / "out";
  o.progress = false;
  o.only_cases = {"a"};  // a-s3 and a-s4
  ASSERT_EQ(run_campaign(d, "t", o).cases_run, 2);
  o.only_cases.clear();
  RunDispatcher dispatcher(2);
  ShareQueue rank1(dispatcher, 1);
  o.queue = &rank1;  // rank 1 alone takes every index (rank 0 is slow to start)
  const auto out = run_campaign(d, "t", o);
  EXPECT_EQ(out.cases_skipped, 2);  // a-s3, a-s4: complete
  EXPECT_EQ(out.cases_run, 2);      // b-s3, b-s4
  EXPECT_EQ(dispatcher.owners(), (std::vector<int>{1, 1, 1, 1}));
  ShareQueue rank0(dispatcher, 0);
  o.queue = &rank0;
  const auto last = run_campaign(d, "t", o);  // nothing left for rank 0: it analyses
  EXPECT_EQ(last.cases_run + last.cases_skipped, 0);
  EXPECT_TRUE(last.analysed());
  EXPECT_EQ(last.result.metrics.at(0).value, 4.0);
  EXPECT_TRUE(dispatcher.all_finished());
  fs::remove_all(dir);
}

TEST(CampaignQueue, NoAnalysisRunsTheRunsAndLeavesTheAnalysis) {
  const fs::path dir = fs::temp_directory_path() / "fbvv-test-campaign-no-analysis";
  fs::remove_all(dir);
  const auto d = queue_campaign(dir / "def");
  CampaignRunOptions o;
  o.output = dir / "out";
  o.progress = false;
  o.analyse = false;
  o.only_cases = {"a-s3", "a-s4", "b"};  // every run: complete afterwards
  const auto out = run_campaign(d, "t", o);
  EXPECT_EQ(out.cases_run, 4);
  EXPECT_TRUE(out.analysis_left);
  EXPECT_FALSE(fs::exists(dir / "out" / "t" / "campaign"));
  o.analyse = true;
  o.only_cases.clear();
  const auto later = run_campaign(d, "t", o);  // the analysis job
  EXPECT_EQ(later.cases_run, 0);
  EXPECT_TRUE(later.analysed());
  EXPECT_TRUE(fs::exists(dir / "out" / "t" / "campaign" / "metrics.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fbvv::validation
