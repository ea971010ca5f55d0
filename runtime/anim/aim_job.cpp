#include "ringside/anim/aim_job.hpp"

#include <algorithm>
#include <cmath>

#include "ringside/anim/foot_lock.hpp"
#include "ringside/anim/foot_lock_job.hpp"

namespace ringside::anim {

namespace {
float smoothstep(float u) {
  u = std::clamp(u, 0.0f, 1.0f);
  return u * u * (3 - 2 * u);
}
bool finite_non_negative(float x) { return x >= 0 && std::isfinite(x); }
// The solver's least elbow bend (solve_two_bone's default), so the reach reported is the one it reaches.
constexpr float kMinBend = 0.01f;
}  // namespace

Status AimOptions::validate() const {
  if (!finite_non_negative(hold_s) || !finite_non_negative(release_s))
    return Error::usage("aim: hold_s and release_s must be finite and not negative");
  if (!(trunk_share >= 0 && trunk_share <= 1)) return Error::usage("aim: trunk_share must lie in 0 .. 1");
  if (!(max_trunk_yaw >= 0 && max_trunk_yaw <= 1.5707964f)) return Error::usage("aim: max_trunk_yaw must lie in 0 .. pi/2");
  return {};
}

float aim_weight(float t, float from, float impact, float hold_s, float release_s) {
  if (t <= from) return 0;
  if (t < impact) return smoothstep((t - from) / std::max(impact - from, 1e-4f));
  const float after = t - impact - hold_s;
  if (after <= 0) return 1;
  if (!(release_s > 0)) return 0;
  return 1 - smoothstep(after / release_s);
}

void fit_release(float impact, float duration, float& hold_s, float& release_s) {
  const float left = std::max(duration - impact, 0.0f), want = hold_s + release_s;
  if (want <= left || !(want > 0)) return;
  hold_s *= left / want;
  release_s *= left / want;
}

float trunk_yaw(Float3 pivot, Float3 unaimed_fist, Float3 target, float share, float max_yaw) {
  const float ux = unaimed_fist.x - pivot.x, uz = unaimed_fist.z - pivot.z;
  const float tx = target.x - pivot.x, tz = target.z - pivot.z;
  if (ux * ux + uz * uz < 1e-8f || tx * tx + tz * tz < 1e-8f) return 0;
  // Signed angle about +Y from u to t (yaw_rotation's sense: +Z turns towards +X).
  const float azimuth = std::atan2(uz * tx - ux * tz, ux * tx + uz * tz);
  return std::clamp(share * azimuth, -max_yaw, max_yaw);
}

float beyond_reach(Float3 shoulder, float upper_length, float fore_length, Float3 hand_target) {
  const float l1 = upper_length, l2 = fore_length;
  const float reach = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(kMinBend));
  return std::max(length(hand_target - shoulder) - reach, 0.0f);
}

Float3 elbow_pole(Float3 shoulder, Float3 elbow, Float3 wrist, float down_m) {
  const Float3 line_v = wrist - shoulder;
  const float n = length(line_v);
  if (!(n > 1e-6f)) return {};
  const Float3 line = line_v * (1 / n);
  const Float3 ab = elbow - shoulder;
  const Float3 bend = ab - line * dot(ab, line);
  const Float3 down{0, -1, 0};
  return bend + (down - line * dot(down, line)) * down_m;
}

bool aim_arm(const ArmFrame& f, Float3 correction, float yaw_full, float weight, AimSolution& out) {
  const Quat turn = yaw_rotation(weight * yaw_full);
  const Float3 pivot = f.trunk.translation;
  const auto turned = [&](const Transform& t) { return Transform{pivot + rotate(turn, t.translation - pivot), turn * t.rotation}; };
  const Transform parent = turned(f.arm_parent), upper = turned(f.upper), fore = turned(f.fore), hand = turned(f.hand);
  const Float3 fist = pivot + rotate(turn, f.fist - pivot);
  // Where the fist should be now, and so the hand (which keeps its turned rotation).
  const Float3 move = f.fist + correction * weight - fist;
  // The elbow drops more as the aim comes in, never at weight 0 (which must leave the pose alone).
  const Float3 pole = elbow_pole(upper.translation, fore.translation, hand.translation, 0.03f * weight);
  AimSolution s;
  s.trunk = normalize(conjugate(f.trunk_parent_rotation) * turn * f.trunk.rotation);
  if (!solve_limb(upper, fore, hand, parent.rotation, hand.translation + move, pole, s.arm, &s.reached)) return false;
  out = s;
  return true;
}

}  // namespace ringside::anim
