#pragma once
// Runs n independent jobs on worker threads. done(i, result) is called under a
// lock as each job ends (completion order), so results can be saved at once.
// The first exception stops the remaining work and is rethrown.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace sb::bench {

/// Results of fn(0) .. fn(n-1), in index order.
template <typename R, typename Fn, typename Done>
std::vector<R> RunParallel(int n, int jobs, Fn fn, Done done) {
  std::vector<R> results(n);
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mu;
  auto worker = [&] {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n || failed.load()) return;
      try {
        R r = fn(i);
        std::lock_guard<std::mutex> lock(mu);
        done(i, r);
        results[i] = std::move(r);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  const int t = std::max(1, std::min(jobs, n));
  std::vector<std::thread> threads;
  for (int k = 1; k < t; ++k) threads.emplace_back(worker);
  worker();
  for (auto& th : threads) th.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace sb::bench
