// simplify --cubic on real takes: the world-space bound holds at every source frame when the output
// file is read back and sampled by the independent reference (tests/support/gltf_reference: its own
// CUBICSPLINE evaluation), and the pipeline's metric agrees with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gltf_reference.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/motion/simplify.hpp"
#include "test_support.hpp"

using namespace ringside::pipeline;

namespace {

Take take_of(const char* file) {
  auto bvh = read_bvh(take_path(file));
  return std::move(ingest_bvh(bvh.value(), {})).value();
}

// docs/error_metrics.md's metric from the two files by the reference poser: every node, its origin
// and three virtual points at d, at every source frame; the maximum in mm.
double reference_max_mm(const std::string& source, const std::string& lossy, double rate, double d = 0.03) {
  ref::GltfPoser a(source), b(lossy);
  const double duration = a.duration();
  const size_t n = static_cast<size_t>(std::floor(duration * rate + 1e-6)) + 1;
  double worst = 0;
  for (size_t k = 0; k < n; ++k) {
    const double t = std::min(duration, k / rate);
    const auto fa = a.world_at_time(t), fb = b.world_at_time(t);
    for (size_t j = 0; j < fa.size(); ++j)
      for (int axis = -1; axis < 3; ++axis) {
        ref::V3 p{0, 0, 0};
        if (axis >= 0) p[axis] = d;
        const ref::V3 pa = ref::mul(fa[j].rotation, p), pb = ref::mul(fb[j].rotation, p);
        double s = 0;
        for (int c = 0; c < 3; ++c) s += std::pow((fa[j].position[c] + pa[c]) - (fb[j].position[c] + pb[c]), 2);
        worst = std::max(worst, std::sqrt(s) * 1000);
      }
  }
  return worst;
}

struct Case {
  const char* file;
  double tolerance_mm;
  bool quantize;
};

class CubicRealTake : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(CubicRealTake, BoundHoldsAtEverySourceFrameReadBackByTheReference) {
  const Case c = GetParam();
  Take take = take_of(c.file);
  SimplifyOptions opt;
  opt.tolerance_m = c.tolerance_mm / 1000;
  opt.quantize = c.quantize;
  opt.cubic = true;
  auto r = simplify_animation(take, take.animations[0], opt);
  ASSERT_TRUE(r) << r.error().format();
  EXPECT_LE(r->error.overall.max_mm, c.tolerance_mm);
  size_t cubic_tracks = 0;
  for (const auto& t : r->animation.tracks) cubic_tracks += t.cubic();
  EXPECT_GT(cubic_tracks, 0u) << "no track took cubic keys";
  EXPECT_EQ(r->animation.duration(), take.animations[0].duration());

  const std::string stem = std::string(c.file).substr(0, std::string(c.file).find('.')) + "_" +
                           std::to_string(static_cast<int>(c.tolerance_mm * 100)) + (c.quantize ? "q" : "f");
  const std::string src_path = test_out("cubic_src_" + stem + ".glb"), out_path = test_out("cubic_" + stem + ".glb");
  ASSERT_TRUE(write_take_glb(take, src_path));
  Take simplified = take;
  simplified.animations[0] = r->animation;
  ASSERT_TRUE(write_take_glb(simplified, out_path));
  const double ref_max = reference_max_mm(src_path, out_path, take.frame_rate);
  EXPECT_LE(ref_max, c.tolerance_mm + 1e-6);
  EXPECT_NEAR(ref_max, r->error.overall.max_mm, 1e-3);
  // And the pipeline's own reader gives back the same curves.
  auto back = read_take_gltf(out_path);
  ASSERT_TRUE(back) << back.error().format();
  const ErrorReport again = measure_error(take, take.animations[0], back->animations[0]);
  EXPECT_NEAR(again.overall.max_mm, r->error.overall.max_mm, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Takes, CubicRealTake,
                         ::testing::Values(Case{"Boxing_Toes.bvh", 1.0, true}, Case{"Boxing_Toes.bvh", 0.25, false},
                                           Case{"01_01.bvh", 1.0, false}));
