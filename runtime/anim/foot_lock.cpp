#include "ringside/anim/foot_lock.hpp"

#include <algorithm>
#include <cmath>

namespace ringside::anim {

namespace {

bool finite(Float3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
Float3 unit(Float3 v) {
  const float l = length(v);
  return l > 0 ? v * (1 / l) : Float3{};
}
Quat axis_angle_quat(Float3 axis, float angle) {
  const float s = std::sin(angle * 0.5f);
  return {axis.x * s, axis.y * s, axis.z * s, std::cos(angle * 0.5f)};
}
float clamped_acos(float x) { return std::acos(std::clamp(x, -1.0f, 1.0f)); }

}  // namespace

Quat rotation_between(Float3 u, Float3 v) {
  const float d = dot(u, v);
  if (d < -0.999999f) {
    // Opposite: any perpendicular axis.
    Float3 axis = cross(Float3{1, 0, 0}, u);
    if (length(axis) < 1e-6f) axis = cross(Float3{0, 1, 0}, u);
    return axis_angle_quat(unit(axis), 3.14159265358979f);
  }
  const Float3 c = cross(u, v);
  return normalize(Quat{c.x, c.y, c.z, 1 + d});
}

Float3 knee_direction(Float3 a, Float3 b, Float3 c) {
  const Float3 line = unit(c - a);
  const Float3 ab = b - a;
  return unit(ab - line * dot(ab, line));
}

Float3 knee_pole(Float3 a, Float3 b, Float3 c, Float3 ball) {
  const Float3 line = unit(c - a), ab = b - a;
  const Float3 bend = ab - line * dot(ab, line);
  Float3 toes = ball - c;
  toes.y = 0;
  Float3 pole = bend + unit(toes) * 0.03f;
  return length(pole) > 1e-6f ? unit(pole) : knee_direction(a, b, c);
}

bool solve_two_bone(Float3 a, Float3 b, Float3 c, Float3 target, Float3 pole, TwoBoneSolution& out, float min_bend) {
  out = {};
  if (!finite(a) || !finite(b) || !finite(c) || !finite(target) || !finite(pole)) return false;
  const float l1 = length(b - a), l2 = length(c - b);
  if (!(l1 > 1e-6f) || !(l2 > 1e-6f)) return false;
  const Float3 to_target = target - a;
  const float want = length(to_target);
  if (!(want > 1e-6f)) return false;
  // The bend plane: the hip-target line and the pole (the knee's original direction).
  const Float3 dir = to_target * (1 / want);
  Float3 side = cross(dir, pole);
  if (length(side) < 1e-6f) side = cross(unit(c - a), knee_direction(a, b, c));
  if (length(side) < 1e-6f) return false;
  side = unit(side);
  const Float3 up = unit(cross(side, dir));  // in the plane, towards the pole
  // Law of cosines for the hip angle (between hip-target and thigh), the reach clamped so the knee
  // keeps at least min_bend.
  const float max_reach = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(min_bend));
  const float d = std::clamp(want, std::abs(l1 - l2) + 1e-5f, max_reach);
  out.reached = want <= max_reach && want >= std::abs(l1 - l2) + 1e-5f;
  const float hip_angle = clamped_acos((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d));
  const Float3 knee_new = a + (dir * std::cos(hip_angle) + up * std::sin(hip_angle)) * l1;
  const Float3 ankle_new = a + dir * d;
  // Hip: the thigh from its old to its new direction. Knee: then the shin the same way.
  out.hip = rotation_between(unit(b - a), unit(knee_new - a));
  const Float3 shin_after_hip = rotate(out.hip, c - b);
  out.knee = rotation_between(unit(shin_after_hip), unit(ankle_new - knee_new));
  return true;
}

void SlidingMeter::add(int foot, bool in_contact, float x, float z, float dt) {
  Foot& f = feet_[foot & 1];
  if (in_contact) {
    if (!f.in) {
      ++contacts_;
      f.travel = 0;
    } else {
      const double step = std::hypot(x - f.x, z - f.z);
      f.travel += step;
      travel_ += step;
      seconds_ += dt;
      worst_ = std::max(worst_, f.travel);
    }
    f.x = x;
    f.z = z;
  }
  f.in = in_contact;
}

void SlidingMeter::merge(const SlidingMeter& o) {
  contacts_ += o.contacts_;
  seconds_ += o.seconds_;
  travel_ += o.travel_;
  worst_ = std::max(worst_, o.worst_);
}

MotionMeter::MotionMeter(std::size_t joints, float dt) : joints_(joints), dt_(dt) {
  for (auto& h : hist_) h.resize(joints);
}

void MotionMeter::add(std::span<const Float3> p) {
  // hist_[0] newest ... hist_[3] oldest.
  std::swap(hist_[3], hist_[2]);
  std::swap(hist_[2], hist_[1]);
  std::swap(hist_[1], hist_[0]);
  std::copy_n(p.begin(), std::min(p.size(), joints_), hist_[0].begin());
  filled_ = std::min(filled_ + 1, 4);
  if (pending_ >= 0 && --pending_ < 0) pending_ = -1;
  if (filled_ < 4) {
    if (boundary_) pending_ = 1, boundary_ = false;
    return;
  }
  const double inv3 = 1.0 / (dt_ * dt_ * dt_), inv2 = 1.0 / (dt_ * dt_);
  const bool measure_pop = pending_ == 0;
  double worst = 0;
  for (std::size_t j = 0; j < joints_; ++j) {
    const Float3 d3 = hist_[0][j] - hist_[1][j] * 3 + hist_[2][j] * 3 - hist_[3][j];
    const double sq = static_cast<double>(dot(d3, d3));
    sum_sq_ += sq * inv3 * inv3;
    if (measure_pop) worst = std::max(worst, std::sqrt(sq) * inv2);
  }
  count_ += static_cast<long>(joints_);
  if (measure_pop) {
    worst_pop_ = std::max(worst_pop_, worst);
    pop_sum_ += worst;
    ++pops_;
    pending_ = -1;
  }
  if (boundary_) pending_ = 1, boundary_ = false;
}

void MotionMeter::merge(const MotionMeter& o) {
  sum_sq_ += o.sum_sq_;
  count_ += o.count_;
  worst_pop_ = std::max(worst_pop_, o.worst_pop_);
  pop_sum_ += o.pop_sum_;
  pops_ += o.pops_;
}

}  // namespace ringside::anim
