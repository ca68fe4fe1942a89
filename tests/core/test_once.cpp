// OnceFlag: one initialization however many threads ask at once; a throwing one is retried.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/once.h"

namespace anthroplan {

TEST(OnceFlag, ManyThreadsAskingAtOnceRunTheInitializerOnceAndAllSeeItsWork) {
  for (int round = 0; round < 200; ++round) {
    OnceFlag flag;
    std::atomic<int> runs{0};
    int value = 0;  // written by the initializer, read by every caller after call() returns
    std::atomic<bool> go{false};
    std::vector<int> seen(8, -1);
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t)
      threads.emplace_back([&, t] {
        while (!go.load()) std::this_thread::yield();
        flag.call([&] {
          ++runs;
          std::this_thread::yield();  // a slow initializer: the others find it running
          value = 42;
        });
        seen[t] = value;
      });
    go = true;
    for (auto& th : threads) th.join();
    ASSERT_EQ(runs.load(), 1) << "round " << round;
    for (int v : seen) ASSERT_EQ(v, 42) << "round " << round;
  }
}

TEST(OnceFlag, AnInitializerThatThrowsLeavesItUnsetForTheNextCaller) {
  OnceFlag flag;
  int runs = 0;
  EXPECT_THROW(flag.call([&] {
    ++runs;
    throw std::runtime_error("no");
  }),
               std::runtime_error);
  flag.call([&] { ++runs; });
  flag.call([&] { ++runs; });
  EXPECT_EQ(runs, 2);
}

}  // namespace anthroplan
