#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/parallel.h"

namespace anthroplan {
namespace {

TEST(ParallelFor, EveryIndexOnceAtAnyThreadCount) {
  for (size_t threads : {0, 1, 2, 3, 7, 100}) {
    std::vector<int> calls(50, 0);
    std::vector<double> value(50, 0.0);
    parallel_for(calls.size(), [&](size_t i) {
      ++calls[i];  // each index is one thread's
      value[i] = 0.5 * static_cast<double>(i * i);
    }, threads);
    for (size_t i = 0; i < calls.size(); ++i) {
      EXPECT_EQ(calls[i], 1) << "threads " << threads << ", index " << i;
      EXPECT_EQ(value[i], 0.5 * static_cast<double>(i * i));
    }
  }
  std::atomic<int> none{0};
  parallel_for(0, [&](size_t) { ++none; });
  EXPECT_EQ(none.load(), 0);
}

TEST(ParallelFor, AThrownErrorReachesTheCallerAfterAllStop) {
  std::atomic<int> done{0};
  EXPECT_THROW(parallel_for(40, [&](size_t i) {
                 if (i == 17) throw std::runtime_error("index 17");
                 ++done;
               }, 2),
               std::runtime_error);
  EXPECT_GE(done.load(), 20);  // the other thread's share ran to its end
}

}  // namespace
}  // namespace anthroplan
