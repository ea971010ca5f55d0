// The small fixed vocabulary through which the behaviour system directs an actor (paper 2.1.3,
// 2.2): action names the routines request, style attributes the controller sets, and the intention
// generator's conditions and intentions. Annotations (annotations/*.xml) must use these names;
// `ringside lint` checks them against this table. It lives in core, below both the animation layer
// and the behaviour layer, so that neither depends on the other for names. How an action plays
// (the idle between actions, the turns that may be interrupted, the reactions the bout starts) is
// data in this table, read by anim::ActorPolicy::from_vocabulary(), never a name compared in code.
//
// Each enum has ONE table (its names and columns, in enum order), checked at compile time: the
// table's order matches the enum and its names are unique. Callers resolve a name to its id once
// (at load: annotations, asset clips) and work with ids from then on.
#pragma once

#include <cstdint>
#include <iterator>
#include <optional>
#include <span>
#include <string_view>

namespace ringside::vocabulary {

namespace detail {
// Entry i of `table` has the id i, and no two entries share a name.
template <class Table>
constexpr bool ids_in_order_and_names_unique(const Table& table) {
  const int n = static_cast<int>(std::size(table));
  for (int i = 0; i < n; ++i) {
    if (static_cast<int>(table[i].id) != i) return false;
    for (int j = 0; j < i; ++j)
      if (table[j].name == table[i].name) return false;
  }
  return true;
}
// The id named `name` in `table`, if any.
template <class Table>
constexpr auto find_id(const Table& table, std::string_view name) -> std::optional<decltype(table[0].id)> {
  for (const auto& e : table)
    if (e.name == name) return e.id;
  return std::nullopt;
}
}  // namespace detail

// The seven behaviour routines, one per intention (paper 2.2.3).
enum class Intention { FaceOpponent, Approach, Recover, Evade, Attack, EscapeRopes, Defend };

struct IntentionInfo {
  std::string_view name;
  Intention id;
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
static_assert(detail::ids_in_order_and_names_unique(kIntentions));

// The six conditions of the intention generator (paper 4); each returns a confidence in [0, 1].
enum class Condition : std::uint8_t { Facing, Threatened, Tired, NearRopes, InRange, Opening };

struct ConditionInfo {
  std::string_view name;
  Condition id;
  std::string_view description;
};

inline constexpr ConditionInfo kConditions[] = {
    {"facing", Condition::Facing, "the opponent is within the gaze (about 60 deg)"},
    {"threatened", Condition::Threatened, "an incoming punch is seen (striking joint within about 45 deg of the view)"},
    {"tired", Condition::Tired, "energy is low"},
    {"near_ropes", Condition::NearRopes, "the ring boundary is close behind or beside"},
    {"in_range", Condition::InRange, "the opponent is within punching distance"},
    {"opening", Condition::Opening, "the opponent is open: guard down, recovering, or off balance"},
};
static_assert(detail::ids_in_order_and_names_unique(kConditions));

// Who needs an action: a routine, or the bout itself (reactions are played by the simulation).
// A required action must have a clip; an optional one may be missing, and its routine then plays
// the fallback instead (so a repertoire without uppercuts still boxes).
// How an action plays (paper 3): Normal actions play to completion; the Idle one fills the time
// between actions; Turn actions may be interrupted on the 0.1 s grid; a Reaction is started by the
// bout itself and interrupts whatever plays.
enum class Playback : std::uint8_t { Normal, Idle, Turn, Reaction };

struct PlaybackInfo {
  std::string_view name;
  Playback id;
};
inline constexpr PlaybackInfo kPlaybacks[] = {
    {"normal", Playback::Normal}, {"idle", Playback::Idle}, {"turn", Playback::Turn}, {"reaction", Playback::Reaction}};
static_assert(detail::ids_in_order_and_names_unique(kPlaybacks));

// What an action does in a bout (the simulation and the routines read this, not names): punches
// have an impact; a block covers; steps, turns and evasions move (and drain energy as movement);
// guard and recover are rest (energy recovers).
enum class ActionKind : std::uint8_t { Guard, Block, Step, Turn, Punch, Evade, Recover, Reaction };

struct ActionKindInfo {
  std::string_view name;
  ActionKind id;
};
inline constexpr ActionKindInfo kActionKinds[] = {
    {"guard", ActionKind::Guard}, {"block", ActionKind::Block},     {"step", ActionKind::Step},
    {"turn", ActionKind::Turn},   {"punch", ActionKind::Punch},     {"evade", ActionKind::Evade},
    {"recover", ActionKind::Recover}, {"reaction", ActionKind::Reaction}};
static_assert(detail::ids_in_order_and_names_unique(kActionKinds));

// The actions, in kActions order: what the Actor, the routines and the bout pass around (an action
// name is resolved to its id once, when clips and annotations load).
enum class ActionId : std::uint8_t {
  Guard, Block, StepForward, StepBack, StepLeft, StepRight, TurnLeftSmall, TurnLeftLarge, TurnRightSmall,
  TurnRightLarge, Jab, Cross, Hook, Uppercut, Evade, Recover, HitReaction, Fall, GetUp,
};

struct ActionInfo {
  std::string_view name;
  ActionId id;
  std::string_view needed_by;  // intention name, or "bout"
  bool required;
  std::string_view fallback;   // optional actions: what is played instead
  std::string_view description;
  Playback playback = Playback::Normal;
  ActionKind kind = ActionKind::Guard;
  ActionId mirror;             // the action that moves the other way (left <-> right), else itself
};

inline constexpr ActionInfo kActions[] = {
    {"guard", ActionId::Guard, "defend", true, "", "stand in guard; the idle between actions", Playback::Idle, ActionKind::Guard, ActionId::Guard},
    {"block", ActionId::Block, "defend", true, "", "gloves up, elbows in: cover up against a punch", Playback::Normal, ActionKind::Block, ActionId::Block},
    {"step_forward", ActionId::StepForward, "approach", true, "", "one step towards the opponent", Playback::Normal, ActionKind::Step, ActionId::StepForward},
    {"step_back", ActionId::StepBack, "evade", true, "", "one step away", Playback::Normal, ActionKind::Step, ActionId::StepBack},
    {"step_left", ActionId::StepLeft, "escape_ropes", true, "", "one sidestep to the boxer's left", Playback::Normal, ActionKind::Step, ActionId::StepRight},
    {"step_right", ActionId::StepRight, "escape_ropes", true, "", "one sidestep to the boxer's right", Playback::Normal, ActionKind::Step, ActionId::StepLeft},
    {"turn_left_small", ActionId::TurnLeftSmall, "face_opponent", true, "", "a small turning step to the left", Playback::Turn, ActionKind::Turn, ActionId::TurnRightSmall},
    {"turn_left_large", ActionId::TurnLeftLarge, "face_opponent", true, "", "a large turning step to the left", Playback::Turn, ActionKind::Turn, ActionId::TurnRightLarge},
    {"turn_right_small", ActionId::TurnRightSmall, "face_opponent", true, "", "a small turning step to the right", Playback::Turn, ActionKind::Turn, ActionId::TurnLeftSmall},
    {"turn_right_large", ActionId::TurnRightLarge, "face_opponent", true, "", "a large turning step to the right", Playback::Turn, ActionKind::Turn, ActionId::TurnLeftLarge},
    {"jab", ActionId::Jab, "attack", true, "", "lead-hand straight punch", Playback::Normal, ActionKind::Punch, ActionId::Jab},
    {"cross", ActionId::Cross, "attack", true, "", "rear-hand straight punch", Playback::Normal, ActionKind::Punch, ActionId::Cross},
    {"hook", ActionId::Hook, "attack", false, "cross", "curved punch from the side, arm bent", Playback::Normal, ActionKind::Punch, ActionId::Hook},
    {"uppercut", ActionId::Uppercut, "attack", false, "cross", "rising punch from below", Playback::Normal, ActionKind::Punch, ActionId::Uppercut},
    {"evade", ActionId::Evade, "evade", false, "step_back", "slip or duck under a punch without stepping", Playback::Normal, ActionKind::Evade, ActionId::Evade},
    {"recover", ActionId::Recover, "recover", false, "guard", "catch breath, guard relaxed", Playback::Normal, ActionKind::Recover, ActionId::Recover},
    {"hit_reaction", ActionId::HitReaction, "bout", true, "", "recoil from a landed punch", Playback::Reaction, ActionKind::Reaction, ActionId::HitReaction},
    {"fall", ActionId::Fall, "bout", true, "", "go down to the canvas", Playback::Reaction, ActionKind::Reaction, ActionId::Fall},
    {"get_up", ActionId::GetUp, "bout", true, "", "rise from the canvas", Playback::Reaction, ActionKind::Reaction, ActionId::GetUp},
};

inline constexpr int kActionCount = static_cast<int>(std::size(kActions));
static_assert(detail::ids_in_order_and_names_unique(kActions));

constexpr bool fallbacks_and_mirrors_are_actions() {
  for (const auto& a : kActions) {
    if (!a.fallback.empty() && !detail::find_id(kActions, a.fallback)) return false;
    if (kActions[static_cast<int>(a.mirror)].mirror != a.id) return false;  // a pairing
  }
  return true;
}
static_assert(fallbacks_and_mirrors_are_actions());

constexpr const ActionInfo& action_info(ActionId id) { return kActions[static_cast<int>(id)]; }
constexpr std::string_view action_name(ActionId id) { return action_info(id).name; }
constexpr std::optional<ActionId> action_id(std::string_view name) { return detail::find_id(kActions, name); }
// What an optional action's routine plays when the repertoire lacks it.
constexpr std::optional<ActionId> fallback_of(ActionId id) { return action_id(action_info(id).fallback); }

// Style attributes (paper 2.1.3, 2.2.1). Weights in the repertoire come from measured features
// (docs/annotations.md); a clip's missing attributes weigh zero.
enum class Attribute : std::uint8_t { Skilled, Amateur, Offensive, Defensive, Energetic, Tired, Powerful };

struct AttributeInfo {
  std::string_view name;
  Attribute id;
};
inline constexpr AttributeInfo kAttributes[] = {
    {"skilled", Attribute::Skilled},     {"amateur", Attribute::Amateur}, {"offensive", Attribute::Offensive},
    {"defensive", Attribute::Defensive}, {"energetic", Attribute::Energetic}, {"tired", Attribute::Tired},
    {"powerful", Attribute::Powerful},
};
static_assert(detail::ids_in_order_and_names_unique(kAttributes));

inline constexpr int attribute_count() { return static_cast<int>(std::size(kAttributes)); }
constexpr int attribute_index(std::string_view n) {
  const auto id = detail::find_id(kAttributes, n);
  return id ? static_cast<int>(*id) : -1;
}
constexpr const ActionInfo* find_action(std::string_view n) {
  const auto id = action_id(n);
  return id ? &action_info(*id) : nullptr;
}

constexpr bool is_action(std::string_view n) { return action_id(n).has_value(); }
constexpr bool is_attribute(std::string_view n) { return detail::find_id(kAttributes, n).has_value(); }
constexpr bool is_condition(std::string_view n) { return detail::find_id(kConditions, n).has_value(); }
constexpr std::optional<Condition> condition_id(std::string_view n) { return detail::find_id(kConditions, n); }
constexpr std::optional<Intention> intention_id(std::string_view n) { return detail::find_id(kIntentions, n); }
constexpr bool is_intention(std::string_view n) { return detail::find_id(kIntentions, n).has_value(); }

}  // namespace ringside::vocabulary
