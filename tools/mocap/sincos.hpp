// sin and cos of one angle together, for the per-key Euler conversions of ingest (a few hundred
// thousand per take, where libm's sincos was two thirds of the conversion). Within about one ulp of
// the exact values, like libm's, so that the quaternions written as floats come out the same; and the
// same on every machine (libm's results may change between its versions).
//
// Method: the angle is reduced to r in [-pi/4, pi/4] with x = r + k * pi/2, pi/2 split in three
// parts (so that r keeps its precision near multiples of pi/2); sin r and cos r are their Taylor
// series (the truncation error is below 1e-19 on that interval), and the quadrant k picks and signs them.
#pragma once

#include <cmath>
#include <cstddef>

namespace ringside::pipeline::detail {

inline void sincos_reduced(double r, double r_tail, double& s, double& c) {
  const double z = r * r;
  // sin r = r - r^3/3! + ... + r^17/17!; cos r = 1 - r^2/2! + ... + r^18/18!
  constexpr double s3 = -1.0 / 6, s5 = 1.0 / 120, s7 = -1.0 / 5040, s9 = 1.0 / 362880, s11 = -1.0 / 39916800,
                   s13 = 1.0 / 6227020800.0, s15 = -1.0 / 1307674368000.0, s17 = 1.0 / 355687428096000.0;
  constexpr double c4 = 1.0 / 24, c6 = -1.0 / 720, c8 = 1.0 / 40320, c10 = -1.0 / 3628800, c12 = 1.0 / 479001600,
                   c14 = -1.0 / 87178291200.0, c16 = 1.0 / 20922789888000.0, c18 = -1.0 / 6402373705728000.0;
  // Estrin's scheme: the terms in pairs, so that the multiplications do not wait on each other.
  const double z2 = z * z, z4 = z2 * z2;
  const double ps = (s5 + z * s7) + z2 * (s9 + z * s11) + z4 * ((s13 + z * s15) + z2 * s17);
  // The small terms first, the leading r last; the tail enters through its derivative (cos r ~ 1 - z/2).
  s = r + (r * z * (s3 + z * ps) + r_tail * (1 - 0.5 * z));
  const double pc = (c6 + z * c8) + z2 * (c10 + z * c12) + z4 * ((c14 + z * c16) + z2 * c18);
  const double hz = 0.5 * z;
  const double w = 1 - hz;
  // 1 - hz rounded, plus what that rounding lost, plus the higher terms and the tail's -r * r_tail.
  c = w + (((1 - w) - hz) + (z2 * (c4 + z * pc) - r * r_tail));
}

// The reduction and the quadrant, without branches, so that a loop over many angles vectorizes.
// Exact for |x| < 1e5 other than zero (sincos() below handles both).
inline void sincos_core(double x, double& s, double& c) {
  // pi/2 = p1 + p2 + p3 + ..., p1 and p2 with 33 significant bits each, so that k * p1 and k * p2
  // are exact for |k| < 2^20.
  constexpr double p1 = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double p2 = 6.07710050630396597660e-11;  // next 33 bits
  constexpr double p3 = 2.02226624879595063154e-21;  // the rest, to double precision
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  // Round to the nearest integer by adding and taking off 1.5 * 2^52 (no libm call on plain x86-64).
  constexpr double round_bias = 6755399441055744.0;
  const double k = (x * two_over_pi + round_bias) - round_bias;
  // x - k*p1 is exact (Sterbenz); k*p2 and k*p3 are taken off with the rounding errors carried.
  const double a = x - k * p1;
  const double b = -(k * p2);
  // r1 + e1 = a + b exactly (Knuth's two-sum: no assumption on which is larger).
  const double r1 = a + b;
  const double bv = r1 - a;
  const double e1 = (a - (r1 - bv)) + (b - bv);
  const double b3 = k * p3;
  const double r = r1 + (e1 - b3);
  const double r_tail = (r1 - r) + (e1 - b3);
  double sr, cr;
  sincos_reduced(r, r_tail, sr, cr);
  // The quadrant picks and signs them (one term of each sum is zero, the other exact). Integer
  // parts by the same rounding, so that everything stays in doubles: m = k mod 4, odd = k mod 2.
  const double m = k - 4 * ((k * 0.25 - 0.375 + round_bias) - round_bias);
  const double h = (m * 0.5 - 0.25 + round_bias) - round_bias;  // m >= 2: sin is negated
  const double odd = m - 2 * h;
  const double hc = odd + h - 2 * odd * h;                        // m is 1 or 2: cos is negated
  const double ss = 1 - 2 * h, cs = 1 - 2 * hc;
  s = ss * (odd * cr + (1 - odd) * sr);
  c = cs * (odd * sr + (1 - odd) * cr);
}

inline void sincos(double x, double& s, double& c) {
  if (x == 0) {  // keeps the sign of zero, as libm does
    s = x;
    c = 1;
  } else if (!(std::abs(x) < 1e5)) {  // far beyond any joint angle: libm's full reduction
    s = std::sin(x);
    c = std::cos(x);
  } else {
    sincos_core(x, s, c);
  }
}

inline void sincos_fixups(const double* x, double* s, double* c, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (x[i] == 0 || !(std::abs(x[i]) < 1e5)) sincos(x[i], s[i], c[i]);
}

inline void sincos_n_portable(const double* x, double* s, double* c, size_t n) {
  for (size_t i = 0; i < n; ++i) sincos_core(x[i], s[i], c[i]);
  sincos_fixups(x, s, c, n);
}

#if defined(__x86_64__) && defined(__GNUC__)
// The same loop in 4-wide AVX2 where the processor has it: the same operations in the same order
// (AVX2 alone has no fused multiply-add to contract them into), so the same bits as the portable one.
__attribute__((target("avx2"))) inline void sincos_n_avx2(const double* x, double* s, double* c, size_t n) {
  for (size_t i = 0; i < n; ++i) sincos_core(x[i], s[i], c[i]);
  sincos_fixups(x, s, c, n);
}
#endif

// sin and cos of n angles.
inline void sincos_n(const double* x, double* s, double* c, size_t n) {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return sincos_n_avx2(x, s, c, n);
#endif
  sincos_n_portable(x, s, c, n);
}

}  // namespace ringside::pipeline::detail
