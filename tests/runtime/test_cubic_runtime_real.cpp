// simplify --cubic output played by the runtime: Boxing_Toes simplified at 1 mm with CUBICSPLINE
// allowed, written to glTF, loaded by the runtime's loader (runtime/assets) and sampled by its clip
// sampler (runtime/anim, float) at every source frame, agrees with the pipeline's double-precision
// sampler (tools/mocap/pose.cpp) on every node to float precision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ringside/anim/clip.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/motion/simplify.hpp"
#include "test_support.hpp"

using namespace ringside;

TEST(CubicRuntime, TheRuntimePlaysACubicSimplifyOutputAsThePipelineSamplesIt) {
  auto bvh = pipeline::read_bvh(take_path("Boxing_Toes.bvh"));
  ASSERT_TRUE(bvh);
  auto take = pipeline::ingest_bvh(bvh.value(), {});
  ASSERT_TRUE(take);
  pipeline::SimplifyOptions o;
  o.tolerance_m = 0.001;
  o.quantize = true;
  o.cubic = true;
  auto r = pipeline::simplify_animation(take.value(), take->animations[0], o);
  ASSERT_TRUE(r) << r.error().format();
  size_t cubic = 0;
  for (const auto& t : r->animation.tracks) cubic += t.cubic();
  ASSERT_GT(cubic, 0u);
  take->animations[0] = r->animation;
  const auto bytes = pipeline::write_take_glb(take.value());
  auto set = assets::load_animation_set_memory({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, "cubic.glb");
  ASSERT_TRUE(set) << set.error().format();
  const anim::Clip& clip = set->clips.at(0);
  size_t runtime_cubic = 0;
  for (const auto& t : clip.tracks) runtime_cubic += t.cubic;
  EXPECT_EQ(runtime_cubic, cubic);

  std::vector<anim::Transform> pose(set->skeleton.size());
  std::vector<pipeline::LocalTransform> local;
  double worst_angle = 0, worst_offset = 0;
  const size_t frames = static_cast<size_t>(std::floor(take->animations[0].duration() * take->frame_rate + 1e-6)) + 1;
  for (size_t k = 0; k < frames; ++k) {
    const double t = std::min(take->animations[0].duration(), k / take->frame_rate);
    ASSERT_TRUE(anim::SampleJob({&set->skeleton, &clip, static_cast<float>(t), anim::Wrap::Clamp, nullptr, pose}).run());
    pipeline::sample_local_pose(take.value(), take->animations[0], t, local);
    for (size_t n = 0; n < take->nodes.size(); ++n) {
      const int j = set->skeleton.find(take->nodes[n].name);
      ASSERT_GE(j, 0) << take->nodes[n].name;
      const auto& q = pose[j].rotation;
      const double dot = std::abs(q.w * local[n].rotation.w + q.x * local[n].rotation.x + q.y * local[n].rotation.y + q.z * local[n].rotation.z);
      worst_angle = std::max(worst_angle, 2 * std::acos(std::min(1.0, dot)));
      const auto& p = pose[j].translation;
      worst_offset = std::max(worst_offset, std::hypot(p.x - local[n].translation.x, p.y - local[n].translation.y, p.z - local[n].translation.z));
    }
  }
  EXPECT_LT(worst_angle, 2e-3);     // float32 sampling against double: well under the budget's ~0.03 rad/m
  EXPECT_LT(worst_offset, 1e-5);    // metres
}
