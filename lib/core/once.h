#pragma once
/// A once-only initialization without a system call. On glibc, std::call_once wakes the futex after every
/// initialization whether or not a thread waits on it: a system call per call, about a microsecond or two on
/// this project's virtual machine, and the distance fields set up thousands of bricks per plan that way.
/// Here the first caller runs the initializer; a caller that finds it running (rare: two threads wanting the
/// same brick at once) yields until it is done. An initializer that throws leaves the flag unset, so the next
/// caller runs it again (as std::call_once does).
#include <atomic>
#include <cstdint>
#include <thread>

namespace anthroplan {

class OnceFlag {
 public:
  template <class Init>
  void call(Init&& init) {
    if (state_.load(std::memory_order_acquire) == kDone) return;
    for (;;) {
      uint8_t seen = kUnset;
      if (state_.compare_exchange_strong(seen, kRunning, std::memory_order_acquire)) {
        try {
          init();
        } catch (...) {
          state_.store(kUnset, std::memory_order_release);
          throw;
        }
        state_.store(kDone, std::memory_order_release);
        return;
      }
      if (seen == kDone) return;
      std::this_thread::yield();
    }
  }

 private:
  static constexpr uint8_t kUnset = 0, kRunning = 1, kDone = 2;
  std::atomic<uint8_t> state_{kUnset};
};

}  // namespace anthroplan
