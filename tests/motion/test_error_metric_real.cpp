// The world-space error metric against cases whose answer is known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/mocap/bvh.hpp"
#include "ringside/motion/error_metric.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/pose.hpp"
#include "test_support.hpp"

using namespace ringside::pipeline;

namespace {
Take take_of(const char* file) {
  auto bvh = read_bvh(take_path(file));
  return std::move(ingest_bvh(bvh.value(), {})).value();
}
}  // namespace

TEST(ErrorMetric, IdenticalAnimationsHaveNoError) {
  Take t = take_of("Boxing_Toes.bvh");
  ErrorReport r = measure_error(t, t.animations[0], t.animations[0]);
  EXPECT_EQ(r.samples, 3069u);
  EXPECT_EQ(r.overall.max_mm, 0.0);
  EXPECT_EQ(r.joints.size(), t.nodes.size());
}

TEST(ErrorMetric, RootTranslationOffsetMovesEveryPointByItsLength) {
  Take t = take_of("Boxing_Toes.bvh");
  Animation moved = t.animations[0];
  for (auto& tr : moved.tracks)
    if (tr.node == 0 && tr.path == TrackPath::Translation)
      for (size_t k = 0; k < tr.key_count(); ++k) tr.values[k * 3 + 1] += 0.002f;  // 2 mm up
  ErrorReport r = measure_error(t, t.animations[0], moved);
  EXPECT_NEAR(r.overall.max_mm, 2.0, 1e-3);
  EXPECT_NEAR(r.overall.mean_mm, 2.0, 1e-3);
  EXPECT_NEAR(r.overall.p99_mm, 2.0, 1e-3);
}

TEST(ErrorMetric, EndJointRotationMovesItsVirtualPointsByTheChord) {
  Take t = take_of("Boxing_Toes.bvh");
  const int wrist = t.find_node("LeftWrist");
  const int tip = t.find_node("LeftWrist_End");
  ASSERT_GE(wrist, 0);
  // Rotate the wrist by 2 degrees about its local X on every key: its own points at 3 cm on Y and Z
  // move by the chord 2 * 0.03 * sin(1 deg); the fist tip (15 cm along X) does not move.
  const double theta = 2.0 * 3.14159265358979323846 / 180;
  const glm::dquat extra(std::cos(theta / 2), std::sin(theta / 2), 0, 0);
  Animation turned = t.animations[0];
  for (auto& tr : turned.tracks)
    if (tr.node == wrist && tr.path == TrackPath::Rotation)
      for (size_t k = 0; k < tr.key_count(); ++k) {
        float* v = &tr.values[k * 4];
        glm::dquat q = glm::dquat(v[3], v[0], v[1], v[2]) * extra;
        v[0] = float(q.x); v[1] = float(q.y); v[2] = float(q.z); v[3] = float(q.w);
      }
  ErrorReport r = measure_error(t, t.animations[0], turned);
  const double chord_mm = 2 * 30.0 * std::sin(theta / 2);
  EXPECT_NEAR(r.joints[wrist].stats.max_mm, chord_mm, 2e-3);
  EXPECT_NEAR(r.joints[wrist].stats.mean_mm, chord_mm, 2e-3);
  // The tip lies on the rotation axis: only its own virtual points off the axis move, by the chord too.
  EXPECT_NEAR(r.joints[tip].stats.max_mm, chord_mm, 2e-3);
  EXPECT_EQ(r.joints[t.find_node("RightWrist")].stats.max_mm, 0.0);
  EXPECT_NEAR(r.overall.max_mm, chord_mm, 2e-3);
}

TEST(ErrorMetric, InterpolatedKeysAreSampledLikeAPlayer) {
  // Dropping every other key of a track: the metric must see the interpolation between the kept keys.
  Take t = take_of("Boxing_Toes.bvh");
  Animation sparse = t.animations[0];
  for (auto& tr : sparse.tracks) {
    if (tr.node != t.find_node("RightElbow") || tr.path != TrackPath::Rotation) continue;
    Track kept;
    kept.node = tr.node;
    kept.path = tr.path;
    for (size_t k = 0; k < tr.key_count(); k += 2) {
      kept.times.push_back(tr.times[k]);
      kept.values.insert(kept.values.end(), tr.values.begin() + k * 4, tr.values.begin() + k * 4 + 4);
    }
    tr = kept;
  }
  ErrorReport r = measure_error(t, t.animations[0], sparse);
  EXPECT_GT(r.joints[t.find_node("RightWrist")].stats.max_mm, 0.01);  // the forearm's child moves
  EXPECT_EQ(r.joints[t.find_node("RightShoulder")].stats.max_mm, 0.0);  // the parent does not
  EXPECT_LE(r.overall.p99_mm, r.overall.max_mm);
  EXPECT_LE(r.overall.mean_mm, r.overall.p99_mm);
}
