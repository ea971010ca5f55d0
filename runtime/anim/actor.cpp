#include "ringside/anim/actor.hpp"

#include <algorithm>
#include <cmath>

namespace ringside::anim {

int AnimationSet::find_clip(std::string_view name) const {
  for (size_t i = 0; i < clips.size(); ++i)
    if (clips[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

// X/Z translation and yaw of a root transform: the part of it that is root motion.
Transform motion_part(const Transform& root) {
  return {{root.translation.x, 0, root.translation.z}, yaw_rotation(yaw_of(root.rotation))};
}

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

}  // namespace

// Bollo's quintic over a fixed interval: x(0) = x0, x'(0) = v0, x(t1) = x'(t1) = x''(t1) = 0, with
// the initial acceleration Bollo chooses. Applied per component, so the whole offset velocity is
// carried into the transition (Bollo's overshoot clamp works on a magnitude and would drop the
// velocity across the offset's axis).
void Actor::Decay::init(float x0_, float v0_, float blend) {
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

void Actor::Decay3::init(Float3 x0, Float3 v0, float blend) {
  c[0].init(x0.x, v0.x, blend);
  c[1].init(x0.y, v0.y, blend);
  c[2].init(x0.z, v0.z, blend);
}

float Actor::Decay::at(float t) const {
  if (t >= t1) return 0;
  return (((((A * t + B) * t + C) * t + 0.5f * a0) * t + v0) * t) + x0;
}

Actor::Actor(const AnimationSet& set, const ActorOptions& options)
    : set_(&set), options_(options), attributes_(attribute_count(), 0.0f) {
  rng_.state = options.seed;
  const size_t n = set.skeleton.size();
  raw_.resize(n), pose_.resize(n), previous_.resize(n), stored_.resize(n), scratch_.resize(n);
  rot_decay_.resize(n);
  cursor_.key.reserve(64);
  if (set.clips.empty()) {
    std::copy(set.skeleton.rest.begin(), set.skeleton.rest.end(), pose_.begin());
    return;
  }
  int first = 0;
  if (const auto* idle = set.repertoire.find(options.idle_action))
    first = choose_clip(*idle, attributes_, rng_, options.perturbation);
  clip_ = first;
  cursor_.reset(set.clips[clip_]);
  compose_pose();
  previous_ = pose_;
}

bool Actor::set_attribute(std::string_view name, float value) {
  const int i = attribute_index(name);
  if (i < 0) return false;
  attributes_[i] = value;
  return true;
}

bool Actor::idle() const { return clip_ < 0 || set_->clips[clip_].action == options_.idle_action; }

bool Actor::interruptible(int clip) const {
  return clip >= 0 && set_->clips[clip].action.rfind("turn_", 0) == 0;
}

PerformResult Actor::perform(std::string_view action) {
  const Actionset* s = set_->repertoire.find(action);
  if (!s || s->clips.empty()) return PerformResult::UnknownAction;
  const int chosen = choose_clip(*s, attributes_, rng_, options_.perturbation);
  last_chosen_ = chosen;
  if (idle()) {
    start(chosen);
    compose_pose();
    return PerformResult::Started;
  }
  pending_ = chosen;
  return PerformResult::Queued;
}

void Actor::play(int clip) {
  if (clip < 0 || clip >= static_cast<int>(set_->clips.size())) return;
  pending_ = -1;
  start(clip);
  compose_pose();
}

void Actor::emit(ActorEventType type, int clip, float time, int node) {
  if (event_count_ >= kMaxEvents) {
    ++dropped_events_;
    return;
  }
  events_[event_count_++] = {type, clip, time, node};
}

void Actor::sample_world(int clip, float t, std::vector<Transform>& out, SamplingCursor* cursor) {
  SampleJob job;
  job.skeleton = &set_->skeleton;
  job.clip = &set_->clips[clip];
  job.time = t;
  job.cursor = cursor;
  job.output = out;
  (void)job.run();  // inputs are the actor's own, validated at construction
  out[set_->root] = placement_ * out[set_->root];
}

void Actor::start(int clip) {
  // The pose at the switch, and the motion into it, are what the transition starts from.
  stored_ = pose_;
  if (clip_ >= 0) {
    // The root motion so far of the clip being left becomes part of the placement.
    SampleJob job{&set_->skeleton, &set_->clips[clip_], time_, Wrap::Clamp, nullptr, scratch_};
    (void)job.run();
    placement_ = placement_ * motion_part(scratch_[set_->root]);
  }
  clip_ = clip;
  time_ = 0;
  cursor_.reset(set_->clips[clip]);
  transitioning_ = options_.transition != TransitionMode::Cut && options_.transition_s > 0;
  if (options_.transition == TransitionMode::Inertialize && transitioning_) {
    // Offsets between the old pose and the new clip's first frame, with their velocities.
    const float h = 0.01f;
    sample_world(clip, 0, raw_, nullptr);
    sample_world(clip, h, scratch_, nullptr);
    const float dt = std::max(last_dt_, 1e-4f);
    for (size_t i = 0; i < raw_.size(); ++i) {
      Float3 axis;
      float angle;
      axis_angle(stored_[i].rotation * conjugate(raw_[i].rotation), axis, angle);
      const Float3 w_old = angular_velocity(previous_[i].rotation, stored_[i].rotation, dt);
      const Float3 w_new = angular_velocity(raw_[i].rotation, scratch_[i].rotation, h);
      rot_decay_[i].init(axis * angle, w_old - w_new, options_.transition_s);
    }
    const int r = set_->root;
    const Float3 v = (stored_[r].translation - previous_[r].translation) * (1 / dt) -
                     (scratch_[r].translation - raw_[r].translation) * (1 / h);
    move_decay_.init(stored_[r].translation - raw_[r].translation, v, options_.transition_s);
  }
}

void Actor::compose_pose() {
  if (clip_ < 0) return;
  sample_world(clip_, time_, raw_, &cursor_);
  if (!transitioning_ || time_ >= options_.transition_s) {
    transitioning_ = false;
    pose_ = raw_;
    return;
  }
  if (options_.transition == TransitionMode::Crossfade) {
    BlendJob job{stored_, raw_, std::clamp(time_ / options_.transition_s, 0.0f, 1.0f), pose_};
    (void)job.run();
    return;
  }
  for (size_t i = 0; i < raw_.size(); ++i) {
    const Float3 o = rot_decay_[i].at(time_);
    const float angle = length(o);
    pose_[i].rotation = angle > 1e-9f ? normalize(from_axis_angle(o * (1 / angle), angle) * raw_[i].rotation) : raw_[i].rotation;
    pose_[i].translation = raw_[i].translation;
  }
  const int r = set_->root;
  pose_[r].translation = raw_[r].translation + move_decay_.at(time_);
}

void Actor::step(float dt) {
  event_count_ = 0;
  if (clip_ < 0 || !(dt > 0)) return;
  previous_ = pose_;
  last_dt_ = dt;
  float remaining = dt;
  for (int guard = 0; remaining > 0 && guard < 64; ++guard) {
    const Clip& c = set_->clips[clip_];
    const float t0 = time_;
    float limit = c.duration;
    const float grid = options_.interrupt_step_s;
    const bool interrupt = pending_ >= 0 && interruptible(clip_) && grid > 0;
    if (interrupt) {
      const float mark = (std::floor(t0 / grid + 1e-4f) + 1) * grid;
      if (std::abs(t0 / grid - std::round(t0 / grid)) < 1e-4f && t0 > 0) limit = t0;  // on a mark now
      else limit = std::min(limit, mark);
    }
    const float t1 = std::min(t0 + remaining, limit);
    for (const auto& e : c.events)
      if ((e.time > t0 || (t0 == 0 && e.time == 0)) && e.time <= t1)
        emit(e.type == EventType::Impact ? ActorEventType::Impact
                                         : e.type == EventType::Contact ? ActorEventType::Contact : ActorEventType::Other,
             clip_, e.time, e.node);
    remaining -= t1 - t0;
    time_ = t1;
    if (t1 >= c.duration) {
      emit(ActorEventType::ActionFinished, clip_, c.duration, -1);
      int next = pending_;
      pending_ = -1;
      if (next < 0) {
        const Actionset* idle = set_->repertoire.find(options_.idle_action);
        next = idle ? choose_clip(*idle, attributes_, rng_, options_.perturbation) : clip_;
      }
      compose_pose();
      start(next);
    } else if (interrupt && t1 >= limit) {
      compose_pose();
      const int next = pending_;
      pending_ = -1;
      start(next);
    }
  }
  compose_pose();
}

Status Actor::model(std::span<Float4x4> out) const {
  LocalToModelJob job;
  job.skeleton = &set_->skeleton;
  job.local = pose_;
  job.output = out;
  return job.run();
}

}  // namespace ringside::anim
