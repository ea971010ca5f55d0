// The clip player alone (no Actor) over a hand-built two-node set: clip time, the queue and the
// interrupt grid of a turn, events and their fixed-capacity buffer, root-motion chaining, every
// invalid input create(), play() and queue() refuse; and a caller-owned PoseCache beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "ringside/anim/clip_player.hpp"
#include "ringside/anim/pose_cache.hpp"
#include "runtime_checks.hpp"

using namespace ringside;
using namespace ringside::anim;

namespace {

constexpr float kQuarterTurn = 1.5707964f;

// A clip of `duration` s whose root walks `forward` metres along +Z and turns `yaw` radians.
Clip walk(const char* name, float duration, float forward, float yaw) {
  Clip c;
  c.name = name;
  c.duration = duration;
  c.tracks = {{0, false, 0, 2, 0}, {0, true, 2, 2, 6}};
  c.times = {0, duration, 0, duration};
  const Quat q = yaw_rotation(yaw);
  c.values = {0, 1, 0, 0, 1, forward, 0, 0, 0, 1, q.x, q.y, q.z, q.w};
  return c;
}

// Root (node 0) with a hand (node 1), its mirror partner itself and the hand's node 1.
std::shared_ptr<AnimationSet> two_node_set() {
  auto s = std::make_shared<AnimationSet>();
  s->skeleton.names = {"root", "hand"};
  s->skeleton.parents = {-1, 0};
  s->skeleton.rest = {Transform{}, Transform{{0.3f, 0, 0}, {}}};
  s->body.mirror = {0, 1};
  s->clips = {walk("stand", 1.0f, 0, 0), walk("step", 0.5f, 1, 0), walk("turn", 1.0f, 0, kQuarterTurn)};
  s->clips[1].events = {{EventType::Contact, 0.1f, 1, HitTarget::None, 0.2f}, {EventType::Impact, 0.3f, 1, HitTarget::Head, 0}};
  for (auto& c : s->clips) c.build_index();
  return s;
}

const std::vector<ClipPlayback> kPlayback{ClipPlayback::Idle, ClipPlayback::Normal, ClipPlayback::Turn};

// What a bare player's owner does when a clip ends with nothing queued: play clip 0 again.
struct BackToStand : ClipPlayer::Switcher {
  int idle_clip() override { return 0; }
};

ClipPlayer make(const AnimationSet& s, int first = 0) {
  auto p = ClipPlayer::create(&s, kPlayback, first);
  EXPECT_OK(p);
  return std::move(p).value();
}

}  // namespace

TEST(ClipPlayer, CreateRefusesEveryInvalidInput) {
  const auto s = two_node_set();
  EXPECT_OK(ClipPlayer::create(s.get(), kPlayback, 0));
  EXPECT_FALSE(ClipPlayer::create(nullptr, kPlayback, 0).ok()) << "no set";
  EXPECT_FALSE(ClipPlayer::create(s.get(), {ClipPlayback::Idle}, 0).ok()) << "playback for one clip of three";
  EXPECT_FALSE(ClipPlayer::create(s.get(), kPlayback, -1).ok()) << "first clip before the set";
  EXPECT_FALSE(ClipPlayer::create(s.get(), kPlayback, 3).ok()) << "first clip past the set";
  EXPECT_FALSE(ClipPlayer::create(s.get(), kPlayback, 0, -0.1f).ok()) << "a negative grid";
  EXPECT_FALSE(ClipPlayer::create(s.get(), kPlayback, 0, NAN).ok()) << "a grid that is not a number";
  auto empty = std::make_shared<AnimationSet>(*s);
  empty->clips.clear();
  EXPECT_FALSE(ClipPlayer::create(empty.get(), {}, 0).ok()) << "no clips";
  auto no_map = std::make_shared<AnimationSet>(*s);
  no_map->body.mirror.clear();
  EXPECT_OK(ClipPlayer::create(no_map.get(), kPlayback, 0));
  EXPECT_FALSE(ClipPlayer::create(no_map.get(), kPlayback, 0, 0.1f, true).ok()) << "mirroring without the map";
  auto bad_root = std::make_shared<AnimationSet>(*s);
  bad_root->root = 2;
  EXPECT_FALSE(ClipPlayer::create(bad_root.get(), kPlayback, 0).ok()) << "root outside the skeleton";
  auto unindexed = std::make_shared<AnimationSet>(*s);
  unindexed->clips[1].indexed = false;
  EXPECT_FALSE(ClipPlayer::create(unindexed.get(), kPlayback, 0).ok()) << "a clip without its index";
  auto outside = std::make_shared<AnimationSet>(*s);
  outside->clips[2].tracks[0].node = 5;
  outside->clips[2].build_index();
  EXPECT_FALSE(ClipPlayer::create(outside.get(), kPlayback, 0).ok()) << "a clip animating a node the skeleton lacks";
}

TEST(ClipPlayer, PlayAndQueueRefuseClipsOutsideTheSetAndChangeNothing) {
  const auto s = two_node_set();
  ClipPlayer p = make(*s);
  ASSERT_OK(p.queue(2));
  for (int bad : {-1, 3}) {
    EXPECT_FALSE(p.play(bad).ok());
    EXPECT_FALSE(p.queue(bad).ok());
  }
  EXPECT_EQ(p.clip(), 0);
  EXPECT_EQ(p.queued(), 2);
  EXPECT_EQ(p.clip_starts(), 1u);
}

TEST(ClipPlayer, AClipPlaysToItsEndThenTheQueuedOneOrTheOwnersIdleClip) {
  const auto s = two_node_set();
  ClipPlayer p = make(*s, 1);
  BackToStand owner;
  EXPECT_FALSE(p.idle());
  p.step(0.2f, owner);
  EXPECT_FLOAT_EQ(p.time(), 0.2f);
  EXPECT_FLOAT_EQ(p.progress(), 0.4f);
  EXPECT_FLOAT_EQ(p.remaining(), 0.3f);
  ASSERT_OK(p.queue(2));
  p.step(0.4f, owner);  // past the end: the queued turn plays, 0.1 s into it
  EXPECT_EQ(p.clip(), 2);
  EXPECT_NEAR(p.time(), 0.1f, 1e-6);
  EXPECT_EQ(p.queued(), -1);
  EXPECT_EQ(p.clip_starts(), 2u);
  ASSERT_OK(p.play(1));
  p.step(0.6f, owner);  // nothing queued: the owner's idle clip
  EXPECT_EQ(p.clip(), 0);
  EXPECT_TRUE(p.idle());
  EXPECT_EQ(p.clip_starts(), 4u);
  p.step(0, owner);
  p.step(-1, owner);
  EXPECT_NEAR(p.time(), 0.1f, 1e-6) << "no time passes for dt <= 0";
  EXPECT_TRUE(p.events().empty());
}

TEST(ClipPlayer, ATurnIsInterruptedOnlyOnTheGrid) {
  const auto s = two_node_set();
  ClipPlayer p = make(*s, 2);
  BackToStand owner;
  EXPECT_TRUE(p.interruptible());
  p.step(0.03f, owner);
  EXPECT_NEAR(p.next_interrupt_in(), 0.07f, 1e-6);
  ASSERT_OK(p.queue(1));
  p.step(0.05f, owner);
  EXPECT_EQ(p.clip(), 2) << "before the mark the turn goes on";
  p.step(0.05f, owner);  // crosses 0.1 s: the step clip cuts in there and plays the rest of the step
  EXPECT_EQ(p.clip(), 1);
  EXPECT_NEAR(p.time(), 0.03f, 1e-5);
  EXPECT_EQ(p.next_interrupt_in(), -1) << "not a turn";
  auto off = ClipPlayer::create(s.get(), kPlayback, 2, 0);  // no grid: a turn plays to its end
  ASSERT_OK(off);
  ASSERT_OK(off.value().queue(1));
  off.value().step(0.5f, owner);
  EXPECT_EQ(off.value().clip(), 2);
}

TEST(ClipPlayer, EventsReportWhatHappenedInTheStepMirroredNodesIncluded) {
  auto s = two_node_set();
  s->body.mirror = {1, 0};  // a set whose two nodes are each other's partners
  for (bool mirror : {false, true}) {
    auto created = ClipPlayer::create(s.get(), kPlayback, 1, 0.1f, mirror);
    ASSERT_OK(created);
    ClipPlayer p = std::move(created).value();
    BackToStand owner;
    p.step(0.2f, owner);
    ASSERT_EQ(p.events().size(), 1u);
    EXPECT_EQ(p.events()[0].type, ActorEventType::Contact);
    EXPECT_FLOAT_EQ(p.events()[0].time, 0.1f);
    EXPECT_EQ(p.events()[0].node, mirror ? 0 : 1);
    p.step(0.35f, owner);  // the impact, then the end
    ASSERT_EQ(p.events().size(), 2u);
    EXPECT_EQ(p.events()[0].type, ActorEventType::Impact);
    EXPECT_EQ(p.events()[0].target, HitTarget::Head);
    EXPECT_EQ(p.events()[1].type, ActorEventType::ActionFinished);
    EXPECT_EQ(p.events()[1].clip, 1);
    EXPECT_EQ(p.events()[1].node, -1);
  }
}

TEST(ClipPlayer, TheEventBufferHoldsItsCapacityAndCountsTheRest) {
  auto s = two_node_set();
  for (int i = 0; i < ClipPlayer::kMaxEvents + 4; ++i)
    s->clips[1].events.push_back({EventType::Other, 0.4f, -1, HitTarget::None, 0});
  ClipPlayer p = make(*s, 1);
  BackToStand owner;
  p.step(0.45f, owner);
  EXPECT_EQ(p.events().size(), static_cast<size_t>(ClipPlayer::kMaxEvents));
  EXPECT_EQ(p.dropped_events(), 6) << "20 at 0.4 s and the two before, into 16";
}

TEST(ClipPlayer, AClipStartsWhereItsPredecessorEnded) {
  const auto s = two_node_set();
  auto created = ClipPlayer::create(s.get(), kPlayback, 2, 0);  // no grid: the turn plays to its end
  ASSERT_OK(created);
  ClipPlayer p = std::move(created).value();
  BackToStand owner;
  ASSERT_OK(p.queue(1));
  p.step(1.0f, owner);  // the turn to its end (a quarter turn left): the step starts facing +X
  ASSERT_EQ(p.clip(), 1);
  EXPECT_NEAR(yaw_of(p.clip_start().rotation), kQuarterTurn, 1e-5);
  ASSERT_OK(p.queue(1));
  p.step(0.5f, owner);  // one step, 1 m along +X
  EXPECT_NEAR(p.clip_start().translation.x, 1.0f, 1e-5);
  EXPECT_NEAR(p.clip_start().translation.z, 0.0f, 1e-5);
  p.step(0.25f, owner);  // half the next: the root motion so far adds up
  const Transform now = p.root_motion();
  EXPECT_NEAR(now.translation.x, 1.5f, 1e-5);
  EXPECT_EQ(now.translation.y, 0.0f) << "only X/Z and yaw chain";
  p.correct(0.5f, -1);
  EXPECT_NEAR(p.root_motion().translation.x, 2.0f, 1e-5);
  EXPECT_NEAR(p.root_motion().translation.z, -1.0f, 1e-5);
  const ClipPlayer& read_only = p;
  EXPECT_EQ(read_only.local(1, 0, 0.25f).translation.z, p.local(1, 0, 0.25f).translation.z)
      << "with or without the cursor, the same keys";
}

TEST(ClipPlayer, ACallerOwnedPoseCacheHoldsThePlayersPoseForTheStep) {
  const auto s = two_node_set();
  ClipPlayer p = make(*s, 1);
  BackToStand owner;
  PoseCache cache(s->skeleton.size());
  EXPECT_FALSE(cache.has_full());
  p.step(0.25f, owner);  // half the step clip: the root 0.5 m along +Z, 1 m up
  const Clip& c = s->clips[p.clip()];
  ASSERT_OK((SampleJob{&s->skeleton, &c, p.time(), Wrap::Clamp, p.cursor_for(c), cache.local}.run()));
  cache.mark_full();
  EXPECT_TRUE(cache.has_local(1));
  const auto model = cache.model_of(s->skeleton, p.clip_start());
  EXPECT_NEAR(model[0].m[13], 1.0f, 1e-6);
  EXPECT_NEAR(model[0].m[14], 0.5f, 1e-6);
  EXPECT_NEAR(model[1].m[12], 0.3f, 1e-6) << "the hand beside the root";
  cache.local[0].translation.z = 9;  // not read again this step: the model is cached
  EXPECT_NEAR(cache.model_of(s->skeleton, p.clip_start())[0].m[14], 0.5f, 1e-6);
  p.correct(1, 0);
  cache.invalidate_world();  // the start moved: the world is stale, the locals are not
  EXPECT_TRUE(cache.has_full());
  EXPECT_FALSE(cache.has_model());
  EXPECT_NEAR(cache.model_of(s->skeleton, p.clip_start())[0].m[12], 1.0f, 1e-6);
  p.step(0.1f, owner);
  cache.invalidate_local();
  EXPECT_FALSE(cache.has_full());
  EXPECT_FALSE(cache.has_local(0));
  EXPECT_FALSE(cache.has_world(0));
}
