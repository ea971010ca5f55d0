// The reactive boxer and the bout on the project's mini bout asset: the paper's adjustment formula
// and the halving rule on known numbers, the perception cones at their edges, routines in set-up
// situations (checked by what the played clips do, not by their names), punches that land, are
// blocked and miss in set-up geometries, stance, determinism, and bouts that keep their invariants.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/sim/bout.hpp"
#include "runtime_checks.hpp"
#include "shipped_tree.hpp"

using namespace ringside;
using namespace ringside::behaviour;
using anim::BodyPart;
using anim::Float3;
using ringside_test::name_of;
using vocabulary::ActionId;

namespace {

constexpr float kDeg = 3.14159265f / 180;

const assets::BoutAsset& mini() {
  static const assets::BoutAsset a = std::move(assets::load_bout(RINGSIDE_MINI_BOUT)).value();
  return a;
}

Boxer make_boxer(BoxerProfile p = {}, std::uint64_t seed = 1) {
  auto b = Boxer::create(mini().performers[0].animation, p, ringside_test::shipped_tree(), seed);
  EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().format());
  return std::move(b).value();
}

Float3 gaze_of(Boxer& b) {
  Float3 g = rotate(b.actor().world(BodyPart::Head).rotation, {0, 0, 1});
  g.y = 0;
  return g * (1 / length(g));
}

// What `self` perceives of `other` now: `other` evaluates what perception reads of him first, as
// the bout does before a decision.
Perception perceive_now(Boxer& self, Boxer& other, const RingGeometry& ring) {
  other.evaluate_for_opponent();
  return self.perceive(other, ring);
}

// Puts `other`'s pelvis at `distance` from `self`'s head, `angle` radians left of `direction`.
void place_at(Boxer& self, Boxer& other, Float3 direction, float angle, float distance) {
  const Float3 d = rotate(anim::yaw_rotation(angle), direction);
  const Float3 head = self.actor().world(BodyPart::Head).translation;
  other.actor().set_placement({head.x + d.x * distance, head.z + d.z * distance, 0});
  const Float3 pelvis = other.actor().world(BodyPart::Pelvis).translation;
  other.actor().correct(head.x + d.x * distance - pelvis.x, head.z + d.z * distance - pelvis.z);
}

// Plays whatever the actor has started to its end; returns the change of yaw and of the distance
// to `target`.
std::pair<float, float> play_out(Boxer& b, Float3 target) {
  const auto p0 = b.actor().placement();
  const float d0 = std::hypot(target.x - p0.x, target.z - p0.z);
  for (int i = 0; i < 300 && !b.actor().idle(); ++i) b.actor().step(0.01f);
  const auto p1 = b.actor().placement();
  return {std::remainder(p1.yaw - p0.yaw, 2 * 3.14159265f), std::hypot(target.x - p1.x, target.z - p1.z) - d0};
}

}  // namespace

TEST(Intention, AdjustedConfidenceFollowsThePaper) {
  EXPECT_FLOAT_EQ(adjust_confidence(0.0f, 0.3f), 0.0f);   // c = 0 never moves up
  EXPECT_FLOAT_EQ(adjust_confidence(0.0f, 5.0f), 0.0f);
  EXPECT_FLOAT_EQ(adjust_confidence(1.0f, 0.3f), 1.0f);   // c = 1 never moves down
  EXPECT_FLOAT_EQ(adjust_confidence(1.0f, 5.0f), 1.0f);
  EXPECT_FLOAT_EQ(adjust_confidence(0.5f, 0.4f), 0.2f);   // alpha < 1: alpha c
  EXPECT_FLOAT_EQ(adjust_confidence(0.6f, 1.0f), 0.6f);   // alpha = 1: c
  EXPECT_FLOAT_EQ(adjust_confidence(0.6f, 2.0f), 0.8f);   // alpha > 1: 1 - (1 - c) / alpha
  EXPECT_FLOAT_EQ(adjust_confidence(0.2f, 4.0f), 0.8f);
}

TEST(Intention, LearningHalvesTheStepUpThePathTrueOneWayFalseTheOther) {
  // A(then B, else X); B(then Y, else C); C(then Z, else W): confidences 1, 0, 1 give the path
  // A true, B false, C true, ending at Z.
  IntentionTree t;
  t.nodes = {{false, int(Condition::Facing), Intention::FaceOpponent, 1, 2},
             {false, int(Condition::Threatened), Intention::FaceOpponent, 3, 4},
             {true, -1, Intention::FaceOpponent, -1, -1},
             {true, -1, Intention::Defend, -1, -1},
             {false, int(Condition::Opening), Intention::FaceOpponent, 5, 6},
             {true, -1, Intention::Attack, -1, -1},
             {true, -1, Intention::Approach, -1, -1}};
  LearningParams lp;
  lp.reward_step = 0.2f, lp.punish_step = 0.1f;
  auto g = IntentionGenerator::create(t, lp).value();
  Rng rng;
  const std::array<float, kConditionCount> c{1, 0, 0.5f, 0.5f, 0.5f, 1};
  ASSERT_EQ(g.decide(c, rng), Intention::Attack);
  ASSERT_EQ(g.path().size(), 3u);
  EXPECT_EQ(g.learn(true), 3);
  const auto& a = g.adjustments();
  EXPECT_NEAR(a[int(Condition::Opening)], std::exp(0.2f), 1e-6);       // last condition, true: up, full step
  EXPECT_NEAR(a[int(Condition::Threatened)], std::exp(-0.1f), 1e-6);   // one up, false: down, half
  EXPECT_NEAR(a[int(Condition::Facing)], std::exp(0.05f), 1e-6);       // two up, true: up, a quarter
  EXPECT_FLOAT_EQ(a[int(Condition::Tired)], 1.0f);                     // not on the path
  g.learn(false);  // a punishment the other way, with its own step
  EXPECT_NEAR(a[int(Condition::Opening)], std::exp(0.2f - 0.1f), 1e-6);
  EXPECT_NEAR(a[int(Condition::Threatened)], std::exp(-0.1f + 0.05f), 1e-6);
  EXPECT_NEAR(a[int(Condition::Facing)], std::exp(0.05f - 0.025f), 1e-6);
  for (int i = 0; i < 200; ++i) g.learn(true);  // bounded, positive, finite
  for (float x : a) EXPECT_TRUE(x >= lp.min_alpha && x <= lp.max_alpha && std::isfinite(x)) << x;
  EXPECT_FLOAT_EQ(a[int(Condition::Opening)], lp.max_alpha);
  EXPECT_FLOAT_EQ(a[int(Condition::Threatened)], lp.min_alpha);
  IntentionTree cyclic = t;
  cyclic.nodes[4].else_child = 1;
  EXPECT_FALSE(IntentionGenerator::create(cyclic).ok());
}

TEST(Perception, TheOpponentIsVisibleWithinSixtyDegreesOfTheGaze) {
  Boxer self = make_boxer(), other = make_boxer({}, 2);
  const RingGeometry ring{20, 0.3f, 0.45f};  // a big ring: no ropes in the way
  const Float3 g = gaze_of(self);
  for (const auto& [deg, seen] : {std::pair{59.0f, true}, {61.0f, false}, {-59.0f, true}, {-61.0f, false}, {0.0f, true}}) {
    place_at(self, other, g, deg * kDeg, 2.0f);
    const auto p = perceive_now(self, other, ring);
    EXPECT_EQ(p.visible, seen) << deg;
    if (seen) {
      EXPECT_NEAR(p.angle + self.aim_offset(), deg * kDeg, 0.5f * kDeg) << deg;
      EXPECT_GT(p.distance, 1.5f);
    } else {
      EXPECT_EQ(p.last_side, deg > 0 ? 1 : -1) << "the side it disappeared to";
    }
  }
}

TEST(Perception, AnIncomingPunchIsSeenOnlyWithinFortyFiveDegrees) {
  // The opponent's jab frozen before its impact; the boxer turned so that the striking joint lies
  // at 44 or 46 degrees from his gaze (found by bisection on his yaw, measured independently here).
  const RingGeometry ring{20, 0.3f, 0.45f};
  for (float edge : {44.0f, 46.0f}) {
    Boxer self = make_boxer(), other = make_boxer({}, 2);
    place_at(self, other, gaze_of(self), 0, 1.0f);
    other.actor().set_placement({other.actor().placement().x, other.actor().placement().z,
                                 self.actor().placement().yaw + 3.14159265f});
    ASSERT_EQ(other.actor().perform(ActionId::Jab).value(), anim::PerformResult::Started);
    for (int i = 0; i < 10; ++i) other.actor().step(0.01f);
    ASSERT_LT(other.actor().time(), other.actor().impact_time());
    const Float3 fist = other.actor().world(other.actor().striking_node()).translation;
    const auto angle_at = [&](float yaw) {
      self.actor().set_placement({self.actor().placement().x, self.actor().placement().z, yaw});
      const auto head = self.actor().world(BodyPart::Head);
      const Float3 v = fist - head.translation, g = rotate(head.rotation, {0, 0, 1});
      return std::acos(std::clamp(dot(v, g) / (length(v) * length(g)), -1.0f, 1.0f)) / kDeg;
    };
    // Face the fist first (the yaw, on a 1 degree scan, that brings it nearest the gaze), so the
    // bisection always starts inside the cone; then turn away until the angle crosses the edge.
    float lo = self.actor().placement().yaw;
    for (int k = 0; k < 360; ++k) {
      const float yaw = static_cast<float>(k) * kDeg;
      if (angle_at(yaw) < angle_at(lo)) lo = yaw;
    }
    float hi = lo + 120 * kDeg;
    ASSERT_LT(angle_at(lo), 40.0f) << "facing the fist puts it well inside the cone";
    ASSERT_GT(angle_at(hi), 50.0f) << "turned away, the fist is well outside it";
    for (int k = 0; k < 40; ++k) {
      const float mid = 0.5f * (lo + hi);
      (angle_at(mid) < edge ? lo : hi) = mid;
    }
    const float a = angle_at(lo);
    ASSERT_NEAR(a, edge, 0.05f);
    const auto p = perceive_now(self, other, ring);
    EXPECT_EQ(p.threat, edge < 45) << "fist at " << a << " degrees";
  }
}

TEST(Routines, FaceOpponentTurnsTheQuickerWayAndTowardsTheLastSeenSide) {
  const RingGeometry ring{20, 0.3f, 0.45f};
  for (bool orthodox : {true, false}) {
    BoxerProfile prof;
    prof.orthodox = orthodox;  // mirrored or not on the mini asset: the turn still goes the right way
    {
      Boxer self = make_boxer(prof), other = make_boxer({}, 2);
      const Float3 aim = rotate(anim::yaw_rotation(self.aim_offset()), gaze_of(self));
      place_at(self, other, aim, 30 * kDeg, 2.5f);
      const auto p = perceive_now(self, other, ring);
      ASSERT_TRUE(p.visible);
      const auto action = self.routine_action(Intention::FaceOpponent, p);
      ASSERT_TRUE(action.has_value());
      ASSERT_EQ(self.command_action(*action).value(), anim::PerformResult::Started);
      const auto [turn, closer] = play_out(self, other.actor().world(BodyPart::Pelvis).translation);
      EXPECT_GT(turn, 5 * kDeg) << "opponent at +30 deg: turn left (" << name_of(action) << ", orthodox " << orthodox << ")";
    }
    {
      Boxer self = make_boxer(prof), other = make_boxer({}, 2);
      const Float3 aim = rotate(anim::yaw_rotation(self.aim_offset()), gaze_of(self));
      place_at(self, other, aim, -50 * kDeg, 2.5f);
      ASSERT_TRUE(perceive_now(self, other, ring).visible);  // seen on the right ...
      place_at(self, other, aim, -120 * kDeg, 2.5f);    // ... then gone behind on that side
      const auto p = perceive_now(self, other, ring);
      ASSERT_FALSE(p.visible);
      const auto action = self.routine_action(Intention::FaceOpponent, p);
      ASSERT_TRUE(action.has_value());
      ASSERT_EQ(self.command_action(*action).value(), anim::PerformResult::Started);
      const auto [turn, closer] = play_out(self, other.actor().world(BodyPart::Pelvis).translation);
      EXPECT_LT(turn, -20 * kDeg) << "opponent at -120 deg: a large turn right (" << name_of(action) << ")";
    }
  }
}

TEST(Routines, ApproachWhenFarAttackWhenCloseBlockWhenTiredAndThreatened) {
  const RingGeometry ring{20, 0.3f, 0.45f};
  Boxer self = make_boxer(), other = make_boxer({}, 2);
  const Float3 aim = rotate(anim::yaw_rotation(self.aim_offset()), gaze_of(self));
  place_at(self, other, aim, 0, 3.0f);
  auto p = perceive_now(self, other, ring);
  auto c = self.conditions(p);
  EXPECT_EQ(c[int(Condition::Facing)], 1.0f);
  EXPECT_EQ(c[int(Condition::InRange)], 0.0f);
  Rng rng;
  // Facing, no threat, away from the ropes, fresh, out of range: the generator approaches.
  ASSERT_EQ(self.generator().decide(c, rng), Intention::Approach);
  const auto step = self.routine_action(Intention::Approach, p);
  ASSERT_TRUE(step.has_value());
  ASSERT_EQ(self.command_action(*step).value(), anim::PerformResult::Started);
  EXPECT_LT(play_out(self, other.actor().world(BodyPart::Pelvis).translation).second, -0.1f) << name_of(step) << " comes closer";
  // Close (within the jab's reach): every attack the routine picks is a punch.
  place_at(self, other, aim, 0, self.reach(ActionId::Jab) - 0.1f);
  p = perceive_now(self, other, ring);
  place_at(self, other, aim, 0, self.strike_distance(0) - 0.08f);  // within the jab's strike distance
  p = perceive_now(self, other, ring);
  EXPECT_GT(self.conditions(p)[int(Condition::InRange)], 0.9f);
  for (int i = 0; i < 20; ++i) {
    const auto punch = self.routine_action(Intention::Attack, p);
    EXPECT_GE(punch_index(punch), 0) << name_of(punch);
  }
  // Tired and threatened: the tree defends, and defending under a threat is a block.
  std::array<float, kConditionCount> tired_threat{1, 1, 1, 0, 1, 0};
  ASSERT_EQ(self.generator().decide(tired_threat, rng), Intention::Defend);
  Perception threat = p;
  threat.threat = true;
  const auto defence = self.routine_action(Intention::Defend, threat);
  ASSERT_TRUE(defence.has_value());
  EXPECT_EQ(vocabulary::action_info(*defence).kind, vocabulary::ActionKind::Block);
  // Not tired: evade instead.
  std::array<float, kConditionCount> fresh_threat{1, 1, 0, 0, 1, 0};
  EXPECT_EQ(self.generator().decide(fresh_threat, rng), Intention::Evade);
  // Near the ropes: the escape step leads away from them.
  Boxer roped = make_boxer();
  roped.actor().set_placement({2.7f, 0, 0});
  const RingGeometry small{3.05f, 0.3f, 0.45f};
  auto rp = perceive_now(roped, other, small);
  EXPECT_GT(roped.conditions(rp)[int(Condition::NearRopes)], 0.9f);
  const auto esc = roped.routine_action(Intention::EscapeRopes, rp);
  ASSERT_TRUE(esc.has_value());
  ASSERT_EQ(roped.command_action(*esc).value(), anim::PerformResult::Started);
  const float x0 = roped.actor().placement().x;
  for (int i = 0; i < 100 && !roped.actor().idle(); ++i) roped.actor().step(0.01f);
  EXPECT_LT(roped.actor().placement().x, x0 - 0.05f) << name_of(esc) << " leads off the +X rope";
}

namespace {

// A bout with both corners on direct actions, red's aim on blue at `distance`.
// Every punch on target unless a test asks otherwise (geometry decides, not the accuracy draw).
sim::BoutConfig on_target(sim::BoutConfig cfg = {}) {
  cfg.rules.accuracy = {1, 1, 1, 1};
  cfg.rules.skill_spread = 0, cfg.rules.defence = 0;
  return cfg;
}

sim::Bout facing_bout(float distance, sim::BoutConfig cfg = on_target()) {
  cfg.ring.half_size = 20;
  auto b = sim::Bout::create(mini().performers[0].animation, BoxerProfile{}, BoxerProfile{}, ringside_test::shipped_tree(), cfg).value();
  for (int i = 0; i < 2; ++i) b.boxer(i).set_control(Control::Actions);
  Boxer& red = b.boxer(0);
  Boxer& blue = b.boxer(1);
  const Float3 aim = rotate(anim::yaw_rotation(red.aim_offset()), gaze_of(red));
  place_at(red, blue, aim, 0, distance);
  // Blue faces red the same way.
  const Float3 back{-aim.x, 0, -aim.z};
  const float blue_yaw = std::atan2(back.x, back.z) - blue.aim_offset() -
                         (std::atan2(gaze_of(blue).x, gaze_of(blue).z) - blue.actor().placement().yaw);
  blue.actor().set_placement({blue.actor().placement().x, blue.actor().placement().z, blue_yaw});
  return b;
}

std::vector<sim::PunchOutcome> outcomes_of(sim::Bout& b, int steps) {
  std::vector<sim::PunchOutcome> out;
  for (int i = 0; i < steps; ++i) {
    b.step();
    for (const auto& e : b.step_events())
      if (e.type == sim::BoutEvent::Type::Punch) out.push_back(e.outcome);
  }
  return out;
}

}  // namespace

TEST(Bout, PunchesLandAreBlockedAndMissInSetUpGeometries) {
  {
    auto b = facing_bout(0.6f);
    ASSERT_EQ(b.boxer(0).command_action(ActionId::Jab).value(), anim::PerformResult::Started);
    const auto o = outcomes_of(b, 60);
    ASSERT_EQ(o.size(), 1u);
    EXPECT_TRUE(o[0] == sim::PunchOutcome::LandedHead || o[0] == sim::PunchOutcome::LandedBody);
    EXPECT_EQ(b.boxer(1).stats().hits_taken, 1);
    EXPECT_GT(b.hurt(1), 0.0f) << "the target is hurt";
    EXPECT_EQ(b.boxer(1).actor().action(), "guard") << "a light jab does not interrupt him";
  }
  {
    sim::BoutConfig heavy;
    heavy.rules.heavy_reaction_damage = 0;  // every landed punch is heavy: the hit reaction plays whole
    auto b = facing_bout(0.6f, on_target(heavy));
    ASSERT_EQ(b.boxer(0).command_action(ActionId::Jab).value(), anim::PerformResult::Started);
    const auto o = outcomes_of(b, 60);
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(b.boxer(1).actor().action(), "hit_reaction");
  }
  {
    auto b = facing_bout(0.6f);
    ASSERT_EQ(b.boxer(1).command_action(ActionId::Block).value(), anim::PerformResult::Started);
    ASSERT_EQ(b.boxer(0).command_action(ActionId::Jab).value(), anim::PerformResult::Started);
    const auto o = outcomes_of(b, 60);
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(o[0], sim::PunchOutcome::Blocked);
  }
  {
    auto b = facing_bout(2.0f);
    ASSERT_EQ(b.boxer(0).command_action(ActionId::Jab).value(), anim::PerformResult::Started);
    const auto o = outcomes_of(b, 60);
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(o[0], sim::PunchOutcome::Missed);
  }
  {
    // In reach but off target (accuracy 0): aimed beside the head, it passes and misses.
    sim::BoutConfig off;
    off.rules.accuracy = {0, 0, 0, 0};
    auto b = facing_bout(0.6f, off);
    ASSERT_EQ(b.boxer(0).command_action(ActionId::Jab).value(), anim::PerformResult::Started);
    const auto o = outcomes_of(b, 60);
    ASSERT_EQ(o.size(), 1u);
    EXPECT_EQ(o[0], sim::PunchOutcome::Missed);
    EXPECT_EQ(b.boxer(1).stats().hits_taken, 0);
  }
}

TEST(Bout, ACornerDrivenByIntentionsActsThemOutByTheSameRules) {
  sim::BoutConfig cfg;
  cfg.tuning.footwork.too_close = 0.3f;  // 0.6 m is close for the mini boxers
  auto b = facing_bout(0.6f, cfg);
  Boxer& red = b.boxer(0);
  red.set_control(Control::Intentions);
  red.command_intention(Intention::Attack);
  for (int i = 0; i < 5 && red.actor().idle(); ++i) b.step();
  EXPECT_EQ(red.intention(), Intention::Attack);
  EXPECT_GE(punch_index(red.actor().action_id()), 0) << "the attack routine threw a punch: " << red.actor().action();
  // The punch plays to completion: commanding another intention now changes nothing until it ends.
  const int punch = red.actor().clip();
  red.command_intention(Intention::Approach);
  b.step();
  EXPECT_EQ(red.actor().clip(), punch);
  for (int i = 0; i < 200 && red.actor().clip() == punch; ++i) b.step();
  // (A combination's second punch or a step out may follow first: queued by the attack.)
  for (int i = 0; i < 300 && red.intention() != Intention::Approach; ++i) b.step();
  EXPECT_EQ(red.intention(), Intention::Approach);
  const auto kind = vocabulary::action_info(*red.actor().action_id()).kind;
  EXPECT_TRUE(kind == vocabulary::ActionKind::Step || kind == vocabulary::ActionKind::Turn || kind == vocabulary::ActionKind::Guard)
      << "approaching is footwork: " << red.actor().action();
}

TEST(Bout, TheSameClipTwiceInARowIsTwoPunches) {
  auto b = facing_bout(2.0f);  // out of reach: both miss
  auto& red = b.boxer(0);
  ASSERT_EQ(red.command_action(ActionId::Jab).value(), anim::PerformResult::Started);
  const int clip = red.actor().clip();
  ASSERT_EQ(red.command_action(ActionId::Jab).value(), anim::PerformResult::Queued);
  ASSERT_EQ(red.actor().player().queued(), clip) << "the mini asset has one jab clip: the queue holds the same clip";
  std::vector<sim::PunchOutcome> o;
  for (int i = 0; i < 150; ++i) {
    b.step();
    for (const auto& e : b.step_events())
      if (e.type == sim::BoutEvent::Type::Punch) o.push_back(e.outcome);
  }
  EXPECT_EQ(red.stats().thrown[0], 2);
  EXPECT_EQ(o.size(), 2u);
}

TEST(Bout, AKnockedDownBoxerStaysDownThroughTheCountAndIsCountedOutOrRises) {
  for (float needed : {0.9f, 0.02f}) {
    sim::BoutConfig cfg;
    cfg.rules.knockdown_chance = {1, 1, 1, 1};  // the next landed punch drops him
    cfg.rules.body_factor = 1;
    cfg.rules.counted_out_base = needed > 0.5f ? 1.0f : 0.0f, cfg.rules.counted_out_hurt = 0, cfg.rules.counted_out_per_knockdown = 0;
    auto b = facing_bout(0.6f, on_target(cfg));
    ASSERT_EQ(b.boxer(0).command_action(ActionId::Jab).value(), anim::PerformResult::Started);
    for (int i = 0; i < 60 && !b.down(1); ++i) b.step();
    ASSERT_TRUE(b.down(1));
    EXPECT_EQ(b.boxer(1).actor().action(), "fall");
    EXPECT_EQ(b.boxer(1).stats().knockdowns, 1);
    bool got_up = false;
    float lying_height = 1e9f;
    for (int i = 0; i < 1200 && !b.finished(); ++i) {
      b.step();
      got_up |= b.boxer(1).actor().action() == "get_up";
      // Until he rises he is on the canvas: the fall's last frame held, never the idle guard.
      if (!got_up && b.down(1)) {
        ASSERT_EQ(b.boxer(1).actor().action(), "fall") << "step " << i;
        if (b.boxer(1).actor().player().remaining() <= cfg.dt) lying_height = std::min(lying_height, b.boxer(1).actor().world(anim::BodyPart::Head).translation.y);
      }
      if (got_up && !b.down(1)) break;
    }
    EXPECT_LT(lying_height, 0.8f) << "his head near the canvas while he is down";
    if (needed > 0.5f) {
      EXPECT_TRUE(b.finished()) << "counted out";
      EXPECT_EQ(b.result().winner, 0);
      EXPECT_EQ(b.result().method, sim::Method::KO);
      EXPECT_NEAR(b.result().time, 0.3 + cfg.rules.count_s, 0.3) << "the count ran its 10 s";
    } else {
      EXPECT_TRUE(got_up);
      EXPECT_FALSE(b.finished());
      EXPECT_FALSE(b.down(1)) << "back on his feet after get_up";
    }
  }
}

TEST(Bout, RoundsEndInADecisionOnPointsOrADraw) {
  sim::BoutConfig cfg;
  cfg.rounds = 2;
  cfg.round_s = 1.0f;
  auto b = facing_bout(0.6f, on_target(cfg));
  ASSERT_EQ(b.boxer(0).command_action(ActionId::Jab).value(), anim::PerformResult::Started);  // red scores a point
  int rounds_seen = 1;
  for (int i = 0; i < 400 && !b.finished(); ++i) {
    b.step();
    rounds_seen = std::max(rounds_seen, b.round());
  }
  ASSERT_TRUE(b.finished());
  EXPECT_EQ(rounds_seen, 2);
  const auto r = b.result();
  EXPECT_NEAR(r.time, 2.0, 0.02);
  EXPECT_EQ(r.method, sim::Method::Decision);
  EXPECT_EQ(r.winner, 0);
  EXPECT_GT(r.points[0], r.points[1]);
  auto quiet = facing_bout(2.5f, cfg);  // nobody lands anything: a draw
  const auto d = quiet.run();
  EXPECT_EQ(d.method, sim::Method::Draw);
  EXPECT_EQ(d.winner, -1);
}

TEST(Bout, TheRingKnowsABoxerIsOnTheRopes) {
  sim::BoutConfig cfg;  // the 6.1 m ring
  auto b = sim::Bout::create(mini().performers[0].animation, BoxerProfile{}, BoxerProfile{}, ringside_test::shipped_tree(), cfg).value();
  EXPECT_FALSE(b.on_ropes(0));
  b.boxer(0).actor().set_placement({2.6f, 0, 0});
  EXPECT_TRUE(b.on_ropes(0));
  b.boxer(0).actor().set_placement({3.5f, 0, 0});  // past the ropes: the next step puts him back inside
  b.boxer(0).set_control(Control::Actions);
  b.step();
  EXPECT_LE(b.boxer(0).position().x, cfg.ring.half_size - cfg.ring.body_radius + 1e-4f);
}

TEST(Bout, AnAssetWithoutARequiredActionIsRefused) {
  auto set = std::make_shared<anim::AnimationSet>(*mini().performers[0].animation);
  for (auto& c : set->clips)
    if (c.action == "fall") c.action = "fall_over";  // no Actionset "fall" any more
  set->repertoire = anim::Repertoire::from_clips(set->clips);
  auto b = Boxer::create(set, BoxerProfile{}, ringside_test::shipped_tree(), 1);
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().format().find("no clip for the required action 'fall'"), std::string::npos) << b.error().format();
  BoxerProfile bad;
  bad.skill = 1.5f;
  EXPECT_FALSE(Boxer::create(mini().performers[0].animation, bad, ringside_test::shipped_tree(), 1).ok());
}

TEST(Bout, OrthodoxAndSouthpawEachJabWithTheLeadHand) {
  const auto& set = *mini().performers[0].animation;
  ASSERT_TRUE(performer_orthodox(set));  // the mini take's boxer leads with the left
  for (bool orthodox : {true, false}) {
    BoxerProfile p;
    p.orthodox = orthodox;
    Boxer b = make_boxer(p);
    ASSERT_EQ(b.command_action(ActionId::Jab).value(), anim::PerformResult::Started);
    EXPECT_EQ(b.actor().striking_node(), set.body.node(orthodox ? BodyPart::LeftFist : BodyPart::RightFist)) << orthodox;
  }
}

// Handedness "captured": the performer's own stance, whatever `orthodox` said; no clip mirrored.
TEST(Bout, ACapturedStanceIsThePerformersOwn) {
  const auto& set = *mini().performers[0].animation;
  for (bool orthodox : {true, false}) {
    BoxerProfile p;
    p.orthodox = orthodox;
    p.captured_stance = true;
    Boxer b = make_boxer(p);
    EXPECT_EQ(b.profile().orthodox, performer_orthodox(set)) << orthodox;
    ASSERT_EQ(b.command_action(ActionId::Jab).value(), anim::PerformResult::Started);
    EXPECT_EQ(b.actor().striking_node(), set.body.node(BodyPart::LeftFist)) << "the mini boxer's own lead, " << orthodox;
  }
}

TEST(Bout, SameSeedSameBoutAnotherSeedDiffers) {
  const auto run = [](std::uint64_t seed) {
    sim::BoutConfig cfg;
    cfg.rounds = 1;
    cfg.round_s = 40;
    cfg.seed = seed;
    cfg.learn = true;
    auto b = sim::Bout::create(mini().performers[0].animation, BoxerProfile{}, BoxerProfile{}, ringside_test::shipped_tree(), cfg).value();
    const auto r = b.run();
    return std::tuple{r.points, r.stats[0].thrown, r.stats[1].hits_taken, r.adjustments, r.stats[0].decisions};
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(Bout, ManyBoutsKeepTheBoxersInsideTheRopesApartAndFinite) {
  sim::BoutConfig cfg;
  cfg.rounds = 1;
  cfg.round_s = 20;
  cfg.learn = true;
  const float lim = cfg.ring.half_size - cfg.ring.body_radius + 1e-4f;
  BoxerProfile puncher;
  puncher.style = 0.9f, puncher.strength = 0.9f, puncher.skill = 0.5f;
  int bouts = 0, punches = 0;
  long steps = 0;
  float deepest = -1;
  const auto pushing = [](sim::CapsuleGroup a, sim::CapsuleGroup b) {
    using G = sim::CapsuleGroup;
    return a != G::Arm && a != G::Glove && b != G::Arm && b != G::Glove;
  };
  const sim::BodyCapsules body[2] = {sim::BodyCapsules::build(*mini().performers[0].animation), sim::BodyCapsules::build(*mini().performers[0].animation)};
  std::vector<sim::WorldCapsule> placed[2];
  for (std::uint64_t seed = 1; seed <= 1000; ++seed, ++bouts) {
    cfg.seed = seed;
    auto b = sim::Bout::create(mini().performers[0].animation, BoxerProfile{}, puncher, ringside_test::shipped_tree(), cfg).value();
    while (!b.finished()) {
      b.step();
      const Float3 p0 = b.boxer(0).position(), p1 = b.boxer(1).position();  // the roots as drawn
      ASSERT_LE(std::abs(p0.x), lim);
      ASSERT_LE(std::abs(p0.z), lim);
      ASSERT_LE(std::abs(p1.x), lim);
      ASSERT_LE(std::abs(p1.z), lim);
      // Bodies (heads, torsos, legs) never interpenetrate by more than what the contact rate leaves.
      if (++steps % 7 == 0) {
        for (int i = 0; i < 2; ++i) body[i].place([&, i](int n) { return b.boxer(i).actor().world(n); }, placed[i]);
        // (A falling boxer's legs sweep out faster than contact resolves: knockdowns are left out.)
        if (!b.down(0) && !b.down(1)) deepest = std::max(deepest, sim::deepest_overlap(placed[0], placed[1], pushing).depth);
      }
      for (int i = 0; i < 2; ++i) ASSERT_TRUE(std::isfinite(b.boxer(i).energy()));
    }
    const auto r = b.result();
    for (int i = 0; i < 2; ++i) {
      for (float a : r.adjustments[i]) ASSERT_TRUE(std::isfinite(a) && a > 0);
      for (int t = 0; t < 4; ++t) punches += r.stats[i].thrown[t];
    }
  }
  EXPECT_EQ(bouts, 1000);
  EXPECT_GT(punches, 1000) << "they fight";
  EXPECT_LT(deepest, 0.04f) << "the deepest overlap of two bodies";
}

// decide() records one step per condition: a chain of 16 conditions is walked, 17 are refused.
TEST(IntentionTree, SixteenConditionsDeepIsWalkedSeventeenIsRefused) {
  // A chain laid out as condition, leaf, condition, ..., the last intention.
  const auto laid_out = [&](int conditions) {
    IntentionTree t;
    for (int k = 0; k < conditions; ++k) {
      IntentionTree::Node c;
      c.leaf = false;
      c.condition = k % kConditionCount;
      c.then_child = static_cast<int>(t.nodes.size()) + 1;  // a leaf
      c.else_child = static_cast<int>(t.nodes.size()) + 2;  // the next condition (or the last leaf)
      t.nodes.push_back(c);
      IntentionTree::Node leaf;
      leaf.leaf = true;
      leaf.intention = Intention::Defend;
      t.nodes.push_back(leaf);
    }
    IntentionTree::Node last;
    last.leaf = true;
    last.intention = Intention::Attack;
    t.nodes.push_back(last);
    return t;
  };
  EXPECT_TRUE(laid_out(16).validate().ok());
  auto g = IntentionGenerator::create(laid_out(16));
  ASSERT_TRUE(g.ok());
  std::array<float, kConditionCount> never{};  // every condition false: the walk goes to the end
  Rng rng;
  EXPECT_EQ(g->decide(never, rng), Intention::Attack);
  EXPECT_FALSE(laid_out(17).validate().ok());
}
