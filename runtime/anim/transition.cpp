#include "ringside/anim/transition.hpp"

#include <algorithm>
#include <cmath>

namespace ringside::anim {

namespace {

// Rotation offset as axis and angle (angle >= 0, the short way).
void axis_angle(Quat q, Float3& axis, float& angle) {
  if (q.w < 0) q = {-q.x, -q.y, -q.z, -q.w};
  const float s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  angle = 2 * std::atan2(s, q.w);
  axis = s > 1e-9f ? Float3{q.x / s, q.y / s, q.z / s} : Float3{1, 0, 0};
}

Quat from_axis_angle(Float3 axis, float angle) {
  const float s = std::sin(angle * 0.5f);
  return {axis.x * s, axis.y * s, axis.z * s, std::cos(angle * 0.5f)};
}

// Angular velocity (axis * rad/s) taking a to b in dt.
Float3 angular_velocity(Quat a, Quat b, float dt) {
  Float3 axis;
  float angle;
  axis_angle(b * conjugate(a), axis, angle);
  return axis * (angle / dt);
}

bool finite_positive(float v) { return v > 0 && std::isfinite(v); }

}  // namespace

// Per component, so the whole offset velocity is carried into the transition (Bollo's overshoot
// clamp works on a magnitude and would drop the velocity across the offset's axis).
void QuinticDecay::init(float x0_, float v0_, float blend) {
  x0 = x0_;
  v0 = v0_;
  t1 = blend;
  if (t1 <= 1e-6f) {
    t1 = 0;
    return;
  }
  a0 = (-8 * v0 * t1 - 20 * x0) / (t1 * t1);
  A = -(a0 * t1 * t1 + 6 * v0 * t1 + 12 * x0) / (2 * std::pow(t1, 5.0f));
  B = (3 * a0 * t1 * t1 + 16 * v0 * t1 + 30 * x0) / (2 * std::pow(t1, 4.0f));
  C = -(3 * a0 * t1 * t1 + 12 * v0 * t1 + 20 * x0) / (2 * std::pow(t1, 3.0f));
}

float QuinticDecay::at(float t) const {
  if (t >= t1) return 0;
  return (((((A * t + B) * t + C) * t + 0.5f * a0) * t + v0) * t) + x0;
}

void QuinticDecay3::init(Float3 x0, Float3 v0, float blend) {
  c[0].init(x0.x, v0.x, blend);
  c[1].init(x0.y, v0.y, blend);
  c[2].init(x0.z, v0.z, blend);
}

Transform crossfade(const Transform& from, const Transform& to, float t, float blend_s) {
  const float u = std::clamp(t / blend_s, 0.0f, 1.0f);
  const float w = u * u * (3 - 2 * u);  // smoothstep: no velocity jump where the blend begins and ends
  return {lerp(from.translation, to.translation, w), normalize(slerp(from.rotation, to.rotation, w))};
}

Status CrossfadeJob::run() const {
  if (from.size() != to.size() || out.size() != from.size())
    return Error::usage("CrossfadeJob: from, to and out differ in length");
  if (!finite_positive(blend_s) || !std::isfinite(t)) return Error::usage("CrossfadeJob: blend_s must be positive and finite, t finite");
  for (size_t i = 0; i < out.size(); ++i) out[i] = crossfade(from[i], to[i], t, blend_s);
  return {};
}

Transform inertialize(const Transform& raw, const QuinticDecay3& rotation, const QuinticDecay3* translation, float t) {
  Transform out = raw;
  const Float3 o = rotation.at(t);
  const float angle = length(o);
  if (angle > 1e-9f) out.rotation = normalize(from_axis_angle(o * (1 / angle), angle) * raw.rotation);
  if (translation) out.translation = raw.translation + translation->at(t);
  return out;
}

Status InertializeJob::run() const {
  const size_t n = from.size();
  if (before.size() != n || to.size() != n || to_next.size() != n || rotation.size() != n)
    return Error::usage("InertializeJob: from, before, to, to_next and rotation differ in length");
  if (root < 0 || static_cast<size_t>(root) >= n) return Error::usage("InertializeJob: the root is outside the pose");
  if (!translation) return Error::usage("InertializeJob: no translation output for the root");
  if (!finite_positive(dt_old) || !finite_positive(h) || !(blend_s >= 0 && std::isfinite(blend_s)))
    return Error::usage("InertializeJob: dt_old and h must be positive and finite, blend_s finite and not negative");
  for (size_t i = 0; i < n; ++i) {
    Float3 axis;
    float angle;
    axis_angle(from[i].rotation * conjugate(to[i].rotation), axis, angle);
    const Float3 w_old = angular_velocity(before[i].rotation, from[i].rotation, dt_old);
    const Float3 w_new = angular_velocity(to[i].rotation, to_next[i].rotation, h);
    rotation[i].init(axis * angle, w_old - w_new, blend_s);
  }
  const Float3 v = (from[root].translation - before[root].translation) * (1 / dt_old) -
                   (to_next[root].translation - to[root].translation) * (1 / h);
  translation->init(from[root].translation - to[root].translation, v, blend_s);
  return {};
}

}  // namespace ringside::anim
