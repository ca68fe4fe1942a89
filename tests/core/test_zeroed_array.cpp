#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

#include "core/zeroed_array.h"

namespace anthroplan {
namespace {

TEST(ZeroedArray, SmallAndMappedArraysStartZeroAndKeepWhatIsWritten) {
  // 1,000 bytes come from the heap, 4 MiB from a mapping of their own: both read zero everywhere at first.
  for (size_t n : {size_t{1000}, size_t{1} << 22}) {
    ZeroedArray<uint8_t> a(n);
    ASSERT_EQ(a.size(), n);
    for (size_t i = 0; i < n; i += 997) EXPECT_EQ(a[i], 0) << "n " << n << ", index " << i;
    a[0] = 1;
    a[n - 1] = 2;
    a[n / 2] = 3;
    EXPECT_EQ(a[0], 1);
    EXPECT_EQ(a[n - 1], 2);
    EXPECT_EQ(a[n / 2], 3);
    a.reset(n);  // zero again
    EXPECT_EQ(a[0], 0);
    EXPECT_EQ(a[n - 1], 0);
    EXPECT_EQ(a[n / 2], 0);
  }
}

TEST(ZeroedArray, CopiesAreDeepAndMovesTakeTheValues) {
  ZeroedArray<int64_t> a(size_t{1} << 18);  // 2 MiB: mapped
  a[5] = -7;
  a[(size_t{1} << 18) - 1] = 42;
  ZeroedArray<int64_t> b = a;
  b[5] = 9;
  EXPECT_EQ(a[5], -7);
  EXPECT_EQ(b[5], 9);
  EXPECT_EQ(b[(size_t{1} << 18) - 1], 42);
  ZeroedArray<int64_t> c = std::move(a);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(c[5], -7);
  c = ZeroedArray<int64_t>(3);
  EXPECT_EQ(c.size(), 3u);
  EXPECT_EQ(c[2], 0);
  c.reset(0);
  EXPECT_TRUE(c.empty());
}

TEST(ZeroedArray, GrowingKeepsTheValuesAndAddsZeros) {
  // From the heap to the heap, from the heap to a mapping, and a mapping grown (mremap).
  for (auto [from, to] : {std::pair{size_t{100}, size_t{1000}}, std::pair{size_t{1000}, size_t{1} << 16},
                          std::pair{size_t{1} << 16, size_t{1} << 20}}) {
    ZeroedArray<int64_t> a(from);
    for (size_t i = 0; i < from; i += 7) a[i] = static_cast<int64_t>(i) + 1;
    a.grow(to);
    ASSERT_EQ(a.size(), to);
    for (size_t i = 0; i < from; ++i) ASSERT_EQ(a[i], i % 7 == 0 ? static_cast<int64_t>(i) + 1 : 0) << "index " << i;
    for (size_t i = from; i < to; i += 13) ASSERT_EQ(a[i], 0) << "index " << i;
    a[to - 1] = -1;
    EXPECT_EQ(a[to - 1], -1);
    a.grow(from);  // never shrinks
    EXPECT_EQ(a.size(), to);
  }
}

}  // namespace
}  // namespace anthroplan
