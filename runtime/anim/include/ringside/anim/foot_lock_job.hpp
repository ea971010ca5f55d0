// Runtime foot locking, apart from the Actor (docs/clean.md): the lock state machine of one foot
// (engage where the contact begins, hold the ball there while it lasts, release by blending the
// last correction out over release_s) and the leg IK that holds it (the two-bone solver of
// foot_lock.hpp on hip-knee-ankle, turned into the three nodes' local rotations). The Actor feeds
// them its unlocked pose (actor.hpp); a tool or test may drive them alone.
//
// Threads: plain values and a pure function: one lock per foot, owned by its user.
#pragma once

#include <array>

#include "ringside/anim/math.hpp"

namespace ringside::anim {

class FootLockState {
 public:
  bool planted() const { return contact_; }
  bool releasing() const { return release_t_ >= 0; }
  Float3 anchor() const { return anchor_; }
  // Whether a step whose contact is `contact_now` engages or releases the lock: the caller then
  // passes the unlocked ball (where the clip puts it) to step().
  bool changes(bool contact_now) const { return contact_now != contact_; }
  // One step of dt seconds: engages at `ball` when a contact begins, starts the release (the
  // correction at `ball` blended out over release_s) when it ends, else advances a release.
  // `ball` is read only when changes(contact_now).
  void step(bool contact_now, Float3 ball, float dt, float release_s);
  // Plants again where the ball now is (the actor was placed elsewhere); a release stops.
  void replant(Float3 ball);
  void stop_release() { release_t_ = -1; }
  // Where the ball must move on the canvas now (X/Z; y 0): to the anchor while planted, the
  // release's blended correction while releasing, else nothing.
  Float3 correction(Float3 ball, float release_s) const;

 private:
  bool contact_ = false;
  Float3 anchor_;          // where the ball is held while planted
  Float3 release_offset_;  // the correction when the contact ended, blended out
  float release_t_ = -1;   // seconds since the contact ended (< 0: not releasing)
};

// The two-bone IK of a limb as local rotations (legs here, arms in aim_job.hpp): from the world
// transforms of the limb's three nodes (hip-knee-ankle, shoulder-elbow-wrist), the world rotation
// of the first one's parent, where the third should be and the pole its middle joint bends towards,
// the three nodes' local rotations; the third keeps its world rotation. `reached`: the target was
// within reach (else the limb straightens towards it). False, `local` untouched, on degenerate input.
bool solve_limb(const Transform& upper, const Transform& middle, const Transform& end, Quat parent_rotation,
                Float3 end_target, Float3 pole, std::array<Quat, 3>& local, bool* reached = nullptr);

// The IK that moves a leg's ball by `offset` (the lock's correction): from the unlocked world
// transforms of hip, knee and ankle, the world rotation of the hip's parent and the unlocked ball,
// the local rotations of hip, knee and ankle (in that order). False, `local` untouched, when the
// offset is negligible (under 1e-6 m) or the solver finds the leg degenerate.
bool lock_leg(const Transform& hip, const Transform& knee, const Transform& ankle, Quat parent_rotation, Float3 ball,
              Float3 offset, std::array<Quat, 3>& local);

}  // namespace ringside::anim
