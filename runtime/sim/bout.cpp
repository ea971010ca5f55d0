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
// Energy a landed punch drains, by type (jab, cross, hook, uppercut), before the attacker's
// strength factor (0.5 + strength) and the head factor; points a landed punch scores.
constexpr float kDamage[4] = {4, 8, 10, 12};
constexpr float kHeadFactor = 1.25f;
constexpr double kPoints[4] = {1, 2, 2, 3};
constexpr double kKnockdownPoints = 5;

float segment_distance(Float3 p, Float3 a, Float3 b) {
  const Float3 ab = b - a;
  const float l2 = dot(ab, ab);
  const float t = l2 > 1e-12f ? std::clamp(dot(p - a, ab) / l2, 0.0f, 1.0f) : 0.0f;
  return length(p - (a + ab * t));
}

}  // namespace

Result<Bout> Bout::create(std::shared_ptr<const anim::AnimationSet> set, const BoxerProfile& red, const BoxerProfile& blue,
                          const behaviour::IntentionTree& tree, const BoutConfig& config) {
  return create(std::array<std::shared_ptr<const anim::AnimationSet>, 2>{set, set}, red, blue, tree, config);
}

Result<Bout> Bout::create(std::array<std::shared_ptr<const anim::AnimationSet>, 2> sets, const BoxerProfile& red,
                          const BoxerProfile& blue, const behaviour::IntentionTree& tree, const BoutConfig& config) {
  if (!(config.dt > 0 && config.dt <= 0.1f) || config.rounds < 1 || !(config.round_s > 0) || !(config.rest_s >= 0) ||
      !(config.ring.half_size > 2 * config.ring.body_radius) || !(config.ring.body_radius > 0))
    return Error::usage("bout: dt in (0, 0.1] s, at least one round of positive length, a ring wider than two boxers");
  Bout b;
  b.config_ = config;
  anim::ActorOptions actor_options;
  actor_options.foot_locking = config.foot_locking;
  for (int i = 0; i < 2; ++i) {
    if (!sets[i]) return Error::usage(std::string("bout: no animation set for the ") + (i == 0 ? "red" : "blue") + " corner");
    auto boxer = Boxer::create(sets[i], i == 0 ? red : blue, tree, config.seed * 2 + static_cast<std::uint64_t>(i), actor_options);
    if (!boxer) return boxer.error();
    b.boxers_.push_back(std::move(boxer).value());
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
  }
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
  punch_[i] = p;
  boxers_[i].add_energy(-boxers_[i].profile().energy.punch_drain);
  ++boxers_[i].stats().thrown[p.type];
  emit({BoutEvent::Type::Throw, 0, i, static_cast<int>(boxers_[i].intention()), p.clip, p.type});
}

void Bout::land(int attacker, int type, bool head) {
  Boxer& a = boxers_[attacker];
  Boxer& d = boxers_[1 - attacker];
  const float damage = kDamage[type] * (0.5f + a.profile().strength) * (head ? kHeadFactor : 1.0f);
  d.add_energy(-damage);
  a.add_energy(a.profile().energy.land_boost);
  (head ? a.stats().landed_head : a.stats().landed_body)[type]++;
  ++d.stats().hits_taken;
  points_[attacker] += kPoints[type];
  BoutEvent e{BoutEvent::Type::Punch, 0, attacker, static_cast<int>(a.intention()), punch_[attacker].clip, type,
              head ? PunchOutcome::LandedHead : PunchOutcome::LandedBody, damage};
  emit(e);
  if (config_.learn) {
    a.stats().rewards += a.generator().learn(true) > 0;
    d.stats().punishments += d.generator().learn(false) > 0;
  }
  if (d.energy() <= 0 || (damage >= config_.heavy_blow && d.tired())) knock_down(1 - attacker);
  else react(1 - attacker, ActionId::HitReaction);
}

void Bout::react(int i, ActionId reaction) {
  [[maybe_unused]] const auto started = boxers_[i].actor().interrupt(reaction);
  assert(started.ok());  // Boxer::create refuses an asset without the (required) reactions
}

void Bout::knock_down(int i) {
  down_[i] = true;
  count_[i] = 0;
  ++boxers_[i].stats().knockdowns;
  points_[1 - i] += kKnockdownPoints;
  react(i, ActionId::Fall);
  emit({BoutEvent::Type::Knockdown, 0, i});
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
  if (t < p.impact - config_.impact_window_s) return;
  if (dk == ActionKind::Evade || dk == ActionKind::Step) p.evaded = true;
  if (t > p.impact + config_.impact_window_s) {  // the window passed: a miss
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
  Float3 glove_c{0, 0, 0};
  float glove_r = 0.07f;
  for (const auto& v : body.volumes)
    if (v.node == p.striker) glove_c = v.a, glove_r = v.radius;
  const Transform sw = a.actor().world(p.striker);
  const Float3 glove = sw.translation + rotate(sw.rotation, glove_c);
  int hit = -1;
  for (const auto& v : d.actor().set().body.volumes) {
    if (v.part != BodyPart::Head && v.part != BodyPart::Chest && v.part != BodyPart::Pelvis) continue;
    const Transform w = d.actor().world(v.node);
    const Float3 va = w.translation + rotate(w.rotation, v.a), vb = w.translation + rotate(w.rotation, v.b);
    if (segment_distance(glove, va, vb) <= v.radius + glove_r && (hit < 0 || v.part == BodyPart::Head)) hit = static_cast<int>(v.part);
  }
  if (hit < 0) return;
  p.resolved = true;
  // A block facing the attacker stops it.
  if (dk == ActionKind::Block) {
    const Transform dh = d.actor().world(BodyPart::Head);
    const Float3 g = rotate(dh.rotation, {0, 0, 1});
    const Float3 to_a = a.actor().world(BodyPart::Head).translation - dh.translation;
    const float ang = std::atan2(g.z * to_a.x - g.x * to_a.z, g.x * to_a.x + g.z * to_a.z);
    if (std::abs(ang) <= 60 * kPi / 180) {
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

void Bout::keep_apart() {
  const auto& ring = config_.ring;
  const float lim = ring.half_size - ring.body_radius;
  Float3 p[2] = {boxers_[0].position(), boxers_[1].position()};
  // Apart: each pushed back half the overlap along the line between them.
  const float dx = p[1].x - p[0].x, dz = p[1].z - p[0].z, d = std::hypot(dx, dz), min_d = 2 * ring.body_radius;
  if (d < min_d) {
    const float ux = d > 1e-6f ? dx / d : 1.0f, uz = d > 1e-6f ? dz / d : 0.0f, push = 0.5f * (min_d - d);
    boxers_[0].actor().correct(-ux * push, -uz * push);
    boxers_[1].actor().correct(ux * push, uz * push);
    p[0].x -= ux * push, p[0].z -= uz * push, p[1].x += ux * push, p[1].z += uz * push;
  }
  // Inside the ropes.
  for (int i = 0; i < 2; ++i) {
    const float cx = std::clamp(p[i].x, -lim, lim) - p[i].x, cz = std::clamp(p[i].z, -lim, lim) - p[i].z;
    if (cx != 0 || cz != 0) boxers_[i].actor().correct(cx, cz);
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
    if (since_decision_[i] >= config_.decision_period_s - 1e-6f && b.can_act() && !down_[1 - i]) {
      boxers_[1 - i].evaluate_for_opponent();  // what b's perception reads of him, through const
      if (auto intent = b.decide(boxers_[1 - i], config_.ring)) {
        since_decision_[i] = 0;
        if (config_.keep_log) emit({BoutEvent::Type::Intention, 0, i, static_cast<int>(*intent)});
        if (config_.learn && config_.recover_punishment && *intent == behaviour::Intention::Recover && !b.tired())
          b.stats().punishments += b.generator().learn(false) > 0;
      }
    }
  }
  for (int i = 0; i < 2; ++i) {
    boxers_[i].actor().step(dt);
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
  for (int i = 0; i < 2; ++i)
    if (!down_[i] && !down_[1 - i]) resolve_punch(i);
  // Knockdowns: the count runs while the boxer rests on the canvas; up with enough energy in time.
  for (int i = 0; i < 2; ++i) {
    if (!down_[i]) continue;
    Boxer& b = boxers_[i];
    count_[i] += dt;
    b.add_energy(config_.down_recovery * b.profile().energy.rest_recovery_per_second * dt);
    const auto action = [&b] { return b.actor().action_id(); };
    const bool fallen = action() != ActionId::Fall || b.actor().player().remaining() <= 0;
    if (fallen && b.energy() >= config_.get_up_fraction * b.profile().energy.max && action() != ActionId::GetUp) {
      react(i, ActionId::GetUp);
      emit({BoutEvent::Type::GetUp, 0, i});
    }
    if (action() == ActionId::GetUp && b.actor().player().remaining() <= dt) down_[i] = false;
    if (down_[i] && count_[i] >= config_.count_s && action() != ActionId::GetUp) {
      emit({BoutEvent::Type::KO, 0, i});
      finish(1 - i, Method::KO);
      return;
    }
  }
  clock_ += dt;
  round_time_ += dt;
  if (round_time_ >= config_.round_s - 1e-6f) {
    if (round_ >= config_.rounds) {
      const double diff = points_[0] - points_[1];
      if (std::abs(diff) < 0.5) finish(-1, Method::Draw);
      else finish(diff > 0 ? 0 : 1, Method::Decision);
      return;
    }
    // The rest: both recover for rest_s (at their rest rate), then the next round from the corners.
    for (auto& b : boxers_) b.add_energy(b.profile().energy.rest_recovery_per_second * config_.rest_s);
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
