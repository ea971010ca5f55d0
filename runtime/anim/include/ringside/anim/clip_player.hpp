// The clip player, a part of the Actor usable alone over an AnimationSet: clip time, the queue with
// its interrupt grid (a turn is interruptible on a grid of clip time: a queued clip cuts in at the
// next mark), events (action-finished, impact, contact; a fixed-capacity buffer per step) and
// root-motion chaining (a clip starts where its predecessor ended: X/Z translation and yaw
// accumulate into the start transform, the root's other degrees of freedom pass through).
//
// It samples only the root, at a switch, and allocates nothing in step(). What plays when a clip
// ends with nothing queued, and what else happens at a switch (an Actor's transition), is the
// owner's: step() asks its Switcher.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "ringside/anim/animation_set.hpp"
#include "ringside/core/error.hpp"

namespace ringside::anim {

// How a clip plays (per clip): an idle clip is replaced as soon as anything is queued, a turn is
// interruptible on the grid, the others play to their end.
enum class ClipPlayback : std::uint8_t { Normal, Idle, Turn, Reaction };

enum class ActorEventType : std::uint8_t { ActionFinished, Impact, Contact, Other };

struct ActorEvent {
  ActorEventType type = ActorEventType::Other;
  int clip = -1;
  float time = 0;                      // clip time of the event, seconds
  int node = -1;                       // the striking node of an impact (mirrored for a mirrored player)
  HitTarget target = HitTarget::None;  // what an impact aims at
};

// X/Z translation and yaw of a root transform: the part of it that is root motion.
Transform motion_part(const Transform& root);

class ClipPlayer {
 public:
  static constexpr int kMaxEvents = 16;

  // What step() asks its owner: the clip to play when one ends with nothing queued, and the switch
  // itself (an owner with a transition captures the pose before calling player.start(next)).
  class Switcher {
   public:
    virtual int idle_clip() = 0;
    virtual void start(ClipPlayer& player, int next) { player.start(next); }

   protected:
    ~Switcher() = default;
  };

  // Validates once: a set with clips, `playback` one entry per clip, `first` a clip, the grid finite
  // and not negative, the mirror map complete when mirroring. The set must outlive the player.
  static Result<ClipPlayer> create(const AnimationSet* set, std::vector<ClipPlayback> playback, int first,
                                   float interrupt_step_s = 0.1f, bool mirror = false);

  const AnimationSet& set() const { return *set_; }
  bool mirror() const { return mirror_; }

  // Plays `clip` now (chaining root motion, clearing the queue) / when the current one ends or at
  // the next mark of a turn (replacing the queue); errors, changing nothing, outside the clip set.
  Status play(int clip);
  Status queue(int clip);
  Status check_clip(int clip) const;
  void clear_queue() { pending_ = -1; }
  // The switch without checks (the owner validated `clip`): the current clip's root motion so far
  // chains into the start, then `clip` plays from 0. Returns the start before the switch.
  Transform start(int clip);

  // Advances by dt seconds (nothing for dt <= 0); events() then holds what happened in this step.
  void step(float dt, Switcher& switcher);
  std::span<const ActorEvent> events() const { return {events_.data(), static_cast<size_t>(event_count_)}; }
  int dropped_events() const { return dropped_events_; }

  int clip() const { return clip_; }
  float time() const { return time_; }  // clip time, seconds
  float remaining() const { return set_->clips[clip_].duration - time_; }
  float progress() const;               // 0 .. 1 through the clip
  bool idle() const { return playback_[clip_] == ClipPlayback::Idle; }
  bool interruptible() const { return playback_[clip_] == ClipPlayback::Turn; }
  float next_interrupt_in() const;      // seconds to the next mark (-1: not interruptible)
  int queued() const { return pending_; }  // clip, or -1
  std::uint32_t clip_starts() const { return starts_; }  // changes with every start, the same clip again included

  // Where the current clip's root motion starts; moving it (placement corrections) moves the
  // player rigidly.
  const Transform& clip_start() const { return start_; }
  void set_clip_start(const Transform& start) { start_ = start; }
  void shift_start(const Float3& d) { start_.translation = start_.translation + d; }
  void correct(float dx, float dz) { start_.translation.x += dx, start_.translation.z += dz; }

  // A node's local transform in `clip` at `t` (mirrored for a mirrored player; the root relative to
  // the clip start). The non-const one uses the playing clip's cursor; both give the same values.
  Transform local(int clip, int node, float t);
  Transform local(int clip, int node, float t) const;
  // The root motion so far: the clip start times the current clip's X/Z and yaw at its time.
  Transform root_motion() const { return start_ * motion_part(local(clip_, set_->root, time_)); }
  // The cursor for sampling `c` (the playing clip's, else none).
  SamplingCursor* cursor_for(const Clip& c) { return cursor_.clip == &c ? &cursor_ : nullptr; }

 // A placeholder (an Actor's before create() assigns it): only create() gives a usable player.
  ClipPlayer() = default;

 private:
  void emit(ActorEventType type, float time, int node, HitTarget target);
  Transform sample(int clip, int node, float t, SamplingCursor* cursor) const;

  const AnimationSet* set_ = nullptr;
  std::vector<ClipPlayback> playback_;
  float grid_ = 0.1f;
  bool mirror_ = false;
  int clip_ = -1, pending_ = -1;
  std::uint32_t starts_ = 1;  // the first clip
  float time_ = 0;
  Transform start_;
  SamplingCursor cursor_;
  std::array<ActorEvent, kMaxEvents> events_;
  int event_count_ = 0, dropped_events_ = 0;
};

}  // namespace ringside::anim
