// An actor: one boxer's animation state over shared resources (paper 2.1: many actors to one
// skeleton, clip set and repertoire). It plays the clips the Actionsets choose, chains root motion
// (a clip starts where its predecessor ended: X/Z translation and yaw accumulate into the actor's
// placement, the root's other degrees of freedom pass through), blends into each new clip
// (crossfade per the paper, or inertialization after Bollo 2018), and reports action-finished,
// impact and contact events. step() allocates nothing.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/anim/clip.hpp"
#include "ringside/anim/repertoire.hpp"

namespace ringside::anim {

// Resources shared by actors.
struct AnimationSet {
  Skeleton skeleton;
  std::vector<Clip> clips;
  Repertoire repertoire;
  int root = 0;  // the node that carries root motion

  int find_clip(std::string_view name) const;
};

enum class TransitionMode : std::uint8_t { Cut, Crossfade, Inertialize };

struct ActorOptions {
  TransitionMode transition = TransitionMode::Crossfade;
  float transition_s = 0.2f;
  float perturbation = 0.02f;       // tie-breaking noise added to Actionset scores
  std::uint64_t seed = 1;
  float interrupt_step_s = 0.1f;    // turns may be interrupted only on this grid of clip time
  std::string idle_action = "guard";
};

enum class ActorEventType : std::uint8_t { ActionFinished, Impact, Contact, Other };

struct ActorEvent {
  ActorEventType type = ActorEventType::Other;
  int clip = -1;
  float time = 0;   // clip time of the event, seconds
  int node = -1;
};

enum class PerformResult : std::uint8_t {
  Started,        // the actor was idle: the chosen clip plays now
  Queued,         // it plays when the current action ends (or, for a turn, at the next 0.1 s mark)
  UnknownAction,  // no Actionset for that action: nothing happens
};

class Actor {
 public:
  static constexpr int kMaxEvents = 16;

  explicit Actor(const AnimationSet& set, const ActorOptions& options = {});

  // Attribute state (paper 2.1.3), by vocabulary index or name; false for an unknown name.
  void set_attribute(int index, float value) { attributes_.at(index) = value; }
  bool set_attribute(std::string_view name, float value);
  std::span<const float> attributes() const { return attributes_; }

  PerformResult perform(std::string_view action);
  // Plays `clip` now regardless of the current action (tests, tools, the viewer's clip browser).
  void play(int clip);
  // Plays `clip` when the current one ends (or at the next interrupt mark of a turn).
  void queue(int clip) { if (clip >= 0 && clip < static_cast<int>(set_->clips.size())) pending_ = clip; }
  // Advances by dt seconds; events() then holds what happened during this step.
  void step(float dt);
  void step_ms(int ms) { step(static_cast<float>(ms) / 1000.0f); }  // the paper's millisecond clock

  std::span<const ActorEvent> events() const { return {events_.data(), static_cast<size_t>(event_count_)}; }
  int dropped_events() const { return dropped_events_; }
  // The current local pose; the root node's transform is in world space (placement applied).
  std::span<const Transform> pose() const { return pose_; }
  // World matrices of every node.
  Status model(std::span<Float4x4> out) const;

  const Transform& placement() const { return placement_; }  // where the current clip started
  int clip() const { return clip_; }
  float time() const { return time_; }
  bool idle() const;
  int last_chosen() const { return last_chosen_; }

  std::vector<std::array<float, 4>> colours;  // the actor's own material colours (assets fill them)

 private:
  bool interruptible(int clip) const;
  void start(int clip);
  void sample_world(int clip, float t, std::vector<Transform>& out, SamplingCursor* cursor);
  void compose_pose();
  void emit(ActorEventType type, int clip, float time, int node);

  const AnimationSet* set_;
  ActorOptions options_;
  Rng rng_;
  std::vector<float> attributes_;
  int clip_ = -1, pending_ = -1, last_chosen_ = -1;
  float time_ = 0, last_dt_ = 0.01f;
  Transform placement_;
  SamplingCursor cursor_;
  std::vector<Transform> raw_, pose_, previous_, stored_, scratch_;
  // Inertialization: per node, the rotation offset (as a rotation vector) and the root's translation
  // offset, each component decaying to zero by Bollo's quintic, starting with the offset's velocity.
  struct Decay {
    float x0 = 0, v0 = 0, a0 = 0, A = 0, B = 0, C = 0, t1 = 0;
    void init(float x0, float v0, float blend);
    float at(float t) const;
  };
  struct Decay3 {
    Decay c[3];
    void init(Float3 x0, Float3 v0, float blend);
    Float3 at(float t) const { return {c[0].at(t), c[1].at(t), c[2].at(t)}; }
  };
  std::vector<Decay3> rot_decay_;
  Decay3 move_decay_;
  bool transitioning_ = false;
  std::array<ActorEvent, kMaxEvents> events_;
  int event_count_ = 0, dropped_events_ = 0;
};

}  // namespace ringside::anim
