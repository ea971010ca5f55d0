#include "ringside/infra/parallel.hpp"

#include <cstdlib>

namespace ringside::pipeline {

int pipeline_threads() {
  static const int n = [] {
    if (const char* e = std::getenv("RINGSIDE_THREADS")) {
      int v = std::atoi(e);
      if (v >= 1) return v;
    }
    unsigned hw = std::thread::hardware_concurrency();
    return static_cast<int>(std::clamp(hw, 1u, 8u));
  }();
  return n;
}

}  // namespace ringside::pipeline
