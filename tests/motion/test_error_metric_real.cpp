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

namespace {

// Every other key of the node's tracks dropped (the kind of change simplify's loosening makes).
Animation thinned(const Animation& a, int node) {
  Animation out = a;
  for (auto& tr : out.tracks) {
    if (tr.node != node) continue;
    const size_t c = tr.values.size() / tr.key_count();
    Track kept = tr;
    kept.times.clear();
    kept.values.clear();
    for (size_t k = 0; k < tr.key_count(); k += 2) {
      kept.times.push_back(tr.times[k]);
      kept.values.insert(kept.values.end(), tr.values.begin() + k * c, tr.values.begin() + (k + 1) * c);
    }
    tr = std::move(kept);
  }
  return out;
}

void expect_same_report(const ErrorReport& full, const ErrorReport& incremental) {
  ASSERT_EQ(full.joints.size(), incremental.joints.size());
  EXPECT_EQ(full.samples, incremental.samples);
  EXPECT_NEAR(full.overall.max_mm, incremental.overall.max_mm, 1e-9);
  EXPECT_NEAR(full.overall.p99_mm, incremental.overall.p99_mm, 1e-9);
  EXPECT_NEAR(full.overall.mean_mm, incremental.overall.mean_mm, 1e-9);
  for (size_t j = 0; j < full.joints.size(); ++j) {
    EXPECT_NEAR(full.joints[j].stats.max_mm, incremental.joints[j].stats.max_mm, 1e-9) << full.joints[j].joint;
    EXPECT_NEAR(full.joints[j].stats.p99_mm, incremental.joints[j].stats.p99_mm, 1e-9) << full.joints[j].joint;
    EXPECT_NEAR(full.joints[j].stats.mean_mm, incremental.joints[j].stats.mean_mm, 1e-9) << full.joints[j].joint;
  }
}

}  // namespace

// The incremental metric (simplify's search) against the full one on a real take: a chain of
// candidates, each thinning one more node's tracks, some accepted and some not; after each, the
// accepted candidate's report equals measure_error's to 1e-9 mm, its verdict is the full metric's,
// and only the changed node's subtree was re-measured.
TEST(ErrorMetric, IncrementalMetricEqualsTheFullOneOnARealTake) {
  Take t = take_of("Boxing_Toes.bvh");
  const Animation& source = t.animations[0];
  for (const double p99_bound : {0.0, 3.0}) {
    const double max_bound = 40;
    IncrementalError metric(t, source, {}, max_bound, p99_bound);
    ASSERT_TRUE(metric.try_candidate(source));
    EXPECT_EQ(metric.last_nodes_measured(), t.nodes.size());
    metric.accept();
    Animation accepted = source;
    int accepted_count = 0, rejected_count = 0;
    for (const char* joint : {"LeftWrist", "RightElbow", "Chest", "LeftKnee", "Hips", "Head", "RightShoulder"}) {
      const int node = t.find_node(joint);
      ASSERT_GE(node, 0) << joint;
      const Animation candidate = thinned(accepted, node);
      const bool meets = metric.try_candidate(candidate);
      size_t subtree = 0;
      std::vector<char> in(t.nodes.size(), 0);
      for (size_t j = 0; j < t.nodes.size(); ++j) {
        in[j] = static_cast<int>(j) == node || (t.nodes[j].parent >= 0 && in[t.nodes[j].parent]);
        subtree += in[j];
      }
      EXPECT_EQ(metric.last_nodes_measured(), subtree) << joint;
      const ErrorReport full = measure_error(t, source, candidate);
      EXPECT_EQ(meets, full.overall.max_mm <= max_bound && (p99_bound == 0 || full.overall.p99_mm <= p99_bound)) << joint;
      if (meets) {
        metric.accept();
        accepted = candidate;
        ++accepted_count;
        expect_same_report(full, metric.report());
      } else {
        ++rejected_count;
        expect_same_report(measure_error(t, source, accepted), metric.report());
      }
    }
    EXPECT_GT(accepted_count, 0);
    EXPECT_GT(rejected_count, 0);  // the hips thinned move the hands by 100 mm
  }
}
