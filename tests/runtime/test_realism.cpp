// The realism meter (runtime/sim/realism): each measure on synthetic frames whose answer is known
// (a clamped spacing, a sliding foot, a pop, a glove 5 cm inside, a rope excursion, a facing
// angle, a CompuBox round), and a live bout that observing does not change.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/sim/realism.hpp"
#include "shipped_tree.hpp"

namespace {

using namespace ringside;
using anim::Float3;
using anim::Transform;
using sim::BoutEvent;
using sim::CapsuleGroup;
using sim::RealismEvent;

constexpr float kPi = 3.14159265f;
enum Node { Pelvis, Head, LeftFoot, RightFoot, LeftGlove, RightGlove, kNodes };

// A stick boxer: pelvis at 1 m, head above it, two feet flat on the canvas, two gloves forward.
sim::RealismBody stick_body() {
  sim::RealismBody b;
  b.parents = {-1, 0, 0, 0, 0, 0};
  b.pelvis = Pelvis, b.head = Head;
  b.joints = {0, 1, 2, 3, 4, 5};
  auto& c = b.capsules.capsules;
  c.push_back({CapsuleGroup::Head, Head, -1, {0, 0, 0}, {0, 0, 0}, 0.1f});
  c.push_back({CapsuleGroup::Torso, Pelvis, -1, {0, 0, 0}, {0, 0.5f, 0}, 0.15f});
  c.push_back({CapsuleGroup::Leg, LeftFoot, -1, {0, 0, -0.1f}, {0, 0, 0.1f}, 0.04f});   // heel to toe
  c.push_back({CapsuleGroup::Leg, RightFoot, -1, {0, 0, -0.1f}, {0, 0, 0.1f}, 0.04f});
  c.push_back({CapsuleGroup::Glove, LeftGlove, -1, {0, 0, 0}, {0, 0, 0}, 0.06f});
  c.push_back({CapsuleGroup::Glove, RightGlove, -1, {0, 0, 0}, {0, 0, 0}, 0.06f});
  b.foot_capsules = {2, 3};
  b.pop_threshold = 20;  // m/s^2
  return b;
}

// The stick boxer standing at (x, z) facing `yaw` (0: +Z): world transforms of his nodes.
std::vector<Transform> stand(float x, float z, float yaw) {
  const anim::Quat q = anim::yaw_rotation(yaw);
  const auto at = [&](Float3 local) { return Transform{Float3{x, 0, z} + rotate(q, local), q}; };
  return {at({0, 1, 0}), at({0, 1.75f, 0}), at({-0.15f, 0.04f, 0}), at({0.15f, 0.04f, 0}), at({-0.2f, 1.4f, 0.3f}), at({0.2f, 1.4f, 0.3f})};
}

sim::RealismMeter stick_meter() { return sim::RealismMeter({stick_body(), stick_body()}, 3.05f); }

// Red at -d/2 facing +Z, blue at +d/2 facing -Z.
void add_pair(sim::RealismMeter& m, float d, float red_turn = 0) {
  m.add_frame(stand(0, -d / 2, red_turn), stand(0, d / 2, kPi));
}

const sim::RealismCheck& check(const sim::RealismReport& r, const char* key) {
  const auto* c = r.find(key);
  EXPECT_NE(c, nullptr) << key;
  static const sim::RealismCheck none;
  return c ? *c : none;
}

TEST(Realism, AClampedSpacingIsASpikeInTheDistribution) {
  auto clamped = stick_meter();
  for (int k = 0; k < 300; ++k) add_pair(clamped, 1.2f);
  const auto r = clamped.report();
  EXPECT_NEAR(check(r, "hipsClamp").value, 100, 1e-9);
  EXPECT_FALSE(check(r, "hipsClamp").pass);
  EXPECT_NEAR(check(r, "hipsInRange").value, 100, 1e-9);
  EXPECT_NEAR(r.hips_deciles[4], 1.2, 0.001);
  // Spread evenly over 0.7 .. 1.7 m: 50% within 0.9-1.4, 10% under 0.8, no 2 cm window above ~2%.
  auto spread = stick_meter();
  for (int k = 0; k < 1000; ++k) add_pair(spread, 0.7f + 0.001f * (k + 0.5f));
  const auto s = spread.report();
  EXPECT_NEAR(check(s, "hipsInRange").value, 50, 0.3);
  EXPECT_NEAR(check(s, "hipsClose").value, 10, 0.3);
  EXPECT_LE(check(s, "hipsClamp").value, 2.2);
  EXPECT_NEAR(s.hips_deciles[0], 0.8, 0.002);
  EXPECT_NEAR(s.hips_deciles[8], 1.6, 0.002);
}

TEST(Realism, ASlidingPlantedFootCounts) {
  auto still = stick_meter(), sliding = stick_meter();
  for (int k = 0; k < 31; ++k) {
    add_pair(still, 1.2f);
    auto red = stand(0, -0.6f, 0);
    red[LeftFoot].translation.x += 0.01f * k;  // 30 cm/s on the canvas
    sliding.add_frame(red, stand(0, 0.6f, kPi));
  }
  EXPECT_EQ(still.data().planted, 4 * 30);
  EXPECT_EQ(still.data().sliding, 0);
  EXPECT_EQ(sliding.data().sliding, 30);  // one foot of four, every frame after the first
  EXPECT_NEAR(check(sliding.report(), "footSliding").value, 25, 1e-6);
  // A lifted foot is not planted.
  auto lifted = stick_meter();
  for (int k = 0; k < 31; ++k) {
    auto red = stand(0, -0.6f, 0);
    red[LeftFoot].translation.y += 0.1f;
    lifted.add_frame(red, stand(0, 0.6f, kPi));
  }
  EXPECT_EQ(lifted.data().planted, 3 * 30);
}

TEST(Realism, PoseAccelerationAndAPop) {
  // Joints moving with a constant 2 m/s^2 relative to the pelvis: exactly that.
  const float dt = 1.0f / 30;
  std::vector<Float3> f[3];
  for (int k = 0; k < 3; ++k) f[k] = {{0, 0, 0}, {0.5f * 2 * (k * dt) * (k * dt), 0, 0}};
  EXPECT_NEAR(sim::pose_acceleration(f[0], f[1], f[2], dt), 1.0f, 1e-3f);  // mean over the two joints
  auto smooth = stick_meter(), popped = stick_meter();
  for (int k = 0; k < 60; ++k) {
    add_pair(smooth, 1.2f);
    auto red = stand(0, -0.6f, 0);
    if (k == 30) red[Head].translation.y += 0.3f;  // one frame off: three second differences see it
    popped.add_frame(red, stand(0, 0.6f, kPi));
  }
  EXPECT_EQ(smooth.data().pops, 0);
  EXPECT_EQ(popped.data().pops, 3);
  EXPECT_EQ(popped.data().pose_frames, 2 * 58);
  // A round's start is a cut: the corners' jump (here a quarter turn) is no pop.
  auto cut = stick_meter();
  cut.add_event({BoutEvent::Type::Round, 0, 0, 0, -1, sim::PunchOutcome::Missed, -1, 1});
  for (int k = 0; k < 10; ++k) add_pair(cut, 1.2f);
  cut.add_event({BoutEvent::Type::Round, 10, 5, 0, -1, sim::PunchOutcome::Missed, -1, 2});
  for (int k = 0; k < 10; ++k) add_pair(cut, 3.0f, kPi / 2);
  EXPECT_EQ(cut.data().pops, 0);
  auto uncut = stick_meter();
  for (int k = 0; k < 20; ++k) add_pair(uncut, k < 10 ? 1.2f : 3.0f, k < 10 ? 0 : kPi / 2);
  EXPECT_GT(uncut.data().pops, 0);
}

TEST(Realism, AGloveFiveCentimetresInsideIsAnEpisodeAndALandedPunchItsDepth) {
  auto m = stick_meter();
  // Red's left glove reaches into blue's head (0.1 m radius at (0, 1.75, 0.6)): 5 cm deep at its
  // deepest, then back out.
  const float depths[] = {-0.05f, -0.02f, 0.01f, 0.03f, 0.05f, 0.03f, 0.0f, -0.05f, -0.1f, 0.035f, -0.05f};
  m.add_event({BoutEvent::Type::Round, 0, 0, 0, -1, sim::PunchOutcome::Missed, -1, 1});
  int k = 0;
  for (float depth : depths) {
    if (k == 1) m.add_event({BoutEvent::Type::Punch, k, k / 30.0, 0, 0, sim::PunchOutcome::LandedHead, LeftGlove, 0});
    auto red = stand(0, -0.6f, 0);
    const float gap = 0.16f - depth;  // radii sum less the depth
    red[LeftGlove].translation = {0, 1.75f, 0.6f - gap};
    m.add_frame(red, stand(0, 0.6f, kPi));
    ++k;
  }
  const auto d = m.data();
  EXPECT_EQ(d.glove_deep_episodes, 1);  // the 5 cm frames; the later 3.5 cm touch does not count
  ASSERT_EQ(d.landed_m.size(), 1u);
  EXPECT_NEAR(d.landed_m[0], -0.05f, 1e-4f);
  const auto r = realism_report(d);
  EXPECT_NEAR(check(r, "landedSurface").value, 0, 1e-9);  // -5 cm is outside -4..+3
  EXPECT_NEAR(r.landed_deciles_cm[4], -5, 0.01);
}

TEST(Realism, ARopeExcursionIsCountedWithItsDepth) {
  auto m = stick_meter();
  for (int k = 0; k < 10; ++k) {
    auto blue = stand(2.6f, 0.6f, kPi);
    if (k >= 4 && k < 7) blue[LeftGlove].translation.x = 3.05f + 0.1f - 0.06f;  // the glove's surface 10 cm past
    m.add_frame(stand(2.6f, -0.6f, 0), blue);
  }
  const auto r = m.report();
  EXPECT_EQ(check(r, "ropeFrames").value, 3);
  EXPECT_NEAR(r.rope_worst_cm, 10, 0.01);
}

TEST(Realism, FacingWithinFortyFiveDegreesAndThrowsOffTheLine) {
  auto near = stick_meter(), off = stick_meter(), far = stick_meter();
  for (int k = 0; k < 30; ++k) {
    add_pair(near, 1.2f, 30 * kPi / 180);
    if (k == 10) off.add_event({BoutEvent::Type::Throw, k, k / 30.0, 0, 0, sim::PunchOutcome::Missed, -1, 0});
    add_pair(off, 1.2f, 60 * kPi / 180);
    add_pair(far, 2.0f, 60 * kPi / 180);
  }
  EXPECT_NEAR(check(near.report(), "facing").value, 100, 1e-9);  // red at 30 deg, blue square on
  EXPECT_NEAR(check(off.report(), "facing").value, 50, 1e-9);   // red at 60 deg: not facing
  EXPECT_NEAR(check(off.report(), "throwsOffLine").value, 100, 1e-9);
  EXPECT_FALSE(check(far.report(), "facing").measured);  // never within 1.6 m
  // The aim offset turns the line of punches off the gaze.
  auto b = stick_body();
  b.aim_offset = 60 * kPi / 180;
  sim::RealismMeter aimed({b, stick_body()}, 3.05f);
  for (int k = 0; k < 30; ++k) add_pair(aimed, 1.2f, -60 * kPi / 180);
  EXPECT_NEAR(check(aimed.report(), "facing").value, 100, 1e-9);
}

TEST(Realism, CompuBoxPerRoundAndIdleWindows) {
  auto m = stick_meter();
  using T = BoutEvent::Type;
  m.add_event({T::Round, 0, 0, 0, -1, sim::PunchOutcome::Missed, -1, 1});
  m.add_event({T::Throw, 0, 1, 0, 0});
  m.add_event({T::Punch, 0, 1.2, 0, 0, sim::PunchOutcome::LandedHead});
  m.add_event({T::Throw, 0, 25, 0, 2});
  m.add_event({T::Punch, 0, 25.2, 0, 2, sim::PunchOutcome::LandedBody});
  m.add_event({T::Knockdown, 0, 26, 1});
  m.add_event({T::Round, 0, 30, 0, -1, sim::PunchOutcome::Missed, -1, 2});
  m.add_event({T::Throw, 0, 31, 1, 1});
  m.set_end(45);
  add_pair(m, 1.2f);
  const auto d = m.data();
  ASSERT_EQ(d.rounds.size(), 4u);
  const auto& r1 = d.rounds[0];
  EXPECT_EQ(r1.round, 1);
  EXPECT_EQ(r1.thrown_total(), 2);
  EXPECT_EQ(r1.landed_head[0], 1);
  EXPECT_EQ(r1.landed_body[2], 1);
  EXPECT_EQ(r1.windows, 3);
  EXPECT_EQ(r1.idle_windows, 1);  // 10-20 s
  EXPECT_EQ(d.rounds[1].knockdowns, 1);
  EXPECT_EQ(d.rounds[1].idle_windows, 3);
  EXPECT_NEAR(d.rounds[2].seconds, 15, 1e-9);
  EXPECT_EQ(d.rounds[3].thrown[1], 1);
  EXPECT_EQ(d.rounds[3].idle_windows, 0);
  const auto r = realism_report(d);
  EXPECT_NEAR(check(r, "landedShare").value, 100.0 * 2 / 3, 1e-6);
  EXPECT_NEAR(check(r, "headShare").value, 50, 1e-9);
  // Bouts add: the same rounds twice.
  auto twice = d;
  twice.merge(d);
  EXPECT_EQ(twice.rounds.size(), 4u);
  EXPECT_EQ(twice.rounds[0].thrown_total(), 4);
  EXPECT_EQ(twice.frames, 2);
}

const assets::BoutAsset& mini() {
  static const assets::BoutAsset a = std::move(assets::load_bout(RINGSIDE_MINI_BOUT)).value();
  return a;
}

TEST(Realism, ObservingALiveBoutDoesNotChangeIt) {
  sim::BoutConfig cfg;
  cfg.rounds = 1;
  cfg.round_s = 20;
  cfg.seed = 5;
  const auto& set = mini().performers[0].animation;
  const auto tree = ringside_test::shipped_tree();
  auto plain = sim::Bout::create(set, {}, {}, tree, cfg).value();
  const auto a = plain.run();
  auto watched = sim::Bout::create(set, {}, {}, tree, cfg).value();
  auto meter = sim::RealismMeter::for_bout(watched);
  meter.observe(watched);
  while (!watched.finished()) {
    watched.step();
    meter.observe(watched);
  }
  const auto b = watched.result();
  EXPECT_EQ(a.winner, b.winner);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.final_energy, b.final_energy);
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(a.stats[c].thrown, b.stats[c].thrown);
    EXPECT_EQ(a.stats[c].landed_head, b.stats[c].landed_head);
    EXPECT_EQ(a.stats[c].landed_body, b.stats[c].landed_body);
    EXPECT_EQ(a.stats[c].decisions, b.stats[c].decisions);
  }
  // 30 frames a second from the first, and every punch of the bout in its table.
  EXPECT_NEAR(meter.frames(), b.time * 30 + 1, 1.01);
  const auto d = meter.data();
  int thrown = 0;
  for (const auto& r : d.rounds) thrown += r.thrown_total();
  EXPECT_EQ(thrown, b.stats[0].thrown[0] + b.stats[0].thrown[1] + b.stats[0].thrown[2] + b.stats[0].thrown[3] + b.stats[1].thrown[0] +
                        b.stats[1].thrown[1] + b.stats[1].thrown[2] + b.stats[1].thrown[3]);
  EXPECT_GT(meter.bodies()[0].pop_threshold, 0);
}

}  // namespace
