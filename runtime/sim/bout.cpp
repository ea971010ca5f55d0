#include "ringside/sim/bout.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <span>

namespace ringside::sim {

using anim::BodyPart;
using anim::Float3;
using anim::Transform;
using vocabulary::ActionId;
using vocabulary::ActionKind;

namespace {

constexpr float kPi = 3.14159265f;

// Body contact pushes bodies apart: heads, torsos and legs. Arms and gloves do not push (a punch
// that meets the body is the punch's business: aimed, landed or not).
bool pushes(CapsuleGroup a, CapsuleGroup b) {
  const auto body = [](CapsuleGroup g) { return g == CapsuleGroup::Head || g == CapsuleGroup::Torso || g == CapsuleGroup::Leg; };
  return body(a) && body(b);
}

float glove_radius(const anim::Body& body) {
  for (const auto& v : body.volumes)
    if (v.part == BodyPart::LeftFist || v.part == BodyPart::RightFist) return v.radius;
  return 0.07f;
}

}  // namespace

Result<Bout> Bout::create(std::shared_ptr<const anim::AnimationSet> set, const BoxerProfile& red, const BoxerProfile& blue,
                          const behaviour::IntentionTree& tree, const BoutConfig& config) {
  return create(std::array<std::shared_ptr<const anim::AnimationSet>, 2>{set, set}, red, blue, tree, config);
}

Status BoutRules::validate() const {
  const auto nonneg = [](float v) { return v >= 0 && std::isfinite(v); };
  for (float v : {decision_period_s, impact_window_s, head_factor, energy_per_damage, knockdown_points, hurt_gain, body_factor, tired_factor, count_s,
                  rise_min_s, rise_max_s, counted_out_base, counted_out_per_knockdown, counted_out_hurt, down_recovery,
                  heavy_reaction_damage, block_cone_deg, contact_period_s, neutral_corner_inset_m})
    if (!nonneg(v)) return Error::usage("bout rules: every number must be finite and not negative");
  for (int t = 0; t < 4; ++t)
    if (!nonneg(damage[t]) || !nonneg(points[t]) || !(knockdown_chance[t] >= 0 && knockdown_chance[t] <= 1))
      return Error::usage("bout rules: damage and points not negative, knockdown chances in [0, 1]");
  if (!(rise_min_s <= rise_max_s && rise_max_s < count_s)) return Error::usage("bout rules: riseMin <= riseMax < the count");
  if (!(hurt_rest_healing >= 0 && hurt_rest_healing <= 1)) return Error::usage("bout rules: hurtRestHealing lies in [0, 1]");
  if (knockdowns_stop < 0) return Error::usage("bout rules: knockdownsStop is a count (0: no such rule)");
  if (!(decision_period_s > 0)) return Error::usage("bout rules: the decision period must be positive");
  return {};
}

Result<Bout> Bout::create(std::array<std::shared_ptr<const anim::AnimationSet>, 2> sets, const BoxerProfile& red,
                          const BoxerProfile& blue, const behaviour::IntentionTree& tree, const BoutConfig& config) {
  if (!(config.dt > 0 && config.dt <= 0.1f) || config.rounds < 1 || !(config.round_s > 0) || !(config.rest_s >= 0) ||
      !(config.ring.half_size > 2 * config.ring.body_radius) || !(config.ring.body_radius > 0))
    return Error::usage("bout: dt in (0, 0.1] s, at least one round of positive length, a ring wider than two boxers");
  if (auto st = config.rules.validate(); !st) return st.error();
  Bout b;
  b.config_ = config;
  b.rng_.state = config.seed ^ 0xB0B7ull;
  anim::ActorOptions actor_options;
  actor_options.foot_locking = config.foot_locking;
  for (int i = 0; i < 2; ++i) {
    if (!sets[i]) return Error::usage(std::string("bout: no animation set for the ") + (i == 0 ? "red" : "blue") + " corner");
    auto boxer = Boxer::create(sets[i], i == 0 ? red : blue, tree, config.seed * 2 + static_cast<std::uint64_t>(i), actor_options,
                               config.tuning);
    if (!boxer) return boxer.error();
    b.boxers_.push_back(std::move(boxer).value());
    // Only what pushes: heads, torsos and legs (arms and gloves are the punches' business).
    b.bodies_[i] = BodyCapsules::build(*sets[i]);
    b.whole_[i] = b.bodies_[i];
    auto& caps = b.bodies_[i].capsules;
    caps.erase(std::remove_if(caps.begin(), caps.end(), [](const BodyCapsule& c) { return !pushes(c.group, c.group); }), caps.end());
    b.bodies_[i].nodes.clear();
    for (const auto& c : caps)
      for (int n : {c.node, c.node_b})
        if (n >= 0 && std::find(b.bodies_[i].nodes.begin(), b.bodies_[i].nodes.end(), n) == b.bodies_[i].nodes.end())
          b.bodies_[i].nodes.push_back(n);
  }
  if (config.measure_motion) {
    for (int i = 0; i < 2; ++i) {
      b.motion_.emplace_back(sets[i]->skeleton.size(), config.dt);
      b.motion_starts_[i] = b.boxers_[i].actor().player().clip_starts();
    }
    b.positions_.resize(std::max(sets[0]->skeleton.size(), sets[1]->skeleton.size()));
  }
  b.start_round();
  return b;
}

void Bout::measure(int i) {
  anim::Actor& a = boxers_[i].actor();
  for (int f = 0; f < a.foot_count(); ++f) {
    const Float3 p = a.world(a.foot_node(f)).translation;
    sliding_[i].add(f, a.foot_planted(f), p.x, p.z, config_.dt);
  }
  if (a.player().clip_starts() != motion_starts_[i]) {
    motion_[i].mark_boundary();
    motion_starts_[i] = a.player().clip_starts();
  }
  const auto model = a.model();
  for (size_t k = 0; k < model.size(); ++k) positions_[k] = {model[k].m[12], model[k].m[13], model[k].m[14]};
  motion_[i].add(std::span<const Float3>(positions_.data(), model.size()));  // his skeleton's joints
}

void Bout::emit(BoutEvent e) {
  e.time = clock_;
  if (config_.keep_log) log_.push_back(e);
  step_events_.push_back(e);
}

void Bout::start_round() {
  ++round_;
  round_time_ = 0;
  // Corners: red at -Z facing +Z, blue at +Z facing -Z, 3 m apart.
  boxers_[0].actor().set_placement({0, -1.5f, 0});
  boxers_[1].actor().set_placement({0, 1.5f, kPi});
  for (auto& m : motion_) m.restart();  // the corners are a cut, not motion
  for (auto& m : sliding_) m.restart();
  for (int i = 0; i < 2; ++i) {
    down_[i] = false;
    punch_[i].resolved = true;
    since_decision_[i] = 1e9f;
    round_knockdowns_[i] = 0;
  }
  since_contact_ = 1;  // the corners are a cut: resolve at once
  emit({BoutEvent::Type::Round, 0, 0, round_});
}

void Bout::finish(int winner, Method m) {
  finished_ = true;
  winner_ = winner;
  method_ = m;
}

void Bout::track_punch(int i) {
  auto& a = boxers_[i].actor();
  if (a.player().clip_starts() == last_start_[i]) return;  // the same clip playing on (a repeat counts as new)
  last_start_[i] = a.player().clip_starts();
  if (config_.keep_log) emit({BoutEvent::Type::Action, 0, i, -1, a.clip()});
  if (boxers_[i].kind() != ActionKind::Punch || a.striking_node() < 0) return;
  Punch p;
  p.clip = a.clip();
  p.type = std::max(0, behaviour::punch_index(a.action_id()));
  p.striker = a.striking_node();
  p.impact = a.impact_time();
  p.resolved = false;
  // The target and whether the punch is on it, drawn once (seeded).
  const auto& rules = config_.rules;
  const Boxer& d = boxers_[1 - i];
  p.head = rng_.uniform() < rules.head_share[p.type];
  const float accuracy = rules.accuracy[p.type] * (1 - rules.skill_spread / 2 + rules.skill_spread * boxers_[i].profile().skill) *
                         (1 - rules.defence * d.profile().skill);
  p.on_target = rng_.uniform() < accuracy;
  p.side = rng_.uniform() < 0.5f ? 1.0f : -1.0f;
  punch_[i] = p;
  boxers_[i].add_energy(-boxers_[i].profile().energy.punch_drain);
  ++boxers_[i].stats().thrown[p.type];
  emit({BoutEvent::Type::Throw, 0, i, static_cast<int>(boxers_[i].intention()), p.clip, p.type});
}

void Bout::aim_punch(int attacker) {
  Punch& p = punch_[attacker];
  anim::Actor& a = boxers_[attacker].actor();
  // Until the impact; a landed one on through its hold, so that it stays on the moving surface.
  if (a.clip() != p.clip || (p.resolved && !p.landed) || a.time() > p.impact + 0.1f) return;
  // The target moves slowly: re-aimed every third step, every step over the last 50 ms before the
  // impact and after a landing (where the surface matters to the centimetre).
  if (a.aiming() && !p.landed && a.time() < p.impact - 0.05f && (++p.aims % 3) != 0) return;
  Boxer& d = boxers_[1 - attacker];
  const auto& body = d.actor().set().body;
  const float glove_r = glove_radius(a.set().body);
  const auto from = a.unaimed_impact();
  if (!from) return;
  // The target's surface point facing the glove: the head's sphere, or the chest's capsule at the
  // point nearest the glove's unaimed impact. A block puts the nearer guard glove there instead.
  const anim::HitVolume* target = nullptr;
  for (const auto& v : body.volumes)
    if (v.part == (p.head ? BodyPart::Head : BodyPart::Chest)) target = &v;
  if (!target) return;
  const Transform w = d.actor().world(target->node);
  Float3 ca = w.translation + rotate(w.rotation, target->a), cb = w.translation + rotate(w.rotation, target->b);
  Float3 c, on_glove;
  segment_distance(ca, cb, *from, *from, &c, &on_glove);
  float r = target->radius;
  if (d.kind() == ActionKind::Block) {
    float best = 1e9f;
    for (const auto& v : body.volumes) {
      if (v.part != BodyPart::LeftFist && v.part != BodyPart::RightFist) continue;
      const Transform g = d.actor().world(v.node);
      const Float3 gc = g.translation + rotate(g.rotation, v.a);
      if (length(gc - *from) < best) best = length(gc - *from), c = gc, r = v.radius;
    }
  }
  // The surface faces the puncher (his chest): towards the unaimed impact would find the far side
  // of a head the punch would have gone through.
  Float3 n = a.world(BodyPart::Chest).translation - c;
  const float l = length(n);
  n = l > 1e-6f ? n * (1 / l) : Float3{0, 0, 1};
  Float3 goal = c + n * (r + glove_r);
  // The defender's layers: a block moves his guard into the punch's path in front of his head; a
  // slip moves his head off its line.
  if (d.kind() == ActionKind::Block && a.time() <= p.impact) {
    const Transform head = d.actor().world(BodyPart::Head);
    Float3 to_a = a.world(BodyPart::Chest).translation - head.translation;
    const float la = length(to_a);
    if (la > 1e-6f) (void)d.actor().guard_to(head.translation + to_a * (0.22f / la));
  }
  if (d.kind() == ActionKind::Evade && a.time() <= p.impact) {
    const Float3 side = cross(n, Float3{0, 1, 0});
    if (length(side) > 1e-6f) (void)d.actor().slip(side * p.side, 0.12f);
  }
  // Off target, or the target slipping away: beside it, never through it.
  if (!p.on_target || p.evaded) {
    Float3 side = cross(n, Float3{0, 1, 0});
    const float sl = length(side);
    side = sl > 1e-6f ? side * (p.side / sl) : Float3{p.side, 0, 0};
    goal = c + n * (0.5f * r) + side * (r + glove_r + config_.rules.miss_clearance_m);
  }
  (void)a.aim(goal);
}


void Bout::land(int attacker, int type, bool head) {
  punch_[attacker].landed = true;
  Boxer& a = boxers_[attacker];
  Boxer& d = boxers_[1 - attacker];
  const auto& rules = config_.rules;
  const float strength = 0.5f + a.profile().strength;
  const float damage = rules.damage[type] * strength * (head ? rules.head_factor : 1.0f);
  const int target = 1 - attacker;
  const bool tired = d.tired();
  d.add_energy(-damage * rules.energy_per_damage);
  hurt_[target] += damage;
  a.add_energy(a.profile().energy.land_boost);
  (head ? a.stats().landed_head : a.stats().landed_body)[type]++;
  ++d.stats().hits_taken;
  points_[attacker] += rules.points[type];
  BoutEvent e{BoutEvent::Type::Punch, 0, attacker, static_cast<int>(a.intention()), punch_[attacker].clip, type,
              head ? PunchOutcome::LandedHead : PunchOutcome::LandedBody, damage};
  emit(e);
  if (config_.learn) {
    a.stats().rewards += a.generator().learn(true) > 0;
    d.stats().punishments += d.generator().learn(false) > 0;
  }
  // A knockdown is a matter of chance: the punch, the puncher's strength, what the target has taken.
  const float chance = rules.knockdown_chance[type] * strength * (head ? 1.0f : rules.body_factor) *
                       (1 + rules.hurt_gain * hurt_[target] / d.profile().energy.max) * (tired ? rules.tired_factor : 1.0f);
  if (rng_.uniform() < chance) knock_down(target);
  else if (damage >= rules.heavy_reaction_damage) react(target, ActionId::HitReaction);
  else if (const auto fist = a.actor().striking_fist()) {
    // A light blow is layered on what he does: the head snaps or the body folds the way it travels.
    const Float3 dir = *fist - a.actor().world(BodyPart::Chest).translation;
    if (length(dir) > 1e-6f)
      (void)d.actor().flinch(dir, std::clamp(damage / std::max(rules.heavy_reaction_damage, 1e-3f), 0.25f, 1.0f),
                             head ? anim::FlinchPart::Head : anim::FlinchPart::Body);
  }
}

void Bout::react(int i, ActionId reaction) {
  [[maybe_unused]] const auto started = boxers_[i].actor().interrupt(reaction);
  assert(started.ok());  // Boxer::create refuses an asset without the (required) reactions
}

void Bout::knock_down(int i) {
  const auto& rules = config_.rules;
  Boxer& b = boxers_[i];
  down_[i] = true;
  count_[i] = 0;
  // Whether he beats the count, and when he rises, are decided now (seeded): the more knockdowns and
  // the more he has taken, the likelier he stays down.
  const float out = rules.counted_out_base + rules.counted_out_per_knockdown * b.stats().knockdowns +
                    rules.counted_out_hurt * hurt_[i] / b.profile().energy.max;
  stays_down_[i] = rng_.uniform() < out;
  rise_at_[i] = rules.rise_min_s + (rules.rise_max_s - rules.rise_min_s) * rng_.uniform();
  ++b.stats().knockdowns;
  ++round_knockdowns_[i];
  points_[1 - i] += rules.knockdown_points;
  punch_[0].resolved = punch_[1].resolved = true;
  react(i, ActionId::Fall);
  emit({BoutEvent::Type::Knockdown, 0, i});
  if (rules.knockdowns_stop > 0 && round_knockdowns_[i] >= rules.knockdowns_stop) {
    emit({BoutEvent::Type::KO, 0, i});
    finish(1 - i, Method::TKO);
  }
}

void Bout::resolve_punch(int attacker) {
  Punch& p = punch_[attacker];
  Boxer& a = boxers_[attacker];
  Boxer& d = boxers_[1 - attacker];
  if (p.resolved || a.actor().clip() != p.clip) {
    p.resolved = true;
    return;
  }
  const float t = a.actor().time();
  const ActionKind dk = d.kind();
  const float window = config_.rules.impact_window_s;
  if (t < p.impact - window) return;
  if (dk == ActionKind::Evade) p.evaded = true;  // a slip takes the head off the line (a step alone does not)
  if (t > p.impact + window) {  // the window passed: a miss
    p.resolved = true;
    (p.evaded ? a.stats().evaded : a.stats().missed)[p.type]++;
    emit({BoutEvent::Type::Punch, 0, attacker, static_cast<int>(a.intention()), p.clip, p.type,
          p.evaded ? PunchOutcome::Evaded : PunchOutcome::Missed});
    if (config_.learn && p.evaded) d.stats().rewards += d.generator().learn(true) > 0;
    return;
  }
  // The glove: the fist volume on the striking node (a sphere), against the opponent's head, chest
  // and pelvis volumes.
  const auto& body = a.actor().set().body;
  // The glove: the striking arm's fist volume (aim included), as the aim moves it.
  const auto fist = a.actor().striking_fist();
  if (!fist) return;
  const Float3 glove = *fist;
  const float glove_r = glove_radius(body);
  const float tolerance = config_.rules.contact_tolerance_m;
  int hit = -1;
  bool guard = false;
  for (const auto& v : d.actor().set().body.volumes) {
    const bool fist = v.part == BodyPart::LeftFist || v.part == BodyPart::RightFist;
    if (v.part != BodyPart::Head && v.part != BodyPart::Chest && v.part != BodyPart::Pelvis && !(fist && dk == ActionKind::Block)) continue;
    const Transform w = d.actor().world(v.node);
    const Float3 va = w.translation + rotate(w.rotation, v.a), vb = w.translation + rotate(w.rotation, v.b);
    if (segment_distance(glove, glove, va, vb) > v.radius + glove_r + tolerance) continue;
    if (fist) guard = true;
    else if (hit < 0 || v.part == BodyPart::Head) hit = static_cast<int>(v.part);
  }
  // An off-target punch is aimed to pass beside: what it grazes on its way does not land.
  if ((hit < 0 && !guard) || (!p.on_target && !guard)) return;
  p.resolved = true;
  // A block facing the attacker stops it (the glove met the guard or the covered head and body).
  if (dk == ActionKind::Block || guard) {
    const Transform dh = d.actor().world(BodyPart::Head);
    const Float3 g = rotate(dh.rotation, {0, 0, 1});
    const Float3 to_a = a.actor().world(BodyPart::Head).translation - dh.translation;
    const float ang = std::atan2(g.z * to_a.x - g.x * to_a.z, g.x * to_a.x + g.z * to_a.z);
    if (std::abs(ang) <= config_.rules.block_cone_deg * kPi / 180) {
      a.stats().blocked[p.type]++;
      emit({BoutEvent::Type::Punch, 0, attacker, static_cast<int>(a.intention()), p.clip, p.type, PunchOutcome::Blocked});
      if (config_.learn) {
        a.stats().punishments += a.generator().learn(false) > 0;
        d.stats().rewards += d.generator().learn(true) > 0;
      }
      return;
    }
  }
  land(attacker, p.type, hit == static_cast<int>(BodyPart::Head));
}

void Bout::place_capsules(int i) {
  if (capsules_placed_[i]) return;
  anim::Actor& a = boxers_[i].actor();
  bodies_[i].place([&a](int node) { return a.world(node); }, capsules_[i]);
  capsules_placed_[i] = true;
  const Float3 r = boxers_[i].position();
  float e = 0;
  for (const auto& c : capsules_[i])
    for (const Float3& p : {c.a, c.b}) e = std::max(e, std::hypot(p.x - r.x, p.z - r.z) + c.radius);
  extent_[i] = e;
}

void Bout::keep_apart() {
  const auto& ring = config_.ring;
  // The roots inside the ropes every step; bodies at the contact rate (30 Hz): a body moves a
  // centimetre or two between two checks.
  for (int i = 0; i < 2; ++i) {
    const Float3 p = boxers_[i].position();
    const float lim = ring.half_size - ring.body_radius;
    const float cx = std::clamp(p.x, -lim, lim) - p.x, cz = std::clamp(p.z, -lim, lim) - p.z;
    if (cx != 0 || cz != 0) boxers_[i].actor().correct(cx, cz);
  }
  since_contact_ += config_.dt;
  if (since_contact_ < config_.rules.contact_period_s - 1e-6f) return;
  since_contact_ = 0;
  capsules_placed_ = {false, false};
  // Inside the ropes: the whole body, not only the root (near a rope, every capsule's extent).
  for (int i = 0; i < 2; ++i) {
    const Float3 p = boxers_[i].position();
    float cx = 0, cz = 0;
    if (ring.half_size - std::max(std::abs(p.x), std::abs(p.z)) < 1.2f && !whole_[i].capsules.empty()) {
      // Every part, arms and gloves too: no body part past the rope line.
      anim::Actor& a = boxers_[i].actor();
      whole_[i].place([&a](int node) { return a.world(node); }, whole_capsules_[i]);
      float over[4] = {0, 0, 0, 0};  // past +x, -x, +z, -z
      for (const auto& c : whole_capsules_[i])
        for (const Float3& e : {c.a, c.b}) {
          over[0] = std::max(over[0], e.x + c.radius - ring.half_size), over[1] = std::max(over[1], -e.x + c.radius - ring.half_size);
          over[2] = std::max(over[2], e.z + c.radius - ring.half_size), over[3] = std::max(over[3], -e.z + c.radius - ring.half_size);
        }
      if (over[0] > 0) cx = std::min(cx, -over[0]);
      if (over[1] > 0) cx = std::max(cx, over[1]);
      if (over[2] > 0) cz = std::min(cz, -over[2]);
      if (over[3] > 0) cz = std::max(cz, over[3]);
    }
    if (cx != 0 || cz != 0) boxers_[i].actor().correct(cx, cz), capsules_placed_[i] = false;
  }
  // Then body to body (ropes first: a boxer put back inside must not end inside his opponent).
  const Float3 p0 = boxers_[0].position(), p1 = boxers_[1].position();
  const float d = std::hypot(p1.x - p0.x, p1.z - p0.z);
  // Broad phase: the bodies' reaches when last placed, with room for what they move till the next.
  const float broad = extent_[0] + extent_[1] + 0.08f;
  // Heads, torsos and legs never interpenetrate. The deepest overlap is pushed apart
  // on the canvas, shared by how freely each can move: a boxer in mid-step (no foot planted) takes
  // most of it; planted feet stay where they are (the foot locks hold them while the body moves).
  // Bodies in contact are checked again the next step (not at the contact rate), and each check
  // resolves up to three overlaps, the deepest first.
  for (int pass = 0; pass < 3 && d < broad && !bodies_[0].capsules.empty() && !bodies_[1].capsules.empty(); ++pass) {
    place_capsules(0), place_capsules(1);
    const Overlap o = deepest_overlap(capsules_[0], capsules_[1], pushes);
    if (o.depth <= 0) break;
    since_contact_ = config_.rules.contact_period_s;
    {
      float free[2];
      for (int i = 0; i < 2; ++i) {
        const auto& a = boxers_[i].actor();
        int planted = 0;
        for (int f = 0; f < a.foot_count(); ++f) planted += a.foot_planted(f);
        free[i] = down_[i] ? 0.05f : planted == 0 ? 1.0f : planted == 1 ? 0.5f : 0.25f;
      }
      // The normal from the overlap's points, or the line between the hips when they coincide.
      Float3 n = o.normal;
      if (std::abs(n.x) + std::abs(n.z) < 1e-3f && d > 1e-6f) n = Float3{(p1.x - p0.x) / d, 0, (p1.z - p0.z) / d};
      const float push = o.depth + 0.002f, total = free[0] + free[1];
      boxers_[0].actor().correct(-n.x * push * free[0] / total, -n.z * push * free[0] / total);
      boxers_[1].actor().correct(n.x * push * free[1] / total, n.z * push * free[1] / total);
      capsules_placed_ = {false, false};
    }
  }
}

void Bout::to_neutral_corner(int i) {
  // The neutral corner farther from the downed boxer (red's corner is -X -Z, blue's +X +Z).
  const float c = config_.ring.half_size - config_.rules.neutral_corner_inset_m;
  const Float3 down = boxers_[1 - i].position();
  const Float3 a{c, 0, -c}, b{-c, 0, c};
  const Float3 corner = std::hypot(a.x - down.x, a.z - down.z) > std::hypot(b.x - down.x, b.z - down.z) ? a : b;
  boxers_[i].walk_to(corner, 0.4f, down);
}

void Bout::count(int i) {
  const auto& rules = config_.rules;
  Boxer& b = boxers_[i];
  count_[i] += config_.dt;
  b.add_energy(rules.down_recovery * b.profile().energy.rest_recovery_per_second * config_.dt);
  const auto action = b.actor().action_id();
  // He rises from the floor at his count (held on the canvas until then), unless he stays down.
  if (!stays_down_[i] && action == ActionId::Fall && count_[i] >= rise_at_[i]) {
    react(i, ActionId::GetUp);
    emit({BoutEvent::Type::GetUp, 0, i});
    return;
  }
  if (action == ActionId::GetUp && b.actor().player().remaining() <= config_.dt) {
    down_[i] = false;
    since_decision_[0] = since_decision_[1] = 1e9f;  // both fight on at once
    return;
  }
  if (count_[i] >= rules.count_s && action != ActionId::GetUp) {
    emit({BoutEvent::Type::KO, 0, i});
    finish(1 - i, Method::KO);
  }
}

void Bout::step() {
  if (finished_) return;
  step_events_.clear();
  const float dt = config_.dt;
  for (int i = 0; i < 2; ++i) {
    Boxer& b = boxers_[i];
    if (down_[i]) continue;
    since_decision_[i] += dt;
    if (since_decision_[i] < config_.rules.decision_period_s - 1e-6f || !b.can_act()) continue;
    if (down_[1 - i]) {  // the other is down: to a neutral corner
      to_neutral_corner(i);
      since_decision_[i] = 0;
      continue;
    }
    boxers_[1 - i].evaluate_for_opponent();  // what b's perception reads of him, through const
    if (auto intent = b.decide(boxers_[1 - i], config_.ring)) {
      since_decision_[i] = 0;
      if (config_.keep_log) emit({BoutEvent::Type::Intention, 0, i, static_cast<int>(*intent)});
      if (config_.learn && config_.recover_punishment && *intent == behaviour::Intention::Recover && !b.tired())
        b.stats().punishments += b.generator().learn(false) > 0;
    }
  }
  for (int i = 0; i < 2; ++i) {
    anim::Actor& a = boxers_[i].actor();
    // A fallen boxer stays on the canvas: the fall holds its last frame until he rises.
    const bool lying = down_[i] && a.action_id() == ActionId::Fall && a.player().remaining() <= dt;
    if (!lying) a.step(dt);
    boxers_[i].account(dt);
    track_punch(i);
  }
  keep_apart();
  if (config_.measure_motion)
    for (int i = 0; i < 2; ++i) measure(i);
  {
    const Float3 a = boxers_[0].position(), b = boxers_[1].position();
    if (std::hypot(a.x - b.x, a.z - b.z) > 1.5f)
      for (auto& x : boxers_) x.stats().apart_time += dt;
  }
  for (int i = 0; i < 2 && !finished_; ++i)
    if (!down_[i] && !down_[1 - i]) {
      aim_punch(i);
      resolve_punch(i);
    }
  if (finished_) return;
  for (int i = 0; i < 2 && !finished_; ++i)
    if (down_[i]) count(i);
  if (finished_) return;
  clock_ += dt;
  round_time_ += dt;
  if (round_time_ >= config_.round_s - 1e-6f) {
    if (round_ >= config_.rounds) {
      const double diff = points_[0] - points_[1];
      if (std::abs(diff) < 0.5) finish(-1, Method::Draw);
      else finish(diff > 0 ? 0 : 1, Method::Decision);
      return;
    }
    // The rest: both recover for rest_s (at their rest rate) and heal part of their hurt, then the
    // next round from the corners.
    for (int i = 0; i < 2; ++i) {
      boxers_[i].add_energy(boxers_[i].profile().energy.rest_recovery_per_second * config_.rest_s);
      hurt_[i] *= 1 - config_.rules.hurt_rest_healing;
    }
    start_round();
  }
}

void Bout::evaluate_for_drawing() {
  for (auto& b : boxers_) (void)b.actor().model();
}

bool Bout::on_ropes(int i) {
  const Float3 p = boxers_[i].position();
  const float h = config_.ring.half_size - config_.ring.body_radius;
  return h - std::max(std::abs(p.x), std::abs(p.z)) < config_.ring.on_ropes;
}

BoutResult Bout::run() {
  while (!finished_) step();
  return result();
}

BoutResult Bout::result() const {
  BoutResult r;
  r.winner = winner_;
  r.method = method_;
  r.time = clock_;
  r.rounds = round_;
  r.points = points_;
  for (int i = 0; i < 2; ++i) {
    r.stats[i] = boxers_[i].stats();
    r.adjustments[i] = boxers_[i].generator().adjustments();
    r.final_energy[i] = boxers_[i].energy();
    if (config_.measure_motion) {
      auto& m = r.motion[i];
      m.contacts = sliding_[i].contacts();
      m.contact_s = sliding_[i].contact_seconds();
      m.sliding_m = sliding_[i].travel_m();
      m.worst_contact_cm = sliding_[i].worst_contact_cm();
      m.jitter = motion_[i].jitter_rms();
      m.worst_pop = motion_[i].worst_pop();
      m.mean_pop = motion_[i].mean_pop();
      m.clip_starts = motion_[i].boundaries();
    }
  }
  return r;
}

}  // namespace ringside::sim
