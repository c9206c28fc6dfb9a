// parallelFor: every index once, whatever the thread count, and the first exception rethrown
// after every thread has joined.
#include "flexarm/common/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace flexarm {
namespace {

TEST(ParallelFor, CallsTheBodyOnceForEveryIndex) {
  for (unsigned threads : {0U, 1U, 2U, 7U}) {
    for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{1000}}) {
      std::vector<std::atomic<int>> calls(count);
      parallelFor(count, threads, [&](std::size_t k) { ++calls[k]; });
      for (std::size_t k = 0; k < count; ++k) {
        EXPECT_EQ(calls[k].load(), 1) << "index " << k << ", " << threads << " threads";
      }
    }
  }
}

TEST(ParallelFor, RethrowsAnExceptionOnceAllThreadsHaveStopped) {
  std::atomic<int> calls{0};
  EXPECT_THROW(parallelFor(100, 2,
                           [&](std::size_t k) {
                             ++calls;
                             if (k == 10) {
                               throw std::runtime_error("ten");
                             }
                           }),
               std::runtime_error);
  EXPECT_GE(calls.load(), 11);
}

TEST(ParallelFor, UsesNoMoreThreadsThanJobs) {
  EXPECT_EQ(threadCount(8, 3), 3U);
  EXPECT_EQ(threadCount(2, 1000), 2U);
  EXPECT_EQ(threadCount(5, 0), 1U);
  EXPECT_GE(threadCount(0, 1000), 1U);
}

}  // namespace
}  // namespace flexarm
