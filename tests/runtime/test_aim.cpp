// Aimed punches (docs/runtime.md, "Aiming"), on the project's mini bout asset (tests/data/bout): the
// aim job alone (its weight curve, trunk yaw, the arm IK at weight 0), then through the Actor: the
// fist meets a reachable target at the impact for both punches, both stances and targets around the
// unaimed point; the pose is the unaimed one outside the aim's weight; the motion stays continuous,
// an interrupted punch included; an unreachable target straightens the arm; the partial evaluation
// sees the aim as the full model does; the foot locks do not notice; the impact points are where
// the punches land.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/anim/actor.hpp"
#include "ringside/anim/aim_job.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "runtime_checks.hpp"
#include "mini_actor.hpp"

using namespace ringside;
using namespace ringside::anim;

namespace {

const AnimationSet& set() { return ringside_test::mini_set(); }
Actor make(ActorOptions o = {}) { return ringside_test::mini_actor(o); }
int clip(const char* name) { return ringside_test::mini_clip(name); }
float dist(Float3 a, Float3 b) { return length(a - b); }
Float3 at(const Float4x4& m) { return ringside_test::translation_of(m); }
bool finite(Float3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

const Placement kPlace{0.4f, -0.3f, 0.7f};

// Two actors playing `clip_name` from kPlace: `aimed` (to be aimed) and its unaimed twin.
struct Pair {
  Actor aimed, plain;
  explicit Pair(const char* clip_name, ActorOptions o = {}) : aimed(make(o)), plain(make(o)) {
    for (Actor* a : {&aimed, &plain}) {
      a->set_placement(kPlace);
      EXPECT_OK(a->play(clip(clip_name)));
    }
  }
  void step(float dt) { aimed.step(dt), plain.step(dt); }
};

// A target `off` from the unaimed impact, in the boxer's frame (x his left, y up, z ahead).
Float3 offset_target(Float3 unaimed, Float3 off) {
  return unaimed + rotate(yaw_rotation(kPlace.yaw), off);
}

// Steps by 10 ms up to the step nearest the impact.
void step_to_impact(Pair& p) {
  const float impact = p.aimed.impact_time();
  while (p.aimed.time() + 0.005f < impact) p.step(0.01f);
}

// The striking arm's shoulder joint (its upper arm's) at the impact, unaimed, from kPlace.
Float3 shoulder_at_impact(const char* punch, const ActorOptions& o) {
  Pair p(punch, o);
  step_to_impact(p);
  const auto& parents = set().skeleton.parents;
  return p.plain.world(parents[parents[p.plain.striking_node()]]).translation;
}

}  // namespace

TEST(AimJob, TheWeightRisesToTheImpactHoldsAndReleasesSmoothly) {
  const float from = 0.05f, impact = 0.25f, hold = 0.05f, release = 0.1f;
  EXPECT_EQ(aim_weight(0.0f, from, impact, hold, release), 0.0f);
  EXPECT_EQ(aim_weight(from, from, impact, hold, release), 0.0f);
  EXPECT_NEAR(aim_weight(0.15f, from, impact, hold, release), 0.5f, 1e-5);
  EXPECT_EQ(aim_weight(impact, from, impact, hold, release), 1.0f);
  EXPECT_EQ(aim_weight(impact + hold, from, impact, hold, release), 1.0f);
  EXPECT_NEAR(aim_weight(impact + hold + release / 2, from, impact, hold, release), 0.5f, 1e-5);
  EXPECT_EQ(aim_weight(impact + hold + release, from, impact, hold, release), 0.0f);
  EXPECT_EQ(aim_weight(2.0f, from, impact, hold, release), 0.0f);
  // Continuous, with a continuous slope: no step between 1 ms samples larger than the steepest part allows.
  float worst = 0, last = 0;
  for (float t = 0; t < 0.6f; t += 0.001f) {
    const float w = aim_weight(t, from, impact, hold, release);
    worst = std::max(worst, std::abs(w - last));
    last = w;
  }
  EXPECT_LT(worst, 1.5f * 0.001f / release + 1e-4f);
  // Fitted into what is left of the clip, in proportion.
  float h = 0.1f, r = 0.3f;
  fit_release(0.3f, 0.5f, h, r);
  EXPECT_NEAR(h, 0.05f, 1e-6);
  EXPECT_NEAR(r, 0.15f, 1e-6);
  h = 0.1f, r = 0.1f;
  fit_release(0.3f, 0.6f, h, r);
  EXPECT_EQ(h, 0.1f);
  EXPECT_EQ(r, 0.1f);
}

TEST(AimJob, TheTrunkTakesABoundedShareOfTheAzimuth) {
  const Float3 pivot{0, 1.3f, 0};
  // From straight ahead (+Z) to 40 degrees towards +X: a positive yaw (yaw_rotation's sense).
  const Float3 ahead{0, 1.4f, 0.6f}, turned{0.6f * std::sin(0.698f), 1.2f, 0.6f * std::cos(0.698f)};
  EXPECT_NEAR(trunk_yaw(pivot, ahead, turned, 0.5f, 1.0f), 0.349f, 1e-3);
  EXPECT_NEAR(trunk_yaw(pivot, turned, ahead, 0.5f, 1.0f), -0.349f, 1e-3);
  EXPECT_NEAR(trunk_yaw(pivot, ahead, turned, 1.0f, 0.4363f), 0.4363f, 1e-6) << "bounded";
  EXPECT_EQ(trunk_yaw(pivot, ahead, {0, 2.0f, 0}, 0.5f, 1.0f), 0.0f) << "straight above: no azimuth";
  const Float3 rotated = rotate(yaw_rotation(0.349f), ahead - pivot);
  EXPECT_NEAR(std::atan2(rotated.x, rotated.z), 0.349f, 1e-4) << "the yaw turns the fist towards the target";
}

TEST(AimJob, AtWeightZeroTheArmIsLeftAloneAndAtOneTheFistIsOnTarget) {
  // A bent arm along +X from a shoulder at the origin, the trunk 20 cm inside it.
  ArmFrame f;
  f.trunk = {{-0.2f, 0, 0}, {}};
  f.arm_parent = f.trunk;
  f.upper = {{0, 0, 0}, {}};
  f.fore = {{0.28f, 0, 0.05f}, {}};
  f.hand = {{0.5f, 0, 0}, {}};
  f.fist = {0.58f, 0, 0};
  AimSolution s;
  ASSERT_TRUE(aim_arm(f, {0, 0.2f, 0.1f}, 0.3f, 0, s));
  for (const Quat& q : {s.trunk, s.arm[0], s.arm[1], s.arm[2]}) EXPECT_GT(std::abs(q.w), 1 - 1e-6f);
  const Float3 correction{-0.1f, -0.15f, 0.05f};
  ASSERT_TRUE(aim_arm(f, correction, 0.2f, 1, s));
  EXPECT_TRUE(s.reached);
  // Forward kinematics of the solution (the unaimed rotations are all identity): trunk, arm, hand.
  const Quat trunk = s.trunk, upper = trunk * s.arm[0], fore = upper * s.arm[1], hand = fore * s.arm[2];
  EXPECT_NEAR(yaw_of(trunk), 0.2f, 1e-5);
  const Float3 shoulder = f.trunk.translation + rotate(trunk, f.upper.translation - f.trunk.translation);
  const Float3 elbow = shoulder + rotate(upper, f.fore.translation - f.upper.translation);
  const Float3 wrist = elbow + rotate(fore, f.hand.translation - f.fore.translation);
  const Float3 fist = wrist + rotate(hand, f.fist - f.hand.translation);
  EXPECT_LT(dist(fist, f.fist + correction), 1e-5f);
  EXPECT_LT(dist(rotate(hand, {1, 0, 0}), rotate(trunk, {1, 0, 0})), 1e-5f) << "the hand keeps its frame, turned with the trunk";
}

TEST(Aim, TheFistMeetsAReachableTargetAtTheImpact) {
  const Float3 offsets[] = {{0.25f, 0, -0.1f}, {-0.25f, 0, -0.1f}, {0, -0.25f, -0.1f}, {0, 0.2f, -0.1f}, {0.18f, -0.18f, -0.1f}};
  for (bool mirror : {false, true})
    for (const char* punch : {"jab_01", "cross_01"})
      for (const Float3& off : offsets) {
        ActorOptions o;
        o.mirror = mirror;
        Pair p(punch, o);
        const auto unaimed = p.aimed.unaimed_impact();
        ASSERT_TRUE(unaimed);
        // Beside a punch at full stretch, a target within reach is nearer the shoulder than the
        // punch's own extension: drawn in towards the shoulder until the aim finds it reachable.
        const Float3 shoulder = shoulder_at_impact(punch, o);
        Float3 target = offset_target(*unaimed, off);
        ASSERT_OK(p.aimed.aim(target));
        for (int k = 0; k < 10 && p.aimed.aim_report().beyond_reach_m > 0; ++k) {
          target = shoulder + (target - shoulder) * 0.95f;
          ASSERT_OK(p.aimed.aim(target));
        }
        EXPECT_TRUE(p.aimed.aiming());
        EXPECT_EQ(p.aimed.aim_report().beyond_reach_m, 0.0f) << punch << " mirror " << mirror;
        EXPECT_GT(dist(target, *unaimed), 0.2f);
        EXPECT_LT(dist(target, *unaimed), 0.35f);
        step_to_impact(p);
        const Float3 fist = *p.aimed.striking_fist(), plain = *p.plain.striking_fist();
        EXPECT_LT(dist(fist, target), 0.01f) << punch << " mirror " << mirror << " offset " << off.x << " " << off.y;
        EXPECT_LT(dist(plain, *unaimed), 0.01f) << "the unaimed twin lands where unaimed_impact() said";
        EXPECT_LT(dist(fist, p.aimed.world(p.aimed.striking_node()).translation), 0.12f) << "the striking hand's fist";
        EXPECT_NEAR(p.aimed.aim_weight(), 1.0f, 1e-3);
      }
}

TEST(Aim, ThePoseIsTheUnaimedOneOutsideTheAimAndTheMotionStaysContinuous) {
  AimOptions ao;
  ao.hold_s = 0.05f, ao.release_s = 0.1f;
  for (bool mirror : {false, true}) {
    ActorOptions o;
    o.mirror = mirror;
    Pair p("jab_01", o);
    for (int i = 0; i < 5; ++i) p.step(0.01f);  // the aim starts at 0.05 s
    const Float3 target = offset_target(*p.aimed.unaimed_impact(), {0.25f, -0.1f, -0.1f});
    ASSERT_OK(p.aimed.aim(target, ao));
    const float end = p.aimed.impact_time() + ao.hold_s + ao.release_s;
    double same = 0, apart = 0, worst_jump = 0;
    Float3 last_a = *p.aimed.striking_fist(), last_p = *p.plain.striking_fist();
    while (p.aimed.clip() == clip("jab_01")) {
      p.step(0.01f);
      if (p.aimed.clip() != clip("jab_01")) break;
      const auto ma = p.aimed.model(), mp = p.plain.model();
      double w = 0;
      for (size_t n = 0; n < ma.size(); ++n) w = std::max(w, double(dist(at(ma[n]), at(mp[n]))));
      if (p.aimed.time() >= end + 1e-4f) same = std::max(same, w);
      else apart = std::max(apart, w);
      const Float3 fa = *p.aimed.striking_fist(), fp = *p.plain.striking_fist();
      worst_jump = std::max(worst_jump, double(dist(fa - last_a, fp - last_p)));
      last_a = fa, last_p = fp;
    }
    EXPECT_LT(same, 1e-5) << "after the release, the unaimed pose";
    EXPECT_GT(apart, 0.2) << "the aim bends the punch";
    // The steepest the curve allows: 0.3 m of correction over a 0.1 s release by smoothstep (1.5x
    // the mean slope), per 10 ms, plus the trunk's share.
    EXPECT_LT(worst_jump, 0.06) << "mirror " << mirror;
  }
}

TEST(Aim, BeforeTheAimAndAfterClearAimThePoseIsUnaimed) {
  Pair p("cross_01");
  for (int i = 0; i < 8; ++i) {
    p.step(0.01f);
    EXPECT_LT(dist(*p.aimed.striking_fist(), *p.plain.striking_fist()), 1e-6f);
  }
  ASSERT_OK(p.aimed.aim(offset_target(*p.aimed.unaimed_impact(), {0.2f, 0, -0.1f})));
  EXPECT_LT(dist(*p.aimed.striking_fist(), *p.plain.striking_fist()), 1e-6f) << "weight 0 when first called";
  for (int i = 0; i < 10; ++i) p.step(0.01f);
  EXPECT_GT(dist(*p.aimed.striking_fist(), *p.plain.striking_fist()), 0.02f);
  p.aimed.clear_aim();
  EXPECT_FALSE(p.aimed.aiming());
  EXPECT_LT(dist(*p.aimed.striking_fist(), *p.plain.striking_fist()), 1e-6f);
  const auto ma = p.aimed.model(), mp = p.plain.model();
  for (size_t n = 0; n < ma.size(); ++n) EXPECT_LT(dist(at(ma[n]), at(mp[n])), 1e-6f) << n;
}

TEST(Aim, AimingAgainMovesTheTargetWithoutRestartingTheWeight) {
  Pair p("jab_01"), q("jab_01");
  const Float3 unaimed = *p.aimed.unaimed_impact();
  const Float3 first = offset_target(unaimed, {0.2f, 0, -0.1f}), second = offset_target(unaimed, {0, -0.2f, -0.1f});
  ASSERT_OK(p.aimed.aim(first));
  ASSERT_OK(q.aimed.aim(second));
  for (int i = 0; i < 10; ++i) p.step(0.01f), q.step(0.01f);
  const float w = p.aimed.aim_weight();
  ASSERT_OK(p.aimed.aim(second));
  EXPECT_EQ(p.aimed.aim_weight(), w);
  EXPECT_EQ(p.aimed.aim_weight(), q.aimed.aim_weight()) << "the curve from the first call";
  EXPECT_LT(dist(*p.aimed.striking_fist(), *q.aimed.striking_fist()), 1e-5f) << "as if aimed there from the start";
  step_to_impact(p);
  EXPECT_LT(dist(*p.aimed.striking_fist(), second), 0.01f);
}

TEST(Aim, TheAimFollowsACorrectionOfThePlacement) {
  Pair p("cross_01");
  const Float3 target = offset_target(*p.aimed.unaimed_impact(), {0.2f, -0.15f, -0.15f});
  ASSERT_OK(p.aimed.aim(target));
  EXPECT_EQ(p.aimed.aim_report().beyond_reach_m, 0.0f);
  for (int i = 0; i < 10; ++i) p.step(0.01f);
  p.aimed.correct(-0.04f, 0.03f);  // pushed back by the collision: the target stays where it is
  step_to_impact(p);
  EXPECT_LT(dist(*p.aimed.striking_fist(), target), 0.01f);
}

TEST(Aim, AnUnreachableTargetStraightensTheArmTowardsIt) {
  for (bool mirror : {false, true}) {
    ActorOptions o;
    o.mirror = mirror;
    Pair p("jab_01", o);
    const Float3 unaimed = *p.aimed.unaimed_impact();
    const Float3 target = offset_target(unaimed, {0.1f, -0.2f, 0.8f});
    ASSERT_OK(p.aimed.aim(target));
    EXPECT_GT(p.aimed.aim_report().beyond_reach_m, 0.5f);
    step_to_impact(p);
    const int hand = p.aimed.striking_node();
    const int fore = set().skeleton.parents[hand], upper = set().skeleton.parents[fore];
    const auto m = p.aimed.model();
    for (const auto& x : m) ASSERT_TRUE(finite(at(x)));
    const float l1 = dist(at(m[upper]), at(m[fore])), l2 = dist(at(m[fore]), at(m[hand]));
    EXPECT_GT(dist(at(m[upper]), at(m[hand])), l1 + l2 - 0.001f) << "straight";
    const Float3 fist = *p.aimed.striking_fist();
    EXPECT_LT(dist(fist, target), length(target - unaimed)) << "towards the target";
    EXPECT_GT(dist(fist, target), 0.4f);
  }
}

TEST(Aim, PartialEvaluationSeesTheAimAsTheFullModelDoes) {
  for (bool mirror : {false, true})
    for (auto mode : {TransitionMode::Crossfade, TransitionMode::Inertialize}) {
      ActorOptions o;
      o.mirror = mirror;
      o.transition = mode;
      Actor parts = make(o), full = make(o);
      double worst = 0;
      int aimed_steps = 0;
      for (int i = 0; i < 300; ++i) {
        for (Actor* a : {&parts, &full}) {
          if (a->idle()) {
            EXPECT_OK(a->perform(i % 120 < 60 ? ActionId::Jab : ActionId::Cross));
          }
          if (a->impact_time() > a->time()) {
            const Float3 target = rotate(yaw_rotation(a->placement().yaw), {0.1f, 1.2f, 0.6f}) + Float3{a->placement().x, 0, a->placement().z};
            EXPECT_OK(a->aim(target));
          }
          a->step(0.01f);
        }
        aimed_steps += parts.aim_weight() > 0.5f;
        const auto model = full.model();
        const auto all = (i % 2) ? parts.body_parts() : std::array<Transform, kBodyPartCount>{};
        for (int p = 0; p < kBodyPartCount; ++p) {
          const int n = set().body.nodes[p];
          const Transform w = (i % 2) ? all[p] : parts.world(static_cast<BodyPart>(p));
          worst = std::max(worst, double(dist(w.translation, at(model[n]))));
          worst = std::max(worst, double(dist(rotate(w.rotation, {1, 0, 0}), {model[n].m[0], model[n].m[1], model[n].m[2]})));
        }
        if (const int s = parts.striking_node(); s >= 0) worst = std::max(worst, double(dist(parts.world(s).translation, at(model[s]))));
        if (const auto f = parts.striking_fist()) {
          // The same actor's full model afterwards agrees with what its parts gave.
          const auto own = parts.model();
          const int s = parts.striking_node();
          worst = std::max(worst, double(dist(parts.world(s).translation, at(own[s]))));
        }
      }
      EXPECT_GT(aimed_steps, 30);
      EXPECT_LT(worst, 1e-5) << "mirror " << mirror << " mode " << int(mode);
    }
}

TEST(Aim, AnInterruptedAimedPunchBlendsOutFromItsAimedPose) {
  for (auto mode : {TransitionMode::Crossfade, TransitionMode::Inertialize}) {
    ActorOptions o;
    o.transition = mode;
    Actor a = make(o);
    EXPECT_OK(a.play(clip("jab_01")));
    ASSERT_OK(a.aim(offset_target(*a.unaimed_impact(), {0.25f, -0.2f, -0.1f})));
    while (a.time() < 0.24f) a.step(0.01f);
    const int hand = a.striking_node();
    Float3 last = a.world(hand).translation;
    float before = 0;
    for (int i = 0; i < 3; ++i) {
      a.step(0.01f);
      const Float3 now = a.world(hand).translation;
      before = std::max(before, dist(now, last));
      last = now;
    }
    ASSERT_TRUE(a.aiming());
    EXPECT_OK(a.interrupt(ActionId::HitReaction));
    EXPECT_FALSE(a.aiming()) << "the aim ends with its clip";
    a.step(0.01f);
    EXPECT_LT(dist(a.world(hand).translation, last), before + 0.03f) << "mode " << int(mode);
  }
}

TEST(Aim, TheFeetDoNotNoticeTheAim) {
  Pair p("cross_01");
  ASSERT_OK(p.aimed.aim(offset_target(*p.aimed.unaimed_impact(), {-0.25f, -0.2f, -0.1f})));
  for (int i = 0; i < 60; ++i) {
    p.step(0.01f);
    for (BodyPart f : {BodyPart::LeftFoot, BodyPart::RightFoot, BodyPart::Pelvis})
      ASSERT_LT(dist(p.aimed.world(f).translation, p.plain.world(f).translation), 1e-6f) << i;
  }
}

TEST(Aim, ImpactPointsAreWhereThePunchesLandMirroredToo) {
  Actor a = make();
  ActorOptions m;
  m.mirror = true;
  Actor b = make(m);
  const auto& pa = a.impact_points();
  const auto& pb = b.impact_points();
  ASSERT_EQ(pa.size(), set().clips.size());
  for (const char* punch : {"jab_01", "cross_01"}) {
    const ImpactPoint& i = pa[clip(punch)];
    const ImpactPoint& j = pb[clip(punch)];
    EXPECT_GE(i.node, 0);
    EXPECT_EQ(j.node, set().body.mirror[i.node]);
    EXPECT_EQ(i.target, HitTarget::Head);
    EXPECT_GT(i.fist.z, 0.3f) << punch << ": ahead";
    EXPECT_GT(i.height, 1.2f) << punch << ": head height";
    EXPECT_EQ(i.height, i.fist.y);
    EXPECT_NEAR(j.fist.x, -i.fist.x, 1e-5) << "mirrored";
    EXPECT_NEAR(j.fist.y, i.fist.y, 1e-5);
    EXPECT_NEAR(j.fist.z, i.fist.z, 1e-5);
    // From a placement: where unaimed_impact() says and where the fist goes.
    for (Actor* x : {&a, &b}) {
      x->set_placement(kPlace);
      EXPECT_OK(x->play(clip(punch)));
      const ImpactPoint& k = x->impact_points()[clip(punch)];
      const Placement s = x->placement();
      const Float3 world = Float3{s.x, 0, s.z} + rotate(yaw_rotation(s.yaw), k.fist);
      EXPECT_LT(dist(world, *x->unaimed_impact()), 0.01f) << punch;  // the transition from guard may differ a little
    }
  }
  EXPECT_GT(pa[clip("jab_01")].fist.x, pa[clip("cross_01")].fist.x) << "the lead (left) hand lands on the boxer's left";
  EXPECT_EQ(pa[clip("guard_01")].node, -1);
  EXPECT_EQ(pa[clip("guard_01")].time, -1.0f);
}

TEST(Aim, WhatCannotBeAimedIsAnErrorAndChangesNothing) {
  Actor a = make();
  const Status guard = a.aim({0, 1.4f, 0.6f});
  ASSERT_FALSE(guard.ok());
  EXPECT_NE(guard.error().format().find("has no impact"), std::string::npos) << guard.error().format();
  EXPECT_FALSE(a.unaimed_impact());
  EXPECT_FALSE(a.striking_fist());
  EXPECT_OK(a.play(clip("jab_01")));
  EXPECT_FALSE(a.aim({std::nanf(""), 1, 0}).ok());
  AimOptions bad;
  bad.trunk_share = 2;
  EXPECT_FALSE(a.aim({0, 1.4f, 0.6f}, bad).ok());
  bad = {};
  bad.release_s = -1;
  EXPECT_FALSE(a.aim({0, 1.4f, 0.6f}, bad).ok());
  EXPECT_FALSE(a.aiming());
  while (a.time() < a.impact_time()) a.step(0.01f);
  const Status late = a.aim({0, 1.4f, 0.6f});
  ASSERT_FALSE(late.ok());
  EXPECT_NE(late.error().format().find("past its impact"), std::string::npos) << late.error().format();
  EXPECT_FALSE(a.aiming());
}
