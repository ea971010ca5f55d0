#include "ringside/behaviour/boxer.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ringside::behaviour {

using anim::BodyPart;
using anim::Float3;
using vocabulary::ActionId;
using vocabulary::ActionKind;

namespace {

constexpr float kPi = 3.14159265f;
float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }
Float3 flat(Float3 v) {
  v.y = 0;
  const float l = length(v);
  return l > 1e-6f ? v * (1 / l) : Float3{0, 0, 1};
}
// Signed angle on the canvas from direction a to direction b, + to the left (towards +X from +Z).
float signed_angle(Float3 a, Float3 b) { return std::atan2(a.z * b.x - a.x * b.z, a.x * b.x + a.z * b.z); }

ActionKind kind_of(std::optional<ActionId> action) { return action ? vocabulary::action_info(*action).kind : ActionKind::Guard; }

}  // namespace

int punch_index(std::optional<ActionId> action) {
  for (int i = 0; i < 4; ++i)
    if (kPunches[i] == action) return i;
  return -1;
}

Status BoxerProfile::validate() const {
  const auto unit = [](float v) { return v >= 0 && v <= 1; };
  if (!unit(skill) || !unit(style) || !unit(strength)) return Error::usage("profile '" + name + "': skill, style and strength lie in [0, 1]");
  const auto& e = energy;
  for (float v : {e.start, e.move_drain_per_second, e.punch_drain, e.rest_recovery_per_second, e.land_boost, e.tired})
    if (!(v >= 0 && std::isfinite(v))) return Error::usage("profile '" + name + "': energy parameters must be finite and not negative");
  if (!(e.max > 0 && std::isfinite(e.max)) || e.start > e.max || e.tired > e.max)
    return Error::usage("profile '" + name + "': energy needs 0 < max, start <= max, tired <= max");
  for (float a : adjustments)
    if (!(a > 0 && std::isfinite(a))) return Error::usage("profile '" + name + "': adjustments must be positive and finite");
  return {};
}

namespace {
// Whether one node is the other or below it: an impact may be named on the wrist, the hand or the
// knuckles, and the body's fist on another joint of the same arm.
bool on_one_chain(const anim::Skeleton& s, int a, int b) {
  if (a < 0 || b < 0) return false;
  for (int n = a; n >= 0; n = s.parents[n])
    if (n == b) return true;
  for (int n = b; n >= 0; n = s.parents[n])
    if (n == a) return true;
  return false;
}
}  // namespace

bool performer_orthodox(const anim::AnimationSet& set) {
  if (const auto* jabs = set.repertoire.find(ActionId::Jab))
    for (const auto& e : set.clips[jabs->clips.front()].events)
      if (e.type == anim::EventType::Impact) return on_one_chain(set.skeleton, e.node, set.body.node(BodyPart::LeftFist));
  return true;
}

float measure_aim_offset(const anim::AnimationSet& set) {
  // From the head's gaze at the jab's start to its fist at impact, on the canvas, over the jabs.
  const auto* jabs = set.repertoire.find(ActionId::Jab);
  if (!jabs) return 0;
  std::vector<anim::Transform> local(set.skeleton.size());
  std::vector<anim::Float4x4> model(set.skeleton.size());
  double sum = 0;
  int n = 0;
  const int head = set.body.node(BodyPart::Head);
  for (int c : jabs->clips) {
    const auto& clip = set.clips[c];
    for (const auto& e : clip.events) {
      if (e.type != anim::EventType::Impact || e.node < 0) continue;
      anim::SampleJob{&set.skeleton, &clip, 0, anim::Wrap::Clamp, nullptr, local}.sample();
      anim::LocalToModelJob{&set.skeleton, local, {}, model}.compute();
      const Float3 gaze = flat({model[head].m[8], model[head].m[9], model[head].m[10]});
      anim::SampleJob{&set.skeleton, &clip, e.time, anim::Wrap::Clamp, nullptr, local}.sample();
      anim::LocalToModelJob{&set.skeleton, local, {}, model}.compute();
      const Float3 to_fist = flat({model[e.node].m[12] - model[head].m[12], 0, model[e.node].m[14] - model[head].m[14]});
      sum += signed_angle(gaze, to_fist);
      ++n;
      break;
    }
  }
  return n ? static_cast<float>(sum / n) : 0.0f;
}

Result<Boxer> Boxer::create(std::shared_ptr<const anim::AnimationSet> set, const BoxerProfile& profile,
                            const IntentionTree& tree, std::uint64_t seed, anim::ActorOptions actor_options) {
  if (auto st = profile.validate(); !st) return st.error();
  if (!set) return Error::usage("Boxer: no animation set");
  if (!set->body.has_parts()) return Error::usage("Boxer: the asset has no body parts (repack it with `ringside pack`)");
  for (const auto& a : vocabulary::kActions)
    if (a.required && !set->repertoire.find(a.id))
      return Error::usage("Boxer: the asset has no clip for the required action '" + std::string(a.name) + "'");
  BoxerProfile resolved = profile;
  if (profile.captured_stance) resolved.orthodox = performer_orthodox(*set);
  actor_options.mirror = resolved.orthodox != performer_orthodox(*set);
  actor_options.seed = seed * 2 + 1;
  auto actor = anim::Actor::create(set, actor_options);
  if (!actor) return actor.error();
  auto gen = IntentionGenerator::create(tree, profile.learning);
  if (!gen) return gen.error();
  Boxer b(std::move(actor).value(), std::move(gen).value());
  for (int c = 0; c < kConditionCount; ++c)
    b.generator_.adjustments()[c] = std::clamp(profile.adjustments[c], profile.learning.min_alpha, profile.learning.max_alpha);
  b.profile_ = resolved;
  for (const auto& c : set->clips) b.kinds_.push_back(kind_of(c.action_id));
  b.rng_.state = seed ^ 0xB0C5E5ull;
  b.energy_ = profile.energy.start;
  // Reach of each punch: the striking joint's largest distance on the canvas from the root.
  std::vector<anim::Transform> local(set->skeleton.size());
  std::vector<anim::Float4x4> model(set->skeleton.size());
  for (int p = 0; p < 4; ++p) {
    const auto* s = set->repertoire.find(kPunches[p]);
    if (!s) continue;
    float best = 0;
    for (int c : s->clips) {
      const auto& clip = set->clips[c];
      int node = -1;
      for (const auto& e : clip.events)
        if (e.type == anim::EventType::Impact) node = e.node;
      if (node < 0) continue;
      for (float t = 0; t <= clip.duration; t += 0.01f) {
        anim::SampleJob{&set->skeleton, &clip, t, anim::Wrap::Clamp, nullptr, local}.sample();
        anim::LocalToModelJob{&set->skeleton, local, {}, model}.compute();
        const auto& f = model[node].m;
        const auto& r = model[set->root].m;
        best = std::max(best, std::hypot(f[12] - r[12], f[14] - r[14]));
      }
    }
    if (best > 0) b.reach_[p] = best;
  }
  // A mirrored actor's punches go the other way off its gaze.
  b.aim_offset_ = measure_aim_offset(*set) * (b.actor_.options().mirror ? -1.0f : 1.0f);
  b.update_attributes();
  return b;
}

void Boxer::add_energy(float delta) { energy_ = std::clamp(energy_ + delta, 0.0f, profile_.energy.max); }

void Boxer::update_attributes() {
  const float e = energy_ / profile_.energy.max;
  using vocabulary::Attribute;
  const std::pair<Attribute, float> values[] = {
      {Attribute::Skilled, profile_.skill},     {Attribute::Amateur, 1 - profile_.skill},
      {Attribute::Offensive, profile_.style},   {Attribute::Defensive, 1 - profile_.style},
      {Attribute::Powerful, profile_.strength}, {Attribute::Energetic, e},
      {Attribute::Tired, 1 - e}};
  for (const auto& [attribute, v] : values) actor_.set_attribute(attribute, v);
}

float Boxer::reach(ActionId punch) const {
  const int i = punch_index(punch);
  return i < 0 ? 0 : reach_[i];
}

void Boxer::evaluate_for_opponent() {
  actor_.world(BodyPart::Pelvis);
  if (const int striker = incoming_striker(); striker >= 0) actor_.world(striker);
}

int Boxer::incoming_striker() const {
  const int striker = actor_.striking_node();
  return striker >= 0 && actor_.time() <= actor_.impact_time() + 0.05f ? striker : -1;
}

Perception Boxer::perceive(const Boxer& opponent, const RingGeometry& ring, const PerceptionLimits& limits) {
  Perception p;
  p.last_side = perception_.last_side;
  const anim::Transform head = actor_.world(BodyPart::Head);
  const Float3 gaze3 = rotate(head.rotation, {0, 0, 1});  // the head joint's forward, from the pose
  const Float3 gaze = flat(gaze3);
  const Float3 self = actor_.world(BodyPart::Pelvis).translation;
  const Float3 other = opponent.actor_.evaluated_world(BodyPart::Pelvis).translation;
  const Float3 to_other{other.x - head.translation.x, 0, other.z - head.translation.z};
  const float angle = signed_angle(gaze, flat(to_other));
  p.visible = std::abs(angle) <= limits.gaze_half_angle;
  if (p.visible) {
    p.angle = std::remainder(angle - aim_offset_, 2 * kPi);
    p.distance = std::hypot(other.x - self.x, other.z - self.z);
    p.last_side = angle >= 0 ? 1 : -1;
  }
  // An incoming punch: the opponent's striking joint, before its impact, within the punch cone.
  const auto& oa = opponent.actor_;
  if (const int striker = opponent.incoming_striker(); striker >= 0) {
    const Float3 fist = oa.evaluated_world(striker).translation;
    const Float3 v = fist - head.translation;
    const float d = length(v);
    const float cosang = d > 1e-6f ? dot(v, gaze3) / (d * length(gaze3)) : 1.0f;
    p.threat = std::acos(std::clamp(cosang, -1.0f, 1.0f)) <= limits.punch_half_angle;
    p.threat_distance = d;
  }
  // The ring is always known (2.2.1): the nearest rope and the way away from it.
  const float h = ring.half_size;
  const float d[4] = {h - self.x, h + self.x, h - self.z, h + self.z};
  const Float3 away[4] = {{-1, 0, 0}, {1, 0, 0}, {0, 0, -1}, {0, 0, 1}};
  const int k = static_cast<int>(std::min_element(d, d + 4) - d);
  p.rope_distance = d[k] - ring.body_radius;
  p.away_from_ropes = away[k];
  if (p.visible) {
    float open = 0.25f;
    switch (opponent.kind()) {
      case ActionKind::Reaction: open = 1.0f; break;
      case ActionKind::Punch: open = oa.time() > oa.impact_time() ? 0.8f : 0.4f; break;
      case ActionKind::Recover: open = 0.8f; break;
      case ActionKind::Step: case ActionKind::Turn: case ActionKind::Evade: open = 0.5f; break;
      case ActionKind::Block: open = 0.05f; break;
      case ActionKind::Guard: open = 0.25f; break;
    }
    p.opponent_openness = clamp01(open + 0.2f * (1 - opponent.energy_ / opponent.profile_.energy.max));
  }
  perception_ = p;
  return p;
}

std::array<float, kConditionCount> Boxer::conditions(const Perception& p) const {
  std::array<float, kConditionCount> c{};
  const float deg = kPi / 180;
  c[int(Condition::Facing)] = p.visible ? clamp01((40 * deg - std::abs(p.angle)) / (30 * deg)) : 0.0f;
  c[int(Condition::Threatened)] = p.threat ? clamp01((1.2f - p.threat_distance) / 0.6f) : 0.0f;
  const float T = profile_.energy.tired;
  c[int(Condition::Tired)] = T > 0 ? clamp01((1.25f * T - energy_) / (0.5f * T)) : 0.0f;
  c[int(Condition::NearRopes)] = clamp01((0.9f - p.rope_distance) / 0.6f);
  const float reach = std::max(reach_[0], reach_[1]) + 0.15f;  // fist reach plus the opponent's head offset
  c[int(Condition::InRange)] = p.visible ? clamp01((reach + 0.15f - p.distance) / 0.3f) : 0.0f;
  c[int(Condition::Opening)] = p.visible ? p.opponent_openness : 0.0f;
  return c;
}

bool Boxer::can_act() const { return actor_.idle() || actor_.player().interruptible(); }

Result<anim::PerformResult> Boxer::command_action(ActionId action) {
  // An action the repertoire lacks plays its vocabulary fallback (an optional action).
  if (!actor_.set().repertoire.find(action))
    if (const auto fallback = vocabulary::fallback_of(action)) action = *fallback;
  return actor_.perform(action, actor_.player().interruptible() ? anim::QueueMode::Replace : anim::QueueMode::Keep);
}

std::optional<ActionId> Boxer::routine_action(Intention intention, const Perception& p) {
  // A mirrored actor plays every clip reflected: its "left" clips move it to its right. Routines
  // ask for a direction; sided() picks the clip that goes that way in this actor.
  const bool mirrored = actor_.options().mirror;
  const auto sided = [&](ActionId left, bool want_left) {
    return (want_left != mirrored) ? left : vocabulary::action_info(left).mirror;
  };
  const float deg = kPi / 180;
  const auto face = [&]() -> std::optional<ActionId> {
    const bool left = p.visible ? p.angle > 0 : p.last_side > 0;
    const bool large = !p.visible || std::abs(p.angle) > 35 * deg;
    if (p.visible && std::abs(p.angle) < 10 * deg) return std::nullopt;
    return large ? sided(ActionId::TurnLeftLarge, left) : sided(ActionId::TurnLeftSmall, left);
  };
  // Circle away from the opponent's power hand: an orthodox opponent's right is on our left, so
  // sidestep to our right (and the other way round for a southpaw).
  const auto circle = [&]() { return sided(ActionId::StepLeft, !opponent_orthodox_); };
  switch (intention) {
    case Intention::FaceOpponent: return face();
    case Intention::Approach:
      if (p.visible && std::abs(p.angle) < 30 * deg) return ActionId::StepForward;
      return face();
    case Intention::Recover:
      return p.visible && p.distance < std::max(reach_[0], reach_[1]) + 0.4f ? ActionId::StepBack : ActionId::Recover;
    case Intention::Evade: {
      const float r = rng_.uniform();
      if (r < 0.5f) return ActionId::Evade;
      if (r < 0.8f) return ActionId::StepBack;
      return circle();
    }
    case Intention::Attack: {
      // Stochastic choice by distance and state: jabs from afar and when tired, power punches from
      // strong boxers up close (paper 2.2.3, appendix A).
      float w[4] = {1.0f + (1 - profile_.strength) + 0.5f * (1 - profile_.style), 0.5f + profile_.strength,
                    0.2f + profile_.strength, 0.1f + 0.8f * profile_.strength};
      if (tired()) w[0] *= 2;
      float total = 0;
      for (int i = 0; i < 4; ++i) {
        if (p.visible && p.distance > reach_[i] + 0.3f) w[i] = 0;  // out of this punch's range
        total += w[i];
      }
      if (total <= 0) return ActionId::Jab;
      float r = rng_.uniform() * total;
      for (int i = 0; i < 4; ++i) {
        if (r < w[i]) return kPunches[i];
        r -= w[i];
      }
      return kPunches[0];
    }
    case Intention::EscapeRopes: {
      // The step whose direction on the canvas leads furthest from the nearest rope.
      const float yaw = actor_.placement().yaw;
      const Float3 fwd{std::sin(yaw), 0, std::cos(yaw)}, left{std::cos(yaw), 0, -std::sin(yaw)};
      const std::pair<ActionId, float> options[] = {
          {ActionId::StepForward, dot(fwd, p.away_from_ropes)}, {ActionId::StepBack, -dot(fwd, p.away_from_ropes)},
          {sided(ActionId::StepLeft, true), dot(left, p.away_from_ropes)},
          {sided(ActionId::StepLeft, false), -dot(left, p.away_from_ropes)}};
      return std::max_element(std::begin(options), std::end(options), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
    }
    case Intention::Defend: return p.threat ? std::optional<ActionId>(ActionId::Block) : std::nullopt;
  }
  return std::nullopt;
}

std::optional<Intention> Boxer::decide(const Boxer& opponent, const RingGeometry& ring) {
  if (control_ == Control::Actions || !can_act()) return std::nullopt;
  opponent_orthodox_ = opponent.profile_.orthodox;
  const Perception p = perceive(opponent, ring);
  update_attributes();
  intention_ = control_ == Control::Generator ? generator_.decide(conditions(p), rng_) : commanded_;
  ++stats_.decisions;
  const std::optional<ActionId> action = routine_action(intention_, p);
  // A turn that already goes where the routine wants plays on (re-starting it every 0.1 s would
  // never turn); anything else replaces what a turn has queued, at its next 0.1 s mark.
  if (action && !(actor_.player().interruptible() && actor_.action_id() == action)) {
    [[maybe_unused]] const auto performed = command_action(*action);
    assert(performed.ok());  // create() checked every required action; optional ones fall back
  }
  return intention_;
}

void Boxer::account(float dt) {
  switch (kind()) {
    case ActionKind::Step: case ActionKind::Turn: case ActionKind::Evade:
      add_energy(-profile_.energy.move_drain_per_second * dt);
      break;
    case ActionKind::Guard: case ActionKind::Recover:
      add_energy(profile_.energy.rest_recovery_per_second * dt);
      break;
    default: break;
  }
  stats_.time += dt;
  stats_.intention_time[static_cast<int>(intention_)] += dt;
  stats_.energy_min = std::min<double>(stats_.energy_min, energy_);
  stats_.energy_sum += energy_ * dt;
  if (tired()) stats_.tired_time += dt;
}

}  // namespace ringside::behaviour
