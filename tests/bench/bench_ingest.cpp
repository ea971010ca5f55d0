// Reading and ingesting a real take, in MB/s of BVH text. The take defaults to Boxing_Toes.bvh;
// RINGSIDE_BENCH_TAKE=path picks another.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take_gltf.hpp"

using namespace ringside::pipeline;

namespace {

const std::string& take_text() {
  static const std::string text = [] {
    const char* env = std::getenv("RINGSIDE_BENCH_TAKE");
    std::string path = env ? env : std::string(RINGSIDE_TAKES_DIR) + "/Boxing_Toes.bvh";
    auto r = read_file(path);
    if (!r) {
      std::fprintf(stderr, "%s\n", r.error().format().c_str());
      std::exit(3);
    }
    return std::move(r).value();
  }();
  return text;
}

void BM_ParseBvh(benchmark::State& state) {
  const auto& text = take_text();
  for (auto _ : state) {
    auto bvh = parse_bvh(text, "take.bvh");
    benchmark::DoNotOptimize(bvh);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond);

void BM_ConvertToTake(benchmark::State& state) {
  const auto& text = take_text();
  auto bvh = parse_bvh(text, "take.bvh");
  for (auto _ : state) {
    auto take = ingest_bvh(bvh.value(), {});
    benchmark::DoNotOptimize(take);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ConvertToTake)->Unit(benchmark::kMillisecond);

void BM_Sha256(benchmark::State& state) {
  const auto& text = take_text();
  for (auto _ : state) benchmark::DoNotOptimize(sha256_hex(text));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_Sha256)->Unit(benchmark::kMillisecond);

// Everything `ringside ingest` does but process start-up and the file write: parse, hash, convert,
// and assemble the GLB bytes.
void BM_IngestToGlb(benchmark::State& state) {
  const auto& text = take_text();
  for (auto _ : state) {
    auto bvh = parse_bvh(text, "take.bvh");
    IngestOptions opt;
    opt.source_sha256 = sha256_hex(text);
    auto take = ingest_bvh(bvh.value(), opt);
    auto glb = write_take_glb(take.value());
    benchmark::DoNotOptimize(glb);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_IngestToGlb)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
