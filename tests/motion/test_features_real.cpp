// Motion features on the real take: the body map, and features against a second computation.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/mocap/bvh.hpp"
#include "ringside/motion/features.hpp"
#include "ringside/mocap/pose.hpp"
#include "real_take.hpp"

using namespace ringside::pipeline;

TEST(Features, BodyMapOnBothSkeletons) {
  Take bt = ingested_take("Boxing_Toes.bvh");
  auto b = find_body(bt);
  ASSERT_TRUE(b.ok()) << b.error().format();
  EXPECT_EQ(bt.nodes[b->fist[0]].name, "LeftWrist_End");
  EXPECT_EQ(bt.nodes[b->fist[1]].name, "RightWrist_End");
  EXPECT_EQ(bt.nodes[b->shoulder[0]].name, "LeftShoulder");
  EXPECT_EQ(bt.nodes[b->foot[1]].name, "RightToes_End");
  EXPECT_EQ(bt.nodes[b->head_tip].name, "Head_End");
  EXPECT_NEAR(b->arm_length[0], 0.25590265 + 0.2345179 + 0.15, 1e-5);

  auto cmu = read_bvh(take_path("01_01.bvh"));
  ASSERT_TRUE(cmu.ok());
  auto ct = ingest_bvh(cmu.value(), {});
  ASSERT_TRUE(ct.ok());
  auto cb = find_body(ct.value());
  ASSERT_TRUE(cb.ok());
  EXPECT_EQ(ct->nodes[cb->shoulder[0]].name, "LeftArm");
  EXPECT_EQ(ct->nodes[cb->foot[0]].name, "LeftToeBase_End");
}

TEST(Features, AgreeWithDirectMeasurementAtSampledFrames) {
  Take t = ingested_take("Boxing_Toes.bvh");
  auto b = find_body(t);
  ASSERT_TRUE(b.ok());
  Features f = compute_features(t, b.value());
  ASSERT_EQ(f.size(), 3069u);
  EXPECT_DOUBLE_EQ(f.rate, 100.0);
  // The calibration T-pose at 1.2 s: both arms straight out.
  EXPECT_NEAR(f.extension[0][120], 1.0, 0.03);
  EXPECT_NEAR(f.extension[1][120], 1.0, 0.03);
  // A second computation of fist speed and root height at a few frames.
  std::vector<LocalTransform> l0, w0, l1, w1;
  for (int k : {350, 585, 1240, 2500}) {
    sample_local_pose(t, t.animations[0], f.time[k - 1], l0);
    local_to_world(t, l0, w0);
    sample_local_pose(t, t.animations[0], f.time[k], l1);
    local_to_world(t, l1, w1);
    for (int s = 0; s < 2; ++s) {
      glm::dvec3 d = (w1[b->fist[s]].translation - w1[0].translation) - (w0[b->fist[s]].translation - w0[0].translation);
      EXPECT_NEAR(f.fist_speed[s][k], glm::length(d) * 100.0, 1e-6);
    }
    EXPECT_NEAR(f.root_height[k], w1[0].translation.y, 1e-9);
  }
}
