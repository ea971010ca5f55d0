// Reactions and guards (docs/runtime.md, "Reactions and guards"), on the project's mini bout asset
// (tests/data/bout): the job alone (the flinch's envelope, the rotation a blow asks for, the spring,
// the stack's bound), then through the Actor beside an unlayered twin playing the same clips: the
// head snaps the way the blow travels by the asked angle, scaled by strength, and comes back to the
// unlayered pose exactly; the body folds forward; stacked flinches are bounded; every node moves
// continuously; the pelvis and feet never move; a flinch goes on across a clip switch; partial
// evaluation sees the layers as the full model does; a slip moves the head centre by the asked
// distance off the punch's line; a guard brings the gloves to their places beside the point; what
// is not finite is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "ringside/anim/actor.hpp"
#include "ringside/anim/reaction_job.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "runtime_checks.hpp"
#include "mini_actor.hpp"

using namespace ringside;
using namespace ringside::anim;

namespace {

const assets::BoutAsset& mini() { return ringside_test::mini_asset(); }
const AnimationSet& set() { return ringside_test::mini_set(); }
Actor make(ActorOptions o = {}) { return ringside_test::mini_actor(o); }
int clip(const char* name) { return ringside_test::mini_clip(name); }
float dist(Float3 a, Float3 b) { return length(a - b); }
Float3 at(const Float4x4& m) { return ringside_test::translation_of(m); }
// The angle of the rotation taking b to a.
float angle_between(Quat a, Quat b) {
  const Quat d = normalize(a * conjugate(b));
  return 2 * std::acos(std::min(std::abs(d.w), 1.0f));
}
int node(BodyPart p) { return set().body.node(p); }

const Placement kPlace{0.4f, -0.3f, 0.7f};
Float3 ahead() { return rotate(yaw_rotation(kPlace.yaw), {0, 0, 1}); }
Float3 to_his_left() { return rotate(yaw_rotation(kPlace.yaw), {1, 0, 0}); }
constexpr float kDeg = 3.14159265f / 180;

// An actor to react and its unlayered twin, both playing `clip_name` from kPlace.
struct Pair {
  Actor layered, plain;
  explicit Pair(const char* clip_name = "guard_01", ActorOptions o = {}) : layered(make(o)), plain(make(o)) {
    for (Actor* a : {&layered, &plain}) {
      a->set_placement(kPlace);
      EXPECT_OK(a->play(clip(clip_name)));
    }
  }
  void step(float dt = 0.01f) { layered.step(dt), plain.step(dt); }
  // The largest distance between the two models' nodes.
  double apart() {
    const auto a = layered.model(), b = plain.model();
    double w = 0;
    for (size_t n = 0; n < a.size(); ++n) w = std::max(w, double(dist(at(a[n]), at(b[n]))));
    return w;
  }
  Float3 head_moved() { return layered.head_centre() - plain.head_centre(); }
};

Float3 fist_centre(Actor& a, BodyPart part) {
  for (const auto& v : set().body.volumes)
    if (v.part == part) {
      const Transform w = a.world(v.node);
      return w.translation + rotate(w.rotation, (v.a + v.b) * 0.5f);
    }
  return a.world(part).translation;
}

}  // namespace

TEST(ReactionJob, TheFlinchRisesFastAndDecaysSmoothlyToExactlyNothing) {
  const float rise = 0.06f, decay = 0.3f;
  EXPECT_EQ(flinch_envelope(0, rise, decay), 0.0f);
  EXPECT_NEAR(flinch_envelope(rise / 2, rise, decay), 0.5f, 1e-5);
  EXPECT_EQ(flinch_envelope(rise, rise, decay), 1.0f);
  EXPECT_NEAR(flinch_envelope(rise + decay / 2, rise, decay), 0.5f, 1e-5);
  EXPECT_EQ(flinch_envelope(rise + decay, rise, decay), 0.0f);
  EXPECT_EQ(flinch_envelope(5, rise, decay), 0.0f);
  // Continuous with a continuous slope: no 1 ms step above the steepest part (smoothstep's 1.5x
  // the rise's mean slope), and none near the flat peak and end.
  float last = 0, worst = 0;
  for (float t = 0.001f; t < 0.5f; t += 0.001f) {
    const float e = flinch_envelope(t, rise, decay);
    worst = std::max(worst, std::abs(e - last));
    last = e;
  }
  EXPECT_LT(worst, 1.5f * 0.001f / rise + 1e-4f);
  EXPECT_LT(1 - flinch_envelope(rise + 0.002f, rise, decay), 1e-3f) << "flat at the peak";
  EXPECT_LT(flinch_envelope(rise + decay - 0.005f, rise, decay), 1e-3f) << "flat at the end";
}

TEST(ReactionJob, ABlowAsksForTheRotationOfItsDirection) {
  const ReactionTuning t;
  const Float3 up{0, 1, 0}, forward{0, 0, 1};
  // A straight shot travels back (-forward): the head tips back, about the boxer's left-right axis,
  // its top moving the way the blow goes.
  const Float3 straight = flinch_axis({0, 0, -1}, FlinchPart::Head, up, forward, t);
  EXPECT_NEAR(length(straight), 1, 1e-5);
  EXPECT_LT(rotate(rotation_of(straight * 0.3f), up).z, -0.25f) << "back";
  EXPECT_NEAR(straight.y, 0, 1e-5) << "no twist";
  // A hook travelling to his right (-X): the head tips right and the face turns right.
  const Float3 hook = flinch_axis({-1, 0, 0}, FlinchPart::Head, up, forward, t);
  const Quat q = rotation_of(hook * 0.3f);
  EXPECT_LT(rotate(q, up).x, -0.2f) << "sideways";
  EXPECT_LT(rotate(q, forward).x, -0.05f) << "the face turns the way the blow goes";
  // An uppercut (rising, a little back) tips the head back.
  const Float3 uppercut = flinch_axis({0, 1, -0.2f}, FlinchPart::Head, up, forward, t);
  EXPECT_LT(rotate(rotation_of(uppercut * 0.3f), up).z, -0.25f);
  // A body blow: the upper body folds forward, a hook's a little away from it.
  const Float3 body = flinch_axis({0, 0, -1}, FlinchPart::Body, up, forward, t);
  EXPECT_GT(rotate(rotation_of(body * 0.3f), up).z, 0.25f) << "forward";
  const Float3 liver = flinch_axis({-1, 0, -0.3f}, FlinchPart::Body, up, forward, t);
  const Float3 top = rotate(rotation_of(liver * 0.3f), up);
  EXPECT_GT(top.z, 0.25f);
  EXPECT_LT(top.x, -0.05f) << "away: the way the blow travels";
  EXPECT_EQ(length(flinch_axis({}, FlinchPart::Head, up, forward, t)), 0.0f);
}

TEST(ReactionJob, TheSpringIsExactAndTheStackBounded) {
  CriticalSpring a, b;
  const Float3 target{0.1f, 0, -0.05f};
  const float omega = spring_omega(0.08f);
  a.step(target, omega, 0.02f);
  b.step(target, omega, 0.01f), b.step(target, omega, 0.01f);
  EXPECT_LT(dist(a.x, b.x), 1e-6f) << "two half steps are one whole step";
  CriticalSpring c;
  for (int i = 0; i < 8; ++i) c.step(target, omega, 0.01f);
  EXPECT_NEAR(dist(c.x, target) / length(target), 0.05f, 0.01f) << "within 5% in the settling time";
  EXPECT_LE(length(c.x), length(target) + 1e-6f) << "no overshoot from rest";

  FlinchStack s;
  for (int i = 0; i < 3; ++i) s.add({0.4f, 0, 0}, FlinchPart::Head);
  s.add({0, 0, 0.3f}, FlinchPart::Body);
  for (int i = 0; i < 6; ++i) s.step(0.01f, 0.06f, 0.3f);
  EXPECT_NEAR(length(s.total(FlinchPart::Head, 0.06f, 0.3f, 0.6f)), 0.6f, 1e-5) << "bounded";
  EXPECT_NEAR(length(s.total(FlinchPart::Body, 0.06f, 0.3f, 0.6f)), 0.3f, 1e-5);
  for (int i = 0; i < 10; ++i) s.add({0.1f, 0, 0}, FlinchPart::Head);
  EXPECT_EQ(s.count(), FlinchStack::kMax);
  for (int i = 0; i < 40; ++i) s.step(0.01f, 0.06f, 0.3f);
  EXPECT_EQ(s.count(), 0) << "all gone after their decay";
  ReactionTuning bad;
  bad.flinch_rise_s = 0;
  EXPECT_FALSE(bad.validate().ok());
  bad = {};
  bad.head_neck_share = 1.5f;
  EXPECT_FALSE(bad.validate().ok());
  EXPECT_OK(ReactionTuning{}.validate());
  ActorOptions o;
  o.reactions.slip_max_m = -1;
  EXPECT_FALSE(Actor::create(mini().performers[0].animation, o).ok());
}

TEST(Reaction, TheHeadSnapsTheWayTheBlowTravelsByTheAskedAngle) {
  for (bool mirror : {false, true}) {
    ActorOptions o;
    o.mirror = mirror;
    // A straight shot (travelling back along his line) and a hook (travelling across to his right).
    for (int kind = 0; kind < 2; ++kind)
      for (float strength : {1.0f, 0.5f}) {
        Pair p("guard_01", o);
        p.step();
        const Float3 blow = kind == 0 ? ahead() * -1.0f : to_his_left() * -1.0f;
        ASSERT_OK(p.layered.flinch(blow, strength, FlinchPart::Head));
        EXPECT_EQ(p.layered.flinches(), 1);
        EXPECT_LT(p.apart(), 1e-6) << "nothing moves at the blow itself";
        for (int i = 0; i < 6; ++i) p.step();  // the peak, 60 ms on
        const Quat head = p.layered.world(BodyPart::Head).rotation, plain = p.plain.world(BodyPart::Head).rotation;
        EXPECT_NEAR(angle_between(head, plain), strength * 25 * kDeg, 0.2f * kDeg) << "kind " << kind << " mirror " << mirror;
        const Float3 moved = p.head_moved();
        const float back = dot(moved, ahead() * -1.0f), across = dot(moved, to_his_left() * -1.0f);
        if (kind == 0) {
          EXPECT_GT(back, strength * 0.04f) << "back, mirror " << mirror;
          EXPECT_LT(std::abs(across), 0.2f * back) << "not sideways";
        } else {
          EXPECT_GT(across, strength * 0.04f) << "sideways, mirror " << mirror;
          EXPECT_LT(std::abs(back), 0.5f * across);
          // The face turns the way the blow goes too (twist about his up).
          const Float3 face = rotate(normalize(head * conjugate(plain)), ahead());
          EXPECT_GT(dot(face, blow), 0.05f) << "the face turns the way the blow goes, mirror " << mirror;
        }
        // Strength scales it.
        if (strength == 0.5f) { EXPECT_LT(length(moved), 0.08f); }
      }
  }
}

TEST(Reaction, TheBodyFoldsForwardAndThePelvisAndFeetStay) {
  Pair p;
  p.step();
  ASSERT_OK(p.layered.flinch(ahead() * -1.0f, 1.0f, FlinchPart::Body));
  for (int i = 0; i < 40; ++i) {
    p.step();
    for (BodyPart f : {BodyPart::LeftFoot, BodyPart::RightFoot, BodyPart::Pelvis})
      ASSERT_LT(dist(p.layered.world(f).translation, p.plain.world(f).translation), 1e-6f) << i;
    const auto a = p.layered.model(), b = p.plain.model();
    for (BodyPart f : {BodyPart::LeftFoot, BodyPart::RightFoot})
      for (int k = node(f); k >= 0 && k != node(BodyPart::Pelvis); k = set().skeleton.parents[k])
        ASSERT_LT(dist(at(a[k]), at(b[k])), 1e-6f) << "the legs, node " << k;
    if (i == 5) {
      EXPECT_NEAR(angle_between(p.layered.world(BodyPart::Chest).rotation, p.plain.world(BodyPart::Chest).rotation), 20 * kDeg, 0.2f * kDeg);
      const Float3 chest = p.layered.world(BodyPart::Chest).translation - p.plain.world(BodyPart::Chest).translation;
      EXPECT_GT(dot(chest, ahead()), 0.01f) << "forward";
      EXPECT_GT(dot(p.head_moved(), ahead()), 0.1f) << "the head goes with it";
      EXPECT_LT(p.head_moved().y, -0.01f) << "down";
    }
  }
}

TEST(Reaction, AFlinchDecaysToTheUnlayeredPoseExactlyAndMovesContinuously) {
  for (auto part : {FlinchPart::Head, FlinchPart::Body}) {
    Pair p;
    p.step();
    ASSERT_OK(p.layered.flinch(ahead() * -1.0f + to_his_left() * 0.4f, 1.0f, part));
    auto last_a = std::vector<Float4x4>(p.layered.model().begin(), p.layered.model().end());
    auto last_b = std::vector<Float4x4>(p.plain.model().begin(), p.plain.model().end());
    double worst_jump = 0, most = 0;
    for (int i = 0; i < 37; ++i) {
      p.step();
      const auto a = p.layered.model(), b = p.plain.model();
      for (size_t n = 0; n < a.size(); ++n)
        worst_jump = std::max(worst_jump, double(dist(at(a[n]) - at(last_a[n]), at(b[n]) - at(last_b[n]))));
      most = std::max(most, p.apart());
      std::copy(a.begin(), a.end(), last_a.begin());
      std::copy(b.begin(), b.end(), last_b.begin());
    }
    EXPECT_GT(most, 0.1) << "it shows";
    // The head's end 25 degrees round the neck, or the spine's 20 round the lower back, over a
    // 60 ms smoothstep: a few cm per 10 ms at the steepest (3.1 cm for the head, 4.6 for the body).
    EXPECT_LT(worst_jump, 0.05) << "part " << int(part);
    EXPECT_EQ(p.layered.flinches(), 0);
    EXPECT_EQ(p.apart(), 0.0) << "exactly the unlayered pose";
  }
}

TEST(Reaction, FlinchesDuringOneAddBounded) {
  Pair one, three;
  one.step(), three.step();
  ASSERT_OK(one.layered.flinch(ahead() * -1.0f, 0.4f, FlinchPart::Head));
  for (int i = 0; i < 3; ++i) ASSERT_OK(three.layered.flinch(ahead() * -1.0f, 1.0f, FlinchPart::Head));
  Pair two;
  two.step();
  ASSERT_OK(two.layered.flinch(ahead() * -1.0f, 0.4f, FlinchPart::Head));
  for (int i = 0; i < 3; ++i) one.step(), two.step(), three.step();
  ASSERT_OK(two.layered.flinch(ahead() * -1.0f, 0.4f, FlinchPart::Head));  // a second during the first
  for (int i = 0; i < 6; ++i) one.step(), two.step(), three.step();
  const auto angle = [](Pair& p) { return angle_between(p.layered.world(BodyPart::Head).rotation, p.plain.world(BodyPart::Head).rotation); };
  EXPECT_GT(angle(two), angle(one) * 1.5f) << "adds";
  EXPECT_NEAR(angle(three), 1.5f * 25 * kDeg, 0.2f * kDeg) << "bounded by stack_limit times the maximum";
}

TEST(Reaction, AFlinchGoesOnAcrossAClipSwitch) {
  for (auto mode : {TransitionMode::Crossfade, TransitionMode::Inertialize}) {
    ActorOptions o;
    o.transition = mode;
    Pair p("guard_01", o);
    p.step();
    const ReactionTuning t;
    ASSERT_OK(p.layered.flinch(ahead() * -1.0f, 1.0f, FlinchPart::Head));
    float age = 0;
    for (int i = 0; i < 30; ++i) {
      if (i == 4) {
        for (Actor* a : {&p.layered, &p.plain}) EXPECT_OK(a->play(clip("jab_01")));  // mid-rise
      }
      p.step();
      age += 0.01f;
      const float expected = 25 * kDeg * flinch_envelope(age, t.flinch_rise_s, t.flinch_decay_s);
      EXPECT_NEAR(angle_between(p.layered.world(BodyPart::Head).rotation, p.plain.world(BodyPart::Head).rotation), expected, 0.2f * kDeg)
          << "step " << i << " mode " << int(mode);
    }
    EXPECT_EQ(p.layered.clip(), clip("jab_01"));
  }
}

TEST(Reaction, PartialEvaluationSeesTheLayersAsTheFullModelDoes) {
  for (bool mirror : {false, true}) {
    ActorOptions o;
    o.mirror = mirror;
    Actor parts = make(o), full = make(o);
    double worst = 0;
    for (int i = 0; i < 240; ++i) {
      for (Actor* a : {&parts, &full}) {
        if (a->idle()) { EXPECT_OK(a->perform(i % 100 < 50 ? ActionId::Jab : ActionId::Guard)); }
        const Placement pl = a->placement();
        const Float3 origin{pl.x, 0, pl.z};
        if (i % 37 == 3) { EXPECT_OK(a->flinch(rotate(yaw_rotation(pl.yaw), {0.3f, 0, -1}), 0.7f, i % 2 ? FlinchPart::Head : FlinchPart::Body)); }
        if (i > 60 && i < 120) { EXPECT_OK(a->slip(rotate(yaw_rotation(pl.yaw), {1, 0, 0}), 0.1f)); }
        if (i > 140 && i < 200) { EXPECT_OK(a->guard_to(origin + rotate(yaw_rotation(pl.yaw), {0, 1.45f, 0.35f}))); }
        a->step(0.01f);
      }
      // The spine below the chest first (a node no body part names), then the parts.
      const int spine = set().skeleton.parents[node(BodyPart::Chest)];
      const Transform spine_w = parts.world(spine);
      const auto model = full.model();
      worst = std::max(worst, double(dist(rotate(spine_w.rotation, {0, 1, 0}), {model[spine].m[4], model[spine].m[5], model[spine].m[6]})));
      const auto all = (i % 2) ? parts.body_parts() : std::array<Transform, kBodyPartCount>{};
      for (int p = 0; p < kBodyPartCount; ++p) {
        const int n = set().body.nodes[p];
        const Transform w = (i % 2) ? all[p] : parts.world(static_cast<BodyPart>(p));
        worst = std::max(worst, double(dist(w.translation, at(model[n]))));
        worst = std::max(worst, double(dist(rotate(w.rotation, {1, 0, 0}), {model[n].m[0], model[n].m[1], model[n].m[2]})));
      }
      const auto own = parts.model();
      for (int p = 0; p < kBodyPartCount; ++p) worst = std::max(worst, double(dist(parts.world(static_cast<BodyPart>(p)).translation, at(own[set().body.nodes[p]]))));
    }
    EXPECT_LT(worst, 1e-5) << "mirror " << mirror;
  }
}

TEST(Reaction, ARequestAfterAnEvaluationIsSeenAsOneBeforeIt) {
  // Both under a flinch, a slip and a guard; in one step `again` is asked for the same slip and
  // guard once more after its whole pose was evaluated: the layers are solved again from the
  // unlayered pose (not from the layered one in the step's cache), so nothing changes.
  Actor once = make(), again = make();
  const Float3 point = Float3{kPlace.x, 1.35f, kPlace.z} + ahead() * 0.35f;
  for (Actor* a : {&once, &again}) {
    a->set_placement(kPlace);
    ASSERT_OK(a->flinch(ahead() * -1.0f, 0.6f, FlinchPart::Body));
    ASSERT_OK(a->flinch(to_his_left(), 0.6f, FlinchPart::Head));
  }
  for (int step = 0; step < 12; ++step) {
    for (Actor* a : {&once, &again}) {
      ASSERT_OK(a->slip(to_his_left(), 0.08f));
      ASSERT_OK(a->guard_to(point));
      a->step(0.01f);
    }
    (void)again.model();
    (void)again.world(BodyPart::Head);
    ASSERT_OK(again.slip(to_his_left(), 0.08f));
    ASSERT_OK(again.guard_to(point));
    const auto a = once.model(), b = again.model();
    for (size_t n = 0; n < a.size(); ++n) ASSERT_LT(dist(at(a[n]), at(b[n])), 1e-6f) << "node " << n << " step " << step;
  }
}

TEST(Reaction, ASlipMovesTheHeadCentreOffThePunchsLineByTheAskedDistance) {
  for (bool mirror : {false, true})
    for (float side : {1.0f, -1.0f})
      for (float metres : {0.06f, 0.12f}) {
        ActorOptions o;
        o.mirror = mirror;
        Pair p("guard_01", o);
        const Float3 away = to_his_left() * side;
        float at_80ms = 0;
        for (int i = 0; i < 30; ++i) {
          ASSERT_OK(p.layered.slip(away, metres));
          p.step();
          if (i == 7) at_80ms = dot(p.head_moved(), away);
        }
        EXPECT_TRUE(p.layered.slipping());
        const Float3 moved = p.head_moved();
        EXPECT_NEAR(dot(moved, away), metres, 0.003f) << "mirror " << mirror << " side " << side;
        EXPECT_LT(std::abs(dot(moved, ahead())), 0.02f) << "off the line, not along it";
        EXPECT_GT(at_80ms, 0.9f * metres) << "reached in about 80 ms";
        EXPECT_LT(dist(p.layered.slip_offset(), away * metres), 1e-3f);
        for (BodyPart f : {BodyPart::LeftFoot, BodyPart::RightFoot, BodyPart::Pelvis})
          EXPECT_LT(dist(p.layered.world(f).translation, p.plain.world(f).translation), 1e-6f);
        // Not asked again: held, then gone, exactly.
        double worst_jump = 0;
        Float3 last = moved;
        for (int i = 0; i < 100 && p.layered.slipping(); ++i) {
          p.step();
          worst_jump = std::max(worst_jump, double(dist(p.head_moved(), last)));
          last = p.head_moved();
        }
        EXPECT_FALSE(p.layered.slipping());
        EXPECT_LT(worst_jump, 0.02);
        EXPECT_EQ(p.apart(), 0.0);
      }
}

TEST(Reaction, AGuardBringsTheGlovesBesideThePointInThePunchsPath) {
  for (bool mirror : {false, true})
    for (const Float3 off : {Float3{0, 0, 0.3f}, Float3{0.1f, -0.05f, 0.3f}, Float3{-0.12f, 0.05f, 0.28f}}) {
      ActorOptions o;
      o.mirror = mirror;
      Pair p("guard_01", o);
      p.step();
      const Float3 head = p.plain.head_centre();
      const Float3 point = head + rotate(yaw_rotation(kPlace.yaw), off);
      ASSERT_OK(p.layered.guard_to(point));
      EXPECT_LT(p.apart(), 1e-6) << "the weight starts at 0";
      for (int i = 0; i < 25; ++i) {
        ASSERT_OK(p.layered.guard_to(point));
        p.step();
      }
      const GuardReport& r = p.layered.guard_report();
      EXPECT_TRUE(r.active);
      EXPECT_GT(r.weight, 0.999f);
      const Float3 left = fist_centre(p.layered, BodyPart::LeftFist), right = fist_centre(p.layered, BodyPart::RightFist);
      EXPECT_TRUE(r.reached[0] && r.reached[1]);
      EXPECT_LT(dist(left, r.goal[0]), 0.03f) << "mirror " << mirror << " off " << off.x;
      EXPECT_LT(dist(right, r.goal[1]), 0.03f) << "mirror " << mirror << " off " << off.x;
      EXPECT_NEAR(dist(r.goal[0], point), 0.0664f, 1e-4) << "each beside the point by its half-width";
      EXPECT_LT(dist((r.goal[0] + r.goal[1]) * 0.5f, point), 1e-5f);
      // Each glove on its own side: the left one stays on the side it guards.
      const float l = dot(fist_centre(p.plain, BodyPart::LeftFist) - fist_centre(p.plain, BodyPart::RightFist), to_his_left());
      EXPECT_GT(dot(left - right, to_his_left()) * l, 0) << "no crossing";
      for (BodyPart f : {BodyPart::LeftFoot, BodyPart::RightFoot, BodyPart::Pelvis, BodyPart::Head})
        EXPECT_LT(dist(p.layered.world(f).translation, p.plain.world(f).translation), 1e-6f);
      // Released: back to the unlayered pose exactly.
      for (int i = 0; i < 150 && p.layered.guarding(); ++i) p.step();
      EXPECT_FALSE(p.layered.guarding());
      EXPECT_EQ(p.apart(), 0.0);
    }
}

TEST(Reaction, GuardAndSlipCompose) {
  Pair p;
  const Float3 point = p.plain.head_centre() + ahead() * 0.3f;
  for (int i = 0; i < 30; ++i) {
    ASSERT_OK(p.layered.slip(to_his_left(), 0.1f));
    ASSERT_OK(p.layered.guard_to(point));
    p.step();
  }
  const GuardReport& r = p.layered.guard_report();
  EXPECT_LT(dist(fist_centre(p.layered, BodyPart::LeftFist), r.goal[0]), 0.03f) << "the gloves in the bent trunk's frame";
  EXPECT_LT(dist(fist_centre(p.layered, BodyPart::RightFist), r.goal[1]), 0.03f);
  EXPECT_NEAR(dot(p.head_moved(), to_his_left()), 0.1f, 0.005f);
}

TEST(Reaction, WhatIsNotFiniteIsRefusedAndChangesNothing) {
  Pair p;
  const float nan = std::nanf("");
  EXPECT_FALSE(p.layered.flinch({nan, 0, 1}, 1, FlinchPart::Head).ok());
  EXPECT_FALSE(p.layered.flinch({0, 0, 1}, nan, FlinchPart::Head).ok());
  EXPECT_FALSE(p.layered.flinch({0, 0, 1}, -0.5f, FlinchPart::Body).ok());
  const Status none = p.layered.flinch({0, 0, 0}, 1, FlinchPart::Head);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().format().find("no direction"), std::string::npos) << none.error().format();
  EXPECT_FALSE(p.layered.slip({nan, 0, 0}, 0.1f).ok());
  EXPECT_FALSE(p.layered.slip({1, 0, 0}, std::numeric_limits<float>::infinity()).ok());
  EXPECT_FALSE(p.layered.slip({0, 1, 0}, 0.1f).ok()) << "no horizontal part";
  EXPECT_FALSE(p.layered.guard_to({0, nan, 0}).ok());
  EXPECT_EQ(p.layered.flinches(), 0);
  EXPECT_FALSE(p.layered.slipping());
  EXPECT_FALSE(p.layered.guarding());
  for (int i = 0; i < 10; ++i) p.step();
  EXPECT_EQ(p.apart(), 0.0);
  // clear_reactions ends everything at once.
  ASSERT_OK(p.layered.flinch(ahead() * -1.0f, 1, FlinchPart::Head));
  ASSERT_OK(p.layered.slip(to_his_left(), 0.1f));
  ASSERT_OK(p.layered.guard_to(p.plain.head_centre() + ahead() * 0.3f));
  for (int i = 0; i < 5; ++i) p.step();
  EXPECT_GT(p.apart(), 0.05);
  p.layered.clear_reactions();
  EXPECT_EQ(p.apart(), 0.0);
}
