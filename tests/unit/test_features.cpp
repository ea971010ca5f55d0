// Motion features and pictures on the real take: the body map, features against a second
// computation, and that the contact sheet and plot draw something.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/mocap/bvh.hpp"
#include "ringside/pictures/contact_sheet.hpp"
#include "ringside/motion/features.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/naming.hpp"
#include "ringside/mocap/pose.hpp"
#include "test_support.hpp"

using namespace ringside::pipeline;

namespace {
Take boxing_take() {
  auto bvh = read_bvh(take_path("Boxing_Toes.bvh"));
  EXPECT_TRUE(bvh.ok());
  auto take = ingest_bvh(bvh.value(), {});
  EXPECT_TRUE(take.ok());
  return std::move(take).value();
}
}  // namespace

TEST(Naming, SidesAndMirrors) {
  std::string key;
  EXPECT_EQ(side_of("LeftWrist", key), 1);
  EXPECT_EQ(key, "Wrist");
  EXPECT_EQ(side_of("RThumb", key), -1);
  EXPECT_EQ(side_of("hand_l", key), 1);
  EXPECT_EQ(side_of("Hips", key), 0);
  EXPECT_EQ(side_of("LowerBack", key), 0);  // 'L' followed by a lower-case letter is not a side
  EXPECT_EQ(mirror_name("LeftToes_End"), "RightToes_End");
  EXPECT_EQ(mirror_name("RHipJoint"), "LHipJoint");
  EXPECT_EQ(mirror_name("arm.R"), "arm.L");
  EXPECT_EQ(mirror_name("Chest"), "Chest");
}

TEST(Features, BodyMapOnBothSkeletons) {
  Take bt = boxing_take();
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
  Take t = boxing_take();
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

TEST(Pictures, ContactSheetAndPlotDrawFigures) {
  Take t = boxing_take();
  auto rows = rows_over_time(2.0, 3.0, 0.25, 4);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].times.size(), 4u);
  EXPECT_EQ(rows[1].times.size(), 1u);
  Image sheet = render_contact_sheet(t, rows, {.cell_height = 80});
  int left = 0, right = 0;
  for (int y = 0; y < sheet.height(); ++y)
    for (int x = 0; x < sheet.width(); ++x) {
      Rgb c = sheet.get(x, y);
      left += c.b == 200 && c.r == 30;
      right += c.r == 200 && c.g == 40;
    }
  EXPECT_GT(left, 200);   // blue left limbs
  EXPECT_GT(right, 200);  // red right limbs
  auto png = sheet.png();
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(std::string(png.begin() + 1, png.begin() + 4), "PNG");
  ASSERT_TRUE(sheet.write_png(test_out("sheet.png")).ok());
  auto b = find_body(t);
  Image plot = plot_features(compute_features(t, b.value()), 0, 5, 50);
  EXPECT_EQ(plot.width(), 110 + 250 + 10);
}
