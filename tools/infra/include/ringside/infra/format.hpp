// Numbers in messages and reports, printf-style ("%.3f"), and keyword matching, shared by the
// pipeline's stages.
#pragma once

#include <cstdio>
#include <cmath>
#include <string>
#include <string_view>

namespace ringside::pipeline {

inline std::string format_number(double v, const char* format = "%.2f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// v rounded to a multiple of `step` (for numbers written to JSON: 0.41 rather than
// 0.40999999999999992 where the extra digits mean nothing).
inline double round_to(double v, double step) { return std::round(v / step) * step; }

// ASCII case-insensitive equality (file formats' keywords: HIERARCHY, :bonedata, rx).
inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

}  // namespace ringside::pipeline
