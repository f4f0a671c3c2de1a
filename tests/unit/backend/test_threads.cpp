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

}  // namespace
}  // namespace demcp::threads
