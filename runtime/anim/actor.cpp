#include "ringside/anim/actor.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

namespace ringside::anim {

ActorPolicy ActorPolicy::from_vocabulary() {
  ActorPolicy p;
  bool idle_found = false;
  for (const auto& a : vocabulary::kActions) {
    if (a.playback == vocabulary::Playback::Idle && !idle_found) p.idle_action = a.id, idle_found = true;
    if (a.playback == vocabulary::Playback::Turn) p.turn_actions.push_back(a.id);
    if (a.playback == vocabulary::Playback::Reaction) p.reaction_actions.push_back(a.id);
  }
  return p;
}

namespace {

const ClipEvent* first_impact(const Clip& c) {
  for (const auto& e : c.events)
    if (e.type == EventType::Impact) return &e;
  return nullptr;
}

Float3 point(const Transform& t, Float3 p) { return t.translation + rotate(t.rotation, p); }
bool finite(Float3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool contains(const std::vector<ActionId>& v, std::optional<ActionId> a) {
  return a && std::find(v.begin(), v.end(), *a) != v.end();
}

Error invalid(const std::string& what) { return Error::usage("Actor: " + what); }

// What create() checks of the shared set once, so the hot paths may assert instead.
Status validate_set(const AnimationSet& s) {
  const size_t n = s.skeleton.size();
  if (n == 0) return invalid("the skeleton has no nodes");
  if (s.skeleton.parents.size() != n || s.skeleton.rest.size() != n)
    return invalid("the skeleton's names, parents and rest transforms differ in count");
  for (size_t i = 0; i < n; ++i)
    if (s.skeleton.parents[i] >= static_cast<int>(i)) return invalid("node " + std::to_string(i) + "'s parent does not precede it");
  if (s.root < 0 || static_cast<size_t>(s.root) >= n) return invalid("the root node " + std::to_string(s.root) + " is outside the skeleton");
  if (s.clips.empty()) return invalid("the animation set has no clips");
  for (const auto& c : s.clips) {
    if (!c.indexed) return invalid("clip '" + c.name + "' has no index or a track without keys (Clip::build_index)");
    if (c.max_node >= static_cast<int>(n)) return invalid("clip '" + c.name + "' animates nodes the skeleton lacks");
    if (!(c.duration >= 0 && std::isfinite(c.duration))) return invalid("clip '" + c.name + "' has no finite duration");
    for (const auto& e : c.events)
      if (e.node >= static_cast<int>(n)) return invalid("clip '" + c.name + "' has an event on a node the skeleton lacks");
  }
  return s.repertoire.validate(s.clips.size());
}

// The options against the set: finite times, an idle clip, a complete mirror map when mirroring.
Status validate_options(const AnimationSet& s, const ActorOptions& options) {
  if (!(options.transition_s >= 0 && std::isfinite(options.transition_s)) ||
      !(options.interrupt_step_s >= 0 && std::isfinite(options.interrupt_step_s)) ||
      !(options.perturbation >= 0 && std::isfinite(options.perturbation)))
    return invalid("transition_s, interrupt_step_s and perturbation must be finite and not negative");
  if (s.repertoire.find_index(options.policy.idle_action) < 0)
    return invalid("no clip performs the idle action '" + std::string(vocabulary::action_name(options.policy.idle_action)) + "'");
  if (!options.mirror) return {};
  const size_t n = s.skeleton.size();
  if (s.body.mirror.size() != n) return invalid("mirroring needs the asset's left/right node map (ringside pack writes it)");
  for (size_t i = 0; i < n; ++i) {
    const int p = s.body.mirror[i];
    if (p < 0 || static_cast<size_t>(p) >= n || s.body.mirror[p] != static_cast<int>(i))
      return invalid("the left/right node map is not a pairing (node " + std::to_string(i) + ")");
  }
  return {};
}

// How each clip plays, from the policy's actions (data, not names).
std::vector<ClipPlayback> playback_of(const AnimationSet& s, const ActorPolicy& policy) {
  std::vector<ClipPlayback> playback;
  for (const auto& c : s.clips)
    playback.push_back(c.action_id == policy.idle_action                ? ClipPlayback::Idle
                       : contains(policy.turn_actions, c.action_id)     ? ClipPlayback::Turn
                       : contains(policy.reaction_actions, c.action_id) ? ClipPlayback::Reaction
                                                                        : ClipPlayback::Normal);
  return playback;
}

}  // namespace

Result<Actor> Actor::create(std::shared_ptr<const AnimationSet> shared, const ActorOptions& options) {
  if (!shared) return invalid("no animation set");
  const AnimationSet& s = *shared;
  if (auto st = validate_set(s); !st) return st.error();
  if (auto st = validate_options(s, options); !st) return st.error();
  if (auto st = options.reactions.validate(); !st) return st.error();
  const size_t n = s.skeleton.size();
  const int idle = s.repertoire.find_index(options.policy.idle_action);

  Actor a;
  a.set_ = std::move(shared);
  a.options_ = options;
  auto selector = ActionSelector::create(&a.set_->repertoire, s.clips.size(), options.seed, options.perturbation);
  if (!selector) return selector.error();
  a.selector_ = std::move(selector).value();
  a.idle_set_ = idle;
  for (auto* v : {&a.from_, &a.tmp_a_, &a.tmp_b_}) v->resize(n);
  a.cache_ = PoseCache(n);
  a.rot_decay_.resize(n);
  a.find_feet();
  a.find_arms();
  a.find_trunk();
  a.index_ik();
  a.find_static_frame_above_root();
  a.index_body_parts();
  auto player = ClipPlayer::create(a.set_.get(), playback_of(s, options.policy), a.choose(idle), options.interrupt_step_s, options.mirror);
  if (!player) return player.error();
  a.player_ = std::move(player).value();
  a.measure_impacts();
  a.measure_frames();
  if (options.keep_previous_pose) {
    a.previous_.resize(n);
    const auto p = a.pose();
    std::copy(p.begin(), p.end(), a.previous_.begin());
  }
  return a;
}

// Feet: the nodes clips plant (contact events with a duration), each with its ankle, knee and hip.
void Actor::find_feet() {
  const AnimationSet& s = *set_;
  for (const auto& c : s.clips)
    for (const auto& e : c.events) {
      if (e.type != EventType::Contact || !(e.duration > 0) || e.node < 0 || foot_count_ >= 2) continue;
      bool known = false;
      for (int i = 0; i < foot_count_; ++i) known = known || feet_[i].ball == e.node;
      if (known) continue;
      FootLock f;
      f.ball = e.node;
      f.ankle = s.skeleton.parents[f.ball];
      f.knee = f.ankle >= 0 ? s.skeleton.parents[f.ankle] : -1;
      f.hip = f.knee >= 0 ? s.skeleton.parents[f.knee] : -1;
      if (f.hip >= 0) feet_[foot_count_++] = f;
    }
}

// Striking arms: the striking node of each clip's first impact (as this actor plays it) is the
// hand, with a fist volume (or the body's fist node) on it or below it; its parent the forearm,
// theirs the upper arm; the trunk that yaws is the body's chest when it lies above the arm, else
// the node above the shoulder.
void Actor::find_arms() {
  const AnimationSet& s = *set_;
  const auto& parents = s.skeleton.parents;
  const auto at_or_below = [&](int k, int above) {
    for (; k >= 0; k = parents[k])
      if (k == above) return true;
    return false;
  };
  // The arm's joints from the rest pose: up the chain from the impact's node, the two longest bones
  // are the forearm and the upper arm (an impact may be named on the wrist, the hand or a finger).
  std::vector<Transform> rest_world(s.skeleton.size());
  for (size_t k = 0; k < s.skeleton.size(); ++k) rest_world[k] = parents[k] < 0 ? s.skeleton.rest[k] : rest_world[parents[k]] * s.skeleton.rest[k];
  const int chest_node = s.body.node(BodyPart::Chest);
  const auto wrist_of = [&](int node) {
    int best[2] = {-1, -1};  // the child joints of the two longest bones
    float len[2] = {0, 0};
    for (int k = node; k >= 0 && parents[k] >= 0 && k != chest_node && parents[k] != chest_node; k = parents[k]) {
      const float l = length(rest_world[k].translation - rest_world[parents[k]].translation);
      if (l > len[0]) best[1] = best[0], len[1] = len[0], best[0] = k, len[0] = l;
      else if (l > len[1]) best[1] = k, len[1] = l;
    }
    if (best[0] < 0 || best[1] < 0) return node;
    // Consecutive bones: the nearer one's child is the wrist.
    const int lower = at_or_below(best[0], best[1]) ? best[0] : best[1], upper = lower == best[0] ? best[1] : best[0];
    return parents[lower] == upper ? lower : node;
  };
  arm_of_clip_.assign(s.clips.size(), -1);
  for (size_t c = 0; c < s.clips.size(); ++c) {
    const ClipEvent* e = first_impact(s.clips[c]);
    if (!e || e->node < 0) continue;
    const int hand = wrist_of(options_.mirror ? s.body.mirror[e->node] : e->node);
    int found = -1;
    for (int i = 0; i < arm_count_; ++i)
      if (arms_[i].hand == hand) found = i;
    if (found < 0 && arm_count_ < 2) {
      Arm arm;
      arm.hand = hand;
      arm.fore = parents[hand];
      arm.upper = arm.fore >= 0 ? parents[arm.fore] : -1;
      arm.parent = arm.upper >= 0 ? parents[arm.upper] : -1;
      if (arm.parent < 0) continue;
      const int chest = s.body.node(BodyPart::Chest);
      arm.trunk = chest >= 0 && chest != arm.upper && at_or_below(arm.upper, chest) ? chest
                  : parents[arm.parent] >= 0                                        ? parents[arm.parent]
                                                                                     : arm.parent;
      for (const auto& v : s.body.volumes)
        if ((v.part == BodyPart::LeftFist || v.part == BodyPart::RightFist) && v.node >= 0 && at_or_below(v.node, hand)) {
          arm.fist_node = v.node, arm.fist_centre = (v.a + v.b) * 0.5f;
          break;
        }
      for (BodyPart p : {BodyPart::LeftFist, BodyPart::RightFist})
        if (arm.fist_node < 0 && s.body.node(p) >= 0 && at_or_below(s.body.node(p), hand)) arm.fist_node = s.body.node(p);
      if (arm.fist_node < 0) continue;  // not a fist: nothing to aim
      arms_[arm_count_] = arm;
      found = arm_count_++;
    }
    arm_of_clip_[c] = static_cast<std::int8_t>(found);
  }
}

// The nodes an IK may override (the locks' legs, the aim's trunk and arms) and those below them.
void Actor::index_ik() {
  if (foot_count_ == 0 && arm_count_ == 0 && trunk_count_ == 0 && glove_count_ == 0) return;
  const AnimationSet& s = *set_;
  const size_t n = s.skeleton.size();
  ik_slot_.assign(n, -1);
  ik_node_.assign(n, 0);
  for (int i = 0; i < foot_count_; ++i)
    for (int k : {feet_[i].hip, feet_[i].knee, feet_[i].ankle}) ik_node_[k] = 1;
  for (int i = 0; i < arm_count_; ++i)
    for (int k : {arms_[i].trunk, arms_[i].upper, arms_[i].fore, arms_[i].hand}) ik_node_[k] = 1;
  for (int j = 0; j < trunk_count_; ++j) ik_node_[trunk_[j].node] = 1;
  for (int i = 0; i < glove_count_; ++i)
    for (int k : {gloves_[i].upper, gloves_[i].fore, gloves_[i].hand}) ik_node_[k] = 1;
  ik_chain_.resize(n);
  ik_chain_node_.resize(n);
  // Queries below a lock's hip or the aim's trunk see the IK; the others need not wait for it.
  ik_affected_.assign(n, 0);
  for (int i = 0; i < foot_count_; ++i) ik_affected_[feet_[i].hip] |= kByFeet;
  for (int i = 0; i < arm_count_; ++i) ik_affected_[arms_[i].trunk] |= kByAim;
  if (trunk_count_ > 0) ik_affected_[trunk_[0].node] |= kByReaction;
  for (int i = 0; i < glove_count_; ++i) ik_affected_[gloves_[i].upper] |= kByReaction;
  for (size_t k = 0; k < n; ++k)
    if (s.skeleton.parents[k] >= 0) ik_affected_[k] |= ik_affected_[s.skeleton.parents[k]];
}

// Per clip where its fist lands unaimed (no transition: the clip as it starts afresh).
void Actor::measure_impacts() {
  const AnimationSet& s = *set_;
  const ClipPlayer& player = player_;
  impact_points_.assign(s.clips.size(), {});
  for (size_t c = 0; c < s.clips.size(); ++c) {
    if (arm_of_clip_[c] < 0) continue;
    const Arm& arm = arms_[arm_of_clip_[c]];
    const ClipEvent* e = first_impact(s.clips[c]);
    const int clip = static_cast<int>(c);
    Transform w;
    for (int k = arm.fist_node; k >= 0; k = s.skeleton.parents[k]) w = player.local(clip, k, e->time) * w;
    const Transform placed = motion_part(player.local(clip, s.root, 0));
    const Float3 fist = point(inverse(placed), point(w, arm.fist_centre));
    impact_points_[c] = ImpactPoint{arm.hand, e->time, e->target, fist, fist.y};
  }
}

// Static nodes above the motion root (a `Root` at the origin above the hips): their rest frame.
void Actor::find_static_frame_above_root() {
  const AnimationSet& s = *set_;
  above_root_ = Transform{};
  root_ancestor_.assign(s.skeleton.size(), 0);
  for (int k = s.skeleton.parents[s.root]; k >= 0; k = s.skeleton.parents[k]) {
    above_root_ = s.skeleton.rest[k] * above_root_;
    root_ancestor_[k] = 1;
  }
}

// Per body part its chain from the root and, per clip, the tracks that animate it (a mirrored
// node's come from its partner); index kBodyPartCount holds the union of the seven chains.
void Actor::index_body_parts() {
  const AnimationSet& s = *set_;
  part_of_node_.assign(s.skeleton.size(), -1);
  if (s.body.has_parts()) {
    for (int p = 0; p < kBodyPartCount; ++p) {
      auto& chain = part_chain_[p];
      for (int k = s.body.nodes[p]; k >= 0; k = s.skeleton.parents[k]) chain.insert(chain.begin(), static_cast<std::uint16_t>(k));
      part_of_node_[s.body.nodes[p]] = static_cast<std::int8_t>(p);
    }
    auto& all = part_chain_[kBodyPartCount];
    for (int p = 0; p < kBodyPartCount; ++p) all.insert(all.end(), part_chain_[p].begin(), part_chain_[p].end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    for (const auto& c : s.clips) {
      auto& per_part = part_tracks_.emplace_back();
      for (int p = 0; p <= kBodyPartCount; ++p)
        for (std::uint16_t node : part_chain_[p]) {
          const int src = options_.mirror ? s.body.mirror[node] : node;
          for (int k = 0; k < 2; ++k)
            if (src <= c.max_node && c.node_tracks[2 * src + k] >= 0)
              per_part[p].push_back(static_cast<std::uint16_t>(c.node_tracks[2 * src + k]));
        }
    }
  }
  for (int p = 0; p <= kBodyPartCount; ++p)
    for (int k : part_chain_[p]) part_has_ik_[p] = part_has_ik_[p] || (!ik_affected_.empty() && ik_affected_[k]);
}

int Actor::choose(int actionset) { return selector_.choose_from(actionset); }

float Actor::impact_time() const {
  const ClipEvent* e = first_impact(set_->clips[clip()]);
  return e ? e->time : -1.0f;
}

int Actor::striking_node() const {
  const ClipEvent* e = first_impact(set_->clips[clip()]);
  if (!e || e->node < 0) return -1;
  return options_.mirror ? set_->body.mirror[e->node] : e->node;
}


namespace {
Error no_actionset(ActionId action) {
  return invalid("the repertoire has no Actionset for the action '" + std::string(vocabulary::action_name(action)) + "'");
}
}  // namespace

Result<PerformResult> Actor::perform(ActionId action, QueueMode mode) {
  const int i = selector_.find(action);
  if (i < 0) return no_actionset(action);
  const bool was_queued = player_.queued() >= 0;
  if (!idle() && was_queued && mode == QueueMode::Keep) return PerformResult::AlreadyQueued;
  const int chosen = choose(i);
  if (idle()) {
    player_.clear_queue();
    start(chosen);
    return PerformResult::Started;
  }
  [[maybe_unused]] const Status queued = player_.queue(chosen);
  assert(queued.ok());  // the selector chooses clips of the set
  return was_queued ? PerformResult::Replaced : PerformResult::Queued;
}

Result<PerformResult> Actor::interrupt(ActionId action) {
  const int i = selector_.find(action);
  if (i < 0) return no_actionset(action);
  const int chosen = choose(i);
  player_.clear_queue();
  start(chosen);
  return PerformResult::Started;
}

Status Actor::play(int clip) {
  if (auto st = player_.check_clip(clip); !st) return st;
  player_.clear_queue();
  start(clip);
  return {};
}

Status Actor::queue(int clip) { return player_.queue(clip); }

// --- evaluation -----------------------------------------------------------------------------

void Actor::clip_pose(int clip, float t, std::span<Transform> out) {
  const Clip& c = set_->clips[clip];
  SamplingCursor* cur = player_.cursor_for(c);
  if (!options_.mirror) {
    SampleJob{&set_->skeleton, &c, t, Wrap::Clamp, cur, out}.sample();
    return;
  }
  SampleJob{&set_->skeleton, &c, t, Wrap::Clamp, cur, cache_.sample}.sample();
  for (size_t i = 0; i < out.size(); ++i) out[i] = reflect(cache_.sample[set_->body.mirror[i]]);
}

Transform Actor::blend(int node, const Transform& raw, float t) const {
  if (!transitioning_ || t >= options_.transition_s) return raw;
  if (options_.transition == TransitionMode::Crossfade) return crossfade(from_[node], raw, t, options_.transition_s);
  return inertialize(raw, rot_decay_[node], node == set_->root ? &move_decay_ : nullptr, t);
}

void Actor::blended_pose(float t, std::span<Transform> out) {
  clip_pose(clip(), t, out);
  if (transitioning_ && t < options_.transition_s)
    for (size_t i = 0; i < out.size(); ++i) out[i] = blend(static_cast<int>(i), out[i], t);
}

void Actor::evaluate_full() {
  resolve_ik();
  if (cache_.has_full()) return;
  blended_pose(time(), cache_.local);
  for (int i = 0; i < slotted_count_; ++i) apply_ik(slotted_[i]);
  cache_.mark_full();
}

void Actor::evaluate_part(int part) {
  if (part_has_ik_[part]) resolve_ik();
  const auto& chain = part_chain_[part];
  const auto& mirror = set_->body.mirror;
  // Sample the tracks of the chain's nodes not yet known this step, in one pass.
  cache_.tracks.clear();
  const Clip& c = set_->clips[clip()];
  for (std::uint16_t t : part_tracks_[clip()][part]) {
    const int node = c.tracks[t].node;
    if (!cache_.has_local(options_.mirror ? mirror[node] : node)) cache_.tracks.push_back(t);
  }
  if (!cache_.tracks.empty() || std::any_of(chain.begin(), chain.end(), [&](int k) { return !cache_.has_local(k); })) {
    const auto& rest = set_->skeleton.rest;
    auto& raw = options_.mirror ? cache_.sample : cache_.local;
    for (std::uint16_t k : chain)
      if (!cache_.has_local(k)) {
        const int src = options_.mirror ? mirror[k] : k;
        raw[src] = rest[src];
      }
    sample_tracks(c, cache_.tracks, time(), player_.cursor_for(c), raw);
    const bool blending = transitioning_ && time() < options_.transition_s;
    for (std::uint16_t k : chain)
      if (!cache_.has_local(k)) {
        if (options_.mirror) cache_.local[k] = reflect(cache_.sample[mirror[k]]);
        if (blending) cache_.local[k] = blend(k, cache_.local[k], time());
        apply_ik(k);
        cache_.local_stamp[k] = cache_.local_epoch;
      }
  }
  const auto& parents = set_->skeleton.parents;
  for (std::uint16_t k : chain)
    if (!cache_.has_world(k)) {
      const int p = parents[k];
      cache_.world[k] = (p < 0 ? player_.clip_start() : cache_.world[p]) * cache_.local[k];
      cache_.world_stamp[k] = cache_.world_epoch;
    }
}

std::array<Transform, kBodyPartCount> Actor::body_parts() {
  std::array<Transform, kBodyPartCount> out;
  if (!set_->body.has_parts()) return out;
  resolve_ik();
  evaluate_part(kBodyPartCount);
  for (int p = 0; p < kBodyPartCount; ++p) out[p] = cache_.world[set_->body.nodes[p]];
  return out;
}

Transform Actor::world(int node) {
  assert(node >= 0 && static_cast<size_t>(node) < set_->skeleton.size());
  if (!ik_affected_.empty() && ik_affected_[node]) resolve_ik();
  if (cache_.has_world(node)) return cache_.world[node];
  if (part_of_node_[node] >= 0) {
    evaluate_part(part_of_node_[node]);
    return cache_.world[node];
  }
  // The chain up to the first node whose world transform is known this step, then down again.
  int depth = 0;
  for (int k = node; k >= 0 && !cache_.has_world(k); k = set_->skeleton.parents[k]) cache_.chain[depth++] = k;
  while (depth > 0) {
    const int k = cache_.chain[--depth];
    if (!cache_.has_local(k)) {
      cache_.local[k] = blend(k, clip_local(clip(), k, time()), time());
      apply_ik(k);
      cache_.local_stamp[k] = cache_.local_epoch;
    }
    const int p = set_->skeleton.parents[k];
    cache_.world[k] = (p < 0 ? player_.clip_start() : cache_.world[p]) * cache_.local[k];
    cache_.world_stamp[k] = cache_.world_epoch;
  }
  return cache_.world[node];
}

std::span<const Transform> Actor::pose() {
  resolve_ik();  // a layer changed since the last pose (clear_aim(), clear_reactions()) invalidates it
  if (!cache_.has_pose()) {
    evaluate_full();
    const Transform& start = player_.clip_start();
    for (size_t i = 0; i < cache_.pose.size(); ++i) cache_.pose[i] = set_->skeleton.parents[i] < 0 ? start * cache_.local[i] : cache_.local[i];
    cache_.pose_stamp = cache_.world_epoch;
  }
  return cache_.pose;
}

std::span<const Float4x4> Actor::model() {
  resolve_ik();
  if (!cache_.has_model()) {
    evaluate_full();
    return cache_.model_of(set_->skeleton, player_.clip_start());
  }
  return cache_.model;
}

Transform Actor::evaluated_world(int node) const {
  assert(node >= 0 && static_cast<size_t>(node) < set_->skeleton.size());
  // The IK that moves this node resolved (the locks', the aim's).
  assert(!ik_dirty_ || ik_slot_.empty() ||
         !(((ik_affected_[node] & kByFeet) && options_.foot_locking) || ((ik_affected_[node] & kByAim) && (aim_.active || aim_slotted_)) ||
           ((ik_affected_[node] & kByReaction) && (reacting() || reaction_slotted_))));
  if (cache_.has_world(node)) return cache_.world[node];
  // The parent's, times the evaluated local: world()'s products in world()'s order, writing nothing.
  assert(cache_.has_local(node));
  const int p = set_->skeleton.parents[node];
  return (p < 0 ? player_.clip_start() : evaluated_world(p)) * cache_.local[node];
}

std::span<const Float4x4> Actor::evaluated_model() const {
  return cache_.has_model() ? std::span<const Float4x4>(cache_.model) : std::span<const Float4x4>();
}


// --- placement ------------------------------------------------------------------------------

Placement Actor::placement() const {
  const Transform now = player_.root_motion();
  return {now.translation.x, now.translation.z, yaw_of(now.rotation)};
}

void Actor::set_placement(const Placement& p) {
  const Transform target{{p.x, 0, p.z}, yaw_rotation(p.yaw)};
  Transform start = target * inverse(motion_part(clip_local(clip(), set_->root, time())));
  start.translation.y = 0;
  player_.set_clip_start(start);
  invalidate_world();
  // A new place: planted feet plant again where they now are.
  for (int i = 0; i < foot_count_; ++i) {
    FootLock& f = feet_[i];
    f.lock.stop_release();
    if (f.lock.planted() && options_.foot_locking) {
      unlocked_chain(f.ball);
      f.lock.replant(ik_chain_[0].translation);
    }
  }
}

void Actor::correct(float dx, float dz) {
  player_.correct(dx, dz);
  invalidate_world();
}

// --- playing --------------------------------------------------------------------------------

void Actor::start(int clip) {
  // The pose at the switch, and (for inertialization) just before it, relative to the old start;
  // without the foot locks' IK, which goes on being applied on top of the blend.
  invalidate_local();
  const float time = player_.time();
  blended_pose(time, cache_.local);
  const bool inertialize = options_.transition == TransitionMode::Inertialize;
  const float h_old = std::min(std::max(last_dt_, 1e-4f), time);
  if (inertialize && h_old > 0) blended_pose(time - h_old, tmp_b_);
  std::copy(cache_.local.begin(), cache_.local.end(), from_.begin());
  if (inertialize && !(h_old > 0)) std::copy(from_.begin(), from_.end(), tmp_b_.begin());
  // An aim ends with its clip; a punch cut short (or left inside its release) blends out from its
  // aimed pose, the aim's change carried by the pose before it too (its velocity kept).
  if (aim_.active) {
    AimSolution aimed;
    if (solve_aim(aimed)) {
      const Arm& m = arms_[aim_.arm];
      const int nodes[4] = {m.trunk, m.upper, m.fore, m.hand};
      const Quat rotations[4] = {aimed.trunk, aimed.arm[0], aimed.arm[1], aimed.arm[2]};
      for (int j = 0; j < 4; ++j) {
        const Quat change = normalize(rotations[j] * conjugate(from_[nodes[j]].rotation));
        from_[nodes[j]].rotation = rotations[j];
        if (inertialize) tmp_b_[nodes[j]].rotation = normalize(change * tmp_b_[nodes[j]].rotation);
      }
    }
    aim_ = {}, aim_report_ = {};
    ik_dirty_ = true;
  }

  // The root motion so far of the clip being left becomes part of the start of the next (the player).
  const Transform old_start = player_.start(clip);
  // Feet planted across the switch: the next clip starts where its planted feet land on the locks'
  // anchors (the mean over both when both are planted), so chaining moves the body, not the foot.
  // Only under a blended transition, which carries the body there smoothly (a cut would jump).
  if (options_.foot_locking && options_.transition != TransitionMode::Cut && options_.transition_s > 0)
    player_.shift_start(planted_shift(clip));
  const Transform back = inverse(player_.clip_start()) * old_start;
  // The kept poses, relative to the new start: the motion root moves (seen from the static frame
  // above it, if any), and so does any other top-level node; the static nodes above the root stay.
  const int r = set_->root;
  const Transform back_r = inverse(above_root_) * back * above_root_;
  from_[r] = back_r * from_[r], tmp_b_[r] = back_r * tmp_b_[r];
  for (size_t i = 0; i < from_.size(); ++i)
    if (set_->skeleton.parents[i] < 0 && static_cast<int>(i) != r && !root_ancestor_[i])
      from_[i] = back * from_[i], tmp_b_[i] = back * tmp_b_[i];

  transitioning_ = options_.transition != TransitionMode::Cut && options_.transition_s > 0;
  if (inertialize && transitioning_) {
    // Offsets between the old pose and the new clip's first frame, with their velocities.
    const float h = 0.01f;
    clip_pose(clip, 0, tmp_a_);
    clip_pose(clip, h, cache_.local);
    const float dt = h_old > 0 ? h_old : 1.0f;
    [[maybe_unused]] const Status offsets =
        InertializeJob{from_, tmp_b_, tmp_a_, cache_.local, dt, h, options_.transition_s, set_->root, rot_decay_, &move_decay_}.run();
    assert(offsets.ok());  // the spans are the skeleton's length, dt and h positive (create validated the rest)
  }
  invalidate_local();
}

void Actor::step(float dt) {
  if (dt > 0 && options_.keep_previous_pose) {
    const auto p = pose();
    std::copy(p.begin(), p.end(), previous_.begin());
  }
  if (dt > 0) last_dt_ = dt;
  player_.step(dt, *this);
  if (!(dt > 0)) return;
  if (transitioning_ && time() >= options_.transition_s) transitioning_ = false;
  invalidate_local();
  step_reactions(dt);
  update_feet(dt);
}

// --- foot locking ---------------------------------------------------------------------------

Float3 Actor::planted_shift(int clip) {
  Float3 sum;
  int count = 0;
  const Clip& c = set_->clips[clip];
  for (int i = 0; i < foot_count_; ++i) {
    const FootLock& f = feet_[i];
    if (!f.lock.planted()) continue;
    const int node = options_.mirror ? set_->body.mirror[f.ball] : f.ball;
    bool planted = false;
    for (const auto& e : c.events)
      planted = planted || (e.type == EventType::Contact && e.duration > 0 && e.node == node && e.time <= 1e-4f);
    if (!planted) continue;
    // The ball at the next clip's first frame, from the new start.
    Transform w;
    for (int k = f.ball; k >= 0; k = set_->skeleton.parents[k]) w = clip_local(clip, k, 0) * w;
    const Float3 ball = (player_.clip_start() * w).translation;
    const Float3 anchor = f.lock.anchor();
    sum = sum + Float3{anchor.x - ball.x, 0, anchor.z - ball.z};
    ++count;
  }
  return count ? sum * (1.0f / count) : Float3{};
}

bool Actor::contact_now(int ball) const {
  const Clip& c = set_->clips[clip()];
  const int node = options_.mirror ? set_->body.mirror[ball] : ball;
  for (const auto& e : c.events)
    if (e.type == EventType::Contact && e.duration > 0 && e.node == node && e.time <= time() + 1e-4f &&
        time() <= e.time + e.duration + 1e-4f)
      return true;
  return false;
}

Transform Actor::unlocked_local(int k) {
  // The step's cache where it holds no IK; otherwise sampled (and cached, unless a lock overrides k).
  if (cache_.has_local(k) && !ik_node_[k]) return cache_.local[k];
  const Transform raw = blend(k, clip_local(clip(), k, time()), time());
  if (!ik_node_[k]) cache_.local[k] = raw, cache_.local_stamp[k] = cache_.local_epoch;
  return raw;
}

int Actor::unlocked_chain(int node) {
  int depth = 0;
  for (int k = node; k >= 0; k = set_->skeleton.parents[k]) ik_chain_node_[depth++] = k;
  Transform w = player_.clip_start();
  for (int d = depth - 1; d >= 0; --d) ik_chain_[d] = w = w * unlocked_local(ik_chain_node_[d]);
  return depth;
}

void Actor::update_feet(float dt) {
  // Engaging and releasing read the unlocked ball here, at the step they happen, so the locks (and
  // so the bout) do not depend on when or whether anyone looks at the pose.
  for (int i = 0; i < foot_count_; ++i) {
    FootLock& f = feet_[i];
    // A contact that continues across a switch stays planted through the transition; one that begins
    // with the new clip waits until the blend has brought the foot to where that clip plants it.
    const bool blending = transitioning_ && time() < options_.transition_s;
    const bool now = contact_now(f.ball) && (f.lock.planted() || !blending);
    // Without foot locking the state only follows the contact (its anchor is never read).
    Float3 ball;
    if (f.lock.changes(now) && options_.foot_locking) {
      unlocked_chain(f.ball);
      ball = ik_chain_[0].translation;
    }
    f.lock.step(now, ball, dt, options_.foot_release_s);
  }
  ik_dirty_ = true;
}

void Actor::resolve_ik() {
  if (!ik_dirty_ || in_ik_ || ik_slot_.empty()) return;
  in_ik_ = true;
  ik_dirty_ = false;
  // The nodes the last solution overrode.
  std::array<int, 2 * kIkSlots> changed{};
  int n_changed = 0;
  for (int i = 0; i < slotted_count_; ++i) changed[n_changed++] = slotted_[i], ik_slot_[slotted_[i]] = -1;
  slotted_count_ = 0;
  const auto override_node = [&](int node, int slot, Quat local) {
    if (ik_slot_[node] >= 0) {  // a later layer over an earlier one (a flinch over the aim's trunk)
      ik_local_[ik_slot_[node]] = local;
      return;
    }
    ik_local_[slot] = local;
    ik_slot_[node] = static_cast<std::int8_t>(slot);
    slotted_[slotted_count_++] = node;
    if (std::find(changed.begin(), changed.begin() + n_changed, node) == changed.begin() + n_changed) changed[n_changed++] = node;
  };
  const auto world_of = [&](int depth, int node) {
    for (int d = 0; d < depth; ++d)
      if (ik_chain_node_[d] == node) return ik_chain_[d];
    return Transform{};
  };
  for (int i = 0; i < foot_count_ && options_.foot_locking; ++i) {
    const FootLock& f = feet_[i];
    if (!f.lock.planted() && !f.lock.releasing()) continue;
    const int depth = unlocked_chain(f.ball);
    const Float3 ball = ik_chain_[0].translation;
    const Float3 offset = f.lock.correction(ball, options_.foot_release_s);
    const int parent = set_->skeleton.parents[f.hip];
    const Quat parent_rot = parent >= 0 ? world_of(depth, parent).rotation : player_.clip_start().rotation;
    std::array<Quat, 3> leg;
    if (!lock_leg(world_of(depth, f.hip), world_of(depth, f.knee), world_of(depth, f.ankle), parent_rot, ball, offset, leg)) continue;
    const int nodes[3] = {f.hip, f.knee, f.ankle};
    for (int j = 0; j < 3; ++j) override_node(nodes[j], i * 3 + j, leg[j]);
  }
  AimSolution aimed;
  aim_slotted_ = aim_.active && solve_aim(aimed);
  if (aim_slotted_) {
    const Arm& m = arms_[aim_.arm];
    override_node(m.trunk, kAimSlot, aimed.trunk);
    const int arm_nodes[3] = {m.upper, m.fore, m.hand};
    for (int j = 0; j < 3; ++j) override_node(arm_nodes[j], kAimSlot + 1 + j, aimed.arm[j]);
  }
  // The reactions over the locks and the aim: the trunk's bend first, then the guard's arms in the
  // bent trunk's frame (so the gloves reach their places however the trunk moves).
  reaction_slotted_ = false;
  if (reacting()) {
    std::array<Quat, kTrunkMax> trunk;
    if (solve_reactions(trunk)) {
      for (int j = 0; j < trunk_count_; ++j) override_node(trunk_[j].node, kTrunkSlot + j, trunk[j]);
      reaction_slotted_ = true;
    }
    if (guard_active_) {
      std::array<std::array<Quat, 3>, 2> arms;
      std::array<bool, 2> solved{};
      solve_guard(arms, solved);
      for (int i = 0; i < glove_count_; ++i) {
        if (!solved[i]) continue;
        const int nodes[3] = {gloves_[i].upper, gloves_[i].fore, gloves_[i].hand};
        for (int j = 0; j < 3; ++j) override_node(nodes[j], kGuardSlot + 3 * i + j, arms[i][j]);
        reaction_slotted_ = true;
      }
    }
  }
  // The step's cached locals of every node whose override changed, brought up to date; the world
  // transforms below them follow.
  for (int c = 0; c < n_changed; ++c) {
    const int k = changed[c];
    if (!cache_.has_local(k)) continue;
    cache_.local[k] = blend(k, clip_local(clip(), k, time()), time());
    apply_ik(k);
  }
  if (n_changed > 0) cache_.invalidate_world();
  in_ik_ = false;
}

// --- aiming ---------------------------------------------------------------------------------

Transform Actor::sampled_in_start(int node, float t) {
  Transform w;
  for (int k = node; k >= 0; k = set_->skeleton.parents[k]) w = blend(k, clip_local(clip(), k, t), t) * w;
  return w;
}

Float3 Actor::fist_in_start(int arm, float t) {
  const Arm& m = arms_[arm];
  return point(sampled_in_start(m.fist_node, t), m.fist_centre);
}

Float3 Actor::unlocked_fist(int arm, int depth) {
  const Arm& m = arms_[arm];
  // Between the hand and the fist's node no IK applies: their locals as the clip has them.
  Transform below;
  for (int k = m.fist_node; k != m.hand; k = set_->skeleton.parents[k]) below = unlocked_local(k) * below;
  Transform hand;
  for (int d = 0; d < depth; ++d)
    if (ik_chain_node_[d] == m.hand) hand = ik_chain_[d];
  return point(hand * below, m.fist_centre);
}

std::optional<Float3> Actor::unaimed_impact() {
  const int arm = arm_of_clip_[clip()];
  if (arm < 0) return std::nullopt;
  return point(player_.clip_start(), fist_in_start(arm, impact_time()));
}

std::optional<Float3> Actor::striking_fist() {
  const int arm = arm_of_clip_[clip()];
  if (arm < 0) return std::nullopt;
  return point(world(arms_[arm].fist_node), arms_[arm].fist_centre);
}

float Actor::aim_weight() const {
  return aim_.active ? anim::aim_weight(time(), aim_.from, aim_.impact, aim_.hold_s, aim_.release_s) : 0.0f;
}

Status Actor::aim(Float3 target, const AimOptions& o) {
  if (auto st = o.validate(); !st) return st;
  if (!finite(target)) return invalid("aim: the target is not finite");
  const Clip& c = set_->clips[clip()];
  const int arm = arm_of_clip_[clip()];
  if (arm < 0) return invalid("aim: clip '" + c.name + "' has no impact thrown with a fist");
  const float impact = impact_time();
  if (!aim_.active) {
    if (time() >= impact) return invalid("aim: clip '" + c.name + "' is past its impact");
    const Arm& m = arms_[arm];
    Aim a;
    a.active = true;
    a.arm = arm;
    a.from = time();
    a.impact = impact;
    a.fist = fist_in_start(arm, impact);
    a.pivot = sampled_in_start(m.trunk, impact).translation;
    a.upper = sampled_in_start(m.upper, impact).translation;
    a.hand = sampled_in_start(m.hand, impact).translation;
    a.upper_length = length(sampled_in_start(m.fore, impact).translation - a.upper);
    a.fore_length = length(a.hand - sampled_in_start(m.fore, impact).translation);
    aim_ = a;
  }
  aim_.target = target;
  aim_.hold_s = o.hold_s, aim_.release_s = o.release_s;
  fit_release(impact, c.duration, aim_.hold_s, aim_.release_s);
  aim_.trunk_share = o.trunk_share, aim_.max_trunk_yaw = o.max_trunk_yaw;
  update_aim_report();
  ik_dirty_ = true;
  return {};
}

void Actor::clear_aim() {
  aim_ = {}, aim_report_ = {};
  ik_dirty_ = true;
}

void Actor::update_aim_report() {
  const Transform& start = player_.clip_start();
  const Float3 fist = point(start, aim_.fist), pivot = point(start, aim_.pivot);
  const float yaw = trunk_yaw(pivot, fist, aim_.target, aim_.trunk_share, aim_.max_trunk_yaw);
  // The reach at the impact, after the trunk's turn: the hand must go where the fist's offset from
  // it (turned with the trunk) puts the fist on the target.
  const Quat turn = yaw_rotation(yaw);
  const Float3 upper = pivot + rotate(turn, point(start, aim_.upper) - pivot);
  const Float3 hand_to_fist = rotate(turn, rotate(start.rotation, aim_.fist - aim_.hand));
  aim_report_ = AimReport{true, aim_.target, fist, yaw,
                          beyond_reach(upper, aim_.upper_length, aim_.fore_length, aim_.target - hand_to_fist)};
}

bool Actor::solve_aim(AimSolution& out) {
  const float w = aim_weight();
  if (!(w > 0)) return false;
  const Arm& m = arms_[aim_.arm];
  const int depth = unlocked_chain(m.hand);
  const auto world_of = [&](int node) {
    for (int d = 0; d < depth; ++d)
      if (ik_chain_node_[d] == node) return ik_chain_[d];
    return Transform{};
  };
  const Transform& start = player_.clip_start();
  ArmFrame f;
  f.trunk = world_of(m.trunk);
  const int above_trunk = set_->skeleton.parents[m.trunk];
  f.trunk_parent_rotation = above_trunk >= 0 ? world_of(above_trunk).rotation : start.rotation;
  f.arm_parent = world_of(m.parent);
  f.upper = world_of(m.upper);
  f.fore = world_of(m.fore);
  f.hand = world_of(m.hand);
  f.fist = unlocked_fist(aim_.arm, depth);
  // The correction from where the fist lands unaimed, with the placement as it is now (a
  // correction of the boxer's place keeps the fist on the target).
  const Float3 fist_at_impact = point(start, aim_.fist);
  const float yaw = trunk_yaw(point(start, aim_.pivot), fist_at_impact, aim_.target, aim_.trunk_share, aim_.max_trunk_yaw);
  return aim_arm(f, aim_.target - fist_at_impact, yaw, w, out);
}

// --- reactions and guards -------------------------------------------------------------------

namespace {
Float3 unit(Float3 v) {
  const float n = length(v);
  return n > 1e-8f ? v * (1 / n) : Float3{};
}
constexpr Float3 kUp{0, 1, 0};
}  // namespace

// The trunk chain from the pelvis up to the head: the spine (the chest and the nodes below it, at
// most kSpineMax, those nearest the chest) and the neck (the nodes above the chest up to the head,
// at most kNeckMax, those nearest the head), parents first, each with its share of every layer;
// and the gloves from the body's fists.
void Actor::find_trunk() {
  const AnimationSet& s = *set_;
  if (!s.body.has_parts()) return;
  const auto& parents = s.skeleton.parents;
  const int head = s.body.node(BodyPart::Head), chest = s.body.node(BodyPart::Chest), pelvis = s.body.node(BodyPart::Pelvis);
  const auto at_or_below = [&](int k, int above) {
    for (; k >= 0; k = parents[k])
      if (k == above) return true;
    return false;
  };
  const ReactionTuning& t = options_.reactions;
  if (head != chest && at_or_below(head, chest) && chest != pelvis && at_or_below(chest, pelvis)) {
    std::array<int, kNeckMax> neck{};
    std::array<int, kSpineMax> spine{};
    int nn = 0, ns = 0;
    for (int k = head; k != chest; k = parents[k])
      if (nn < kNeckMax) neck[nn++] = k;
    for (int k = chest; k != pelvis; k = parents[k])
      if (ns < kSpineMax) spine[ns++] = k;
    for (int j = ns - 1; j >= 0; --j)
      trunk_[trunk_count_++] = TrunkNode{spine[j], (1 - t.head_neck_share) / ns, 1.0f / ns, (1 - t.slip_neck_share) / ns, 1.0f / ns};
    for (int j = nn - 1; j >= 0; --j) trunk_[trunk_count_++] = TrunkNode{neck[j], t.head_neck_share / nn, 0, t.slip_neck_share / nn, 0};
    for (const auto& v : s.body.volumes)
      if (v.part == BodyPart::Head && v.node == head) {
        head_centre_ = (v.a + v.b) * 0.5f;
        break;
      }
  }
  int count = 0;
  for (BodyPart part : {BodyPart::LeftFist, BodyPart::RightFist}) {
    Arm g;
    g.hand = s.body.node(part);
    g.fist_node = g.hand;
    g.fore = g.hand >= 0 ? parents[g.hand] : -1;
    g.upper = g.fore >= 0 ? parents[g.fore] : -1;
    g.parent = g.upper >= 0 ? parents[g.upper] : -1;
    if (g.parent < 0) return;  // no arm to guard with
    float radius = 0.05f;
    for (const auto& v : s.body.volumes)
      if (v.part == part && v.node >= 0 && at_or_below(v.node, g.hand)) {
        g.fist_node = v.node, g.fist_centre = (v.a + v.b) * 0.5f, radius = v.radius;
        break;
      }
    glove_half_width_[count] = radius;
    gloves_[count++] = g;
  }
  glove_count_ = count;
}

// The head's and chest's up and forward in their own frames, from the idle clip's first frame (as
// this actor plays it: mirrored too); and which glove guards which side (the one further left, left).
void Actor::measure_frames() {
  const AnimationSet& s = *set_;
  const Quat facing = yaw_rotation(placement().yaw);
  if (trunk_count_ > 0) {
    const Quat head = world(s.body.node(BodyPart::Head)).rotation, chest = world(s.body.node(BodyPart::Chest)).rotation;
    head_up_ = rotate(conjugate(head), kUp), head_forward_ = rotate(conjugate(head), rotate(facing, {0, 0, 1}));
    chest_up_ = rotate(conjugate(chest), kUp), chest_forward_ = rotate(conjugate(chest), rotate(facing, {0, 0, 1}));
  }
  if (glove_count_ == 2) {
    const Float3 left = rotate(facing, {1, 0, 0});
    float x[2];
    for (int i = 0; i < 2; ++i) x[i] = dot(point(world(gloves_[i].fist_node), gloves_[i].fist_centre), left);
    glove_side_[0] = x[0] >= x[1] ? 1.0f : -1.0f;
    glove_side_[1] = -glove_side_[0];
  }
}

Status Actor::flinch(Float3 hit_direction, float strength, FlinchPart part) {
  if (!finite(hit_direction) || !std::isfinite(strength) || strength < 0)
    return invalid("flinch: the blow's direction and strength must be finite, the strength not negative");
  if (!(length(hit_direction) > 1e-6f)) return invalid("flinch: the blow has no direction");
  if (trunk_count_ == 0) return invalid("flinch: the asset has no chain from the pelvis through the chest to the head");
  const ReactionTuning& t = options_.reactions;
  const bool head = part == FlinchPart::Head;
  const Quat frame = world(set_->body.node(head ? BodyPart::Head : BodyPart::Chest)).rotation;
  const Float3 axis = flinch_axis(hit_direction, part, rotate(frame, head ? head_up_ : chest_up_),
                                  rotate(frame, head ? head_forward_ : chest_forward_), t);
  const float angle = std::min(strength, 1.0f) * (head ? t.head_max_rad : t.spine_max_rad);
  // Kept in the placement's frame: the boxer turning carries the flinch with him.
  flinch_stack_.add(rotate(conjugate(yaw_rotation(placement().yaw)), axis * angle), part);
  ik_dirty_ = true;
  return {};
}

Status Actor::slip(Float3 away, float metres) {
  if (!finite(away) || !std::isfinite(metres) || metres < 0)
    return invalid("slip: the direction and distance must be finite, the distance not negative");
  const Float3 across{away.x, 0, away.z};
  if (!(length(across) > 1e-6f)) return invalid("slip: the direction has no horizontal part");
  if (trunk_count_ == 0) return invalid("slip: the asset has no chain from the pelvis through the chest to the head");
  const ReactionTuning& t = options_.reactions;
  const Float3 offset = unit(across) * std::min(metres, t.slip_max_m);
  slip_target_ = rotate(conjugate(yaw_rotation(placement().yaw)), offset);
  slip_hold_ = t.slip_hold_s;
  slip_active_ = true;
  ik_dirty_ = true;
  return {};
}

Status Actor::guard_to(Float3 point_world) {
  if (!finite(point_world)) return invalid("guard_to: the point is not finite");
  if (glove_count_ < 2) return invalid("guard_to: the asset has no two fists on arms to guard with");
  const Placement p = placement();
  const Float3 local = rotate(conjugate(yaw_rotation(p.yaw)), point_world - Float3{p.x, 0, p.z});
  if (!guard_active_) guard_point_ = CriticalSpring{local, {}}, guard_weight_ = {};  // only the weight moves in
  guard_target_ = local;
  guard_hold_ = options_.reactions.guard_hold_s;
  guard_active_ = true;
  ik_dirty_ = true;
  return {};
}

void Actor::clear_reactions() {
  flinch_stack_.clear();
  slip_ = {}, slip_active_ = false;
  guard_weight_ = {}, guard_point_ = {}, guard_active_ = false, guard_report_ = {};
  ik_dirty_ = true;
}

Float3 Actor::slip_offset() const { return slip_active_ ? rotate(yaw_rotation(placement().yaw), slip_.x) : Float3{}; }

Float3 Actor::head_centre() {
  const int head = set_->body.node(BodyPart::Head);
  return head < 0 ? Float3{} : point(world(head), head_centre_);
}

void Actor::step_reactions(float dt) {
  const ReactionTuning& t = options_.reactions;
  if (flinch_stack_.count() > 0) flinch_stack_.step(dt, t.flinch_rise_s, t.flinch_decay_s);
  if (slip_active_) {
    slip_hold_ -= dt;
    const bool held = slip_hold_ > 0;
    const Float3 target = held ? slip_target_ : Float3{};
    slip_.step(target, spring_omega(held ? t.slip_rise_s : t.slip_release_s), dt);
    if (!held && slip_.settled({}, 1e-5f)) slip_ = {}, slip_active_ = false;  // gone: the pose is the unlayered one
  }
  if (guard_active_) {
    guard_hold_ -= dt;
    const bool held = guard_hold_ > 0;
    guard_weight_.step({held ? 1.0f : 0.0f, 0, 0}, spring_omega(held ? t.guard_rise_s : t.guard_release_s), dt);
    guard_point_.step(guard_target_, spring_omega(t.guard_rise_s), dt);
    if (!held && guard_weight_.settled({}, 1e-5f)) guard_weight_ = {}, guard_active_ = false, guard_report_ = {};
  }
}

int Actor::solved_chain(int node) {
  int depth = 0;
  for (int k = node; k >= 0; k = set_->skeleton.parents[k]) ik_chain_node_[depth++] = k;
  Transform w = player_.clip_start();
  for (int d = depth - 1; d >= 0; --d) {
    const int k = ik_chain_node_[d];
    Transform l = unlocked_local(k);
    if (ik_slot_[k] >= 0) l.rotation = ik_local_[ik_slot_[k]];
    ik_chain_[d] = w = w * l;
  }
  return depth;
}

// Each trunk node j turned by a world rotation D_j about its joint, composed down the chain (what
// a node carries is its parents' turns, then its own): the head centre where the slip's bend by
// `angle` puts it, from the chain solved_chain() left.
Float3 Actor::slipped_head(float angle, Float3 axis, float turn_sign, const std::array<int, 8>& at) const {
  const float yaw = turn_sign * options_.reactions.slip_yaw * angle;
  Quat turned;
  Float3 from, to;  // the last trunk node's joint before and after
  for (int j = 0; j < trunk_count_; ++j) {
    const Float3 joint = ik_chain_[at[j]].translation;
    to = j == 0 ? joint : to + rotate(turned, joint - from);
    from = joint;
    turned = turned * rotation_of(axis * (angle * trunk_[j].bend) + kUp * (yaw * trunk_[j].turn));
  }
  const Float3 centre = point(ik_chain_[0], head_centre_);  // the chain's first node is the head
  return to + rotate(turned, centre - from);
}

float Actor::slip_angle(Float3 offset, Float3 axis, float turn_sign, const std::array<int, 8>& at) {
  const float want = length(offset);
  if (!(want > 0)) return 0;
  const Float3 along = offset * (1 / want);
  const Float3 centre = point(ik_chain_[0], head_centre_);
  // From the small-angle lever of the lowest trunk joint, refined by the chain's own kinematics
  // (the bend is nearly linear in the angle, so a few secant steps from zero settle it).
  const float lever = dot(cross(axis, centre - ik_chain_[at[0]].translation), along);
  float angle = want / std::max(lever, 0.05f);
  for (int i = 0; i < 3; ++i) {
    const float moved = dot(slipped_head(angle, axis, turn_sign, at) - centre, along);
    if (!(moved > 1e-6f)) break;
    angle *= want / moved;
  }
  return std::clamp(angle, 0.0f, 1.0f);
}

bool Actor::solve_reactions(std::array<Quat, kTrunkMax>& local) {
  const ReactionTuning& t = options_.reactions;
  const Float3 head_r = flinch_stack_.total(FlinchPart::Head, t.flinch_rise_s, t.flinch_decay_s, t.stack_limit * t.head_max_rad);
  const Float3 body_r = flinch_stack_.total(FlinchPart::Body, t.flinch_rise_s, t.flinch_decay_s, t.stack_limit * t.spine_max_rad);
  const bool slipping = slip_active_ && length(slip_.x) > 0;
  if (trunk_count_ == 0 || (length(head_r) == 0 && length(body_r) == 0 && !slipping)) return false;
  const int depth = solved_chain(set_->body.node(BodyPart::Head));
  std::array<int, kTrunkMax> at{};
  for (int j = 0; j < trunk_count_; ++j)
    for (int d = 0; d < depth; ++d)
      if (ik_chain_node_[d] == trunk_[j].node) at[j] = d;
  const Quat facing = yaw_rotation(placement().yaw);
  const Float3 head_w = rotate(facing, head_r), body_w = rotate(facing, body_r);
  Float3 bend, turn;
  if (slipping) {
    const Float3 offset = rotate(facing, slip_.x);
    const Float3 axis = unit(cross(kUp, offset));
    // The trunk turns its front towards the side it slips to.
    const int chest = set_->body.node(BodyPart::Chest);
    Float3 chest_forward;
    for (int j = 0; j < trunk_count_; ++j)
      if (trunk_[j].node == chest) chest_forward = rotate(ik_chain_[at[j]].rotation, chest_forward_);
    const float sign = dot(cross(chest_forward, offset), kUp) >= 0 ? 1.0f : -1.0f;
    const float angle = slip_angle(offset, axis, sign, at);
    bend = axis * angle;
    turn = kUp * (sign * t.slip_yaw * angle);
  }
  for (int j = 0; j < trunk_count_; ++j) {
    const TrunkNode& n = trunk_[j];
    const Float3 r = head_w * n.head + body_w * n.body + bend * n.bend + turn * n.turn;
    // The world turn D about the joint, as a local: conj(parent) D world.
    const int d = at[j];
    const Quat parent = d + 1 < depth ? ik_chain_[d + 1].rotation : player_.clip_start().rotation;
    local[j] = normalize(conjugate(parent) * rotation_of(r) * ik_chain_[d].rotation);
  }
  return true;
}

// Each glove (its fist volume's centre) moved by weight towards its place beside the guard's point,
// by two-bone IK in the trunk's frame as this solve left it; an arm that aims is left alone.
void Actor::solve_guard(std::array<std::array<Quat, 3>, 2>& arms, std::array<bool, 2>& solved) {
  const float w = std::clamp(guard_weight_.x.x, 0.0f, 1.0f);
  const Placement p = placement();
  const Quat facing = yaw_rotation(p.yaw);
  const Float3 centre = Float3{p.x, 0, p.z} + rotate(facing, guard_point_.x);
  const Float3 left = rotate(facing, {1, 0, 0});
  guard_report_.active = true, guard_report_.weight = w;
  for (int i = 0; i < glove_count_; ++i) {
    const Arm& g = gloves_[i];
    const Float3 goal = centre + left * (glove_side_[i] * glove_half_width_[i]);
    guard_report_.goal[i] = goal, guard_report_.reached[i] = false, guard_report_.fist_node[i] = g.fist_node;
    if (!(w > 0)) continue;
    if (aim_slotted_) {
      const Arm& m = arms_[aim_.arm];
      bool shared = false;
      for (int a : {m.upper, m.fore, m.hand})
        for (int b : {g.upper, g.fore, g.hand}) shared = shared || a == b;
      if (shared) continue;
    }
    const int depth = solved_chain(g.fist_node);
    const auto world_of = [&](int node) {
      for (int d = 0; d < depth; ++d)
        if (ik_chain_node_[d] == node) return ik_chain_[d];
      return Transform{};
    };
    const Transform upper = world_of(g.upper), fore = world_of(g.fore), hand = world_of(g.hand);
    const Float3 fist = point(world_of(g.fist_node), g.fist_centre);
    // The hand keeps its world rotation, so the fist moves with it.
    const Float3 pole = elbow_pole(upper.translation, fore.translation, hand.translation, 0.03f * w);
    bool reached = false;
    solved[i] = solve_limb(upper, fore, hand, world_of(g.parent).rotation, hand.translation + (goal - fist) * w, pole, arms[i], &reached);
    guard_report_.reached[i] = solved[i] && reached;
  }
}

}  // namespace ringside::anim
