// The boxer mesh's stages on the real take's skeleton: the isosurface at grid spacings 12/8/6 mm
// (faces grow as 1/h^2), OpenMesh decimation of the 8 mm surface to the finest LOD, rigging, and
// Draco encoding. Run: build/bin/ringside_bench_boxer (docs/pack.md).
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/glb_builder.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/rig/mesh_gltf.hpp"
#include "ringside/rig/skinned_mesh.hpp"

using namespace ringside::pipeline;

namespace {

struct Fixture {
  Take take;
  BodyShape body;
  TriangleMesh surface;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    auto bvh = read_bvh(RINGSIDE_TAKES_DIR "/Boxing_Toes.bvh");
    if (!bvh) std::abort();
    x.take = std::move(ingest_bvh(bvh.value(), {})).value();
    x.body = std::move(design_body(x.take, find_body_roles(x.take).value())).value();
    x.surface = isosurface([&](const glm::dvec3& p) { return body_field(x.body, p); }, x.body.lo, x.body.hi, 0.008);
    x.surface.face_labels = face_regions(x.body, x.surface);
    return x;
  }();
  return f;
}

void BM_Isosurface(benchmark::State& state) {
  const auto& f = fixture();
  const double h = state.range(0) / 1000.0;
  size_t faces = 0;
  for (auto _ : state) {
    auto m = isosurface([&](const glm::dvec3& p) { return body_field(f.body, p); }, f.body.lo, f.body.hi, h);
    faces = m.triangles.size();
    benchmark::DoNotOptimize(m);
  }
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_Isosurface)->Arg(12)->Arg(8)->Arg(6)->Unit(benchmark::kMillisecond);

void BM_Decimate(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(decimate(f.surface, static_cast<size_t>(state.range(0))));
  state.counters["input_faces"] = static_cast<double>(f.surface.triangles.size());
}
BENCHMARK(BM_Decimate)->Arg(16000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_RigAndDraco(benchmark::State& state) {
  const auto& f = fixture();
  static const TriangleMesh lod = decimate(f.surface, 16000);
  for (auto _ : state) {
    auto m = rig_mesh(f.take, f.body, lod);
    GlbBuilder b;
    b.doc()["nodes"] = nlohmann::json::array();
    b.doc()["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
    MeshWriteOptions o;
    if (!add_skinned_mesh(b, {m}, "boxer", o)) std::abort();
    benchmark::DoNotOptimize(b.finish());
  }
}
BENCHMARK(BM_RigAndDraco)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
