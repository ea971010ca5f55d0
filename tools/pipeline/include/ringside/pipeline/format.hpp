// Numbers in messages and reports, printf-style ("%.3f"), shared by the pipeline's stages.
#pragma once

#include <cstdio>
#include <string>

namespace ringside::pipeline {

inline std::string format_number(double v, const char* format = "%.2f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace ringside::pipeline
