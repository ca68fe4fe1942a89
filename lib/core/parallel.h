#pragma once
/// Work spread over the cores: indices dealt round-robin to threads. Each index's work must depend only on
/// its index (and read-only shared state), so that results do not depend on the thread count.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace anthroplan {

/// Calls work(i) for every i in [0, n) on up to `threads` threads (0: all cores; never more than n), thread t
/// taking i = t, t + T, t + 2T, ... The calling thread is thread 0. Returns when all are done; the first
/// exception a thread threw (lowest thread first) is rethrown then.
template <class Work>
void parallel_for(size_t n, Work work, size_t threads = 0) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::max<size_t>(1, std::min(threads, n));
  std::vector<std::exception_ptr> failure(threads);
  auto run = [&](size_t t) {
    try {
      for (size_t i = t; i < n; i += threads) work(i);
    } catch (...) {
      failure[t] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(run, t);
    } catch (const std::system_error&) {  // no thread to be had: do that share here
      run(t);
    }
  }
  run(0);
  for (auto& th : pool) th.join();
  for (const auto& f : failure)
    if (f) std::rethrow_exception(f);
}

}  // namespace anthroplan
