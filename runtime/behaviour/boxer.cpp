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

float measure_aim_offset(const anim::AnimationSet& set, ActionId punch) {
  // From the head's gaze at the clip's start to its fist at impact, on the canvas, over the clips.
  const auto* jabs = set.repertoire.find(punch);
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
                            const IntentionTree& tree, std::uint64_t seed, anim::ActorOptions actor_options,
                            const BehaviourTuning& tuning) {
  if (auto st = profile.validate(); !st) return st.error();
  if (auto st = tuning.validate(); !st) return st.error();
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
  b.tuning_ = tuning;
  for (const auto& c : set->clips) b.kinds_.push_back(kind_of(c.action_id));
  for (const auto& v : set->body.volumes) {
    if (v.part == BodyPart::LeftFist && v.radius > 0) b.glove_radius_ = v.radius;
    if (v.part == BodyPart::Head && v.radius > 0) b.head_radius_ = b.opponent_head_radius_ = v.radius;
  }
  b.rng_.state = seed ^ 0xB0C5E5ull;
  b.energy_ = profile.energy.start;
  // Reach of each punch: the striking joint's largest distance on the canvas from the root.
  std::vector<anim::Transform> local(set->skeleton.size());
  std::vector<anim::Float4x4> model(set->skeleton.size());
  const int pelvis = set->body.node(BodyPart::Pelvis);
  for (int p = 0; p < 4; ++p) {
    const auto* s = set->repertoire.find(kPunches[p]);
    if (!s) continue;
    float best = 0;
    std::vector<float> at_impact;
    for (int c : s->clips) {
      const auto& clip = set->clips[c];
      int node = -1;
      float impact = -1;
      for (const auto& e : clip.events)
        if (e.type == anim::EventType::Impact) node = e.node, impact = e.time;
      if (node < 0) continue;
      anim::SampleJob{&set->skeleton, &clip, impact, anim::Wrap::Clamp, nullptr, local}.sample();
      anim::LocalToModelJob{&set->skeleton, local, {}, model}.compute();
      at_impact.push_back(std::hypot(model[node].m[12] - model[pelvis].m[12], model[node].m[14] - model[pelvis].m[14]));
      for (float t = 0; t <= clip.duration; t += 0.01f) {
        anim::SampleJob{&set->skeleton, &clip, t, anim::Wrap::Clamp, nullptr, local}.sample();
        anim::LocalToModelJob{&set->skeleton, local, {}, model}.compute();
        const auto& f = model[node].m;
        const auto& r = model[set->root].m;
        best = std::max(best, std::hypot(f[12] - r[12], f[14] - r[14]));
      }
    }
    if (best > 0) b.reach_[p] = best;
    if (!at_impact.empty()) {
      std::sort(at_impact.begin(), at_impact.end());
      b.impact_reach_[p] = at_impact[at_impact.size() / 2];
      b.has_punch_[p] = true;
    }
  }
  // A mirrored actor's punches go the other way off its gaze.
  const float sign = b.actor_.options().mirror ? -1.0f : 1.0f;
  b.aim_offset_ = measure_aim_offset(*set) * sign;
  // Each punch type's own line off the jab's (a rear hand's cross or hook goes elsewhere).
  for (int t = 0; t < 4; ++t)
    if (b.has_punch_[t]) b.punch_line_[t] = std::remainder(measure_aim_offset(*set, kPunches[t]) * sign - b.aim_offset_, 2 * kPi);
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
  actor_.world(BodyPart::Head);  // his head's stand-out (range)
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
    const auto& o = tuning_.openness;
    float open = o.guard;
    switch (opponent.kind()) {
      case ActionKind::Reaction: open = o.reaction; break;
      case ActionKind::Punch: open = oa.time() > oa.impact_time() ? o.punch_after_impact : o.punch_before_impact; break;
      case ActionKind::Recover: open = o.recover; break;
      case ActionKind::Step: case ActionKind::Turn: case ActionKind::Evade: open = o.moving; break;
      case ActionKind::Block: open = o.block; break;
      case ActionKind::Guard: open = o.guard; break;
    }
    p.opponent_openness = clamp01(open + o.tired_bonus * (1 - opponent.energy_ / opponent.profile_.energy.max));
    // Range: his head's stand-out towards us, his strike distance against us, his place in the ring.
    const Float3 oh = oa.evaluated_world(BodyPart::Head).translation;
    const Float3 to_self = flat({self.x - other.x, 0, self.z - other.z});
    p.head_ahead = dot(Float3{oh.x - other.x, 0, oh.z - other.z}, to_self);
    opponent_head_radius_ = opponent.head_radius_;
    float longest = 0;
    for (int t = 0; t < 4; ++t)
      if (opponent.has_punch_[t]) longest = std::max(longest, opponent.impact_reach_[t]);
    p.opponent_strike = longest + opponent.glove_radius_ + head_radius_;
    const float od[4] = {h - other.x, h + other.x, h - other.z, h + other.z};
    const int ok = static_cast<int>(std::min_element(od, od + 4) - od);
    p.opponent_rope_distance = od[ok] - ring.body_radius;
    p.opponent_escape = flat({-other.x, 0, -other.z});
  }
  perception_ = p;
  return p;
}

float Boxer::strike_distance(int t) const {
  return impact_reach_[t] + glove_radius_ + opponent_head_radius_ + std::max(0.0f, perception_.head_ahead);
}

float Boxer::longest_strike() const {
  float best = 0;
  for (int t = 0; t < 4; ++t)
    if (has_punch_[t]) best = std::max(best, strike_distance(t));
  return best;
}

std::array<float, kConditionCount> Boxer::conditions(const Perception& p) const {
  std::array<float, kConditionCount> c{};
  const float deg = kPi / 180;
  const auto& t = tuning_;
  c[int(Condition::Facing)] = p.visible ? t.facing_deg(std::abs(p.angle) / deg) : 0.0f;
  c[int(Condition::Threatened)] = p.threat ? t.threat_m(p.threat_distance) : 0.0f;
  const float T = profile_.energy.tired;
  c[int(Condition::Tired)] = T > 0 ? t.tired_fraction(energy_ / T) : 0.0f;
  c[int(Condition::NearRopes)] = t.ropes_m(p.rope_distance);
  c[int(Condition::InRange)] = p.visible ? t.range_beyond_m(p.distance - longest_strike()) : 0.0f;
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

ActionId Boxer::sided(ActionId left, bool want_left) const {
  // A mirrored actor plays every clip reflected: its "left" clips move it to its right.
  return (want_left != actor_.options().mirror) ? left : vocabulary::action_info(left).mirror;
}

std::optional<ActionId> Boxer::face(const Perception& p, float tolerance_deg) {
  const float deg = kPi / 180;
  const bool left = p.visible ? p.angle > 0 : p.last_side > 0;
  if (p.visible && std::abs(p.angle) < tolerance_deg * deg) return std::nullopt;
  const bool large = !p.visible || std::abs(p.angle) > 35 * deg;
  return large ? sided(ActionId::TurnLeftLarge, left) : sided(ActionId::TurnLeftSmall, left);
}

Float3 Boxer::side_of() {
  // His left on the canvas: the line of his punches turned a quarter to the left.
  const anim::Transform head = actor_.world(BodyPart::Head);
  const Float3 line = rotate(anim::yaw_rotation(aim_offset_ + kPi / 2), flat(rotate(head.rotation, {0, 0, 1})));
  return line;
}

std::optional<ActionId> Boxer::keep_range(const Perception& p) {
  const float deg = kPi / 180;
  if (!p.visible || std::abs(p.angle) > 25 * deg) return face(p, 10);
  const auto& f = tuning_.footwork;
  // Where he wants to stand: just outside his own longest strike, further out the more defensive he
  // is (an out-fighter denies range), and never inside the opponent's strike unless he means to punch.
  const float stand = longest_strike() + f.stand_off_m * (1.5f - profile_.style);
  // Backing up near the ropes would pin him there: he circles off instead.
  const bool backed_up = p.rope_distance < f.cut_off_m;
  if (p.distance < f.too_close * longest_strike()) return backed_up ? sided(ActionId::StepLeft, dot(side_of(), p.away_from_ropes) > 0) : ActionId::StepBack;
  if (p.distance > stand + f.band_m) return ActionId::StepForward;
  if (p.distance < stand - f.band_m && !backed_up) return ActionId::StepBack;
  if (!backed_up && rng_.uniform() >= f.circle_share) return face(p, 15);
  // Circle: away from the opponent's power hand, or, when he is near the ropes, towards where he
  // would escape (cutting off the ring).
  bool left = !opponent_orthodox_;
  if (backed_up) left = dot(side_of(), p.away_from_ropes) > 0;
  else if (p.opponent_rope_distance < f.cut_off_m) left = dot(side_of(), p.opponent_escape) > 0;
  return sided(ActionId::StepLeft, left);
}

std::optional<ActionId> Boxer::attack(const Perception& p) {
  const float deg = kPi / 180;
  if (!p.visible || std::abs(p.angle) > 30 * deg) return face(p, 10);
  const auto& k = tuning_.punches;
  const auto& f = tuning_.footwork;
  if (p.distance < f.too_close * longest_strike()) return keep_range(p);  // smothered: make room first
  // Stochastic choice by distance and state (paper 2.2.3, appendix A): power punches from strong
  // boxers, jabs from light hitters and tired ones; only punches that reach, with a step in at most.
  float w[4];
  float total = 0;
  for (int t = 0; t < 4; ++t) {
    w[t] = has_punch_[t] ? k.base[t] + k.power[t] * profile_.strength : 0.0f;
    if (t == 0) w[t] *= (1 + k.light_jab * (1 - profile_.strength)) * (tired() ? 2.0f : 1.0f);
    if (p.distance > strike_distance(t) + f.step_in_m) w[t] = 0;
    // A punch whose own line is off the opponent by more than the trunk and arm can take is not thrown.
    if (std::abs(std::remainder(p.angle - punch_line_[t], 2 * kPi)) > 35 * deg) w[t] = 0;
    total += w[t];
  }
  if (total <= 0) {
    // None lines up: turn towards the line of the likeliest punch, or keep range.
    int best = 0;
    for (int t = 1; t < 4; ++t)
      if (has_punch_[t] && (k.base[t] + k.power[t] * profile_.strength) > (k.base[best] + k.power[best] * profile_.strength)) best = t;
    if (std::abs(p.angle) <= 25 * deg && std::abs(std::remainder(p.angle - punch_line_[best], 2 * kPi)) > 35 * deg) {
      Perception q = p;
      q.angle = std::remainder(p.angle - punch_line_[best], 2 * kPi);
      if (auto turn = face(q, 10)) return turn;
    }
    return keep_range(p);
  }
  float r = rng_.uniform() * total;
  int t = 0;
  while (t < 3 && r >= w[t]) r -= w[t++];
  // Out of this punch's distance: step in, the punch follows the step.
  if (p.distance > strike_distance(t) - 0.05f) {
    follow_up_ = kPunches[t];
    return ActionId::StepForward;
  }
  // A combination (jab-cross, double jab, hook off the jab, cross-hook), or a step out after it.
  const float u = rng_.uniform();
  if (u < k.combination_share * (0.5f + profile_.style)) {
    static constexpr int kNext[4][3] = {{1, 0, 2}, {2, 0, 2}, {1, 3, 0}, {2, 1, 2}};
    const int next = kNext[t][static_cast<int>(rng_.uniform() * 2.999f)];
    if (has_punch_[next]) follow_up_ = kPunches[next];
  } else if (u < k.combination_share * (0.5f + profile_.style) + k.step_out_share * (1 - 0.5f * profile_.style)) {
    follow_up_ = ActionId::StepBack;
  }
  return kPunches[t];
}

std::optional<ActionId> Boxer::routine_action(Intention intention, const Perception& p) {
  follow_up_.reset();
  // Smothered (closer than his too-close share of his strike), whatever he meant to do, he makes
  // room first, unless he is escaping the ropes or defending a punch on its way.
  const bool smothered = p.visible && p.distance < tuning_.footwork.too_close * longest_strike();
  if (smothered && intention != Intention::EscapeRopes && intention != Intention::Evade && !(intention == Intention::Defend && p.threat))
    return keep_range(p);
  // Circle away from the opponent's power hand: an orthodox opponent's right is on our left, so
  // sidestep to our right (and the other way round for a southpaw).
  const auto circle = [&]() { return sided(ActionId::StepLeft, !opponent_orthodox_); };
  const auto& f = tuning_.footwork;
  switch (intention) {
    case Intention::FaceOpponent: return face(p, 10);
    case Intention::Approach: return keep_range(p);
    case Intention::Recover:
      // Out of his reach first, then rest.
      return p.visible && p.distance < p.opponent_strike + 0.3f ? std::optional<ActionId>(ActionId::StepBack) : ActionId::Recover;
    case Intention::Evade: {
      const float r = rng_.uniform();
      if (r < 0.5f) return ActionId::Evade;
      if (r < 0.8f) return ActionId::StepBack;
      return circle();
    }
    case Intention::Attack: return attack(p);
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
    case Intention::Defend:
      if (p.threat) return ActionId::Block;
      if (p.visible && p.distance < f.too_close * longest_strike()) return ActionId::StepBack;  // clinches are brief
      return keep_range(p);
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
    // The routine's second action (a combination's next punch, a step out) plays when this ends.
    if (follow_up_ && !actor_.player().interruptible()) (void)command_action(*follow_up_);
  }
  return intention_;
}

std::optional<ActionId> Boxer::walk_to(Float3 target, float arrive_m, Float3 look_at) {
  if (!can_act()) return std::nullopt;
  const anim::Transform head = actor_.world(BodyPart::Head);
  const Float3 self = actor_.world(BodyPart::Pelvis).translation;
  const Float3 line = rotate(anim::yaw_rotation(aim_offset_), flat(rotate(head.rotation, {0, 0, 1})));
  const bool arrived = std::hypot(target.x - self.x, target.z - self.z) < arrive_m;
  const Float3 goal = arrived ? look_at : target;
  Perception p;
  p.visible = true;
  p.angle = signed_angle(line, flat({goal.x - self.x, 0, goal.z - self.z}));
  std::optional<ActionId> action = face(p, arrived ? 20 : 15);
  if (!action && !arrived) action = ActionId::StepForward;
  if (action && !(actor_.player().interruptible() && actor_.action_id() == action)) (void)command_action(*action);
  return action;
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
