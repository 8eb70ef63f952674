#include "lq/util/parallel_tasks.h"

#include <atomic>
#include <chrono>
#include <thread>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "lq/util/errors.h"

namespace lq {
namespace {

TEST(ParallelTasks, RunsEveryTaskOnceOnAnyThreadCount) {
  for (int threads : {1, 2, 5}) {
    std::vector<int> hits(1000, 0);
    std::vector<std::atomic<int>> workers_seen(threads);
    parallel_tasks(1000, threads, [&](int worker, int i) {
      ++hits[i];
      ++workers_seen[worker];
    }, {}, {}, "test");
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(hits[i], 1) << "task " << i << ", threads " << threads;
    int total = 0;
    for (auto& w : workers_seen) total += w;
    EXPECT_EQ(total, 1000);
  }
  parallel_tasks(0, 2, [](int, int) { FAIL() << "no task to run"; }, {}, {}, "none");
}

TEST(ParallelTasks, ReportsWeightedProgressAndCancels) {
  std::vector<double> seen;
  parallel_tasks(50, 2, [](int, int) {}, [](int i) { return static_cast<long long>(i + 1); },
                 [&](double x, const std::string& phase) {
                   EXPECT_EQ(phase, "work");
                   seen.push_back(x);
                   return true;
                 },
                 "work");
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_LE(seen[i - 1], seen[i]);
  // Tasks that take a little time, so that stopping early is observable even on a loaded machine.
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_tasks(20000, 2, [&](int, int) {
    ++ran;
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }, {},
                              [](double x, const std::string&) { return x < 0.2; }, "work"),
               Cancelled);
  EXPECT_LT(ran.load(), 20000) << "cancelling stops the remaining tasks";
}

TEST(ParallelTasks, RethrowsTheFirstError) {
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_tasks(20000, 2, [&](int, int i) {
    ++ran;
    if (i == 10) throw std::runtime_error("task 10 failed");
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }, {}, {}, "work"), std::runtime_error);
  EXPECT_LT(ran.load(), 20000) << "an error stops the other threads";
}

}  // namespace
}  // namespace lq
