// An actor: one boxer's animation state over shared resources (paper 2.1: many actors to one
// skeleton, clip set and repertoire). It plays the clips the Actionsets choose, chains root motion
// (a clip starts where its predecessor ended: X/Z translation and yaw accumulate into the actor's
// placement, the root's other degrees of freedom pass through), blends into each new clip
// (crossfade per the paper, or inertialization after Bollo 2018), and reports action-finished,
// impact and contact events.
//
// Built for a simulation that steps it with dt: step() samples nothing and allocates nothing; poses
// are evaluated on demand into the actor's PoseCache (pose_cache.hpp) for the step: one node's world
// transform (a body part for perception or a hit test) evaluates only that node's chain of tracks,
// the whole pose only when something draws. Evaluating is non-const; the const API reads only. Placement can be set or corrected at any time: every pose the actor keeps is
// relative to its placement, so a correction moves the boxer rigidly and never pops a transition.
// With `mirror` the actor plays every clip reflected across the sagittal plane (left and right
// swapped), so one packed asset serves both stances.
//
// Threads: actors on separate threads may share one AnimationSet (immutable once shared). No const
// method writes (the actor has no mutable member), so several threads may call const methods of one
// actor at once; a non-const call (step, perform, world(), model(), ...) needs the actor to itself
// (docs/runtime.md, "Threads").
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/anim/action_selector.hpp"
#include "ringside/anim/aim_job.hpp"
#include "ringside/anim/animation_set.hpp"
#include "ringside/anim/body.hpp"
#include "ringside/anim/clip.hpp"
#include "ringside/anim/clip_player.hpp"
#include "ringside/anim/foot_lock_job.hpp"
#include "ringside/anim/pose_cache.hpp"
#include "ringside/anim/reaction_job.hpp"
#include "ringside/anim/repertoire.hpp"
#include "ringside/anim/transition.hpp"
#include "ringside/core/error.hpp"

namespace ringside::anim {

enum class TransitionMode : std::uint8_t { Cut, Crossfade, Inertialize };

// How actions play, as data (by default the core vocabulary's Playback column): the idle action
// that fills the time between actions, the turns that may be interrupted on the grid, and the
// reactions a simulation starts with interrupt().
struct ActorPolicy {
  ActionId idle_action = ActionId::Guard;
  std::vector<ActionId> turn_actions;
  std::vector<ActionId> reaction_actions;
  static ActorPolicy from_vocabulary();
};

struct ActorOptions {
  TransitionMode transition = TransitionMode::Crossfade;
  float transition_s = 0.2f;
  float perturbation = 0.02f;       // tie-breaking noise added to Actionset scores
  std::uint64_t seed = 1;
  float interrupt_step_s = 0.1f;    // turns may be interrupted only on this grid of clip time
  bool mirror = false;              // play every clip reflected (the other stance)
  bool keep_previous_pose = false;  // evaluate the pose every step and keep the last (viewers interpolate)
  // Foot locking (docs/clean.md): while a clip's foot contact lasts (contact events with a
  // duration), the ball of that foot stays where the contact began, across clip switches,
  // transitions and placement corrections, by two-bone IK on hip-knee-ankle; released smoothly
  // over foot_release_s.
  bool foot_locking = true;
  float foot_release_s = 0.15f;
  ReactionTuning reactions = {};  // flinch, slip and guard (docs/runtime.md, "Reactions and guards")
  ActorPolicy policy = ActorPolicy::from_vocabulary();
};

// What perform() and interrupt() did (an action without an Actionset is an error, not an outcome).
enum class PerformResult : std::uint8_t {
  Started,        // the actor was idle: the chosen clip plays now
  Queued,         // it plays when the current action ends (or, for a turn, at the next 0.1 s mark)
  AlreadyQueued,  // another action is queued already; it stays queued and this one is not
  Replaced,       // QueueMode::Replace: this one took the queued action's place
};

enum class QueueMode : std::uint8_t { Keep, Replace };

// Where the actor stands: position on the canvas (X, Z) and facing (yaw about +Y, radians; 0 faces +Z).
struct Placement {
  float x = 0, z = 0, yaw = 0;
};

// What the guard does (Actor::guard_report()).
struct GuardReport {
  bool active = false;
  float weight = 0;                  // 0 .. 1, how far the gloves have gone to their places
  std::array<Float3, 2> goal;        // where each glove's centre goes at full weight, world
  std::array<bool, 2> reached{};     // the arm reached it (false: straight towards it, or the arm aims)
  std::array<int, 2> fist_node{-1, -1};  // the gloves' nodes (the body's left and right fist)
};

// Where a clip's punch lands unaimed, for choosing a clip by its target (Actor::impact_points()):
// the striking fist's centre at the clip's first impact, in the frame of the placement the clip
// starts from (+Z ahead, +X to the boxer's left, +Y up from the canvas), as this actor plays it
// (mirrored for a mirrored actor).
struct ImpactPoint {
  int node = -1;    // the striking node (-1: the clip has no impact, or no arm to strike with)
  float time = -1;  // clip time of the impact, seconds
  HitTarget target = HitTarget::None;
  Float3 fist;      // relative to the start placement
  float height = 0; // of the fist above the canvas, m (fist.y)
};

// What the current aim does (Actor::aim_report()).
struct AimReport {
  bool active = false;
  Float3 target;          // world
  Float3 unaimed_impact;  // where the fist would have been at the impact, world
  float trunk_yaw = 0;    // radians at full weight
  float beyond_reach_m = 0;  // how far the target lies beyond the arm's reach (0: reachable)
};

class Actor final : private ClipPlayer::Switcher {
 public:
  static constexpr int kMaxEvents = ClipPlayer::kMaxEvents;

  // Validates the set and options once (clips indexed and inside the skeleton, the repertoire's
  // Actionsets complete, the policy's idle action present, the mirror map complete when mirroring);
  // the actor's hot paths then assert instead of checking again. The actor shares the set.
  static Result<Actor> create(std::shared_ptr<const AnimationSet> set, const ActorOptions& options = {});

  const AnimationSet& set() const { return *set_; }
  const ActorOptions& options() const { return options_; }

  // Attribute state (paper 2.1.3), by vocabulary id, or by index (an error outside the vocabulary):
  // the actor's ActionSelector's (action_selector.hpp), which chooses its clips.
  void set_attribute(vocabulary::Attribute a, float value) { selector_.set_attribute(a, value); }
  Status set_attribute(int index, float value) { return selector_.set_attribute(index, value); }
  const ActionSelector& selector() const { return selector_; }  // attributes(), the repertoire

  // Chooses a clip for `action` with the actor's seeded Rng: plays it now when idle, else queues it
  // (a second action while one is queued is refused with AlreadyQueued unless `mode` is Replace).
  // An error, changing nothing, when the repertoire has no Actionset for `action`.
  Result<PerformResult> perform(ActionId action, QueueMode mode = QueueMode::Keep);
  // Plays a clip for `action` now, whatever plays (reactions: hit_reaction, fall, get_up); clears
  // the queue. An error, changing nothing, when the repertoire has no Actionset for `action`.
  Result<PerformResult> interrupt(ActionId action);
  // Plays `clip` now regardless of the current action (tests, tools, a clip browser); an error for
  // an index outside the clip set.
  Status play(int clip);
  // Plays `clip` when the current one ends (or at the next interrupt mark of a turn); replaces the
  // queue. An error for an index outside the clip set.
  Status queue(int clip);

  // Advances by dt seconds (the clip player's step, with this actor's transitions at its switches,
  // then the foot locks); player().events() then holds what happened during this step.
  void step(float dt);

  // The clip player (clip_player.hpp), read only: the step's events, progress(), remaining(),
  // interruptible() and next_interrupt_in() of a turn, queued(), clip_starts(), clip_start().
  const ClipPlayer& player() const { return player_; }
  // What plays, for the callers that ask every step.
  int clip() const { return player_.clip(); }
  std::string_view action() const { return set_->clips[clip()].action; }
  std::optional<ActionId> action_id() const { return set_->clips[clip()].action_id; }  // none outside the vocabulary
  float time() const { return player_.time(); }  // clip time, seconds
  bool idle() const { return player_.idle(); }
  std::string_view queued_action() const { return player_.queued() < 0 ? std::string_view{} : set_->clips[player_.queued()].action; }
  // The current clip's first impact event (a punch's): clip time and striking node (mirrored for a
  // mirrored actor); -1 / -1 when the clip has none.
  float impact_time() const;
  int striking_node() const;

  // Aiming (docs/runtime.md, "Aiming"): the current clip's punch bent so that its striking fist
  // (the centre of the body's fist volume on that arm) is at `target_world` at the impact: the
  // arm's two-bone IK and a share of the azimuth as trunk yaw, weighted 0 when aim() is first called
  // in the clip, 1 at the impact, held and released per `o`. The correction is the offset between
  // the unaimed fist at the impact and the target, added by that weight to the fist's unaimed path
  // at every step, so the punch's own trajectory is kept and only bent. Calling it again in the same
  // clip moves the target (and takes the new options) without restarting the weight. A target
  // beyond reach straightens the arm towards it (aim_report().beyond_reach_m says by how much).
  // The aim ends with the clip (an interrupted punch blends out from its aimed pose) or with
  // clear_aim(). Errors, changing nothing: a clip without an impact, a non-finite target, invalid
  // options, the impact passed before any aim.
  Status aim(Float3 target_world, const AimOptions& o = {});
  void clear_aim();
  bool aiming() const { return aim_.active; }
  float aim_weight() const;  // at the current clip time (0 without an aim)
  const AimReport& aim_report() const { return aim_report_; }
  // Where the current clip's striking fist will be at its impact without an aim, world (the
  // transition into the clip and the current placement included); none without an impact.
  std::optional<Float3> unaimed_impact();
  // Per clip (clip index): where its punch lands unaimed, measured once in create().
  const std::vector<ImpactPoint>& impact_points() const { return impact_points_; }
  // The current clip's striking fist centre now, world, aim included (evaluates its chain); the
  // current clip without a striking arm: none.
  std::optional<Float3> striking_fist();

  // Reactions and guards (docs/runtime.md, "Reactions and guards"): procedural layers over whatever
  // plays, time-based (they go on across clip switches), shown by world(), body_parts(), pose() and
  // model(); none moves the pelvis or the feet. All refuse non-finite input (an error, nothing
  // changed), and an asset without the head, chest and pelvis body parts (or the fists, for the guard).
  //
  // A light hit: the neck and head snap away from the blow (Head: back for a straight shot,
  // sideways with the face turned for a hook) or the spine folds forward round it (Body), by
  // `strength` (0 .. 1, more is 1) of the tuning's maximum (25 / 20 degrees), rising in 60 ms and
  // decaying to nothing in 300 ms. `hit_direction_world` is the way the blow travels (from the
  // attacker's fist into this boxer). A flinch during another adds to it, bounded. Evaluates the
  // head's (or chest's) chain for its frame.
  Status flinch(Float3 hit_direction_world, float strength, FlinchPart part);
  // An evasion: the trunk and neck bend sideways (and the trunk turns a little) so that the head's
  // centre moves `metres` (0 .. slip_max_m, more is the maximum) along `away_world`'s horizontal
  // part, reached in about 80 ms; held while asked again (each request holds it slip_hold_s more),
  // then gone in about 250 ms. Asking again moves it towards the new offset smoothly.
  Status slip(Float3 away_world, float metres);
  // A block: both gloves (their fist volumes' centres) moved by two-bone IK to either side of
  // `point_world` on the incoming punch's path, each offset sideways (along the boxer's left-right
  // axis) by its own half-width, so that together they cover the point; reached in about 80 ms,
  // held while asked again (guard_hold_s more each time), released in about 200 ms. An arm that aims
  // a punch is left to its aim. The point follows new requests smoothly.
  Status guard_to(Float3 point_world);
  void clear_reactions();  // every flinch, slip and guard ends now (the pose jumps back)
  int flinches() const { return flinch_stack_.count(); }  // under way
  bool slipping() const { return slip_active_; }
  Float3 slip_offset() const;  // the head's asked offset now, world (0 without a slip)
  bool guarding() const { return guard_active_; }
  // The guard now (non-const: it resolves the layers first).
  const GuardReport& guard_report() {
    resolve_ik();
    return guard_report_;
  }
  // The head's centre (its hit volume's centre, else its node), world, evaluating its chain.
  Float3 head_centre();

  // Placement: set it (the actor stands there now, facing `p.yaw`; the current clip plays on from
  // there) or shift it (collision and rope corrections); neither blends, neither pops a transition.
  Placement placement() const;
  void set_placement(const Placement& p);
  void correct(float dx, float dz);

  // Evaluation (non-const: it fills the actor's PoseCache for this step). World transform of one
  // node or body part, evaluating only its chain.
  Transform world(int node);
  Transform world(BodyPart part) { return world(set_->body.node(part)); }
  // All seven body parts at once (BodyPart order): their chains' tracks sampled in one pass.
  std::array<Transform, kBodyPartCount> body_parts();
  // The local pose (root node in world space, placement applied), evaluated once per step.
  std::span<const Transform> pose();
  // The pose at the end of the previous step (keep_previous_pose); empty otherwise.
  std::span<const Transform> previous_pose() const {
    return options_.keep_previous_pose ? std::span<const Transform>(previous_) : std::span<const Transform>();
  }
  // World matrices of every node, evaluated once per step for whoever draws.
  std::span<const Float4x4> model();

  // Reading what was evaluated (const, writes nothing: several threads may read at once). A node's
  // world transform: evaluated, or composed from the evaluated locals of its chain (the whole pose,
  // a body part's chain); asserted in debug builds. The model matrices: empty unless model() ran
  // since the last change. The cache itself (pose_cache.hpp), read only.
  Transform evaluated_world(int node) const;
  Transform evaluated_world(BodyPart part) const { return evaluated_world(set_->body.node(part)); }
  std::span<const Float4x4> evaluated_model() const;
  const PoseCache& cache() const { return cache_; }

  // Feet that clips plant (the nodes of their contact events): how many, which node, and whether
  // the current clip has it planted now (locked, with foot_locking).
  int foot_count() const { return foot_count_; }
  int foot_node(int i) const { return feet_[i].ball; }
  bool foot_planted(int i) const { return feet_[i].lock.planted(); }

 private:
  Actor() = default;
  // create()'s steps over the validated set: the planted feet and their IK nodes, the static
  // frame above the motion root, the body parts' chains and tracks.
  void find_feet();
  void find_arms();    // the striking arms: hand, forearm, upper arm, trunk node, fist volume
  void index_ik();     // the nodes an IK may override and the nodes below them
  void measure_impacts();
  void find_static_frame_above_root();
  void index_body_parts();
  // ClipPlayer::Switcher: the idle action's clip, and a switch with its transition.
  int idle_clip() override { return choose(idle_set_); }
  void start(ClipPlayer&, int clip) override { start(clip); }
  void start(int clip);
  int choose(int actionset);
  Transform clip_local(int clip, int node, float t) { return player_.local(clip, node, t); }  // mirrored, root relative to the clip start
  void clip_pose(int clip, float t, std::span<Transform> out);    // a clip's whole pose, the same way
  Transform blend(int node, const Transform& raw, float t) const;  // the transition applied at clip time t
  void blended_pose(float t, std::span<Transform> out);           // the current clip, blended
  void evaluate_full();
  void evaluate_part(int part);  // one body part's chain, its tracks sampled in one pass
  void invalidate_local() { cache_.invalidate_local(); }
  void invalidate_world() { cache_.invalidate_world(), ik_dirty_ = true; }
  bool contact_now(int ball) const;  // the current clip has `ball` planted at its time
  Float3 planted_shift(int clip);    // how far to move clip's start so its planted feet meet the locks
  void update_feet(float dt);        // after a step: engage and release locks
  void resolve_ik();                 // the locks' IK for this step, before any evaluation uses locals
  Transform sampled_in_start(int node, float t);  // a node of the current clip at t (blended), in the clip-start frame
  Float3 fist_in_start(int arm, float t);
  Float3 unlocked_fist(int arm, int depth);      // the fist's point from the unlocked chain up from its hand
  void update_aim_report();
  bool solve_aim(AimSolution& out);              // the aim at the current time from the unaimed pose
  void find_trunk();         // the chain from the pelvis to the head the reactions bend, and the gloves
  void measure_frames();     // the head's and chest's up and forward, the gloves' sides
  void step_reactions(float dt);
  int solved_chain(int node);  // like unlocked_chain, with this solve's overrides so far
  bool solve_reactions(std::array<Quat, 8>& local);  // the trunk chain's locals (kTrunkMax), flinch and slip
  void solve_guard(std::array<std::array<Quat, 3>, 2>& arms, std::array<bool, 2>& solved);  // after the trunk's
  // The slip's bend (radians about `axis`, its turn `turn_sign` times slip_yaw of it about +Y) that
  // moves the head centre by `offset_world` along itself, over the trunk chain solved_chain() left
  // (`at`: each trunk node's index in it).
  float slip_angle(Float3 offset_world, Float3 axis, float turn_sign, const std::array<int, 8>& at);
  Float3 slipped_head(float angle, Float3 axis, float turn_sign, const std::array<int, 8>& at) const;
  void apply_ik(int node) {
    if (!ik_slot_.empty() && ik_slot_[node] >= 0) cache_.local[node].rotation = ik_local_[ik_slot_[node]];
  }

  std::shared_ptr<const AnimationSet> set_;
  ActorOptions options_;
  ActionSelector selector_;  // the repertoire, attributes, seeded Rng and perturbation
  ClipPlayer player_;         // clip time, queue, events, root-motion chaining, the sampling cursor
  int idle_set_ = -1;
  float last_dt_ = 0.01f;
  Transform above_root_;                    // rest frame of the static nodes above the motion root
  std::vector<std::uint8_t> root_ancestor_; // per node: above the motion root

  // The transition into the current clip (transition.hpp): the pose it starts from (relative to
  // start_), and for inertialization, per node the rotation offset (as a rotation vector) and the
  // root's translation offset, each component decaying to zero by Bollo's quintic.
  bool transitioning_ = false;
  std::vector<Transform> from_;
  std::vector<QuinticDecay3> rot_decay_;
  QuinticDecay3 move_decay_;

  // The step's evaluated transforms and the scratch evaluating them needs (pose_cache.hpp).
  PoseCache cache_;
  // Per body part: its chain from the root (ascending, so parents first) and, per clip, the tracks
  // that animate the chain (a mirrored node's come from its partner): what perception and hit tests
  // need, sampled together, each node once per step however many parts share it.
  // Index kBodyPartCount holds the union of the seven chains.
  std::array<std::vector<std::uint16_t>, kBodyPartCount + 1> part_chain_;
  std::vector<std::array<std::vector<std::uint16_t>, kBodyPartCount + 1>> part_tracks_;  // per clip
  std::vector<std::int8_t> part_of_node_;
  std::vector<Transform> tmp_a_, tmp_b_;  // scratch of a switch: the new clip's first frames, the old pose before it
  std::vector<Transform> previous_;

  // Foot locks: per foot the ball, ankle, knee and hip and the lock's state (foot_lock_job.hpp),
  // and the IK's local rotations for hip, knee and ankle this step (slot foot*3 + j).
  struct FootLock {
    int ball = -1, ankle = -1, knee = -1, hip = -1;
    FootLockState lock;
  };
  std::array<FootLock, 2> feet_;
  int foot_count_ = 0;
  bool ik_dirty_ = true, in_ik_ = false;
  std::vector<std::int8_t> ik_slot_;          // per node
  std::vector<std::uint8_t> ik_node_;         // per node: a hip, knee or ankle a lock may override
  std::vector<Transform> ik_chain_;           // scratch: world transforms up a foot's chain
  std::vector<int> ik_chain_node_;
  std::vector<std::uint8_t> ik_affected_;     // per node: below a lock's hip (kByFeet), the aim's trunk (kByAim)
  static constexpr std::uint8_t kByFeet = 1, kByAim = 2, kByReaction = 4;
  std::array<bool, kBodyPartCount + 1> part_has_ik_{};
  Transform unlocked_local(int k);            // node k's local transform without the locks
  int unlocked_chain(int node);               // world transforms up to `node` into ik_chain_ (depth)
  // Aim: per striking arm its nodes (hand = the striking node), the trunk node that yaws, and the
  // fist's centre in the hand's frame; per clip the arm its first impact strikes with (-1: none).
  struct Arm {
    int hand = -1, fore = -1, upper = -1, parent = -1, trunk = -1, fist_node = -1;
    Float3 fist_centre;  // in fist_node's frame
  };
  std::array<Arm, 2> arms_;
  int arm_count_ = 0;
  std::vector<std::int8_t> arm_of_clip_;
  std::vector<ImpactPoint> impact_points_;
  struct Aim {
    bool active = false;
    int arm = -1;
    float from = 0, impact = 0, hold_s = 0, release_s = 0;
    Float3 target;
    // The unaimed clip at the impact, in the clip-start frame: the fist, the trunk's joint (the
    // yaw's pivot), the upper arm's and hand's joints and the arm's bone lengths (the reach).
    Float3 fist, pivot, upper, hand;
    float upper_length = 0, fore_length = 0;
    float trunk_share = 0, max_trunk_yaw = 0;
  };
  Aim aim_;
  AimReport aim_report_;
  // Reactions: the trunk chain from below the chest (its lowest kSpineMax nodes skipped beyond that)
  // up to the head, parents first, with each node's share of a head snap, a body fold, a slip's bend
  // and the slip's turn; the head's and chest's up and forward in their own frames; the head centre.
  static constexpr int kTrunkMax = 8, kSpineMax = 5, kNeckMax = 3;
  struct TrunkNode {
    int node = -1;
    float head = 0, body = 0, bend = 0, turn = 0;
  };
  std::array<TrunkNode, kTrunkMax> trunk_;
  int trunk_count_ = 0;
  Float3 head_up_, head_forward_, chest_up_, chest_forward_, head_centre_;
  std::array<Arm, 2> gloves_;  // left and right fist; upper, fore, hand as an aim's arm
  std::array<float, 2> glove_side_{1, -1};  // +1: the glove guards on the boxer's left (+X)
  float glove_half_width_[2] = {0, 0};
  int glove_count_ = 0;
  FlinchStack flinch_stack_;
  CriticalSpring slip_;            // the head's offset, in the placement's frame
  Float3 slip_target_;
  float slip_hold_ = 0;
  bool slip_active_ = false;
  CriticalSpring guard_weight_;    // x.x: the weight
  CriticalSpring guard_point_;     // in the placement's frame
  Float3 guard_target_;
  float guard_hold_ = 0;
  bool guard_active_ = false;
  GuardReport guard_report_;
  bool reaction_slotted_ = false;  // the last solution overrode reaction nodes
  bool reacting() const { return flinch_stack_.count() > 0 || slip_active_ || guard_active_; }
  // IK slots: the feet's hip, knee, ankle (foot * 3 + j), then the aim's trunk, upper arm, forearm,
  // hand, the reactions' trunk chain, the guard's upper arm, forearm and hand per glove.
  static constexpr int kAimSlot = 6, kTrunkSlot = 10, kGuardSlot = kTrunkSlot + kTrunkMax, kIkSlots = kGuardSlot + 6;
  std::array<int, kIkSlots> slotted_{};  // the nodes the last solution overrode
  int slotted_count_ = 0;
  bool aim_slotted_ = false;  // the last solution overrode the aim's nodes
  std::array<Quat, kIkSlots> ik_local_;
};

}  // namespace ringside::anim
