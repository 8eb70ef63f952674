#include "lq/util/parallel_tasks.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace lq {

void parallel_tasks(int n_tasks, int threads, const std::function<void(int worker, int task)>& task,
                    const std::function<long long(int task)>& weight, const Progress& progress,
                    const std::string& phase) {
  if (n_tasks <= 0) return;
  long long total = 0;
  for (int i = 0; i < n_tasks; ++i) total += weight ? weight(i) : 1;
  std::atomic<int> next{0};
  std::atomic<long long> done{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::atomic<bool> has_error{false};
  auto fail = [&]() {
    bool expected = false;
    if (has_error.compare_exchange_strong(expected, true)) error = std::current_exception();
    stop = true;
  };
  auto run_one = [&](int worker) {
    const int i = next.fetch_add(1);
    if (i >= n_tasks) return false;
    task(worker, i);
    done.fetch_add(weight ? weight(i) : 1, std::memory_order_relaxed);
    return true;
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, n_tasks); ++t)
    pool.emplace_back([&, t]() {
      try {
        while (!stop.load(std::memory_order_relaxed) && run_one(t)) {
        }
      } catch (...) {
        fail();
      }
    });
  try {
    report(progress, 0.0, phase);
    long long reported = 0;
    const long long step = std::max(1LL, total / 100);
    while (!stop.load(std::memory_order_relaxed) && run_one(0)) {
      const long long d = done.load(std::memory_order_relaxed);
      if (d - reported >= step) {
        reported = d;
        report(progress, static_cast<double>(d) / total, phase);
      }
    }
  } catch (...) {
    fail();
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  report(progress, 1.0, phase);
}

}  // namespace lq
