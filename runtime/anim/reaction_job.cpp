#include "ringside/anim/reaction_job.hpp"

#include <algorithm>
#include <cmath>

namespace ringside::anim {

namespace {
float smoothstep(float u) {
  u = std::clamp(u, 0.0f, 1.0f);
  return u * u * (3 - 2 * u);
}
float smootherstep(float u) {
  u = std::clamp(u, 0.0f, 1.0f);
  return u * u * u * (u * (6 * u - 15) + 10);
}
bool positive(float x) { return x > 0 && std::isfinite(x); }
bool share(float x) { return x >= 0 && x <= 1; }
Float3 normalized(Float3 v) {
  const float n = length(v);
  return n > 1e-8f ? v * (1 / n) : Float3{};
}
}  // namespace

Status ReactionTuning::validate() const {
  for (float s : {flinch_rise_s, flinch_decay_s, slip_rise_s, slip_hold_s, slip_release_s, guard_rise_s, guard_hold_s,
                  guard_release_s})
    if (!positive(s)) return Error::usage("reactions: every rise, hold and release time must be finite and positive");
  if (!(head_max_rad >= 0 && head_max_rad <= 1.5707964f) || !(spine_max_rad >= 0 && spine_max_rad <= 1.5707964f))
    return Error::usage("reactions: head_max_rad and spine_max_rad must lie in 0 .. pi/2");
  if (!share(head_neck_share) || !share(hook_twist) || !share(body_away) || !share(slip_neck_share) || !share(slip_yaw))
    return Error::usage("reactions: head_neck_share, hook_twist, body_away, slip_neck_share and slip_yaw must lie in 0 .. 1");
  if (!(stack_limit >= 1 && stack_limit <= 3)) return Error::usage("reactions: stack_limit must lie in 1 .. 3");
  if (!(slip_max_m >= 0 && slip_max_m <= 0.3f)) return Error::usage("reactions: slip_max_m must lie in 0 .. 0.3");
  return {};
}

float flinch_envelope(float age, float rise_s, float decay_s) {
  if (!(age > 0)) return 0;
  if (age < rise_s) return smoothstep(age / rise_s);
  const float u = (age - rise_s) / decay_s;
  return u >= 1 ? 0.0f : 1 - smootherstep(u);
}

Float3 flinch_axis(Float3 blow, FlinchPart part, Float3 up, Float3 forward, const ReactionTuning& t) {
  const Float3 d = normalized(blow);
  if (length(d) == 0) return {};
  const Float3 u = normalized(up);
  const Float3 f = normalized(forward - u * dot(forward, u));
  const Float3 across = d - u * dot(d, u);           // the blow as it crosses the part
  const Float3 lateral = across - f * dot(across, f);  // its sideways part
  if (part == FlinchPart::Head) {
    // The head tips the way the blow travels: a rising blow (an uppercut) tips it back.
    Float3 m = across + f * -std::max(dot(d, u), 0.0f);
    if (length(m) < 1e-4f) m = f * -1.0f;
    m = normalized(m);
    const Float3 tilt = cross(u, m);
    // The face turns the way a sideways blow travels (forward towards the blow's lateral part).
    const Float3 twist = cross(f, m - f * dot(m, f)) * t.hook_twist;
    return normalized(tilt + twist);
  }
  // The upper body forward over the blow, and a little away from a sideways one.
  return normalized(cross(u, normalized(f + lateral * t.body_away)));
}

Quat rotation_of(Float3 r) {
  const float angle = length(r);
  if (!(angle > 1e-9f)) return {};
  const float s = std::sin(angle * 0.5f) / angle;
  return {r.x * s, r.y * s, r.z * s, std::cos(angle * 0.5f)};
}

void CriticalSpring::step(Float3 target, float omega, float dt) {
  if (!(dt > 0)) return;
  // x(t) = target + (y0 + (v0 + omega y0) t) e^(-omega t), y0 = x0 - target: exact.
  const Float3 y0 = x - target;
  const Float3 c = v + y0 * omega;
  const float e = std::exp(-omega * dt);
  x = target + (y0 + c * dt) * e;
  v = (v - c * (omega * dt)) * e;
}

bool CriticalSpring::settled(Float3 target, float eps) const { return length(x - target) < eps && length(v) < eps; }

float spring_omega(float seconds) { return 4.74f / seconds; }  // 1 - (1 + w t) e^(-w t) = 0.95 at w t = 4.74

void FlinchStack::add(Float3 rotation, FlinchPart part) {
  int slot = count_;
  if (count_ == kMax) {
    // Replace the one that contributes least now.
    float least = 1e30f;
    for (int i = 0; i < kMax; ++i) {
      const float w = flinch_envelope(entries_[i].age, rise_s_, decay_s_) * length(entries_[i].rotation);
      if (w < least) least = w, slot = i;
    }
  } else {
    ++count_;
  }
  entries_[slot] = Entry{rotation, part, 0};
}

void FlinchStack::step(float dt, float rise_s, float decay_s) {
  rise_s_ = rise_s, decay_s_ = decay_s;
  int kept = 0;
  for (int i = 0; i < count_; ++i) {
    Entry e = entries_[i];
    e.age += dt;
    if (e.age < rise_s + decay_s) entries_[kept++] = e;
  }
  count_ = kept;
}

Float3 FlinchStack::total(FlinchPart part, float rise_s, float decay_s, float limit) const {
  Float3 sum;
  for (int i = 0; i < count_; ++i)
    if (entries_[i].part == part) sum = sum + entries_[i].rotation * flinch_envelope(entries_[i].age, rise_s, decay_s);
  const float n = length(sum);
  return n > limit ? sum * (limit / n) : sum;
}

}  // namespace ringside::anim
