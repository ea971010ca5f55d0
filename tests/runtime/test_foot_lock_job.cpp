// The foot-lock job alone (no Actor): the lock's engage, hold and release blend, and the leg IK
// that puts the ball where the lock holds it, including the offsets it declines.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "ringside/anim/foot_lock_job.hpp"

using namespace ringside;
using namespace ringside::anim;

TEST(FootLockJob, ALockEngagesHoldsAndReleasesByABlend) {
  FootLockState f;
  const float dt = 0.01f, release_s = 0.1f;
  EXPECT_FALSE(f.planted());
  EXPECT_TRUE(f.changes(true));
  f.step(true, {1, 0, 2}, dt, release_s);  // the contact begins: planted where the ball is
  EXPECT_TRUE(f.planted());
  EXPECT_FALSE(f.changes(true));
  f.step(true, {9, 9, 9}, dt, release_s);  // held: the ball's unlocked place is not read
  EXPECT_EQ(f.anchor().x, 1.0f);
  const Float3 hold = f.correction({1.5f, 0.3f, 2.0f}, release_s);
  EXPECT_FLOAT_EQ(hold.x, -0.5f);
  EXPECT_EQ(hold.y, 0.0f) << "on the canvas only";
  EXPECT_FLOAT_EQ(hold.z, 0.0f);
  f.step(false, {1.4f, 0, 2}, dt, release_s);  // the contact ends 0.4 m on: released from there
  EXPECT_FALSE(f.planted());
  EXPECT_TRUE(f.releasing());
  EXPECT_FLOAT_EQ(f.correction({5, 0, 5}, release_s).x, -0.4f) << "the whole correction at first";
  for (int i = 0; i < 2; ++i) f.step(false, {}, dt, release_s);  // a fifth of the way: smoothstep 0.104
  EXPECT_NEAR(f.correction({}, release_s).x, -0.4f * (1 - 0.104f), 1e-5);
  for (int i = 0; i < 3; ++i) f.step(false, {}, dt, release_s);  // halfway through the blend
  EXPECT_NEAR(f.correction({}, release_s).x, -0.2f, 1e-5) << "smoothstep at one half";
  int steps = 5;
  for (; f.releasing() && steps < 20; ++steps) f.step(false, {}, dt, release_s);
  EXPECT_GE(steps, 10) << "not before release_s";
  EXPECT_LE(steps, 11) << "within a step of it (ten float steps of 0.01 sum to just under 0.1)";
  EXPECT_EQ(f.correction({}, release_s).x, 0.0f);
}

TEST(FootLockJob, ReplantingMovesTheAnchorAndStopsARelease) {
  FootLockState f;
  f.step(true, {0, 0, 0}, 0.01f, 0.1f);
  f.replant({3, 0, 4});
  EXPECT_EQ(f.anchor().x, 3.0f);
  f.step(false, {3, 0, 4}, 0.01f, 0.1f);
  f.step(true, {3, 0, 4}, 0.01f, 0.1f);
  f.step(false, {2, 0, 4}, 0.01f, 0.1f);
  ASSERT_TRUE(f.releasing());
  f.stop_release();
  EXPECT_FALSE(f.releasing());
  EXPECT_EQ(f.correction({}, 0.1f).x, 0.0f);
}

TEST(FootLockJob, TheLegIkPutsTheAnkleWhereTheLockWantsIt) {
  // A bent leg: hip 1 m up, knee forward, ankle below the hip; move the ball 5 cm along +X.
  const Transform hip{{0, 1, 0}, {}}, knee{{0, 0.55f, 0.05f}, {}}, ankle{{0, 0.1f, 0}, {}};
  const Float3 ball{0, 0, 0.1f}, offset{0.05f, 0, 0};
  std::array<Quat, 3> local{};
  ASSERT_TRUE(lock_leg(hip, knee, ankle, Quat{}, ball, offset, local));
  // The chain rebuilt from the local rotations (bone offsets unchanged, in the parents' frames).
  const Quat hip_w = local[0], knee_w = hip_w * local[1];
  const Float3 knee_p = hip.translation + rotate(hip_w, knee.translation - hip.translation);
  const Float3 ankle_p = knee_p + rotate(knee_w, ankle.translation - knee.translation);
  EXPECT_NEAR(ankle_p.x, 0.05f, 1e-4);
  EXPECT_NEAR(ankle_p.y, 0.1f, 1e-4);
  EXPECT_NEAR(ankle_p.z, 0.0f, 1e-4);
  const Quat ankle_w = knee_w * local[2];
  EXPECT_NEAR(std::abs(ankle_w.w), 1.0f, 1e-5) << "the foot keeps its world orientation";
}

TEST(FootLockJob, TheLegIkDeclinesNegligibleOffsetsAndDegenerateLegs) {
  const Transform hip{{0, 1, 0}, {}}, knee{{0, 0.55f, 0.05f}, {}}, ankle{{0, 0.1f, 0}, {}};
  const std::array<Quat, 3> untouched{Quat{1, 0, 0, 0}, Quat{1, 0, 0, 0}, Quat{1, 0, 0, 0}};
  std::array<Quat, 3> local = untouched;
  EXPECT_FALSE(lock_leg(hip, knee, ankle, Quat{}, {}, {1e-7f, 0, 0}, local));
  const Transform collapsed{{0, 1, 0}, {}};  // a zero-length thigh
  EXPECT_FALSE(lock_leg(hip, collapsed, ankle, Quat{}, {}, {0.05f, 0, 0}, local));
  EXPECT_FALSE(lock_leg(hip, knee, ankle, Quat{}, {}, {NAN, 0, 0}, local));
  for (int j = 0; j < 3; ++j) EXPECT_EQ(local[j].x, 1.0f) << "untouched";
}
