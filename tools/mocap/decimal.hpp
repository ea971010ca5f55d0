// Plain decimals ("-12.345678") read fast, for the motion values of BVH and AMC files: the same
// double std::from_chars gives, or nullptr to say "ask std::from_chars" (exponents, long mantissas,
// anything else).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace ringside::pipeline::detail {

static_assert(std::endian::native == std::endian::little, "the eight-byte scans below read little-endian words");

// Eight bytes at p, in memory order (byte 0 is the first character).
inline std::uint64_t load8(const char* p) {
  std::uint64_t w;
  std::memcpy(&w, p, 8);
  return w;
}

constexpr std::uint64_t kBytes(std::uint8_t b) { return 0x0101010101010101ull * b; }

// How many of the 8 characters in `w` (a little-endian load) are decimal digits before the first
// one that is not. A byte counts as a digit when its high nibble is 3 and adding 6 keeps it so; a
// carry out of a non-digit byte can only make a later byte fail, which ends the run no later.
inline int leading_digits(std::uint64_t w) {
  const std::uint64_t not_digit = ((w & kBytes(0xF0)) ^ kBytes(0x30)) | (((w + kBytes(0x06)) & kBytes(0xF0)) ^ kBytes(0x30));
  return not_digit ? __builtin_ctzll(not_digit) / 8 : 8;
}

// The number the first n (1..8) digit characters of `w` write, eight at a time: pairs, then fours,
// then the eight (byte 0 is the most significant digit).
inline std::uint64_t digits_value(std::uint64_t w, int n) {
  std::uint64_t v = (w - kBytes('0')) << (8 * (8 - n));  // the n digits, after 8 - n leading zeros
  v = (v * 10 + (v >> 8)) & 0x00FF00FF00FF00FFull;
  v = (v * 100 + (v >> 16)) & 0x0000FFFF0000FFFFull;
  v = (v * 10000 + (v >> 32)) & 0xFFFFFFFFull;
  return v;
}

// A run of digits at q into m (m * 10^n + digits), eight at a time while eight bytes remain.
inline const char* read_digits(const char* q, const char* end, std::uint64_t& m, int& count) {
  static constexpr std::uint64_t kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
  while (end - q >= 8) {
    const std::uint64_t w = load8(q);
    const int n = leading_digits(w);
    if (n == 0) return q;
    m = m * kPow10[n] + digits_value(w, n);  // wraps only past 19 digits, which the caller refuses
    count += n;
    q += n;
    if (n < 8) return q;
  }
  while (q < end && static_cast<unsigned>(*q - '0') < 10) { m = m * 10 + static_cast<unsigned>(*q - '0'); ++q; ++count; }
  return q;
}

// Fast path for the plain decimals that fill motion data ("-12.345678"): at most 15 significant
// digits and no exponent, so mantissa and power of ten are exact doubles and one division gives the
// correctly rounded value (Clinger's fast path) - the same double std::from_chars returns. Anything
// else returns nullptr and goes to std::from_chars.
inline const char* parse_plain_decimal(const char* p, const char* end, double& out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  const char* q = p;
  bool neg = false;
  if (q < end && (*q == '-' || *q == '+')) neg = *q++ == '-';
  std::uint64_t m = 0;
  int digits = 0, frac = 0;
  q = read_digits(q, end, m, digits);
  if (q < end && *q == '.') {
    ++q;
    q = read_digits(q, end, m, frac);
    digits += frac;
  }
  if (digits == 0 || digits > 15) return nullptr;
  if (q < end && *q != ' ' && *q != '\t' && *q != '\n' && *q != '\r') return nullptr;  // exponent, junk, ...
  double v = static_cast<double>(m) / kPow10[frac];
  out = neg ? -v : v;
  return q;
}

}  // namespace ringside::pipeline::detail
