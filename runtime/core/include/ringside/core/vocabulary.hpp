// The small fixed vocabulary through which the behaviour system directs an actor (paper 2.1.3,
// 2.2): action names the routines request, style attributes the controller sets, and the intention
// generator's conditions and intentions. Annotations (annotations/*.xml) must use these names;
// `ringside lint` checks them against this table. It lives in core, below both the animation layer
// and the behaviour layer, so that neither depends on the other for names. How an action plays
// (the idle between actions, the turns that may be interrupted, the reactions the bout starts) is
// data in this table, read by anim::ActorPolicy::from_vocabulary(), never a name compared in code.
#pragma once

#include <iterator>
#include <span>
#include <string_view>

namespace ringside::vocabulary {

// The seven behaviour routines, one per intention (paper 2.2.3).
enum class Intention { FaceOpponent, Approach, Recover, Evade, Attack, EscapeRopes, Defend };

struct IntentionInfo {
  std::string_view name;
  Intention intention;
  std::string_view description;
};

inline constexpr IntentionInfo kIntentions[] = {
    {"face_opponent", Intention::FaceOpponent, "turn (small or large step left/right) to line up the opponent"},
    {"approach", Intention::Approach, "step towards the opponent"},
    {"recover", Intention::Recover, "stand off and let the head clear, regaining energy"},
    {"evade", Intention::Evade, "slip, duck or step back out of an incoming punch"},
    {"attack", Intention::Attack, "throw a punch chosen by distance and state"},
    {"escape_ropes", Intention::EscapeRopes, "sidestep or step away from the ropes"},
    {"defend", Intention::Defend, "raise the guard and block"},
};

// The six conditions of the intention generator (paper 4); each returns a confidence in [0, 1].
inline constexpr std::string_view kConditions[] = {
    "facing",      // the opponent is within the gaze (about 60 deg)
    "threatened",  // an incoming punch is seen (striking joint within about 45 deg of the view)
    "tired",       // energy is low
    "near_ropes",  // the ring boundary is close behind or beside
    "in_range",    // the opponent is within punching distance
    "opening",     // the opponent is open: guard down, recovering, or off balance
};

// Who needs an action: a routine, or the bout itself (reactions are played by the simulation).
// A required action must have a clip; an optional one may be missing, and its routine then plays
// the fallback instead (so a repertoire without uppercuts still boxes).
// How an action plays (paper 3): Normal actions play to completion; the Idle one fills the time
// between actions; Turn actions may be interrupted on the 0.1 s grid; a Reaction is started by the
// bout itself and interrupts whatever plays.
enum class Playback { Normal, Idle, Turn, Reaction };

// What an action does in a bout (the simulation and the routines read this, not names): punches
// have an impact; a block covers; steps, turns and evasions move (and drain energy as movement);
// guard and recover are rest (energy recovers).
enum class ActionKind { Guard, Block, Step, Turn, Punch, Evade, Recover, Reaction };

struct ActionInfo {
  std::string_view name;
  std::string_view needed_by;  // intention name, or "bout"
  bool required;
  std::string_view fallback;   // optional actions: what is played instead
  std::string_view description;
  Playback playback = Playback::Normal;
  ActionKind kind = ActionKind::Guard;
};

inline constexpr ActionInfo kActions[] = {
    {"guard", "defend", true, "", "stand in guard; the idle between actions", Playback::Idle, ActionKind::Guard},
    {"block", "defend", true, "", "gloves up, elbows in: cover up against a punch", Playback::Normal, ActionKind::Block},
    {"step_forward", "approach", true, "", "one step towards the opponent", Playback::Normal, ActionKind::Step},
    {"step_back", "evade", true, "", "one step away", Playback::Normal, ActionKind::Step},
    {"step_left", "escape_ropes", true, "", "one sidestep to the boxer's left", Playback::Normal, ActionKind::Step},
    {"step_right", "escape_ropes", true, "", "one sidestep to the boxer's right", Playback::Normal, ActionKind::Step},
    {"turn_left_small", "face_opponent", true, "", "a small turning step to the left", Playback::Turn, ActionKind::Turn},
    {"turn_left_large", "face_opponent", true, "", "a large turning step to the left", Playback::Turn, ActionKind::Turn},
    {"turn_right_small", "face_opponent", true, "", "a small turning step to the right", Playback::Turn, ActionKind::Turn},
    {"turn_right_large", "face_opponent", true, "", "a large turning step to the right", Playback::Turn, ActionKind::Turn},
    {"jab", "attack", true, "", "lead-hand straight punch", Playback::Normal, ActionKind::Punch},
    {"cross", "attack", true, "", "rear-hand straight punch", Playback::Normal, ActionKind::Punch},
    {"hook", "attack", false, "cross", "curved punch from the side, arm bent", Playback::Normal, ActionKind::Punch},
    {"uppercut", "attack", false, "cross", "rising punch from below", Playback::Normal, ActionKind::Punch},
    {"evade", "evade", false, "step_back", "slip or duck under a punch without stepping", Playback::Normal, ActionKind::Evade},
    {"recover", "recover", false, "guard", "catch breath, guard relaxed", Playback::Normal, ActionKind::Recover},
    {"hit_reaction", "bout", true, "", "recoil from a landed punch", Playback::Reaction, ActionKind::Reaction},
    {"fall", "bout", true, "", "go down to the canvas", Playback::Reaction, ActionKind::Reaction},
    {"get_up", "bout", true, "", "rise from the canvas", Playback::Reaction, ActionKind::Reaction},
};

// Style attributes (paper 2.1.3, 2.2.1). Weights in the repertoire come from measured features
// (docs/annotations.md); a clip's missing attributes weigh zero.
inline constexpr std::string_view kAttributes[] = {
    "skilled", "amateur", "offensive", "defensive", "energetic", "tired", "powerful",
};

inline constexpr int attribute_count() { return static_cast<int>(std::size(kAttributes)); }
inline int attribute_index(std::string_view n) {
  for (int i = 0; i < attribute_count(); ++i)
    if (kAttributes[i] == n) return i;
  return -1;
}
inline const ActionInfo* find_action(std::string_view n) {
  for (const auto& a : kActions)
    if (a.name == n) return &a;
  return nullptr;
}

inline bool is_action(std::string_view n) {
  for (const auto& a : kActions)
    if (a.name == n) return true;
  return false;
}
inline bool is_attribute(std::string_view n) {
  for (auto a : kAttributes)
    if (a == n) return true;
  return false;
}
inline bool is_condition(std::string_view n) {
  for (auto c : kConditions)
    if (c == n) return true;
  return false;
}
inline bool is_intention(std::string_view n) {
  for (const auto& i : kIntentions)
    if (i.name == n) return true;
  return false;
}

}  // namespace ringside::vocabulary
