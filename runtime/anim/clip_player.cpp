#include "ringside/anim/clip_player.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace ringside::anim {

int AnimationSet::find_clip(std::string_view name) const {
  for (size_t i = 0; i < clips.size(); ++i)
    if (clips[i].name == name) return static_cast<int>(i);
  return -1;
}

Transform motion_part(const Transform& root) {
  return {{root.translation.x, 0, root.translation.z}, yaw_rotation(yaw_of(root.rotation))};
}

namespace {
Error invalid(const std::string& what) { return Error::usage("ClipPlayer: " + what); }
}  // namespace

Result<ClipPlayer> ClipPlayer::create(const AnimationSet* set, std::vector<ClipPlayback> playback, int first,
                                      float interrupt_step_s, bool mirror) {
  if (!set) return invalid("no animation set");
  const size_t n = set->skeleton.size();
  if (set->clips.empty()) return invalid("the animation set has no clips");
  if (set->root < 0 || static_cast<size_t>(set->root) >= n) return invalid("the root node is outside the skeleton");
  for (const auto& c : set->clips)
    if (!c.indexed || c.max_node >= static_cast<int>(n))
      return invalid("clip '" + c.name + "' has no index or animates nodes the skeleton lacks");
  if (playback.size() != set->clips.size()) return invalid("playback needs one entry per clip");
  if (first < 0 || static_cast<size_t>(first) >= set->clips.size()) return invalid("the first clip is outside the clip set");
  if (!(interrupt_step_s >= 0 && std::isfinite(interrupt_step_s))) return invalid("interrupt_step_s must be finite and not negative");
  if (mirror && set->body.mirror.size() != n) return invalid("mirroring needs the set's left/right node map");
  ClipPlayer p;
  p.set_ = set;
  p.playback_ = std::move(playback);
  p.grid_ = interrupt_step_s;
  p.mirror_ = mirror;
  p.clip_ = first;
  size_t max_tracks = 0;
  for (const auto& c : set->clips) max_tracks = std::max(max_tracks, c.tracks.size());
  p.cursor_.key.reserve(max_tracks);  // so that reset() never allocates in step()
  p.cursor_.reset(set->clips[first]);
  return p;
}

float ClipPlayer::progress() const {
  const float d = set_->clips[clip_].duration;
  return d > 0 ? std::clamp(time_ / d, 0.0f, 1.0f) : 1.0f;
}

float ClipPlayer::next_interrupt_in() const {
  if (!interruptible() || !(grid_ > 0)) return -1;
  if (std::abs(time_ / grid_ - std::round(time_ / grid_)) < 1e-4f && time_ > 0) return 0;
  const float mark = (std::floor(time_ / grid_ + 1e-4f) + 1) * grid_;
  return std::min(mark, set_->clips[clip_].duration) - time_;
}

Status ClipPlayer::check_clip(int clip) const {
  if (clip >= 0 && clip < static_cast<int>(set_->clips.size())) return {};
  return invalid("clip " + std::to_string(clip) + " is outside the " + std::to_string(set_->clips.size()) + " clips");
}

Status ClipPlayer::play(int clip) {
  if (auto st = check_clip(clip); !st) return st;
  pending_ = -1;
  start(clip);
  return {};
}

Status ClipPlayer::queue(int clip) {
  if (auto st = check_clip(clip); !st) return st;
  pending_ = clip;
  return {};
}

Transform ClipPlayer::sample(int clip, int node, float t, SamplingCursor* cursor) const {
  const Clip& c = set_->clips[clip];
  if (!mirror_) return sample_node(c, node, set_->skeleton.rest[node], t, cursor);
  const int p = set_->body.mirror[node];
  return reflect(sample_node(c, p, set_->skeleton.rest[p], t, cursor));
}

Transform ClipPlayer::local(int clip, int node, float t) { return sample(clip, node, t, cursor_for(set_->clips[clip])); }

// The cursor is only a hint for finding keys: without it the same keys are found.
Transform ClipPlayer::local(int clip, int node, float t) const { return sample(clip, node, t, nullptr); }

Transform ClipPlayer::start(int clip) {
  const Transform old_start = start_;
  start_ = start_ * motion_part(local(clip_, set_->root, time_));
  clip_ = clip;
  time_ = 0;
  ++starts_;
  cursor_.reset(set_->clips[clip]);
  return old_start;
}

void ClipPlayer::emit(ActorEventType type, float time, int node, HitTarget target) {
  if (event_count_ >= kMaxEvents) {
    ++dropped_events_;
    return;
  }
  if (mirror_ && node >= 0) node = set_->body.mirror[node];
  events_[event_count_++] = {type, clip_, time, node, target};
}

void ClipPlayer::step(float dt, Switcher& switcher) {
  event_count_ = 0;
  if (!(dt > 0)) return;
  float remaining = dt;
  for (int guard = 0; remaining > 0 && guard < 64; ++guard) {
    const Clip& c = set_->clips[clip_];
    const float t0 = time_;
    float limit = c.duration;
    const bool interrupt = pending_ >= 0 && interruptible() && grid_ > 0;
    if (interrupt) {
      const float mark = (std::floor(t0 / grid_ + 1e-4f) + 1) * grid_;
      if (std::abs(t0 / grid_ - std::round(t0 / grid_)) < 1e-4f && t0 > 0) limit = t0;  // on a mark now
      else limit = std::min(limit, mark);
    }
    const float t1 = std::min(t0 + remaining, limit);
    // What float time cannot resolve any more is not worth another pass (it would spin to the guard).
    if (t1 <= t0 && t1 < limit) break;
    for (const auto& e : c.events)
      if ((e.time > t0 || (t0 == 0 && e.time == 0)) && e.time <= t1)
        emit(e.type == EventType::Impact    ? ActorEventType::Impact
             : e.type == EventType::Contact ? ActorEventType::Contact
                                            : ActorEventType::Other,
             e.time, e.node, e.target);
    remaining -= t1 - t0;
    time_ = t1;
    if (t1 >= c.duration) {
      emit(ActorEventType::ActionFinished, c.duration, -1, HitTarget::None);
      int next = pending_;
      pending_ = -1;
      if (next < 0) next = switcher.idle_clip();
      switcher.start(*this, next);
    } else if (interrupt && t1 >= limit) {
      const int next = pending_;
      pending_ = -1;
      switcher.start(*this, next);
    }
  }
}

}  // namespace ringside::anim
