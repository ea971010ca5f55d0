#include "ringside/viewer/keyboard.hpp"

namespace ringside::viewer {

using behaviour::Intention;

const std::vector<KeyBinding>& default_bindings() {
  static const std::vector<KeyBinding> b = {
      {'W', false, "step_forward", {}, "step forward"},       {'S', false, "step_back", {}, "step back"},
      {'A', false, "step_left", {}, "step left"},             {'D', false, "step_right", {}, "step right"},
      {'Q', false, "turn_left_small", {}, "small turn left"}, {'E', false, "turn_right_small", {}, "small turn right"},
      {'Q', true, "turn_left_large", {}, "large turn left"},  {'E', true, "turn_right_large", {}, "large turn right"},
      {'J', false, "jab", {}, "jab (lead hand)"},             {'K', false, "cross", {}, "cross (rear hand)"},
      {'L', false, "hook", {}, "hook"},                       {'U', false, "uppercut", {}, "uppercut"},
      {' ', false, "block", {}, "block"},
      {'1', false, {}, Intention::FaceOpponent, "intention: face opponent"}, {'2', false, {}, Intention::Approach, "intention: approach"},
      {'3', false, {}, Intention::Recover, "intention: recover"},            {'4', false, {}, Intention::Evade, "intention: evade"},
      {'5', false, {}, Intention::Attack, "intention: attack"},              {'6', false, {}, Intention::EscapeRopes, "intention: escape ropes"},
      {'7', false, {}, Intention::Defend, "intention: defend"},
  };
  return b;
}

KeyResult press_key(behaviour::Boxer& boxer, int key, bool shift, const std::vector<KeyBinding>& bindings) {
  KeyResult r;
  for (const auto& k : bindings) {
    if (k.key != key || k.shift != shift) continue;
    r.handled = true;
    if (k.action.empty()) {
      r.intention = true;
      boxer.set_control(behaviour::Control::Intentions);
      boxer.command_intention(k.intention);
      return r;
    }
    // The user means the boxer's own left and right: a mirrored actor's "left" clips go right.
    std::string_view action = k.action;
    if (boxer.actor().options().mirror) {
      static constexpr std::pair<std::string_view, std::string_view> swap[] = {
          {"step_left", "step_right"}, {"turn_left_small", "turn_right_small"}, {"turn_left_large", "turn_right_large"}};
      for (const auto& [l, rgt] : swap) {
        if (action == l) { action = rgt; break; }
        if (action == rgt) { action = l; break; }
      }
    }
    boxer.set_control(behaviour::Control::Actions);
    r.action = action;
    r.perform = boxer.command_action(action);
    return r;
  }
  return r;
}

}  // namespace ringside::viewer
