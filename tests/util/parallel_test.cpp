#include "util/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace uavplan::util {
namespace {

TEST(ParallelFor, RunsEveryItemExactlyOnceForAnyThreadCount) {
  for (unsigned threads : {0U, 1U, 2U, 7U, 64U}) {
    std::vector<int> hits(1000, 0);
    parallel_for(hits.size(), threads, [&](std::size_t i) { hits[i] += 1; });
    EXPECT_EQ(std::accumulate(hits.begin(), hits.end(), 0), 1000) << threads;
    for (int h : hits) ASSERT_EQ(h, 1);
  }
  int calls = 0;
  parallel_for(0, 4, [&](std::size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, AWorkerExceptionReachesTheCallerAndStopsNewItems) {
  std::atomic<int> started{0};
  EXPECT_THROW(parallel_for(100000, 4,
                            [&](std::size_t i) {
                              ++started;
                              if (i == 10) throw std::runtime_error("item 10");
                            }),
               std::runtime_error);
  // Items already claimed finish; the rest never start.
  EXPECT_LT(started.load(), 100000);
}

TEST(ParallelFor, WorkerCountIsBoundedByTheItems) {
  EXPECT_EQ(worker_count(8, 3), 3U);
  EXPECT_EQ(worker_count(2, 100), 2U);
  EXPECT_EQ(worker_count(5, 0), 1U);
  EXPECT_GE(worker_count(0, 100), 1U);
}

}  // namespace
}  // namespace uavplan::util
