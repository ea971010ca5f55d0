// Keyboard control of one corner (paper 3): keys for direct actions and keys for the seven
// intentions, through the behaviour module's control interface, so the user obeys the boxers' rules
// (actions play to completion, only turns are interrupted on the 0.1 s grid; a key pressed while an
// action plays is queued, a third is reported). Key codes are GLFW's (letters and digits are their
// upper-case ASCII codes, space 32), so a window's key callback passes them straight through and
// tests press them without a window.
#pragma once

#include <string_view>
#include <optional>
#include <vector>

#include "ringside/behaviour/boxer.hpp"

namespace ringside::viewer {

struct KeyBinding {
  int key = 0;
  bool shift = false;
  std::optional<vocabulary::ActionId> action;  // a direct action, or
  behaviour::Intention intention{};           // an intention (when there is no action)
  std::string_view help;
};

// W/S step forward/back, A/D step left/right, Q/E small turns left/right (with Shift: large),
// J jab, K cross, L hook, U uppercut, Space block; 1..7 the intentions in the paper's order.
const std::vector<KeyBinding>& default_bindings();

struct KeyResult {
  bool handled = false;
  bool intention = false;                        // an intention key (the corner switched to intentions)
  std::optional<vocabulary::ActionId> action;    // the action performed (left/right resolved for the stance)
  std::optional<anim::PerformResult> perform;    // what performing it did; none when it failed:
  std::optional<Error> error;                    // the repertoire has no Actionset for it (nor a fallback)
};

// Applies one key press to `boxer`: an action key puts the corner on direct actions and performs
// the action (resolving left/right for a mirrored stance); an intention key puts it on intentions.
KeyResult press_key(behaviour::Boxer& boxer, int key, bool shift, const std::vector<KeyBinding>& bindings = default_bindings());

}  // namespace ringside::viewer
