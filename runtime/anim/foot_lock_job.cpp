#include "ringside/anim/foot_lock_job.hpp"

#include <algorithm>

#include "ringside/anim/foot_lock.hpp"

namespace ringside::anim {

void FootLockState::step(bool contact_now, Float3 ball, float dt, float release_s) {
  if (changes(contact_now)) {
    if (contact_now) {
      anchor_ = ball;
      release_t_ = -1;
    } else {
      release_t_ = 0;
      release_offset_ = {anchor_.x - ball.x, 0, anchor_.z - ball.z};
    }
  } else if (release_t_ >= 0) {
    release_t_ += dt;
    if (release_t_ >= release_s) release_t_ = -1;
  }
  contact_ = contact_now;
}

void FootLockState::replant(Float3 ball) {
  release_t_ = -1;
  if (contact_) anchor_ = ball;
}

Float3 FootLockState::correction(Float3 ball, float release_s) const {
  if (contact_) return {anchor_.x - ball.x, 0, anchor_.z - ball.z};
  if (release_t_ < 0) return {};
  const float u = std::clamp(release_t_ / std::max(release_s, 1e-4f), 0.0f, 1.0f);
  return release_offset_ * (1 - u * u * (3 - 2 * u));
}

bool solve_limb(const Transform& upper, const Transform& middle, const Transform& end, Quat parent_rotation,
                Float3 end_target, Float3 pole, std::array<Quat, 3>& local, bool* reached) {
  TwoBoneSolution sol;
  if (!solve_two_bone(upper.translation, middle.translation, end.translation, end_target, pole, sol)) return false;
  const Quat upper_w = normalize(sol.hip * upper.rotation);
  const Quat middle_w = normalize(sol.knee * sol.hip * middle.rotation);
  local[0] = normalize(conjugate(parent_rotation) * upper_w);
  local[1] = normalize(conjugate(upper_w) * middle_w);
  local[2] = normalize(conjugate(middle_w) * end.rotation);
  if (reached) *reached = sol.reached;
  return true;
}

bool lock_leg(const Transform& hip, const Transform& knee, const Transform& ankle, Quat parent_rotation, Float3 ball,
              Float3 offset, std::array<Quat, 3>& local) {
  if (length(offset) < 1e-6f) return false;
  const Float3 pole = knee_pole(hip.translation, knee.translation, ankle.translation, ball);
  // Out of reach, the leg straightens towards the anchor, which holds: the foot comes back to it
  // when the body does.
  return solve_limb(hip, knee, ankle, parent_rotation, ankle.translation + offset, pole, local);
}

}  // namespace ringside::anim
