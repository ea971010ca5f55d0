// Simplification speed (MB/s of raw data: 10 float32 per joint per sample) on the real take, and
// how it scales with take length (the take played 1x, 2x, 4x end to end): near-linear, not
// quadratic. Run: scripts/bench-simplify (docs/simplify.md).
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/motion/simplify.hpp"

using namespace ringside::pipeline;

namespace {

const Take& base_take() {
  static const Take take = [] {
    const char* env = std::getenv("RINGSIDE_BENCH_TAKE");
    auto bvh = read_bvh(env ? env : RINGSIDE_TAKES_DIR "/Boxing_Toes.bvh");
    if (!bvh) std::abort();
    auto t = ingest_bvh(bvh.value(), {});
    if (!t) std::abort();
    return std::move(t).value();
  }();
  return take;
}

// The take repeated `times` times (each copy's keys shifted by the take's length).
Animation repeated(const Take& take, int times) {
  const Animation& a = take.animations[0];
  const double step = 1.0 / take.frame_rate;
  const float length = static_cast<float>(a.duration() + step);
  Animation out = a;
  for (auto& t : out.tracks) {
    const size_t n = t.key_count();
    const size_t c = t.values.size() / n;
    for (int r = 1; r < times; ++r)
      for (size_t k = 0; k < n; ++k) {
        t.times.push_back(t.times[k] + r * length);
        t.values.insert(t.values.end(), t.values.begin() + k * c, t.values.begin() + (k + 1) * c);
      }
  }
  return out;
}

void BM_Simplify(benchmark::State& state) {
  const Take& take = base_take();
  const Animation a = repeated(take, static_cast<int>(state.range(0)));
  SimplifyOptions opt;
  opt.tolerance_m = state.range(1) / 1000.0;
  opt.quantize = true;
  size_t raw = 0;
  for (auto _ : state) {
    auto r = simplify_animation(take, a, opt);
    if (!r) state.SkipWithError("simplify failed");
    raw = r->stats.raw_bytes;
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<int64_t>(raw) * state.iterations());
  state.SetComplexityN(state.range(0));
}

// The meshopt form (--quantize --meshopt: K-bit lattices, float grids, keys rounded for their world
// rotations) at ACL 2.1's error (range 0: max 0.32 mm, p99 0.09 mm) and at gltfpack -af 0 -cc's
// (range 1: max 1.466 mm), the bytes the search settles on reported as a counter.
void BM_SimplifyMeshopt(benchmark::State& state) {
  const Take& take = base_take();
  SimplifyOptions opt;
  opt.tolerance_m = state.range(0) == 0 ? 0.00032 : 0.001466;
  opt.p99_m = state.range(0) == 0 ? 0.00009 : 0;
  opt.quantize = true;
  opt.meshopt = true;
  size_t raw = 0;
  for (auto _ : state) {
    auto r = simplify_animation(take, take.animations[0], opt);
    if (!r) state.SkipWithError("simplify failed");
    raw = r->stats.raw_bytes;
    benchmark::DoNotOptimize(r);
  }
  state.SetBytesProcessed(static_cast<int64_t>(raw) * state.iterations());
}

}  // namespace

BENCHMARK(BM_SimplifyMeshopt)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Simplify)->ArgsProduct({{1, 2, 4}, {1}})->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);
BENCHMARK(BM_Simplify)->Args({1, 10})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
