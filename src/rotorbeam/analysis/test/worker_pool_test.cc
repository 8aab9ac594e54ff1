#include "rotorbeam/analysis/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace rotorbeam {
namespace {

// Every task runs once, on the pool's threads, while the submitter waits for completions one
// count at a time: the counts it sees rise to the number submitted.
TEST(WorkerPool, RunsEveryTaskOnceAndCountsThemDone) {
  WorkerPool pool(3);
  std::vector<std::atomic<int>> runs(50);
  for (auto& r : runs) r = 0;
  for (int k = 0; k < 50; ++k) pool.Submit([&runs, k] { ++runs[k]; });
  int seen = 0;
  while (seen < 50) {
    const int now = pool.WaitForMore(seen);
    ASSERT_GT(now, seen);
    seen = now;
  }
  pool.Finish();
  for (int k = 0; k < 50; ++k) EXPECT_EQ(runs[k], 1) << k;
  EXPECT_EQ(pool.Completed(), 50);
}

// A task's exception reaches the submitter at Finish; the other tasks still run.
TEST(WorkerPool, FinishRethrowsATasksException) {
  WorkerPool pool(2);
  std::atomic<int> ran = 0;
  pool.Submit([] { throw std::runtime_error("task failed"); });
  for (int k = 0; k < 5; ++k) pool.Submit([&ran] { ++ran; });
  EXPECT_THROW(pool.Finish(), std::runtime_error);
  EXPECT_EQ(ran, 5);
  pool.Finish();  // the exception is reported once
}

}  // namespace
}  // namespace rotorbeam
