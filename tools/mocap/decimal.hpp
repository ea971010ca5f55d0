// Plain decimals ("-12.345678") read fast, for the motion values of BVH and AMC files: the same
// double std::from_chars gives, or nullptr to say "ask std::from_chars" (exponents, long mantissas,
// anything else).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ringside::pipeline::detail {

static_assert(std::endian::native == std::endian::little, "the eight-byte scans below read little-endian words");

// Eight bytes at p, in memory order (byte 0 is the first character).
inline std::uint64_t load8(const char* p) {
  std::uint64_t w;
  std::memcpy(&w, p, 8);
  return w;
}

constexpr std::uint64_t kBytes(std::uint8_t b) { return 0x0101010101010101ull * b; }

// The number the first n (1..8) digit characters of `w` write, eight at a time: pairs, then fours,
// then the eight (byte 0 is the most significant digit).
inline std::uint64_t digits_value(std::uint64_t w, int n) {
  std::uint64_t v = (w - kBytes('0')) << (8 * (8 - n));  // the n digits, after 8 - n leading zeros
  v = (v * 10 + (v >> 8)) & 0x00FF00FF00FF00FFull;
  v = (v * 100 + (v >> 16)) & 0x0000FFFF0000FFFFull;
  v = (v * 10000 + (v >> 32)) & 0xFFFFFFFFull;
  return v;
}

// Fast path for the plain decimals that fill motion data ("-12.345678"): at most 15 significant
// digits and no exponent, so mantissa and power of ten are exact doubles and one division gives the
// correctly rounded value (Clinger's fast path) - the same double std::from_chars returns. Anything
// else returns nullptr and goes to std::from_chars.
inline const char* parse_plain_decimal(const char* p, const char* end, double& out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  const char* q = p;
  // The sign without a branch: motion values are negative about half the time, at random.
  const bool neg = q < end && *q == '-';
  q += neg || (q < end && *q == '+');
  std::uint64_t m = 0;
  int digits = 0, frac = 0;
  while (q < end && static_cast<unsigned>(*q - '0') < 10) { m = m * 10 + static_cast<unsigned>(*q - '0'); ++q; ++digits; }
  if (q < end && *q == '.') {
    ++q;
    while (q < end && static_cast<unsigned>(*q - '0') < 10) { m = m * 10 + static_cast<unsigned>(*q - '0'); ++q; ++digits; ++frac; }
  }
  if (digits == 0 || digits > 15) return nullptr;
  if (q < end && *q != ' ' && *q != '\t' && *q != '\n' && *q != '\r') return nullptr;  // exponent, junk, ...
  const double v = static_cast<double>(m) / kPow10[frac];
  out = std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) ^ (static_cast<std::uint64_t>(neg) << 63));
  return q;
}

// The blanks (spaces and tabs) at p.
inline const char* skip_separators(const char* p, const char* end) {
  while (p < end && (*p == ' ' || *p == '\t')) ++p;
  return p;
}

// One motion value and the blanks after it, from one 16-byte look at the text: where the digits, the
// point and the blanks are comes from byte masks, so that finding the next value waits on one load
// and a few bit operations instead of a scan per run of characters (the digits' value is worked out
// beside it). The same double as parse_plain_decimal; nullptr where that case does not apply (fewer
// than 32 bytes left, more than 8 digits on either side of the point, no blank or line break within
// 16 bytes, ...): the caller then takes the general path. Returns the start of the next token.
inline const char* parse_value16(const char* p, const char* end, double& out) {
#if defined(__SSE2__)
  if (end - p < 32) return nullptr;
  const __m128i w = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  const __m128i d = _mm_sub_epi8(w, _mm_set1_epi8('0'));
  const auto mask = [](__m128i m) { return static_cast<std::uint32_t>(_mm_movemask_epi8(m)); };
  // Bits past the 16 bytes are "not a digit" and "not a blank", so that every run ends by bit 16.
  const std::uint32_t not_digit = ~mask(_mm_cmpeq_epi8(_mm_min_epu8(d, _mm_set1_epi8(9)), d));
  const std::uint32_t blank = mask(_mm_or_si128(_mm_cmpeq_epi8(w, _mm_set1_epi8(' ')), _mm_cmpeq_epi8(w, _mm_set1_epi8('\t'))));
  const std::uint32_t line_end = mask(_mm_or_si128(_mm_cmpeq_epi8(w, _mm_set1_epi8('\n')), _mm_cmpeq_epi8(w, _mm_set1_epi8('\r'))));
  const std::uint32_t point = mask(_mm_cmpeq_epi8(w, _mm_set1_epi8('.')));
  const bool neg = p[0] == '-';
  const int i0 = neg || p[0] == '+';
  const int int_len = __builtin_ctz(not_digit >> i0);
  const int j = i0 + int_len;
  const int has_point = (point >> j) & 1;
  const int f0 = j + has_point;
  const int frac_len = has_point ? __builtin_ctz(not_digit >> f0) : 0;
  const int e = f0 + frac_len;
  if (int_len > 8 || frac_len > 8 || int_len + frac_len == 0 || int_len + frac_len > 15 || e >= 16) return nullptr;
  if (!(((blank | line_end) >> e) & 1)) return nullptr;  // an exponent, junk, ...: the general path
  static constexpr std::uint64_t kPow10u[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8};
  const std::uint64_t int_part = int_len ? digits_value(load8(p + i0), int_len) : 0;
  const std::uint64_t frac_part = frac_len ? digits_value(load8(p + f0), frac_len) : 0;
  const std::uint64_t m = int_part * kPow10u[frac_len] + frac_part;
  const double v = static_cast<double>(m) / kPow10[frac_len];
  out = std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) ^ (static_cast<std::uint64_t>(neg) << 63));
  const int next = e + __builtin_ctz(~blank >> e);
  return next < 16 ? p + next : skip_separators(p + 16, end);
#else
  (void)p, (void)end, (void)out;
  return nullptr;
#endif
}

}  // namespace ringside::pipeline::detail
