// The behaviour's numbers as data (docs/behaviour.md, "Tuning"): the conditions' ramps, how open an
// opponent looks in each kind of action, the footwork distances and the punch choice. Defaults here
// equal annotations/tuning.xml's; the tools load that file (schema schemas/tuning.xsd) for `sim` and
// `bout` alike, so the runtime reads no XML.
#pragma once

#include <array>

#include "ringside/core/error.hpp"

namespace ringside::behaviour {

// A confidence falling linearly from 1 at `full` to 0 at `zero` (either order).
struct Ramp {
  float full = 0, zero = 1;
  float operator()(float v) const {
    const float t = (v - zero) / (full - zero);
    return t < 0 ? 0 : t > 1 ? 1 : t;
  }
};

struct BehaviourTuning {
  // Conditions (docs/behaviour.md, "Conditions").
  Ramp facing_deg{10, 40};      // |angle| from the line of punches to the opponent
  Ramp threat_m{0.6f, 1.2f};    // the incoming fist's distance to the head
  Ramp tired_fraction{0.75f, 1.25f};  // energy over the tired threshold
  Ramp ropes_m{0.1f, 0.5f};     // distance to the nearest rope beyond the body radius
  // In range: the distance beyond the boxer's longest strike distance, where a step-in still lands.
  Ramp range_beyond_m{0.05f, 0.3f};
  // Opening: how open the opponent looks by what he plays; a tired one more so.
  struct Openness {
    float reaction = 1.0f, punch_before_impact = 0.4f, punch_after_impact = 0.8f, recover = 0.8f, moving = 0.4f,
          block = 0.05f, guard = 0.35f, tired_bonus = 0.2f;
  } openness;
  // Footwork (metres of hips distance, relative to the strike distances measured on the clips).
  struct Footwork {
    float stand_off_m = 0.12f;      // a boxer not attacking stands this far outside his longest strike distance
    float band_m = 0.25f;           // ... give or take this much before he steps in or out
    float too_close = 0.85f;        // closer than this share of his longest strike he steps back: clinches are brief
    float step_in_m = 0.3f;         // a punch may begin with a step in from this far outside its distance
    float circle_share = 0.5f;      // when in his band with nothing to do, how often he circles
    float cut_off_m = 1.0f;         // an opponent this near the ropes is cut off (circled towards his escape)
  } footwork;
  // Attack: punch weights (jab, cross, hook, uppercut) as base + strength x power + style x aggression.
  // A light hitter (1 - strength) throws more jabs: jab weight x (1 + light_jab x (1 - strength)).
  struct Punches {
    std::array<float, 4> base{1.0f, 0.5f, 0.25f, 0.15f}, power{0.0f, 0.6f, 0.5f, 0.5f};
    float light_jab = 1.0f;
    float combination_share = 0.45f;  // a punch followed by a second (jab-cross, double jab, hook off the jab)
    float step_out_share = 0.6f;      // after an attack an out-fighter (1 - style) steps out this often
  } punches;
  Status validate() const;
};

}  // namespace ringside::behaviour
