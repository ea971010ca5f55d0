// The Actor as a simulation drives it, on the project's mini bout asset (tests/data/bout): creation
// validates once, placement can be set and corrected without a pop, body-part queries equal the full
// model pose, reactions interrupt, the queue reports, events carry their target, mirroring reflects
// the motion exactly, inertialization ends at rest, and step() (aim() included) never allocates.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "ringside/anim/actor.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "runtime_checks.hpp"
#include "mini_actor.hpp"

// Allocation counter for the whole test binary: operator new counts while `g_counting` is set.
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's temporary buffer uses it), so every allocation this
// binary frees through the operator delete below came from malloc (AddressSanitizer checks pairs).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting) ++g_allocations;
  return std::malloc(n ? n : 1);
}
// GCC cannot see that this operator new is malloc, so it warns about free() on its pointers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace ringside;
using namespace ringside::anim;

namespace {

const assets::BoutAsset& mini() { return ringside_test::mini_asset(); }
const AnimationSet& set() { return ringside_test::mini_set(); }
Actor make(ActorOptions o = {}) { return ringside_test::mini_actor(o); }

// The mini bout's set with no Actionset for `action` (its clips stay).
std::shared_ptr<const AnimationSet> set_without(ActionId action) {
  auto s = std::make_shared<AnimationSet>(set());
  Repertoire r;
  for (const auto& a : s->repertoire.sets())
    if (a.id != action) r.add(a);
  s->repertoire = r;
  return s;
}

int node(const char* name) { return set().skeleton.find(name); }
int clip(const char* name) {
  const int c = set().find_clip(name);
  EXPECT_GE(c, 0) << name;
  return c;
}
float dist(Float3 a, Float3 b) { return length(a - b); }
Float3 reflect_x(Float3 p) { return {-p.x, p.y, p.z}; }

}  // namespace

TEST(Actor, CreateValidatesTheSetAndOptionsOnce) {
  EXPECT_FALSE(Actor::create(nullptr).ok());
  ActorOptions o;
  o.policy.idle_action = ActionId::Recover;
  auto r = Actor::create(set_without(ActionId::Recover), o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().format().find("no clip performs the idle action 'recover'"), std::string::npos) << r.error().format();
  ActorOptions nan;
  nan.transition_s = std::nanf("");
  EXPECT_FALSE(Actor::create(mini().performers[0].animation, nan).ok());

  auto broken = std::make_shared<AnimationSet>(set());
  broken->clips[3].indexed = false;
  r = Actor::create(broken);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().format().find("has no index"), std::string::npos) << r.error().format();

  auto weights = std::make_shared<AnimationSet>(set());
  Actionset bad{"jab", {0, 1}, std::vector<float>(3, 0.0f)};  // wrong weight count
  weights->repertoire.add(bad);
  EXPECT_FALSE(Actor::create(weights).ok());
  auto outside = std::make_shared<AnimationSet>(set());
  outside->repertoire.add(Actionset{"jab", {999}, std::vector<float>(attribute_count(), 0.0f)});
  r = Actor::create(outside);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().format().find("outside the"), std::string::npos);

  auto no_map = std::make_shared<AnimationSet>(set());
  no_map->body.mirror.clear();
  ActorOptions m;
  m.mirror = true;
  r = Actor::create(no_map, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().format().find("left/right node map"), std::string::npos);
  auto bad_map = std::make_shared<AnimationSet>(set());
  bad_map->body.mirror[node("LeftArm")] = static_cast<std::int16_t>(node("Head"));
  EXPECT_FALSE(Actor::create(bad_map, m).ok());
  auto bad_root = std::make_shared<AnimationSet>(set());
  bad_root->root = 1000;
  EXPECT_FALSE(Actor::create(bad_root).ok());
}

TEST(Actor, SetPlacementMidClipMovesTheBoxerWithoutARootJump) {
  ActorOptions o;
  Actor a = make(o), b = make(o);
  EXPECT_OK(a.play(clip("step_forward_01")));
  EXPECT_OK(b.play(clip("step_forward_01")));
  for (int i = 0; i < 20; ++i) a.step(0.01f), b.step(0.01f);
  const int root = set().root;
  // Setting the placement it has changes nothing.
  const Placement here = a.placement();
  const Float3 before = a.world(root).translation;
  a.set_placement(here);
  EXPECT_LT(dist(a.world(root).translation, before), 1e-5f);
  // Moving and turning it puts the boxer there now, and the clip plays on from there: the next
  // steps' root displacement is the unmoved actor's, turned by the change of facing.
  const Placement there{1.5f, -2.0f, 0.7f};
  a.set_placement(there);
  EXPECT_NEAR(a.placement().x, there.x, 1e-5);
  EXPECT_NEAR(a.placement().z, there.z, 1e-5);
  EXPECT_NEAR(a.placement().yaw, there.yaw, 1e-5);
  const float turn = there.yaw - here.yaw;
  for (int i = 0; i < 10; ++i) {
    const Float3 a0 = a.world(root).translation, b0 = b.world(root).translation;
    a.step(0.01f), b.step(0.01f);
    const Float3 da = a.world(root).translation - a0, db = b.world(root).translation - b0;
    const Float3 db_turned = rotate(yaw_rotation(turn), db);
    EXPECT_LT(dist(da, db_turned), 1e-5f) << "step " << i;
    EXPECT_LT(length(da), 0.02f);  // a step's worth, no jump
  }
}

TEST(Actor, CorrectionsDuringATransitionMoveTheWholeBoxerRigidly) {
  for (auto mode : {TransitionMode::Crossfade, TransitionMode::Inertialize}) {
    ActorOptions o;
    o.transition = mode;
    Actor a = make(o), b = make(o);
    EXPECT_OK(a.perform(ActionId::Jab));
    EXPECT_OK(b.perform(ActionId::Jab));
    for (int i = 0; i < 5; ++i) a.step(0.01f), b.step(0.01f);  // mid-blend from guard into the jab
    (void)a.model(), (void)a.world(BodyPart::Head);  // cached for this step: the correction must refresh them
    a.correct(0.03f, -0.02f);
    const auto pa = a.model(), pb = b.model();
    for (size_t n = 0; n < pa.size(); ++n) {
      const Float3 d{pa[n].m[12] - pb[n].m[12], pa[n].m[13] - pb[n].m[13], pa[n].m[14] - pb[n].m[14]};
      EXPECT_LT(dist(d, {0.03f, 0, -0.02f}), 1e-5f) << "node " << n;
    }
    a.step(0.01f), b.step(0.01f);
    EXPECT_LT(dist(a.world(BodyPart::Head).translation - b.world(BodyPart::Head).translation, {0.03f, 0, -0.02f}), 1e-5f);
  }
}

TEST(Actor, ATransitionAfterRootMotionStartsWhereThePreviousClipEnded) {
  // The pose a blend starts from is re-expressed in the next clip's frame: no jump back by the
  // step's travel or turn at the switch, for every blend and both stances.
  for (bool mirror : {false, true})
    for (auto mode : {TransitionMode::Cut, TransitionMode::Crossfade, TransitionMode::Inertialize})
      for (const char* first : {"step_forward_01", "step_left_01", "turn_left_large_01"}) {
        ActorOptions o;
        o.mirror = mirror;
        o.transition = mode;
        Actor a = make(o);
        EXPECT_OK(a.play(clip(first)));
        EXPECT_OK(a.queue(clip("jab_01")));
        float worst = 0;
        Float3 last = a.world(BodyPart::Head).translation;
        for (int i = 0; i < 100; ++i) {
          a.step(0.01f);
          const Float3 now = a.world(BodyPart::Head).translation;
          worst = std::max(worst, dist(now, last));
          last = now;
        }
        EXPECT_LT(worst, 0.03f) << first << " mirror " << mirror << " mode " << int(mode);  // head speed < 3 m/s
      }
}

TEST(Actor, BodyPartWorldTransformsEqualTheFullModelPose) {
  const ActionId actions[] = {ActionId::Jab, ActionId::StepLeft, ActionId::TurnRightLarge, ActionId::Cross, ActionId::Block, ActionId::StepBack, ActionId::TurnLeftSmall};
  for (bool mirror : {false, true})
    for (auto mode : {TransitionMode::Cut, TransitionMode::Crossfade, TransitionMode::Inertialize}) {
      ActorOptions o;
      o.mirror = mirror;
      o.transition = mode;
      Actor parts = make(o), full = make(o);
      double worst = 0;
      for (int i = 0; i < 600; ++i) {
        if (parts.idle()) {
          EXPECT_OK(parts.perform(actions[(i / 7) % 7]));
          EXPECT_OK(full.perform(actions[(i / 7) % 7]));
        }
        parts.step(0.01f), full.step(0.01f);
        const auto model = full.model();
        // One part at a time on even steps (each its own chain), all seven at once on odd ones.
        const auto all = (i % 2) ? parts.body_parts() : std::array<Transform, kBodyPartCount>{};
        for (int p = 0; p < kBodyPartCount; ++p) {
          const int n = set().body.nodes[p];
          const Transform w = (i % 2) ? all[p] : parts.world(static_cast<BodyPart>(p));
          worst = std::max(worst, double(dist(w.translation, {model[n].m[12], model[n].m[13], model[n].m[14]})));
          const Float3 x_axis = rotate(w.rotation, {1, 0, 0});  // the rotation too
          worst = std::max(worst, double(dist(x_axis, {model[n].m[0], model[n].m[1], model[n].m[2]})));
        }
        ASSERT_EQ(parts.clip(), full.clip());
      }
      EXPECT_LT(worst, 1e-6) << "mirror " << mirror << " mode " << int(mode);
    }
}

TEST(Actor, AReactionInterruptsAPunchAndClearsTheQueue) {
  Actor a = make();
  EXPECT_EQ(a.perform(ActionId::Jab).value(), PerformResult::Started);
  a.step(0.1f);
  EXPECT_EQ(a.perform(ActionId::Cross).value(), PerformResult::Queued);
  EXPECT_EQ(a.action(), "jab");
  EXPECT_FALSE(a.player().interruptible());
  EXPECT_EQ(a.interrupt(ActionId::HitReaction).value(), PerformResult::Started);
  EXPECT_EQ(a.action(), "hit_reaction");
  EXPECT_EQ(a.time(), 0.0f);
  EXPECT_EQ(a.player().queued(), -1);
}

TEST(Actor, AnActionWithoutAnActionsetIsAnErrorAndChangesNothing) {
  Actor a = Actor::create(set_without(ActionId::Uppercut)).value();
  EXPECT_OK(a.perform(ActionId::Jab));
  a.step(0.1f);
  const int clip_before = a.clip();
  const float time_before = a.time();
  for (auto r : {a.perform(ActionId::Uppercut), a.perform(ActionId::Uppercut, QueueMode::Replace), a.interrupt(ActionId::Uppercut)}) {
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().format().find("no Actionset for the action 'uppercut'"), std::string::npos) << r.error().format();
  }
  EXPECT_EQ(a.clip(), clip_before);
  EXPECT_EQ(a.time(), time_before);
  EXPECT_EQ(a.player().queued(), -1);
}

TEST(Actor, AClipIndexOutsideTheSetIsAnErrorAndChangesNothing) {
  Actor a = make();
  const int n = static_cast<int>(set().clips.size());
  EXPECT_OK(a.play(clip("jab_01")));
  EXPECT_OK(a.queue(clip("cross_01")));
  for (int bad : {-1, n, n + 7}) {
    const Status played = a.play(bad), queued = a.queue(bad);
    ASSERT_FALSE(played.ok()) << bad;
    ASSERT_FALSE(queued.ok()) << bad;
    EXPECT_NE(played.error().format().find("outside the " + std::to_string(n) + " clips"), std::string::npos) << played.error().format();
  }
  EXPECT_EQ(a.clip(), clip("jab_01"));
  EXPECT_EQ(a.player().queued(), clip("cross_01"));
}

TEST(Actor, AnAttributeIndexOutsideTheVocabularyIsAnError) {
  Actor a = make();
  EXPECT_OK(a.set_attribute(attribute_index("tired"), 0.5f));
  EXPECT_EQ(a.selector().attributes()[attribute_index("tired")], 0.5f);
  a.set_attribute(vocabulary::Attribute::Skilled, 0.25f);
  EXPECT_EQ(a.selector().attributes()[attribute_index("skilled")], 0.25f);
  for (int bad : {-1, attribute_count()}) {
    const Status st = a.set_attribute(bad, 1.0f);
    ASSERT_FALSE(st.ok()) << bad;
    EXPECT_NE(st.error().format().find("outside the"), std::string::npos) << st.error().format();
  }
}

TEST(Actor, ASecondActionWhileOneIsQueuedIsReportedNotReplaced) {
  Actor a = make();
  ASSERT_EQ(a.perform(ActionId::Jab).value(), PerformResult::Started);
  EXPECT_EQ(a.perform(ActionId::Cross).value(), PerformResult::Queued);
  EXPECT_EQ(a.perform(ActionId::StepBack).value(), PerformResult::AlreadyQueued);
  EXPECT_EQ(a.queued_action(), "cross");
  EXPECT_EQ(a.perform(ActionId::StepBack, QueueMode::Replace).value(), PerformResult::Replaced);
  EXPECT_EQ(a.queued_action(), "step_back");
  for (int i = 0; i < 200 && a.action() == "jab"; ++i) a.step(0.01f);
  EXPECT_EQ(a.action(), "step_back");  // the first action played to completion, then the queued one
}

TEST(Actor, ProgressRemainingAndTheInterruptMarkOfATurn) {
  Actor a = make();
  EXPECT_TRUE(a.idle());
  EXPECT_OK(a.play(clip("turn_left_small_01")));
  const float d = set().clips[a.clip()].duration;
  a.step(0.13f);
  EXPECT_FALSE(a.idle());
  EXPECT_TRUE(a.player().interruptible());
  EXPECT_NEAR(a.player().progress(), 0.13f / d, 1e-5);
  EXPECT_NEAR(a.player().remaining(), d - 0.13f, 1e-5);
  EXPECT_NEAR(a.player().next_interrupt_in(), 0.07f, 1e-5);
  EXPECT_EQ(a.perform(ActionId::Jab).value(), PerformResult::Queued);
  a.step(0.05f);
  EXPECT_EQ(a.action(), "turn_left_small");
  a.step(0.03f);  // crosses the 0.2 s mark: the jab has started and run 0.01 s
  EXPECT_EQ(a.action(), "jab");
  EXPECT_NEAR(a.time(), 0.01f, 1e-4);
  EXPECT_EQ(a.player().next_interrupt_in(), -1.0f);
}

TEST(Actor, PreviousPoseIsTheLastStepsPose) {
  ActorOptions o;
  o.keep_previous_pose = true;
  Actor a = make(o);
  EXPECT_OK(a.perform(ActionId::Cross));
  for (int i = 0; i < 30; ++i) {
    const std::vector<Transform> before(a.pose().begin(), a.pose().end());
    a.step(0.01f);
    ASSERT_EQ(a.previous_pose().size(), before.size());
    for (size_t n = 0; n < before.size(); ++n) ASSERT_LT(dist(a.previous_pose()[n].translation, before[n].translation), 1e-7f);
  }
  EXPECT_TRUE(make().previous_pose().empty());
}

TEST(Actor, ImpactEventsCarryTheirTargetAndStrikingNodeMirroredToo) {
  for (bool mirror : {false, true}) {
    ActorOptions o;
    o.mirror = mirror;
    Actor a = make(o);
    EXPECT_OK(a.play(clip("jab_01")));
    int impacts = 0;
    for (int i = 0; i < 100; ++i) {
      a.step(0.01f);
      for (const auto& e : a.player().events())
        if (e.type == ActorEventType::Impact) {
          ++impacts;
          EXPECT_EQ(e.target, HitTarget::Head);
          EXPECT_EQ(e.node, node(mirror ? "RightHand" : "LeftHand"));
        }
    }
    EXPECT_EQ(impacts, 1);
  }
}

TEST(Actor, AMirroredJabIsTheReflectionOfTheJab) {
  ActorOptions o, m;
  m.mirror = true;
  Actor a = make(o), b = make(m);
  EXPECT_OK(a.play(clip("jab_01")));
  EXPECT_OK(b.play(clip("jab_01")));
  double worst = 0, reach = 0;
  const Float3 start = a.world(node("LeftHand")).translation;
  for (int i = 0; i < 50; ++i) {
    a.step(0.01f), b.step(0.01f);
    const Float3 left = a.world(node("LeftHand")).translation, right = b.world(node("RightHand")).translation;
    worst = std::max(worst, double(dist(right, reflect_x(left))));
    reach = std::max(reach, double(dist(left, start)));
    // The whole body too.
    const auto ma = a.model(), mb = b.model();
    for (size_t n = 0; n < ma.size(); ++n) {
      const int p = set().body.mirror[n];
      worst = std::max(worst, double(dist({mb[n].m[12], mb[n].m[13], mb[n].m[14]}, reflect_x({ma[p].m[12], ma[p].m[13], ma[p].m[14]}))));
    }
  }
  EXPECT_GT(reach, 0.2) << "the lead fist travels";
  EXPECT_LT(worst, 1e-5);
}

TEST(Actor, AMirroredLeftTurnTurnsRight) {
  ActorOptions o, m;
  m.mirror = true;
  Actor a = make(o), b = make(m);
  EXPECT_OK(a.play(clip("turn_left_large_01")));
  EXPECT_OK(b.play(clip("turn_left_large_01")));
  for (int i = 0; i < 69; ++i) a.step(0.01f), b.step(0.01f);
  EXPECT_GT(a.placement().yaw, 0.8f);  // about 70 degrees to the left
  EXPECT_NEAR(b.placement().yaw, -a.placement().yaw, 1e-5);
  EXPECT_NEAR(b.placement().x, -a.placement().x, 1e-5);
}

TEST(Actor, InertializationDecaysToRestAtTheEndOfTheInterval) {
  // The quintic alone is tested in test_transition.cpp. Through the actor: from the end of the
  // interval the pose is the clip's own.
  ActorOptions in, cut;
  in.transition = TransitionMode::Inertialize;
  cut.transition = TransitionMode::Cut;
  Actor a = make(in), b = make(cut);
  for (Actor* x : {&a, &b}) {
    EXPECT_OK(x->play(clip("jab_01")));
    for (int i = 0; i < 30; ++i) x->step(0.01f);
    EXPECT_OK(x->play(clip("cross_01")));
  }
  double early = 0, late = 0;
  for (int i = 0; i < 30; ++i) {
    a.step(0.01f), b.step(0.01f);
    const auto ma = a.model(), mb = b.model();
    double w = 0;
    for (size_t n = 0; n < ma.size(); ++n)
      w = std::max(w, double(dist({ma[n].m[12], ma[n].m[13], ma[n].m[14]}, {mb[n].m[12], mb[n].m[13], mb[n].m[14]})));
    if (a.time() < 0.05f) early = std::max(early, w);
    else if (a.time() >= 0.2f) late = std::max(late, w);
  }
  EXPECT_GT(early, 0.01) << "the transition starts from the old pose";
  EXPECT_LT(late, 1e-6) << "and ends on the clip";
}

TEST(Actor, StepsNeverAllocate) {
  ActorOptions o;
  o.transition = TransitionMode::Inertialize;
  o.keep_previous_pose = true;
  ActorOptions m = o;
  m.mirror = true;
  // Clips of different track counts: the jab gets 60 more (copies of its tracks, same result).
  auto wide = std::make_shared<AnimationSet>(set());
  Clip& jab = wide->clips[clip("jab_01")];
  const auto tracks = jab.tracks;
  for (int k = 0; k < 60; ++k) jab.tracks.push_back(tracks[k % tracks.size()]);
  jab.build_index();
  Actor a = Actor::create(wide, o).value(), b = Actor::create(wide, m).value();
  const ActionId actions[] = {ActionId::Jab, ActionId::StepForward, ActionId::TurnLeftLarge, ActionId::Cross, ActionId::Block, ActionId::StepRight};
  g_allocations = 0;
  g_counting = true;
  long steps = 0, aimed = 0, layered = 0;
  for (int i = 0; i < 10000; ++i) {
    for (Actor* x : {&a, &b}) {
      if (x->idle()) (void)x->perform(actions[i % 6]);
      else if (i % 97 == 0) (void)x->perform(ActionId::StepBack);
      if (i % 1500 == 0) (void)x->interrupt(ActionId::HitReaction);
      // Aimed punches too: the opponent's head moves a little every step.
      if (x->impact_time() > x->time()) (void)x->aim({0.1f + 1e-4f * (i % 50), 1.4f, 0.6f});
      aimed += x->aiming();
      // Light hits, slips and blocks layered on whatever plays.
      if (i % 40 == 7) (void)x->flinch({0.2f, 0, -1}, 0.8f, i % 80 < 40 ? FlinchPart::Head : FlinchPart::Body);
      if (i % 200 < 30) (void)x->slip({1, 0, 0}, 0.1f);
      if (i % 300 > 250) (void)x->guard_to({0.05f * (i % 7), 1.4f, 0.4f});
      layered += x->flinches() > 0 && (x->slipping() || x->guarding());
      x->step(0.01f);
      x->correct(1e-4f, 0);
      (void)x->world(BodyPart::RightFist);
      if (i % 3 == 0) (void)x->model();
      ++steps;
    }
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << "over " << steps << " steps";
  EXPECT_GT(aimed, 1000) << "aimed steps";
  EXPECT_GT(layered, 100) << "steps with a flinch and a slip or guard";
}
