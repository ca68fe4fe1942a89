#pragma once
/// Two doubles in one register, through GCC's vector extensions: SSE2 on x86-64, NEON on AArch64, and lane by
/// lane elsewhere. The arithmetic is IEEE lane by lane, so a packet gives each lane the bits the scalar
/// expression gives (the build contracts no multiply-adds: ISO C++ mode).
#include <cstdint>
#include <cstring>

namespace anthroplan {

using Double2 = double __attribute__((vector_size(16)));
/// A lane comparison's result: all ones (-1) where it holds, 0 where not.
using Mask2 = int64_t __attribute__((vector_size(16)));

[[gnu::always_inline]] inline Double2 load2(const double* p) {
  Double2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline void store2(double* p, Double2 v) { std::memcpy(p, &v, sizeof v); }

[[gnu::always_inline]] inline Double2 splat2(double x) { return Double2{x, x}; }

}  // namespace anthroplan
