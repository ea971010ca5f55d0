#include "ringside/viewer/broadcast_camera.hpp"

#include <algorithm>
#include <cmath>

namespace ringside::viewer {

using anim::Float3;

namespace {

constexpr float kPi = 3.14159265f;
constexpr float kDeg = kPi / 180;

float wrap(float a) { return std::remainder(a, 2 * kPi); }

Float3 heading_dir(float heading) { return {std::sin(heading), 0, std::cos(heading)}; }

// A critically damped spring: x follows goal with no overshoot, deterministic for a given dt.
void damp(float& x, float& v, float goal, float omega, float dt) {
  v += (omega * omega * (goal - x) - 2 * omega * v) * dt;
  x += v * dt;
}

// Distance from `p` (inside the square of half size `half`) along `dir` (horizontal) to its edge.
float exit_distance(Float3 p, Float3 dir, float half) {
  float t = 1e9f;
  if (dir.x > 1e-6f) t = std::min(t, (half - p.x) / dir.x);
  if (dir.x < -1e-6f) t = std::min(t, (-half - p.x) / dir.x);
  if (dir.z > 1e-6f) t = std::min(t, (half - p.z) / dir.z);
  if (dir.z < -1e-6f) t = std::min(t, (-half - p.z) / dir.z);
  return std::max(t, 0.0f);
}

// Where the segment from `eye` (outside the square) to `p` (inside) enters the square: the fraction
// along it.
float entry_fraction(Float3 eye, Float3 p, float half) {
  float t = 0;
  for (int axis = 0; axis < 2; ++axis) {
    const float e = axis == 0 ? eye.x : eye.z, q = axis == 0 ? p.x : p.z;
    if (e > half) t = std::max(t, (half - e) / (q - e));
    else if (e < -half) t = std::max(t, (-half - e) / (q - e));
  }
  return t;
}

// The points of a boxer the frame must hold: a cylinder around his root, and his body parts (the
// head's top above the head joint) where they reach beyond it.
template <typename F>
void for_each_framed_point(const CameraSubject& s, const BroadcastCameraOptions& o, F&& f) {
  for (int k = 0; k < 8; ++k) {
    const float a = 2 * kPi * static_cast<float>(k) / 8;
    const Float3 ring{s.root.x + o.boxer_radius * std::cos(a), 0, s.root.z + o.boxer_radius * std::sin(a)};
    f(ring);
    f(Float3{ring.x, o.boxer_height, ring.z});
  }
  if (s.parts) {
    for (const Float3& p : *s.parts) f(p);
    f((*s.parts)[static_cast<int>(anim::BodyPart::Head)] + Float3{0, 0.15f, 0});
  }
}

}  // namespace

void BroadcastCamera::set_frame_region(float left, float right, float bottom, float top) {
  options_.left = left, options_.right = right, options_.bottom = bottom, options_.top = top;
}

Camera BroadcastCamera::camera_of(const Pose& p) const {
  Camera c;
  const Float3 d = heading_dir(p.heading);
  const float horizontal = p.distance * std::cos(p.pitch);
  c.target = p.target;
  c.eye = p.target - d * horizontal + Float3{0, p.distance * std::sin(p.pitch), 0};
  c.fov_y_deg = p.fov_deg;
  return c;
}

// The narrowest lens (at the pose) that still frames both boxers.
float BroadcastCamera::tightest_fov(const Pose& p, const CameraSubject (&s)[2], float aspect) const {
  Pose q = p;
  float lo = options_.min_fov_y_deg, hi = options_.fov_y_deg;
  q.fov_deg = lo;
  if (frames(q, s, aspect)) return lo;
  for (int i = 0; i < 12; ++i) {
    q.fov_deg = (lo + hi) / 2;
    (frames(q, s, aspect) ? hi : lo) = q.fov_deg;
  }
  return hi;
}

bool BroadcastCamera::frames(const Pose& p, const CameraSubject (&s)[2], float aspect) const {
  const Camera c = camera_of(p);
  const auto m = c.view_projection(aspect);
  bool inside = true;
  for (const auto& subject : s)
    for_each_framed_point(subject, options_, [&](Float3 q) {
      const float x = m[0] * q.x + m[4] * q.y + m[8] * q.z + m[12], y = m[1] * q.x + m[5] * q.y + m[9] * q.z + m[13],
                  w = m[3] * q.x + m[7] * q.y + m[11] * q.z + m[15];
      if (w <= c.near_m || x / w < options_.left || x / w > options_.right || y / w < options_.bottom || y / w > options_.top)
        inside = false;
    });
  return inside;
}

// The shortest distance from the look-at point (at the pose's heading and pitch) at which the eye
// is outside the ropes' square by the standoff and both boxers are inside the frame region.
float BroadcastCamera::min_distance(const Pose& p, const CameraSubject (&s)[2], float aspect) const {
  const Float3 back = heading_dir(p.heading) * -1.0f;
  const float outside = exit_distance(p.target, back, options_.ring_half_size + options_.standoff) / std::max(std::cos(p.pitch), 0.1f);
  Pose q = p;
  float lo = outside, hi = outside;
  constexpr float kFar = 40;
  for (q.distance = hi; !frames(q, s, aspect); q.distance = hi) {
    lo = hi;
    hi += 0.5f;
    if (hi > kFar) return kFar;
  }
  if (hi == outside) return outside;
  for (int i = 0; i < 10; ++i) {
    q.distance = (lo + hi) / 2;
    (frames(q, s, aspect) ? hi : lo) = q.distance;
  }
  return hi;
}

// Whether the straight lines from the pose's eye to both boxers' heads and chests (whole_body: to all
// their body parts and the canvas they stand on) pass above the top rope, and above a corner post
// where they pass by one.
bool BroadcastCamera::sees_over_ropes(const Pose& p, const CameraSubject (&s)[2], bool whole_body) const {
  const float h = options_.ring_half_size;
  const Float3 eye = camera_of(p).eye;
  bool clear = true;
  const auto check = [&](Float3 aim) {
    if (!clear || std::abs(aim.x) >= h || std::abs(aim.z) >= h) return;  // leaning out over the ropes: nothing to clear
    const Float3 c = lerp(eye, aim, entry_fraction(eye, aim, h));
    const bool by_post = std::abs(c.x) > h - 0.15f && std::abs(c.z) > h - 0.15f;
    clear = c.y >= (by_post ? options_.post_top : options_.top_rope) + options_.sight_clearance;
  };
  for (const auto& subject : s) {
    const Float3 ground{subject.root.x, 0, subject.root.z};
    if (subject.parts) {
      check((*subject.parts)[int(anim::BodyPart::Head)]);
      check((*subject.parts)[int(anim::BodyPart::Chest)]);
      if (whole_body)
        for (const Float3& part : *subject.parts) check(part);
    } else {
      check(ground + Float3{0, 1.55f, 0});
      check(ground + Float3{0, 1.3f, 0});
    }
    if (whole_body)
      for (int k = 0; k < 8; ++k) {
        const float a = 2 * kPi * static_cast<float>(k) / 8;
        check(ground + Float3{0.3f * std::cos(a), 0, 0.3f * std::sin(a)});  // his footprint
      }
  }
  return clear;
}

// The least pitch (at the pose's heading and distance) that sees over the ropes; none up to max_pitch_deg.
std::optional<float> BroadcastCamera::min_pitch_for_sight(const Pose& p, const CameraSubject (&s)[2], bool whole_body) const {
  Pose q = p;
  const auto clear = [&](float pitch) {
    q.pitch = pitch;
    return sees_over_ropes(q, s, whole_body);
  };
  float lo = -0.2f, hi = options_.max_pitch_deg * kDeg;
  if (clear(lo)) return lo;
  if (!clear(hi)) return std::nullopt;
  for (int i = 0; i < 12; ++i) {
    const float mid = (lo + hi) / 2;
    (clear(mid) ? hi : lo) = mid;
  }
  return hi;
}

// The heading to turn toward. On each side of the boxers' line, of the headings every 10 degrees up
// to 80 from side-on, the one of least cost: off side-on (0 side-on, 1 along the line), the pitch the
// ropes need for the whole of both boxers at the distance that frames them (steep_cost at
// max_pitch_deg, more where even that does not do), and moving the aim (a little for a small move,
// so near ties do not make it hop; up to stay_cost for a large one, which the camera would turn
// through worse views to follow). The camera keeps its side of the line (red stays on one side of
// the picture) unless the other side's best is cheaper by side_cost; at a cut, the side with red on
// the left (as the HUD's columns have him) unless the other is cheaper by side_cost.
float BroadcastCamera::aim(const CameraSubject (&s)[2], Float3 look, float aspect, bool cut) {
  Float3 line{s[1].root.x - s[0].root.x, 0, s[1].root.z - s[0].root.z};
  const float separation = length(line);
  if (separation > 0.25f) line_ = line * (1 / separation);
  const float side_on = std::atan2(line_.z, -line_.x);  // the heading across the line on side +1
  const float preferred = options_.preferred_pitch_deg * kDeg, steepest = options_.max_pitch_deg * kDeg;
  float best[2] = {0, 0}, best_cost[2] = {1e9f, 1e9f};  // side +1, side -1
  for (int side = 0; side < 2; ++side)
    for (int k = -8; k <= 8; ++k) {
      const float off = static_cast<float>(k) * 10 * kDeg;
      const float heading = wrap(side_on + (side ? kPi : 0) + off);
      Pose q{heading, preferred, 0, look, options_.fov_y_deg};
      q.distance = min_distance(q, s, aspect);
      float cost = (off / (kPi / 2)) * (off / (kPi / 2));
      if (const auto pitch = min_pitch_for_sight(q, s, true)) {
        const float steep = std::max(0.0f, *pitch - preferred) / (steepest - preferred);
        cost += options_.steep_cost * steep * steep;
      } else {
        cost += 2 * options_.steep_cost + (min_pitch_for_sight(q, s, false) ? 0.0f : 4 * options_.steep_cost);
      }
      if (!cut) {  // a little for small moves of the aim, up to stay_cost for moving it a quarter turn more than 30 deg
        const float move = std::abs(wrap(heading - aim_));
        cost += 0.05f * move / kPi + options_.stay_cost * std::clamp((move - kPi / 6) / (kPi / 2), 0.0f, 1.0f);
      }
      if (cost < best_cost[side] - 1e-6f) best_cost[side] = cost, best[side] = heading;
    }
  const int here = side_ > 0 ? 0 : 1;
  if (cut) side_ = best_cost[1] + options_.side_cost < best_cost[0] ? -1 : 1;  // side +1 has red on the left
  else if (best_cost[1 - here] + options_.side_cost < best_cost[here]) side_ = -side_;
  return aim_ = best[side_ > 0 ? 0 : 1];
}

Camera BroadcastCamera::update(const CameraSubject& red, const CameraSubject& blue, float dt, float aspect) {
  const CameraSubject s[2] = {red, blue};
  const auto moved = [&](int i) {
    const Float3 d{s[i].root.x - last_roots_[i].x, 0, s[i].root.z - last_roots_[i].z};
    return length(d) > options_.cut_jump_m;
  };
  cut_ = !have_state_ || moved(0) || moved(1);
  last_roots_ = {red.root, blue.root};
  cuts_ += cut_;
  const Float3 look{(red.root.x + blue.root.x) / 2, options_.look_height, (red.root.z + blue.root.z) / 2};
  const float heading = aim(s, cut_ ? look : target_, aspect, cut_);
  const float w = options_.dolly_response, steepest = options_.max_pitch_deg * kDeg;
  if (cut_) {
    heading_ = heading, heading_rate_ = 0;
    target_ = look, target_rate_ = {};
    pitch_ = options_.preferred_pitch_deg * kDeg, pitch_rate_ = 0;
    distance_ = 0, distance_rate_ = 0;
  } else {
    const float max_rate = options_.max_turn_deg_s * kDeg;
    float h = heading_;
    damp(h, heading_rate_, heading_ + wrap(heading - heading_), options_.turn_response, dt);
    heading_rate_ = std::clamp(heading_rate_, -max_rate, max_rate);
    heading_ = wrap(heading_ + heading_rate_ * dt);
    damp(target_.x, target_rate_.x, look.x, w, dt);
    damp(target_.z, target_rate_.z, look.z, w, dt);
    target_.y = look.y;
  }
  // The pitch the ropes need (the whole of both boxers where max_pitch_deg does it, else as steep as
  // allowed, never less than heads and chests need), at the distance that frames them.
  const auto floor_at = [&](const Pose& q) {
    if (const auto whole = min_pitch_for_sight(q, s, true)) return *whole;
    return steepest;
  };
  Pose p{heading_, pitch_, distance_, target_, options_.fov_y_deg};  // the distance at the widest lens
  p.distance = std::max(distance_, min_distance(p, s, aspect));
  const float floor = floor_at(p);
  const float pitch_goal = std::min(std::max(options_.preferred_pitch_deg * kDeg, floor + 2 * kDeg), steepest);
  if (cut_) pitch_ = pitch_goal;
  else damp(pitch_, pitch_rate_, pitch_goal, w, dt);
  if (pitch_ < floor) pitch_ = floor, pitch_rate_ = std::max(pitch_rate_, 0.0f);
  pitch_ = std::min(pitch_, steepest);
  p.pitch = pitch_;
  const float needed = min_distance(p, s, aspect);
  if (cut_) distance_ = needed + 0.3f;
  else damp(distance_, distance_rate_, needed + 0.3f, w, dt);
  if (distance_ < needed) distance_ = needed, distance_rate_ = std::max(distance_rate_, 0.0f);
  p.distance = distance_;
  // A farther eye may need a steeper look over the ropes: raise it (and keep the frame) at once.
  if (const float steeper = floor_at(p); steeper > p.pitch) {
    pitch_ = p.pitch = std::min(steeper, steepest);
    distance_ = p.distance = std::max(p.distance, min_distance(p, s, aspect));
  }
  // Zoom in until the boxers fill `fill` of the frame region (never so far that they leave it).
  const float tight = tightest_fov(p, s, aspect);
  const float fov_goal = std::min(options_.fov_y_deg, 2 * std::atan(std::tan(tight * kDeg / 2) / options_.fill) / kDeg);
  if (cut_) fov_deg_ = fov_goal, fov_rate_ = 0;
  else damp(fov_deg_, fov_rate_, fov_goal, options_.zoom_response, dt);
  if (fov_deg_ < tight) fov_deg_ = tight, fov_rate_ = std::max(fov_rate_, 0.0f);
  p.fov_deg = fov_deg_ = std::min(fov_deg_, options_.fov_y_deg);
  have_state_ = true;
  return camera_of(p);
}

Camera BroadcastCamera::update(Float3 red_root, Float3 blue_root, float dt, float aspect) {
  return update(CameraSubject{red_root, std::nullopt}, CameraSubject{blue_root, std::nullopt}, dt, aspect);
}

Camera BroadcastCamera::update(const sim::Bout& bout, float dt, float aspect) {
  CameraSubject s[2];
  for (int i = 0; i < 2; ++i) {
    const auto& actor = bout.boxer(i).actor();
    s[i].root = bout.boxer(i).evaluated_position();
    std::array<Float3, anim::kBodyPartCount> parts{};
    for (int k = 0; k < anim::kBodyPartCount; ++k) parts[k] = actor.evaluated_world(static_cast<anim::BodyPart>(k)).translation;
    s[i].parts = parts;
  }
  return update(s[0], s[1], dt, aspect);
}

}  // namespace ringside::viewer
