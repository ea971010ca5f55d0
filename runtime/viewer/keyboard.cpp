#include "ringside/viewer/keyboard.hpp"

namespace ringside::viewer {

using behaviour::Intention;
using vocabulary::ActionId;

const std::vector<KeyBinding>& default_bindings() {
  static const std::vector<KeyBinding> b = {
      {'W', false, ActionId::StepForward, {}, "step forward"},       {'S', false, ActionId::StepBack, {}, "step back"},
      {'A', false, ActionId::StepLeft, {}, "step left"},             {'D', false, ActionId::StepRight, {}, "step right"},
      {'Q', false, ActionId::TurnLeftSmall, {}, "small turn left"}, {'E', false, ActionId::TurnRightSmall, {}, "small turn right"},
      {'Q', true, ActionId::TurnLeftLarge, {}, "large turn left"},  {'E', true, ActionId::TurnRightLarge, {}, "large turn right"},
      {'J', false, ActionId::Jab, {}, "jab (lead hand)"},             {'K', false, ActionId::Cross, {}, "cross (rear hand)"},
      {'L', false, ActionId::Hook, {}, "hook"},                       {'U', false, ActionId::Uppercut, {}, "uppercut"},
      {' ', false, ActionId::Block, {}, "block"},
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
    if (!k.action) {
      r.intention = true;
      boxer.set_control(behaviour::Control::Intentions);
      boxer.command_intention(k.intention);
      return r;
    }
    // The user means the boxer's own left and right: a mirrored actor's "left" clips go right.
    const ActionId action = boxer.actor().options().mirror ? vocabulary::action_info(*k.action).mirror : *k.action;
    boxer.set_control(behaviour::Control::Actions);
    r.action = action;
    auto performed = boxer.command_action(action);
    if (performed) r.perform = *performed;
    else r.error = performed.error();
    return r;
  }
  return r;
}

}  // namespace ringside::viewer
