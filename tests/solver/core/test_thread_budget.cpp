// The thread budget (solver/core/thread_budget.hpp): the cores left by the other
// programs decide the threads, within [1, requested]; a fixed budget never changes.
#include <gtest/gtest.h>

#include <omp.h>

#include "solver/core/thread_budget.hpp"

namespace fbvv {
namespace {

TEST(ThreadBudget, UsesTheCoresTheOtherProgramsLeave) {
  // 2 cores; this run kept 2 busy and nobody else: both stay.
  EXPECT_EQ(ThreadBudget::threads_for(2, 2, 2.0, 2.0, 2.0), 2);
  // Another program keeps one core busy (machine 2, own 1): one thread.
  EXPECT_EQ(ThreadBudget::threads_for(2, 2, 2.0, 2.0, 1.0), 1);
  // Another 2-thread run keeps both busy: still at least one thread.
  EXPECT_EQ(ThreadBudget::threads_for(2, 2, 2.0, 2.0, 0.0), 1);
  // The other program went away: back to two.
  EXPECT_EQ(ThreadBudget::threads_for(2, 2, 2.0, 1.0, 1.0), 2);
  // Never more than requested, nor than the cores this process may use.
  EXPECT_EQ(ThreadBudget::threads_for(2, 8, 8.0, 0.5, 0.5), 2);
  EXPECT_EQ(ThreadBudget::threads_for(8, 3, 16.0, 1.0, 1.0), 3);
  // A little background load (0.2 cores) does not cost a whole core.
  EXPECT_EQ(ThreadBudget::threads_for(2, 2, 2.0, 2.0, 1.8), 2);
  EXPECT_EQ(ThreadBudget::threads_for(2, 2, 2.0, 2.0, 1.2), 1);
}

TEST(ThreadBudget, AFixedBudgetKeepsItsThreadCount) {
  ThreadBudget fixed(2, /*adaptive=*/false);
  EXPECT_EQ(fixed.threads(), 2);
  EXPECT_EQ(fixed.update(), 2);
  EXPECT_EQ(omp_get_max_threads(), 2);
  ThreadBudget one(1);
  EXPECT_EQ(one.update(), 1);
  EXPECT_EQ(omp_get_max_threads(), 1);
}

TEST(ThreadBudget, ZeroMeansTheOpenMpDefaultWithinTheAvailableCores) {
  omp_set_num_threads(1);
  ThreadBudget b(0);
  EXPECT_EQ(b.requested(), 1);
  EXPECT_GE(ThreadBudget::available_cores(), 1);
}

}  // namespace
}  // namespace fbvv
