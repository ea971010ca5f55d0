// The runtime's CUBICSPLINE sampling (clip.hpp) against curves known in closed form: a Hermite
// segment reproduces a cubic (with the key interval's scale on the tangents), clamps to the key
// values at the ends, and normalizes rotations after the evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ringside/anim/clip.hpp"

using namespace ringside;
using namespace ringside::anim;

namespace {

// Node 0's translation x = t^3 on [0, 2] (values 0 and 8, slopes 0 and 12 per second); node 0's
// rotation from identity towards a quarter turn about y with tangents that leave the sphere.
Clip cubic_clip() {
  Clip c;
  c.name = "cube";
  c.duration = 2;
  c.tracks = {{0, false, 0, 2, 0, true}, {0, true, 2, 2, 18, true}};
  c.times = {0, 2, 0, 2};
  const float s = std::sqrt(0.5f);
  c.values = {
      9, 9, 9, 0, 0, 0, 0, 0, 0,     // key 0: in-tangent (unused), value, out-tangent
      12, 0, 0, 8, 0, 0, 9, 9, 9,    // key 1: in-tangent, value, out-tangent (unused)
      9, 9, 9, 9, 0, 0, 0, 1, 0, 1, 0, 0,   // rotation key 0
      0, 1, 0, 0, 0, s, 0, s, 9, 9, 9, 9};  // rotation key 1
  c.build_index();
  return c;
}

TEST(CubicClip, HermiteReproducesACubicAndNormalizesRotations) {
  const Clip c = cubic_clip();
  ASSERT_TRUE(c.indexed);
  Skeleton sk;
  sk.names = {"root"};
  sk.parents = {-1};
  sk.rest = {Transform{}};
  std::vector<Transform> out(1);
  for (float t : {0.0f, 0.5f, 1.0f, 1.7f, 2.0f, 3.0f}) {
    ASSERT_TRUE(SampleJob({&sk, &c, t, Wrap::Clamp, nullptr, out}).run());
    const float x = std::min(t, 2.0f);
    EXPECT_NEAR(out[0].translation.x, x * x * x, 1e-4f) << t;
    const Quat q = out[0].rotation;
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0f, 1e-5f) << t;
  }
  // At t = 1 (u = 0.5, interval 2): raw = 0.5 v0 + 0.125 * 2 m0 + 0.5 v1 - 0.125 * 2 m1, normalized.
  ASSERT_TRUE(SampleJob({&sk, &c, 1.0f, Wrap::Clamp, nullptr, out}).run());
  const float s = std::sqrt(0.5f);
  const float w = 0.5f + 0.5f * s, y = 0.25f + 0.5f * s - 0.25f, n = std::sqrt(w * w + y * y);
  EXPECT_NEAR(out[0].rotation.w, w / n, 1e-5f);
  EXPECT_NEAR(out[0].rotation.y, y / n, 1e-5f);
  EXPECT_NEAR(out[0].rotation.x, 0, 1e-6f);
  // Values at the keys exactly, not the unused tangents.
  ASSERT_TRUE(SampleJob({&sk, &c, 2.0f, Wrap::Clamp, nullptr, out}).run());
  EXPECT_NEAR(out[0].rotation.y, s, 1e-6f);
}

TEST(CubicClip, ACubicTrackShortOfThreeElementsPerKeyIsNotIndexed) {
  Clip c = cubic_clip();
  c.values.resize(c.values.size() - 1);
  c.build_index();
  EXPECT_FALSE(c.indexed);
}

}  // namespace
