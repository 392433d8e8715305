// The thread governor's rule on measured core use: fewer threads at once when other processes
// hold cores, more only after a whole window with room for them.
#include "impulse/thread_governor.hpp"

#include <gtest/gtest.h>

namespace {

using impulse::CoreUse;
using impulse::ThreadGovernor;

// One interval of `wall` seconds in which this process used `own` cores and other processes
// `others` cores.
CoreUse interval(double own, double others, double wall = ThreadGovernor::interval) {
  return {wall, own * wall, (own + others) * wall};
}

TEST(ThreadGovernor, KeepsAllThreadsOnAQuietMachine) {
  ThreadGovernor governor(2, 2);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(governor.decide(interval(2.0, 0.0)), 2);
  // Tick-sampled busy time can read a little low or high: 0.2 cores of others is still quiet.
  EXPECT_EQ(governor.decide(interval(1.9, 0.2)), 2);
}

TEST(ThreadGovernor, LeavesABusyCoreAtTheFirstInterval) {
  // Beside a busy loop on 2 cores, three runnable threads share them: this run 4/3, the loop 2/3.
  ThreadGovernor governor(2, 2);
  EXPECT_EQ(governor.decide(interval(4.0 / 3.0, 2.0 / 3.0)), 1);
  // Two runs of two threads at once: each sees the other on one core's worth.
  ThreadGovernor second(2, 2);
  EXPECT_EQ(second.decide(interval(1.0, 1.0)), 1);
}

TEST(ThreadGovernor, TakesTheCoreBackAfterAWholeWindow) {
  ThreadGovernor governor(2, 2);
  ASSERT_EQ(governor.decide(interval(1.0, 1.0)), 1);
  // Still busy: stays at one.
  for (int i = 0; i < 20; ++i) ASSERT_EQ(governor.decide(interval(1.0, 1.0)), 1);
  // The other process has ended: one thread, one idle core. Not before up_window has passed.
  const int before_window = static_cast<int>(ThreadGovernor::up_window / ThreadGovernor::interval) - 1;
  for (int i = 0; i < before_window; ++i) EXPECT_EQ(governor.decide(interval(1.0, 0.0)), 1) << i;
  EXPECT_EQ(governor.decide(interval(1.0, 0.0)), 2);
}

TEST(ThreadGovernor, QuietMomentsOfABusyNeighbourDoNotBringThreadsBack) {
  ThreadGovernor governor(2, 2);
  ASSERT_EQ(governor.decide(interval(1.0, 1.0)), 1);
  // The other process pauses for one interval in three: single quiet intervals, but on average
  // 2/3 of a core taken, so a second thread would not have a core of its own.
  for (int i = 0; i < 60; ++i) EXPECT_EQ(governor.decide(interval(1.0, i % 3 == 0 ? 0.0 : 1.0)), 1) << i;
}

TEST(ThreadGovernor, FitsTheCoresLeftOnALargerMachine) {
  // 8 cores, 8 threads, another job on 3 of them: 5 threads.
  ThreadGovernor governor(8, 8);
  EXPECT_EQ(governor.decide(interval(5.0, 3.0)), 5);
  // Never fewer than one, never more than the run was given.
  EXPECT_EQ(governor.decide(interval(0.5, 7.5)), 1);
  ThreadGovernor few(2, 8);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(few.decide(interval(2.0, 0.0)), 2);
}

TEST(ThreadGovernor, ReadsThisMachine) {
  // /proc/stat and the process clock: the use grows, and this process used no more of the cores
  // than all processes did (tick sampling aside, one tick per core).
  const auto first = impulse::read_core_use();
  ASSERT_TRUE(first.has_value());
  volatile double sink = 0.0;
  for (int i = 0; i < 50'000'000; ++i) sink = sink + 1e-9 * i;
  const auto second = impulse::read_core_use();
  ASSERT_TRUE(second.has_value());
  const CoreUse use = *second - *first;
  EXPECT_GT(use.wall, 0.0);
  EXPECT_GT(use.own, 0.0);
  EXPECT_LE(use.own, use.wall * impulse::affinity_cores() + 1e-3);
  EXPECT_GE(use.busy, 0.0);
}

}  // namespace
