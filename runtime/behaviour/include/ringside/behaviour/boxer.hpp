// One reactive boxer (paper 2.2): the profile's state (skill, style, strength, energy), perception of
// the opponent and the ring, the six conditions' confidences, the intention generator with its
// learned adjustments, and the seven behaviour routines that turn an intention into actions through
// the actor. docs/behaviour.md gives every formula. The control interface lets a caller (the
// viewer's keyboard, a script) drive the boxer by direct actions or by intentions instead of the
// generator; the same rules apply (actions play to completion, only turns are interrupted).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "ringside/anim/actor.hpp"
#include "ringside/behaviour/intention.hpp"
#include "ringside/behaviour/tuning.hpp"

namespace ringside::behaviour {

struct BoxerProfile {
  std::string name = "boxer";
  float skill = 0.5f, style = 0.5f, strength = 0.5f;  // each in [0, 1]
  struct Energy {
    float max = 100, start = 100, move_drain_per_second = 1.5f, punch_drain = 4, rest_recovery_per_second = 6,
          land_boost = 8, tired = 30;
  } energy;
  bool orthodox = true;  // right-handed: left side forward, jabs with the left (paper, appendix A)
  // Stand as the performer was captured (handedness "captured"): `orthodox` is then his, and no clip
  // is mirrored. Resolved by Boxer::create; profile() reports the stance taken.
  bool captured_stance = false;
  std::string performer;  // the bout asset's performer this boxer plays ("" = the asset's first)
  std::array<float, kConditionCount> adjustments{1, 1, 1, 1, 1, 1};
  LearningParams learning;
  Status validate() const;
};

// The ring as a boxer perceives it: a square inside the ropes, centred on the origin.
struct RingGeometry {
  float half_size = 3.05f;    // 6.1 m inside the ropes
  float body_radius = 0.3f;   // a boxer's footprint; boxers keep twice this apart
  float on_ropes = 0.45f;     // within this of a rope (beyond the body radius) a boxer is on the ropes
};

// What the boxer knows of the world (2.2.1), refreshed at each decision.
struct Perception {
  bool visible = false;       // the opponent within ~60 deg of the gaze
  float angle = 0;            // radians to the opponent from the line of the punches (gaze + aim offset), + left (visible only)
  float distance = 0;         // metres between the two roots on the canvas (visible only)
  int last_side = 1;          // +1 left, -1 right: where the opponent was (or disappeared)
  bool threat = false;        // an incoming punch seen (striking joint within ~45 deg of the view)
  float threat_distance = 0;  // striking joint to the own head, metres
  float rope_distance = 0;    // from the root to the nearest rope, less the body radius (always known)
  anim::Float3 away_from_ropes;  // unit direction on the canvas away from the nearest rope
  float opponent_openness = 0;   // how open the opponent looks (visible only): 0 covered .. 1 helpless
  // Range (visible only): how far the opponent's head stands out in front of his pelvis towards us,
  // his longest strike distance (hips to hips), and whether he is near a rope (to cut off).
  float head_ahead = 0;
  float opponent_strike = 0;
  float opponent_rope_distance = 10;
  anim::Float3 opponent_escape{0, 0, 1};  // unit direction on the canvas from him towards the ring's centre
};

// The perception cones, the paper's "about 60" and "about 45" degrees.
struct PerceptionLimits {
  float gaze_half_angle = 60.0f * 3.14159265f / 180;
  float punch_half_angle = 45.0f * 3.14159265f / 180;
};

// How a boxer is driven.
enum class Control : std::uint8_t { Generator, Intentions, Actions };

struct BoxerStats {
  std::array<int, 4> thrown{}, landed_head{}, landed_body{}, blocked{}, missed{}, evaded{};  // per punch type
  int hits_taken = 0, knockdowns = 0;
  std::array<double, kIntentionCount> intention_time{};  // seconds per intention
  double energy_min = 1e9, energy_sum = 0, tired_time = 0, time = 0;
  double apart_time = 0;  // seconds with the two roots more than 1.5 m apart (out of punching range)
  int decisions = 0, rewards = 0, punishments = 0;
};

class Boxer {
 public:
  // A boxer over the bout asset's clips. The actor mirrors them when the profile's stance differs
  // from the performer's (performer_orthodox: read from the data, the hand the jabs strike with).
  static Result<Boxer> create(std::shared_ptr<const anim::AnimationSet> set, const BoxerProfile& profile,
                              const IntentionTree& tree, std::uint64_t seed, anim::ActorOptions actor_options = {},
                              const BehaviourTuning& tuning = {});

  anim::Actor& actor() { return actor_; }
  const anim::Actor& actor() const { return actor_; }
  const BoxerProfile& profile() const { return profile_; }
  IntentionGenerator& generator() { return generator_; }
  const IntentionGenerator& generator() const { return generator_; }
  BoxerStats& stats() { return stats_; }
  const BoxerStats& stats() const { return stats_; }

  float energy() const { return energy_; }
  void add_energy(float delta);
  bool tired() const { return energy_ < profile_.energy.tired; }
  // Sets the Actionset attributes from the state: skilled/amateur from skill, offensive/defensive
  // from style, powerful from strength, tired rising as energy falls, energetic the other way.
  void update_attributes();

  // Perception of `opponent` in `ring` (uses the body parts' world transforms only). Reads the
  // opponent through const only, what he evaluated: call opponent.evaluate_for_opponent() after his
  // last change (the bout does, before each decision); nothing of his changes.
  Perception perceive(const Boxer& opponent, const RingGeometry& ring, const PerceptionLimits& limits = {});
  // Evaluates (into this boxer's actor) what an opponent's perceive() reads of him: the pelvis, and
  // the head and the striking node of a punch before its impact.
  void evaluate_for_opponent();
  // That striking node, while a punch can still land (up to 50 ms after its impact time); else -1.
  int incoming_striker() const;
  const Perception& perception() const { return perception_; }
  // The six confidences from perception and state (docs/behaviour.md, "Conditions").
  std::array<float, kConditionCount> conditions(const Perception& p) const;

  // Control interface.
  void set_control(Control c) { control_ = c; }
  Control control() const { return control_; }
  void command_intention(Intention i) { commanded_ = i; }            // Control::Intentions
  // Control::Actions (and routines): performs `action`, or its vocabulary fallback when the
  // repertoire lacks it; an error when neither has an Actionset.
  Result<anim::PerformResult> command_action(vocabulary::ActionId action);

  // One decision (called by the bout every decision period while the boxer can act): perceive,
  // choose an intention (generator or command), run its routine. Returns the intention acted on.
  std::optional<Intention> decide(const Boxer& opponent, const RingGeometry& ring);
  // The routine of `intention` for the current perception: the action it performs (or none).
  std::optional<vocabulary::ActionId> routine_action(Intention intention, const Perception& p);
  Intention intention() const { return intention_; }
  bool can_act() const;  // idle, or in an interruptible turn
  // Outside the generator (the bout's neutral corner): when he can act, turns towards `target` on the
  // canvas and steps to it until within `arrive_m`, then turns to face `look_at`. The action begun.
  std::optional<vocabulary::ActionId> walk_to(anim::Float3 target, float arrive_m, anim::Float3 look_at);

  // Energy over dt from what the actor plays (movement drains, rest recovers); stats.
  void account(float dt);
  // What the current clip's action does (the vocabulary's kind, cached per clip).
  vocabulary::ActionKind kind() const { return kinds_[actor_.clip()]; }
  vocabulary::ActionKind kind_of_clip(int clip) const { return kinds_[clip]; }
  // Where the boxer stands on the canvas now (the root node's world position; y is its height):
  // evaluated, or (const) read from what was evaluated (Bout::evaluate_for_drawing()).
  anim::Float3 position() { return actor_.world(actor_.set().root).translation; }
  anim::Float3 evaluated_position() const { return actor_.evaluated_world(actor_.set().root).translation; }

  // Reach of each punch (max horizontal distance of the striking joint from the root), metres.
  float reach(vocabulary::ActionId punch) const;
  // Where each punch type lands, measured on its clips: the striking fist's horizontal distance from
  // the own pelvis at the impact event (the median over the type's clips), metres.
  float impact_reach(int punch_type) const { return impact_reach_[punch_type]; }
  // The hips-to-hips distance from which a punch type's glove meets the opponent's head, for the
  // opponent as last perceived (his head's stand-out, his head and our glove radii).
  float strike_distance(int punch_type) const;
  float longest_strike() const;
  const BehaviourTuning& tuning() const { return tuning_; }
  // Where the lead punches go relative to the head's gaze, radians (+ left), measured on the jab
  // clips at impact: a stance turns the head off the line of the punches, so facing means aiming.
  float aim_offset() const { return aim_offset_; }

 private:
  Boxer(anim::Actor actor, IntentionGenerator generator) : actor_(std::move(actor)), generator_(std::move(generator)) {}
  anim::Actor actor_;
  BoxerProfile profile_;
  IntentionGenerator generator_;
  Rng rng_;
  Perception perception_;
  BoxerStats stats_;
  float energy_ = 0;
  Control control_ = Control::Generator;
  Intention commanded_ = Intention::FaceOpponent, intention_ = Intention::FaceOpponent;
  std::array<float, 4> reach_{0.7f, 0.75f, 0.55f, 0.5f};  // jab, cross, hook, uppercut
  std::array<float, 4> impact_reach_{0.65f, 0.7f, 0.6f, 0.55f};
  std::array<bool, 4> has_punch_{};
  std::array<float, 4> punch_line_{};  // each type's line of punches off the jab's, radians
  float glove_radius_ = 0.07f, head_radius_ = 0.093f, opponent_head_radius_ = 0.093f;
  BehaviourTuning tuning_;
  bool opponent_orthodox_ = true;
  // Routines' helpers.
  std::optional<vocabulary::ActionId> attack(const Perception& p);
  std::optional<vocabulary::ActionId> keep_range(const Perception& p);
  std::optional<vocabulary::ActionId> face(const Perception& p, float tolerance_deg);
  vocabulary::ActionId sided(vocabulary::ActionId left, bool want_left) const;
  anim::Float3 side_of();  // his left on the canvas
  std::optional<vocabulary::ActionId> follow_up_;  // what the last routine queues after its action
  float aim_offset_ = 0;
  std::vector<vocabulary::ActionKind> kinds_;  // per clip
};

// The performer's stance in the clips: orthodox when the jabs strike with the left fist.
bool performer_orthodox(const anim::AnimationSet& set);
// Where his lead punches go off his head's gaze in the clips (unmirrored), radians + left: the mean
// over the jab clips of the angle from the gaze at the clip's start to the fist at impact.
float measure_aim_offset(const anim::AnimationSet& set, vocabulary::ActionId punch = vocabulary::ActionId::Jab);

// The punch types of the stats arrays, in the vocabulary's order (jab, cross, hook, uppercut);
// punch_index() is -1 for any other action.
inline constexpr vocabulary::ActionId kPunches[4] = {vocabulary::ActionId::Jab, vocabulary::ActionId::Cross,
                                                     vocabulary::ActionId::Hook, vocabulary::ActionId::Uppercut};
int punch_index(std::optional<vocabulary::ActionId> action);

}  // namespace ringside::behaviour
