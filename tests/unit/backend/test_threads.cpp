// SPDX-License-Identifier: MIT
// The thread count a run gets when none is asked for: one thread per elements_per_thread elements,
// between 1 and the threads available; an explicit request always wins.
#include <gtest/gtest.h>

#include "demcp/backend/threads.hpp"

namespace demcp::threads {
namespace {

TEST(Threads, RequestWins) {
  EXPECT_EQ(choose_thread_count(3, 10, 2), 3);
  EXPECT_EQ(choose_thread_count(1, 1'000'000, 16), 1);
}

TEST(Threads, SizeUnknownGivesAllAvailable) { EXPECT_EQ(choose_thread_count(0, 0, 8), 8); }

TEST(Threads, SmallProblemsRunOnOneThread) {
  EXPECT_EQ(choose_thread_count(0, 1, 16), 1);
  EXPECT_EQ(choose_thread_count(0, 2 * elements_per_thread - 1, 16), 1);
  EXPECT_EQ(choose_thread_count(0, 2 * elements_per_thread, 16), 2);
}

TEST(Threads, OneThreadPerShareUpToTheCores) {
  for (int available : {1, 2, 16})
    for (std::size_t k = 1; k <= 40; ++k) {
      const int n = choose_thread_count(0, k * elements_per_thread, available);
      EXPECT_EQ(n, std::min<int>(static_cast<int>(k), available)) << k << " shares, " << available << " cores";
    }
  EXPECT_EQ(choose_thread_count(0, 1000, 0), 1);  // a runtime that reports no threads still gets one
}

// /proc/loadavg: a core is busy when the runnable tasks now (the caller included) and the 1-minute
// load average both say so.
TEST(Threads, IdleCoresLeaveOutTheCoresOtherProgramsKeepBusy) {
  EXPECT_EQ(idle_cores("0.00 0.01 0.05 1/120 4242\n", 2), 2);   // only the caller runs
  EXPECT_EQ(idle_cores("1.02 0.90 0.70 2/121 4243\n", 2), 1);   // one other program, for a while
  EXPECT_EQ(idle_cores("0.10 0.05 0.01 2/121 4243\n", 2), 2);   // one that runs for an instant
  EXPECT_EQ(idle_cores("1.40 1.20 0.90 1/121 4243\n", 2), 2);   // programs that have just stopped
  EXPECT_EQ(idle_cores("8.70 8.10 6.20 9/300 4244\n", 2), 1);   // a busy machine still leaves one
  EXPECT_EQ(idle_cores("3.00 2.00 1.00 4/140 4245\n", 16), 13);
  EXPECT_EQ(idle_cores("0.00 0.00 0.00 0/100 1\n", 4), 4);      // a count of 0 is read as the caller alone
  // Unreadable or foreign text leaves the cores as they are.
  EXPECT_EQ(idle_cores("", 4), 4);
  EXPECT_EQ(idle_cores("garbage", 4), 4);
  EXPECT_EQ(idle_cores("0.1 0.2 0.3 x/10 5", 4), 4);
}

}  // namespace
}  // namespace demcp::threads
