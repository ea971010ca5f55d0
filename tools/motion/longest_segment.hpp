// The search both key reductions share (LINEAR in simplify.cpp, CUBICSPLINE in cubic.cpp): from key
// `a`, the farthest end whose segment still fits, found by galloping (2, 4, 8, ... samples) to the
// first end that fails, then bisecting between the last that held and it. O(log L) checks for a
// segment of L samples. `fits(a, end)` is only asked of ends in (a + 1, n - 1]; a + 1 is taken to fit.
// Every end that fits lies beyond the ones before it, so the last `fits` that returned true is the
// answer's (callers may keep what that check computed).
#pragma once

#include <cstddef>

namespace ringside::pipeline {

template <class Fits>
size_t longest_fitting_end(size_t a, size_t n, Fits&& fits) {
  size_t good = a + 1, bad = 0, step = 2;
  while (true) {
    const size_t cand = a + step < n - 1 ? a + step : n - 1;
    if (cand == good) break;
    if (fits(a, cand)) {
      good = cand;
      if (cand == n - 1) break;
      step *= 2;
    } else {
      bad = cand;
      break;
    }
  }
  if (bad)
    while (bad - good > 1) {
      const size_t mid = good + (bad - good) / 2;
      (fits(a, mid) ? good : bad) = mid;
    }
  return good;
}

}  // namespace ringside::pipeline
