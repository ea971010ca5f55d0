// A minimal fork-join loop for the pipeline's embarrassingly parallel stages. Each index is handled
// exactly once and results go to caller-owned slots, so output never depends on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace ringside::pipeline {

// Worker count: hardware threads, at most 8; RINGSIDE_THREADS=1 in the environment forces serial.
int pipeline_threads();

template <class Fn>
void parallel_for(int count, Fn&& fn) {
  const int workers = std::min(pipeline_threads(), count);
  if (workers <= 1) {
    for (int i = 0; i < count; ++i) fn(i);
    return;
  }
  std::atomic<int> next{0};
  auto run = [&] {
    for (int i; (i = next.fetch_add(1, std::memory_order_relaxed)) < count;) fn(i);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(run);
  run();
  for (auto& t : pool) t.join();
}

}  // namespace ringside::pipeline
