// Aiming a punch, apart from the Actor (docs/runtime.md, "Aiming"): the weight that blends an aim in
// over a punch's extension and out after its impact, the share of the correction the trunk takes as
// yaw, and the arm IK that bends the punch's own trajectory so that the fist meets its target at the
// impact (the two-bone solver of foot_lock.hpp, through solve_limb). The Actor feeds them its
// unaimed pose (actor.hpp); a tool or test may drive them alone.
//
// Threads: plain values and pure functions.
#pragma once

#include <array>

#include "ringside/anim/math.hpp"
#include "ringside/core/error.hpp"

namespace ringside::anim {

struct AimOptions {
  float hold_s = 0.08f;           // the aim stays whole this long after the impact,
  float release_s = 0.2f;         // then blends out over this (both shortened to end with the clip)
  float trunk_share = 0.5f;       // the share of the correction's azimuth the trunk turns (0 .. 1)
  float max_trunk_yaw = 0.4363f;  // radians (25 degrees), at most pi/2
  Status validate() const;
};

// The aim's weight at clip time t: 0 until `from`, rising smoothly to 1 at `impact`, held for
// hold_s, back to 0 smoothly over release_s. Continuous with a continuous slope.
float aim_weight(float t, float from, float impact, float hold_s, float release_s);

// Hold and release shortened in proportion so that the aim is out by the clip's end.
void fit_release(float impact, float duration, float& hold_s, float& release_s);

// The trunk's yaw (radians about +Y) for an aim: `share` of the azimuth, seen from `pivot`, between
// the unaimed fist and the target, bounded by max_yaw; 0 when either is straight above the pivot.
float trunk_yaw(Float3 pivot, Float3 unaimed_fist, Float3 target, float share, float max_yaw);

// How far (m) `hand_target` lies beyond the reach of an arm at `shoulder` (0 within reach); the
// reach is the solver's (the elbow keeps its least bend).
float beyond_reach(Float3 shoulder, float upper_length, float fore_length, Float3 hand_target);

// The pole the elbow bends towards: its own bend (so an aim of weight 0 changes nothing), plus a
// little downwards by `down_m`, so that a straight arm bends with the elbow down.
Float3 elbow_pole(Float3 shoulder, Float3 elbow, Float3 wrist, float down_m);

// The unaimed world transforms an aim bends: the trunk node that yaws and its parent's world
// rotation, the arm's parent (the trunk itself or below it), upper arm, forearm and hand, and the
// fist's point, fixed in the hand's frame.
struct ArmFrame {
  Transform trunk;
  Quat trunk_parent_rotation;
  Transform arm_parent, upper, fore, hand;
  Float3 fist;
};

// Local rotations of the trunk node, upper arm, forearm and hand.
struct AimSolution {
  Quat trunk;
  std::array<Quat, 3> arm;
  bool reached = false;  // the fist is on its target (else the arm is straight towards it)
};

// The aim at `weight`: the trunk turned by weight * trunk_yaw about +Y through its joint, then the
// arm solved so that the fist is at its unaimed place plus weight * correction (the correction
// being the move from the unaimed fist at the impact to the target). The hand keeps its world
// rotation (turned with the trunk). False, `out` untouched, on a degenerate arm.
bool aim_arm(const ArmFrame& frame, Float3 correction, float trunk_yaw, float weight, AimSolution& out);

}  // namespace ringside::anim
