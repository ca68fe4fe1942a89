#pragma once
/// sin and cos of one angle together, without a library call: forward kinematics takes one pair per moving
/// joint, and the C library's sincos was half of the kinematics' time.
///
/// Contract: for |x| <= kSinCosFastRange (radians) both values are within 4.5e-16 (two ulp of 1.0) of the
/// exact ones, an absolute bound (the test measures it against std::sin and std::cos: the entries of a rotation
/// matrix need no more); beyond that range, and for infinities and NaN, the answer is std::sin and std::cos
/// themselves. Deterministic: the same bits on every call and every thread.
#include <cmath>

namespace anthroplan {

/// Below this |x| the reduction to [-pi/4, pi/4] is done in closed form (n < 2^17 quarter turns).
inline constexpr double kSinCosFastRange = 1.0e5;

inline void sin_cos(double x, double& s, double& c) {
  if (!(std::abs(x) <= kSinCosFastRange)) {  // also NaN
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // n = nearest integer to x / (pi/2), then r = x - n pi/2 with pi/2 split into three 33-bit parts (fdlibm's
  // __rem_pio2 constants): each product n * part is exact for n < 2^20, and the first difference too.
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00;
  constexpr double kPio2_2 = 6.07710050630396597660e-11;
  constexpr double kPio2_3 = 2.02226624871116645580e-21;
  constexpr double kPio2_3t = 8.47842766036889956997e-32;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer (ties to even)
  const double nd = (x * kTwoOverPi + kRound) - kRound;
  const long n = static_cast<long>(nd);
  const double r = (((x - nd * kPio2_1) - nd * kPio2_2) - nd * kPio2_3) - nd * kPio2_3t;
  // fdlibm's kernels on |r| <= pi/4 (+ rounding): sin within 1 ulp, cos as musl evaluates it.
  const double z = r * r;
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double sr = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
  const double sin_r = r + z * r * (S1 + z * sr);
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double cr = z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  const double cos_r = w + (((1.0 - w) - hz) + cr);
  switch (n & 3) {
    case 0: s = sin_r; c = cos_r; break;
    case 1: s = cos_r; c = -sin_r; break;
    case 2: s = -sin_r; c = -cos_r; break;
    default: s = -cos_r; c = sin_r; break;
  }
}

}  // namespace anthroplan
