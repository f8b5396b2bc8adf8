// The thread count of a new run without --threads (run/default_threads.hpp): the cores the load
// average leaves free, at least 1, at most the cores.
#include "run/default_threads.hpp"

#include <gtest/gtest.h>

#include <limits>

using capsim::default_threads;

TEST(DefaultThreads, IdleTwoCoresGiveTwo) {
  EXPECT_EQ(default_threads(2, 0.0), 2);
  EXPECT_EQ(default_threads(2, 0.3), 2);
  EXPECT_EQ(default_threads(2, 0.49), 2);
}

TEST(DefaultThreads, OneBusyProcessOnTwoCoresGivesOne) {
  EXPECT_EQ(default_threads(2, 0.51), 1);
  EXPECT_EQ(default_threads(2, 1.0), 1);
  EXPECT_EQ(default_threads(2, 1.4), 1);
}

TEST(DefaultThreads, NeverBelowOneNorAboveTheCores) {
  EXPECT_EQ(default_threads(2, 2.0), 1);
  EXPECT_EQ(default_threads(2, 7.5), 1);
  EXPECT_EQ(default_threads(1, 0.0), 1);
  EXPECT_EQ(default_threads(8, -1.0), 8);  // a negative reading counts as idle
  EXPECT_EQ(default_threads(0, 0.0), 1);   // no core count: still one thread
}

TEST(DefaultThreads, ManyCoresLeaveTheBusyOnes) {
  EXPECT_EQ(default_threads(16, 3.2), 13);
  EXPECT_EQ(default_threads(16, 15.6), 1);
}

TEST(DefaultThreads, UnknownLoadCountsAsIdle) {
  EXPECT_EQ(default_threads(2, std::nullopt), 2);
  EXPECT_EQ(default_threads(4, std::numeric_limits<double>::quiet_NaN()), 4);
}

TEST(DefaultThreads, MessageSaysTheChoiceAndHowToOverride) {
  EXPECT_EQ(capsim::default_threads_message(2, 2, 0.3), "capsim: 2 threads (2 cores, load 0.30; --threads to choose)");
  EXPECT_EQ(capsim::default_threads_message(1, 2, 1.07), "capsim: 1 thread (2 cores, load 1.07; --threads to choose)");
  EXPECT_EQ(capsim::default_threads_message(1, 1, std::nullopt),
            "capsim: 1 thread (1 core, load unknown; --threads to choose)");
}
