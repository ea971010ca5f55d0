// Numbers in messages and reports, printf-style ("%.3f"), shared by the pipeline's stages.
#pragma once

#include <cstdio>
#include <cmath>
#include <string>

namespace ringside::pipeline {

inline std::string format_number(double v, const char* format = "%.2f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// v rounded to a multiple of `step` (for numbers written to JSON: 0.41 rather than
// 0.40999999999999992 where the extra digits mean nothing).
inline double round_to(double v, double step) { return std::round(v / step) * step; }

}  // namespace ringside::pipeline
