// The bout (paper 3, appendix A): a square ring with ropes and two reactive boxers stepped with a
// fixed dt, everything seeded. Boxers never overlap (body radius) and never leave the ropes: each
// step's overshoot is corrected on the actors' placements. Punches land when the striking glove
// reaches the opponent's head or body volumes inside the clip's impact window, are blocked by a
// block facing them, or miss (an evading opponent counted as the cause). A landed punch drains the
// target's energy by punch type x the attacker's strength, plays hit_reaction and boosts the
// attacker's energy; at zero energy, or a heavy blow when tired, the target falls and a count runs:
// up in time with enough energy, else a KO. Rounds, rest with recovery, a decision on points.
// docs/behaviour.md gives every rule and number. No GL, no pipeline: headless and fast.
// Threads: bouts on separate threads may share one AnimationSet. step() and the other non-const
// methods need the bout to themselves; const methods write nothing, so several threads may read one
// bout through const at once (after evaluate_for_drawing() for the poses; docs/runtime.md, "Threads").
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "ringside/anim/foot_lock.hpp"
#include "ringside/behaviour/boxer.hpp"
#include "ringside/sim/body_capsules.hpp"

namespace ringside::sim {

using behaviour::Boxer;
using behaviour::BoxerProfile;

// The bout's rules and physics as data (docs/behaviour.md, "Tuning"; annotations/tuning.xml, loaded by
// the tools for `sim` and `bout` alike).
struct BoutRules {
  float decision_period_s = 0.1f;  // a boxer that can act re-decides at most this often (reaction time)
  float impact_window_s = 0.06f;   // either side of the clip's impact event
  // A landed punch: energy it drains by type (jab, cross, hook, uppercut), times the attacker's
  // strength factor (0.5 + strength) and the head factor; the points it scores.
  std::array<float, 4> damage{1, 2, 2.3f, 2.6f};
  float head_factor = 1.25f;
  float energy_per_damage = 0.5f;  // how much of the damage also drains the target's energy
  std::array<float, 4> points{1, 2, 2, 3};
  float knockdown_points = 5;
  // Knockdowns: the chance a landed punch to the head drops the target, by type, times the strength
  // factor, times (1 + hurt_gain x hurt / max energy) where hurt is the damage he has taken (a rest
  // heals hurt_rest_healing of it), x body_factor to the body, x tired_factor when he is tired.
  std::array<float, 4> knockdown_chance{0.001f, 0.004f, 0.006f, 0.007f};
  float hurt_gain = 1.5f, hurt_rest_healing = 0.3f, body_factor = 0.35f, tired_factor = 1.5f;
  // The count: a boxer who beats it rises at a count drawn in [rise_min_s, rise_max_s]; he stays down
  // (counted out) with chance counted_out_base + counted_out_per_knockdown x (his earlier knockdowns)
  // + counted_out_hurt x hurt / max energy.
  float count_s = 10, rise_min_s = 3, rise_max_s = 8;
  float counted_out_base = 0.05f, counted_out_per_knockdown = 0.2f, counted_out_hurt = 0.3f;
  float down_recovery = 0.5f;      // on the canvas energy recovers at this fraction of the rest rate
  int knockdowns_stop = 3;         // this many knockdowns in one round stop the bout (TKO); 0: no such rule
  float heavy_reaction_damage = 2.8f; // a landed punch at least this strong plays the hit reaction whole
  float block_cone_deg = 60;       // a block stops punches coming from within this of its gaze
  // Aiming: a punch goes to the head with head_share of its type, else to the body, and is on target
  // with accuracy (by type) x (1 - skill_spread/2 + skill_spread x the attacker's skill) x
  // (1 - defence x the defender's skill); off target it passes beside (miss_clearance_m outside).
  std::array<float, 4> head_share{0.8f, 0.7f, 0.6f, 0.55f};
  std::array<float, 4> accuracy{0.46f, 0.62f, 0.6f, 0.58f};
  float skill_spread = 0.4f, defence = 0.35f, miss_clearance_m = 0.04f;
  float contact_tolerance_m = 0.015f;  // a glove this near a surface touches it
  float contact_period_s = 0.03f;     // body contact and the ropes are resolved this often (30 Hz)
  float neutral_corner_inset_m = 0.7f;
  Status validate() const;
};

struct BoutConfig {
  behaviour::RingGeometry ring;
  float dt = 0.01f;              // fixed step, seconds
  int rounds = 3;
  float round_s = 180, rest_s = 60;
  BoutRules rules;
  behaviour::BehaviourTuning tuning;
  bool learn = false;
  bool recover_punishment = true;  // punish choosing recover while not tired (paper 3)
  std::uint64_t seed = 1;
  bool keep_log = false;           // record every event (BoutEvent) for --log
  bool foot_locking = true;        // the Actor's runtime foot locking (anim::ActorOptions::foot_locking)
  bool measure_motion = false;     // foot sliding, jitter and transition pops per boxer (BoutResult::motion)
};

// What measure_motion records per boxer (docs/clean.md, "Metrics"), sampled every step.
struct MotionStats {
  int contacts = 0;                // foot contacts begun
  double contact_s = 0, sliding_m = 0, worst_contact_cm = 0;
  double jitter = 0;               // RMS third derivative of joint positions, m/s^3
  double worst_pop = 0, mean_pop = 0;  // acceleration jump across clip starts, m/s^2
  int clip_starts = 0;
  double cm_per_contact() const { return contacts ? sliding_m * 100 / contacts : 0; }
  double cm_per_second() const { return contact_s > 0 ? sliding_m * 100 / contact_s : 0; }
};

enum class PunchOutcome : std::uint8_t { LandedHead, LandedBody, Blocked, Missed, Evaded };
// TKO: BoutRules::knockdowns_stop knockdowns in one round.
enum class Method : std::uint8_t { KO, Decision, Draw, TKO };

struct BoutEvent {
  // Throw: a punch started (its outcome follows as a Punch event, unless the clip is cut short).
  enum class Type : std::uint8_t { Intention, Action, Punch, Knockdown, GetUp, KO, Round, Throw } type = Type::Action;
  double time = 0;   // bout clock, seconds of fighting
  int boxer = 0;     // 0 red, 1 blue
  int intention = -1;
  int clip = -1;
  int punch = -1;    // punch type for Punch events
  PunchOutcome outcome = PunchOutcome::Missed;
  float damage = 0;
};

struct BoutResult {
  int winner = -1;                 // 0 red, 1 blue, -1 draw
  Method method = Method::Draw;
  double time = 0;                 // seconds fought
  int rounds = 0;                  // rounds started
  std::array<double, 2> points{};
  std::array<behaviour::BoxerStats, 2> stats{};
  std::array<std::array<float, behaviour::kConditionCount>, 2> adjustments{};
  std::array<float, 2> final_energy{};
  std::array<MotionStats, 2> motion{};  // with BoutConfig::measure_motion
};

class Bout {
 public:
  // Red and blue, each over his own performer's set (sets[0] red, sets[1] blue; they may be one set,
  // or two skeletons: perception and contact read each boxer's own body).
  static Result<Bout> create(std::array<std::shared_ptr<const anim::AnimationSet>, 2> sets, const BoxerProfile& red,
                             const BoxerProfile& blue, const behaviour::IntentionTree& tree, const BoutConfig& config);
  // Red and blue over one shared set.
  static Result<Bout> create(std::shared_ptr<const anim::AnimationSet> set, const BoxerProfile& red, const BoxerProfile& blue,
                             const behaviour::IntentionTree& tree, const BoutConfig& config);

  void step();                 // one fixed dt (during rests: the rest as one step)
  bool finished() const { return finished_; }
  BoutResult run();            // steps to the end
  BoutResult result() const;

  Boxer& boxer(int i) { return boxers_[i]; }
  const Boxer& boxer(int i) const { return boxers_[i]; }
  const BoutConfig& config() const { return config_; }
  double clock() const { return clock_; }      // seconds fought
  int round() const { return round_; }          // 1-based
  float round_time() const { return round_time_; }
  bool down(int i) const { return down_[i]; }
  float hurt(int i) const { return hurt_[i]; }  // damage taken (a rest heals part of it)
  // Boxer i is on the ropes: his root within `ring.on_ropes` of a rope (beyond his body radius).
  bool on_ropes(int i);
  // Evaluates both boxers' whole pose (model matrices), so that what draws a frame reads it through
  // const: Actor::evaluated_model(), evaluated_world(), Boxer::evaluated_position(). Call it after
  // the last step() and before drawing.
  void evaluate_for_drawing();
  const std::vector<BoutEvent>& log() const { return log_; }
  // The last step's events (for meters, tests and the viewer): every type, with or without keep_log
  // (Intention and Action events only with keep_log).
  const std::vector<BoutEvent>& step_events() const { return step_events_; }

 private:
  struct Punch {
    int clip = -1;
    int type = -1;
    int striker = -1;
    float impact = 0;
    bool resolved = true;
    bool evaded = false;
    bool head = true, on_target = true, landed = false;
    float side = 1;  // which side an off-target punch passes
    int aims = 0;
  };
  Bout() = default;
  void start_round();
  void track_punch(int i);
  void aim_punch(int attacker);  // the glove to its target (or beside it) for the impact
  void resolve_punch(int attacker);
  void land(int attacker, int type, bool head);
  void knock_down(int i);
  void react(int i, vocabulary::ActionId reaction);  // interrupts boxer i with a reaction
  void keep_apart();
  void place_capsules(int i);
  void to_neutral_corner(int i);  // while the other is down
  void count(int i);              // the count over a downed boxer
  void emit(BoutEvent e);
  void finish(int winner, Method m);

  BoutConfig config_;
  std::vector<Boxer> boxers_;  // red, blue
  std::array<Punch, 2> punch_{};
  std::array<std::uint32_t, 2> last_start_{0, 0};  // Actor::clip_starts() when last seen
  std::array<float, 2> since_decision_{1e9f, 1e9f};
  std::array<bool, 2> down_{false, false}, stays_down_{false, false};
  std::array<float, 2> count_{0, 0}, rise_at_{0, 0}, hurt_{0, 0};
  std::array<int, 2> round_knockdowns_{0, 0};
  Rng rng_;
  std::array<BodyCapsules, 2> bodies_, whole_;  // what pushes (heads, torsos, legs); every capsule (the ropes)
  std::array<std::vector<WorldCapsule>, 2> capsules_, whole_capsules_;
  std::array<bool, 2> capsules_placed_{false, false};
  std::array<float, 2> extent_{1, 1};  // each body's reach on the canvas from his root, when last placed
  float since_contact_ = 0;
  std::array<double, 2> points_{0, 0};
  double clock_ = 0;
  float round_time_ = 0;
  int round_ = 0;
  bool finished_ = false;
  int winner_ = -1;
  Method method_ = Method::Draw;
  std::vector<BoutEvent> log_, step_events_;
  // measure_motion
  std::array<anim::SlidingMeter, 2> sliding_{};
  std::vector<anim::MotionMeter> motion_;
  std::array<std::uint32_t, 2> motion_starts_{0, 0};
  std::vector<anim::Float3> positions_;
  void measure(int i);
};

}  // namespace ringside::sim
