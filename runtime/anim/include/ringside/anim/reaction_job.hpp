// Procedural reaction layers, apart from the Actor (docs/runtime.md, "Reactions and guards"): the
// flinch of a light hit (the head snapped away from the blow, or the spine folded round it), the
// slip that moves the head off a punch's line, and the guard that moves the gloves into its path.
// Here are their tuning, their curves and state (time-based, fixed-size: nothing allocates) and the
// rotation a blow asks for; the Actor applies them as additive rotations on its trunk chain and as
// the two-bone IK of solve_limb on the arms (actor.hpp). A tool or test may drive them alone.
//
// Threads: plain values and pure functions.
#pragma once

#include <array>
#include <cstdint>

#include "ringside/anim/math.hpp"
#include "ringside/core/error.hpp"

namespace ringside::anim {

enum class FlinchPart : std::uint8_t { Head, Body };

struct ReactionTuning {
  // Flinch: the largest angle at strength 1, a fast rise and a smooth decay back to nothing.
  float head_max_rad = 0.4363f;   // 25 degrees, the head's whole turn (neck and spine together)
  float spine_max_rad = 0.3491f;  // 20 degrees, the fold of the spine
  float flinch_rise_s = 0.06f;
  float flinch_decay_s = 0.3f;
  float head_neck_share = 0.75f;  // of a head snap, what the neck and head take (the spine the rest)
  float hook_twist = 0.5f;        // a sideways blow also turns the face away, this much of the tilt
  float body_away = 0.3f;         // a body fold also bends away from a sideways blow, this much
  float stack_limit = 1.5f;       // flinches during one add, bounded to this many times the maximum
  // Slip: the head centre moved off the punch's line by up to slip_max_m, reached in about
  // slip_rise_s, held slip_hold_s after the last request, gone in about slip_release_s.
  float slip_max_m = 0.15f;
  float slip_rise_s = 0.08f;
  float slip_hold_s = 0.1f;
  float slip_release_s = 0.25f;
  float slip_neck_share = 0.3f;  // of the lateral bend, what the neck and head take
  float slip_yaw = 0.25f;        // the trunk also turns, this share of the bend
  // Guard: the gloves reach their places in about guard_rise_s, held guard_hold_s after the last
  // request, back in about guard_release_s.
  float guard_rise_s = 0.08f;
  float guard_hold_s = 0.1f;
  float guard_release_s = 0.2f;
  Status validate() const;
};

// A flinch's weight `age` seconds after the blow: 0 at the blow, rising by smoothstep to 1 at
// rise_s, back to exactly 0 by the quintic smootherstep over decay_s. Continuous with a continuous
// slope (flat at the blow, the peak and the end).
float flinch_envelope(float age, float rise_s, float decay_s);

// The rotation (a rotation vector: axis times radians, in the frame `up` and `forward` are given
// in) that a blow travelling along `blow` asks of the head or the spine at strength 1, before the
// part's maximum is applied: unit length. Head: the head tips the way the blow travels (back for
// a straight shot, sideways for a hook, back for one rising from below) and a sideways blow also
// turns the face away; Body: the spine folds forward (the upper body towards `forward`) and a
// little away from a sideways blow. `up` and `forward` are the part's own, unit and roughly
// orthogonal. A zero vector when `blow` is zero.
Float3 flinch_axis(Float3 blow, FlinchPart part, Float3 up, Float3 forward, const ReactionTuning& t);

// The rotation of a rotation vector (axis times radians).
Quat rotation_of(Float3 rotation_vector);

// A critically damped spring: x follows its target without overshoot from rest; its step is exact
// for any dt (so two half steps equal one whole step), `omega` from the time it takes to settle.
struct CriticalSpring {
  Float3 x, v;
  void step(Float3 target, float omega, float dt);
  // Settled on `target` within `eps` (position, and velocity times a second).
  bool settled(Float3 target, float eps) const;
};
// The spring constant that brings a step to within 5% of its target in `seconds`.
float spring_omega(float seconds);

// The flinches under way: up to kMax at once, each a rotation vector (in the frame the caller
// chose) scaled by its envelope; a new one when all are in use replaces the one that contributes
// least now (so what pops is the smallest).
class FlinchStack {
 public:
  static constexpr int kMax = 6;
  void add(Float3 rotation, FlinchPart part);
  void step(float dt, float rise_s, float decay_s);  // ages them; those past their decay are gone
  // The sum now for `part`, bounded in length to `limit` radians.
  Float3 total(FlinchPart part, float rise_s, float decay_s, float limit) const;
  int count() const { return count_; }
  void clear() { count_ = 0; }

 private:
  struct Entry {
    Float3 rotation;
    FlinchPart part = FlinchPart::Head;
    float age = 0;
  };
  std::array<Entry, kMax> entries_{};
  int count_ = 0;
  float rise_s_ = 0.06f, decay_s_ = 0.3f;  // of the last step, for choosing what to replace
};

}  // namespace ringside::anim
