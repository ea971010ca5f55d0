// Reading and ingesting a real take, in MB/s of input text. The take defaults to Boxing_Toes.bvh;
// RINGSIDE_BENCH_TAKE=path picks another, and "SKELETON.asf MOTION.amc" (two paths, one space) an
// ASF/AMC pair. BM_IngestCommand is the whole of `ringside ingest` in process (ingest_take_files and
// the GLB written to a file) but for process start-up and printing; the others are its stages.
// Wall time is what counts (the hash and large parses use a second core); the CPU column is the
// process's, all threads.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "ringside/infra/file_io.hpp"
#include "ringside/infra/glb_builder.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take_files.hpp"
#include "ringside/mocap/take_gltf.hpp"

using namespace ringside::pipeline;

namespace {

const std::vector<std::string>& take_paths() {
  static const std::vector<std::string> paths = [] {
    const char* env = std::getenv("RINGSIDE_BENCH_TAKE");
    const std::string spec = env ? env : std::string(RINGSIDE_TAKES_DIR) + "/Boxing_Toes.bvh";
    std::vector<std::string> out;
    const auto space = spec.find(' ');
    out.push_back(spec.substr(0, space));
    if (space != std::string::npos) out.push_back(spec.substr(space + 1));
    return out;
  }();
  return paths;
}

// The inputs' text, concatenated (for the byte rate and the hash).
const std::string& take_text() {
  static const std::string text = [] {
    std::string all;
    for (const auto& p : take_paths()) {
      auto r = read_file(p);
      if (!r) {
        std::fprintf(stderr, "%s\n", r.error().format().c_str());
        std::exit(3);
      }
      all += r.value();
    }
    return all;
  }();
  return text;
}

bool is_bvh() { return take_paths().size() == 1; }

void set_rate(benchmark::State& state) {
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(take_text().size()));
}

TakeFileOptions command_options() {
  TakeFileOptions o;
  o.unknown_as_bvh = true;  // as `ringside ingest` calls it
  return o;
}

void BM_ParseBvh(benchmark::State& state) {
  if (!is_bvh()) return state.SkipWithError("not a BVH take");
  const auto& text = take_text();
  for (auto _ : state) {
    auto bvh = parse_bvh(text, "take.bvh");
    benchmark::DoNotOptimize(bvh);
  }
  set_rate(state);
}
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_ConvertToTake(benchmark::State& state) {
  if (!is_bvh()) return state.SkipWithError("not a BVH take");
  auto bvh = parse_bvh(take_text(), "take.bvh");
  for (auto _ : state) {
    auto take = ingest_bvh(bvh.value(), {});
    benchmark::DoNotOptimize(take);
  }
  set_rate(state);
}
BENCHMARK(BM_ConvertToTake)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void BM_Sha256(benchmark::State& state) {
  const auto& text = take_text();
  for (auto _ : state) benchmark::DoNotOptimize(sha256_hex(text));
  set_rate(state);
}
BENCHMARK(BM_Sha256)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

// The GLB bytes of the ingested take (JSON, accessors, the BIN chunk in memory).
void BM_GlbBytes(benchmark::State& state) {
  auto take = ingest_take_files(take_paths(), command_options());
  if (!take) return state.SkipWithError(take.error().format().c_str());
  for (auto _ : state) {
    GlbBuilder b;
    add_take(b, take.value());
    benchmark::DoNotOptimize(b.finish());
  }
  set_rate(state);
}
BENCHMARK(BM_GlbBytes)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

// The figure kept from before issue 25 (so that old and new binaries compare): parse, hash (on this
// thread), convert and the GLB bytes in memory.
void BM_IngestToGlb(benchmark::State& state) {
  if (!is_bvh()) return state.SkipWithError("not a BVH take");
  const auto& text = take_text();
  for (auto _ : state) {
    auto bvh = parse_bvh(text, "take.bvh");
    IngestOptions opt;
    opt.source_sha256 = sha256_hex(text);
    auto take = ingest_bvh(bvh.value(), opt);
    auto glb = write_take_glb(take.value());
    benchmark::DoNotOptimize(glb);
  }
  set_rate(state);
}
BENCHMARK(BM_IngestToGlb)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

// Everything `ringside ingest` does between start-up and printing: map and detect the files, parse,
// hash, convert (units, up axis, facing, motion root, report, extras), check the values and write
// the GLB file.
void BM_IngestCommand(benchmark::State& state) {
  const std::string out = (std::filesystem::temp_directory_path() / "ringside_bench_ingest.glb").string();
  const auto options = command_options();
  for (auto _ : state) {
    IngestReport rep;
    auto take = ingest_take_files(take_paths(), options, &rep);
    if (!take) return state.SkipWithError(take.error().format().c_str());
    if (auto st = check_finite(take.value(), take_paths()[0]); !st) return state.SkipWithError(st.error().format().c_str());
    GlbBuilder b;
    add_take(b, take.value());
    if (auto st = b.write(out); !st) return state.SkipWithError(st.error().format().c_str());
  }
  std::filesystem::remove(out);
  set_rate(state);
}
BENCHMARK(BM_IngestCommand)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace

int main(int argc, char** argv) {
  // The heap as the CLI sets it up (tools/ringside/main.cpp): one arena, freed memory kept, so that
  // the loop measures the work and not the kernel mapping and zeroing pages for every iteration.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
  mallopt(M_ARENA_MAX, 1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
