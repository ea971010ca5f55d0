#include "ringside/sim/realism.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ringside::sim {

using anim::BodyPart;
using anim::Float3;
using anim::Transform;

namespace {

constexpr float kPi = 3.14159265f;
constexpr float kDeg = kPi / 180;
// The measures' thresholds (docs/realism.md gives each with its reason).
constexpr float kLegDepth = 0.01f, kGloveDepth = 0.04f, kRopeSlack = 0.05f;
constexpr float kPlantedHeight = 0.03f, kPlantedVertical = 0.10f, kSlideSpeed = 0.10f;
constexpr float kFacingRange = 1.6f, kFacingAngle = 45 * kDeg;
constexpr int kHipsBins = 10000;  // 1 mm bins to 10 m (the ring's diagonal is 8.6 m)

Float3 flat(Float3 v) {
  v.y = 0;
  const float l = length(v);
  return l > 1e-6f ? v * (1 / l) : Float3{0, 0, 1};
}
float signed_angle(Float3 a, Float3 b) { return std::atan2(a.z * b.x - a.x * b.z, a.x * b.x + a.z * b.z); }

// The line of punches (head gaze + aim offset) against the direction from the head to the
// opponent's pelvis on the canvas, as Boxer::perceive measures it: radians, + left.
float facing_angle(const RealismBody& self, std::span<const Transform> mine, const RealismBody& other, std::span<const Transform> his) {
  const Transform& head = mine[self.head];
  const Float3 gaze = flat(rotate(head.rotation, {0, 0, 1}));
  const Float3 to = flat(his[other.pelvis].translation - head.translation);
  return std::remainder(signed_angle(gaze, to) - self.aim_offset, 2 * kPi);
}

bool legs_pair(CapsuleGroup a, CapsuleGroup b) {
  const auto body = [](CapsuleGroup g) { return g == CapsuleGroup::Leg || g == CapsuleGroup::Torso; };
  return (a == CapsuleGroup::Leg && body(b)) || (b == CapsuleGroup::Leg && body(a));
}
bool glove_pair(CapsuleGroup a, CapsuleGroup b) {
  const auto target = [](CapsuleGroup g) { return g == CapsuleGroup::Head || g == CapsuleGroup::Torso || g == CapsuleGroup::Arm; };
  return (a == CapsuleGroup::Glove && target(b)) || (b == CapsuleGroup::Glove && target(a));
}

// The ball of the foot: the bottom of the foot volume's front end (the volume runs from the heel,
// a, to the toe cap, b: tools/motion/body.cpp).
Float3 ball(const WorldCapsule& c) { return {c.b.x, c.b.y - c.radius, c.b.z}; }

// Whether one node is the other or on its chain up to the root (an impact may be named on the
// wrist, the hand or the knuckles, and the glove volume sit on another joint of that arm).
bool on_one_chain(std::span<const int> parents, int a, int b) {
  for (int n = a; n >= 0; n = parents[n])
    if (n == b) return true;
  for (int n = b; n >= 0; n = parents[n])
    if (n == a) return true;
  return false;
}

// The q-quantile (0..1) of a histogram of 1 mm bins, metres.
double hist_quantile(const std::vector<std::uint32_t>& h, long total, double q) {
  if (total <= 0) return 0;
  const long rank = std::max<long>(1, static_cast<long>(std::ceil(q * static_cast<double>(total))));
  long seen = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    seen += h[i];
    if (seen >= rank) return (static_cast<double>(i) + 0.5) / 1000;
  }
  return static_cast<double>(h.size()) / 1000;
}

double share(double n, double d) { return d > 0 ? n / d : 0; }

}  // namespace

int RoundBox::landed_total() const {
  int n = 0;
  for (int p = 0; p < 4; ++p) n += landed_head[p] + landed_body[p];
  return n;
}

float pose_acceleration(std::span<const Float3> a, std::span<const Float3> b, std::span<const Float3> c, float frame_dt) {
  if (a.empty()) return 0;
  double sum = 0;
  for (size_t j = 0; j < a.size(); ++j) sum += length(c[j] - b[j] * 2 + a[j]);
  return static_cast<float>(sum / static_cast<double>(a.size()) / (static_cast<double>(frame_dt) * frame_dt));
}

float clip_pop_threshold(const anim::AnimationSet& set, int pelvis, std::span<const int> joints, float frame_dt) {
  std::vector<float> acc;
  std::vector<Transform> local(set.skeleton.size());
  std::vector<anim::Float4x4> model(set.skeleton.size());
  std::vector<Float3> rel[3];
  for (const auto& clip : set.clips) {
    int have = 0;
    for (int k = 0; static_cast<float>(k) * frame_dt <= clip.duration + 1e-6f; ++k) {
      anim::SampleJob{&set.skeleton, &clip, static_cast<float>(k) * frame_dt, anim::Wrap::Clamp, nullptr, local}.sample();
      anim::LocalToModelJob{&set.skeleton, local, {}, model}.compute();
      std::swap(rel[0], rel[1]);
      std::swap(rel[1], rel[2]);
      rel[2].resize(joints.size());
      const Float3 p{model[pelvis].m[12], model[pelvis].m[13], model[pelvis].m[14]};
      for (size_t j = 0; j < joints.size(); ++j) {
        const auto& m = model[joints[j]].m;
        rel[2][j] = Float3{m[12], m[13], m[14]} - p;
      }
      if (++have >= 3) acc.push_back(pose_acceleration(rel[0], rel[1], rel[2], frame_dt));
    }
  }
  if (acc.empty()) return 1e9f;
  const size_t k = std::min(acc.size() - 1, static_cast<size_t>(std::floor(0.999 * static_cast<double>(acc.size()))));
  std::nth_element(acc.begin(), acc.begin() + static_cast<long>(k), acc.end());
  return acc[k];
}

RealismBody RealismBody::of(const anim::AnimationSet& set, float aim_offset, float frame_dt, std::string performer) {
  RealismBody b;
  b.performer = std::move(performer);
  b.capsules = BodyCapsules::build(set);
  b.parents.assign(set.skeleton.parents.begin(), set.skeleton.parents.end());
  b.pelvis = set.body.node(BodyPart::Pelvis);
  b.head = set.body.node(BodyPart::Head);
  for (size_t i = 0; i < set.skeleton.size(); ++i)
    if (i >= set.skeleton.end_site.size() || !set.skeleton.end_site[i]) b.joints.push_back(static_cast<int>(i));
  // BodyCapsules::build puts the body's volumes first, in order.
  for (size_t i = 0; i < set.body.volumes.size() && i < b.capsules.capsules.size(); ++i)
    if (set.body.volumes[i].part == BodyPart::LeftFoot || set.body.volumes[i].part == BodyPart::RightFoot)
      b.foot_capsules.push_back(static_cast<int>(i));
  b.aim_offset = aim_offset;
  b.pop_threshold = b.pelvis >= 0 ? clip_pop_threshold(set, b.pelvis, b.joints, frame_dt) : 1e9f;
  return b;
}

std::vector<RealismEvent> realism_events(const Bout& bout, int frame) {
  std::vector<RealismEvent> out;
  for (const auto& e : bout.step_events()) {
    if (e.type == BoutEvent::Type::Intention || e.type == BoutEvent::Type::Action) continue;
    RealismEvent r;
    r.type = e.type, r.frame = frame, r.time = e.time, r.boxer = e.boxer, r.punch = e.punch, r.outcome = e.outcome;
    if (e.type == BoutEvent::Type::Round) r.round = e.intention, r.punch = -1;
    if (e.type == BoutEvent::Type::Punch && (e.outcome == PunchOutcome::LandedHead || e.outcome == PunchOutcome::LandedBody))
      r.striker = bout.boxer(e.boxer).actor().striking_node();
    out.push_back(r);
  }
  return out;
}

void world_from_local(std::span<const int> parents, std::span<const Transform> local, std::vector<Transform>& world) {
  world.resize(local.size());
  for (size_t i = 0; i < local.size(); ++i) world[i] = parents[i] < 0 ? local[i] : world[parents[i]] * local[i];
}

void RealismData::merge(const RealismData& o) {
  frames += o.frames;
  if (hips_mm.size() < o.hips_mm.size()) hips_mm.resize(o.hips_mm.size(), 0);
  for (size_t i = 0; i < o.hips_mm.size(); ++i) hips_mm[i] += o.hips_mm[i];
  legs_frames += o.legs_frames, legs_episodes += o.legs_episodes, glove_deep_episodes += o.glove_deep_episodes;
  landed_m.insert(landed_m.end(), o.landed_m.begin(), o.landed_m.end());
  rope_frames += o.rope_frames;
  rope_worst_m = std::max(rope_worst_m, o.rope_worst_m);
  planted += o.planted, sliding += o.sliding, pose_frames += o.pose_frames, pops += o.pops;
  close_frames += o.close_frames, facing += o.facing, throws += o.throws, throws_off += o.throws_off;
  for (const auto& r : o.rounds) {
    auto it = std::find_if(rounds.begin(), rounds.end(), [&](const RoundBox& x) { return x.round == r.round && x.boxer == r.boxer; });
    if (it == rounds.end()) {
      rounds.push_back(r);
      continue;
    }
    it->seconds += r.seconds;
    for (int p = 0; p < 4; ++p) it->thrown[p] += r.thrown[p], it->landed_head[p] += r.landed_head[p], it->landed_body[p] += r.landed_body[p];
    it->knockdowns += r.knockdowns, it->windows += r.windows, it->idle_windows += r.idle_windows;
  }
  std::stable_sort(rounds.begin(), rounds.end(), [](const RoundBox& a, const RoundBox& b) {
    return a.round != b.round ? a.round < b.round : a.boxer < b.boxer;
  });
  for (int c = 0; c < 2; ++c) recover_s[c] += o.recover_s[c], intention_s[c] += o.intention_s[c];
  bouts += o.bouts;
}

RealismMeter::RealismMeter(std::array<RealismBody, 2> bodies, float ring_half_size, float frame_dt)
    : bodies_(std::move(bodies)), half_(ring_half_size), dt_(frame_dt) {
  data_.frame_dt = frame_dt;
  data_.hips_mm.assign(kHipsBins, 0);
}

RealismMeter RealismMeter::for_bout(const Bout& bout, std::array<std::string, 2> performers) {
  std::array<RealismBody, 2> bodies;
  for (int c = 0; c < 2; ++c)
    bodies[c] = RealismBody::of(bout.boxer(c).actor().set(), bout.boxer(c).aim_offset(), 1.0f / 30, std::move(performers[c]));
  return RealismMeter(std::move(bodies), bout.config().ring.half_size);
}

void RealismMeter::add_event(const RealismEvent& e) {
  using T = BoutEvent::Type;
  const auto box = [&](int boxer) -> RoundBox* {
    for (auto it = data_.rounds.rbegin(); it != data_.rounds.rend(); ++it)
      if (it->boxer == boxer) return &*it;
    return nullptr;
  };
  if (e.type != T::Round && data_.rounds.empty()) add_event({T::Round, e.frame, 0, 0, -1, PunchOutcome::Missed, -1, 1});
  switch (e.type) {
    case T::Round:
      if (!data_.rounds.empty()) close_round(e.time, data_);
      round_start_ = e.time;
      for (int b = 0; b < 2; ++b) {
        RoundBox r;
        r.round = e.round, r.boxer = b;
        data_.rounds.push_back(r);
        round_throws_[b].clear();
      }
      cut_ = true;  // the corners: a cut, not motion
      for (int a = 0; a < 2; ++a)
        if (landing_[a].active) finish_landing(a);
      break;
    case T::Throw:
      if (e.punch >= 0 && e.punch < 4) ++box(e.boxer)->thrown[e.punch];
      round_throws_[e.boxer].push_back(e.time);
      pending_throws_.push_back(e);
      if (!live_landings_ && landing_[e.boxer].active) finish_landing(e.boxer);  // his next punch: the last one's clip ended
      break;
    case T::Punch:
      if (e.outcome == PunchOutcome::LandedHead || e.outcome == PunchOutcome::LandedBody) {
        const bool head = e.outcome == PunchOutcome::LandedHead;
        if (e.punch >= 0 && e.punch < 4) ++(head ? box(e.boxer)->landed_head : box(e.boxer)->landed_body)[e.punch];
        if (landing_[e.boxer].active) finish_landing(e.boxer);
        Landing& l = landing_[e.boxer];
        l = Landing{};
        l.active = e.striker >= 0;
        l.striker = e.striker, l.target_boxer = 1 - e.boxer, l.head = head;
      }
      break;
    case T::Knockdown:
      ++box(e.boxer)->knockdowns;
      if (!live_landings_ && landing_[e.boxer].active) finish_landing(e.boxer);
      break;
    default: break;
  }
}

float RealismMeter::glove_distance(int attacker, const std::vector<WorldCapsule>& mine, const std::vector<WorldCapsule>& his,
                                   const Landing& l) const {
  // The striking glove: the glove volume on the striking node, else (an impact named on another
  // joint of the arm) the glove volume on its chain.
  const auto& caps = bodies_[attacker].capsules.capsules;
  int glove = -1;
  for (size_t i = 0; i < caps.size(); ++i)
    if (caps[i].group == CapsuleGroup::Glove && caps[i].node == l.striker) glove = static_cast<int>(i);
  for (size_t i = 0; i < caps.size() && glove < 0; ++i)
    if (caps[i].group == CapsuleGroup::Glove && on_one_chain(bodies_[attacker].parents, caps[i].node, l.striker)) glove = static_cast<int>(i);
  if (glove < 0) return 1e9f;
  const WorldCapsule& g = mine[glove];
  float best = 1e9f;
  for (const auto& t : his) {
    if (t.group != (l.head ? CapsuleGroup::Head : CapsuleGroup::Torso)) continue;
    best = std::min(best, segment_distance(g.a, g.b, t.a, t.b) - g.radius - t.radius);
  }
  return best;
}

void RealismMeter::follow(int attacker, float d) {
  Landing& l = landing_[attacker];
  if (d > l.last + 1e-4f && l.best < 1e8f) {  // the glove moves away: its extension is over
    finish_landing(attacker);
    return;
  }
  l.best = std::min(l.best, d);
  l.last = d;
}

void RealismMeter::finish_landing(int attacker) {
  Landing& l = landing_[attacker];
  if (l.active && l.best < 1e8f) data_.landed_m.push_back(l.best);
  l.active = false;
}

void RealismMeter::close_round(double end, RealismData& into) const {
  const double seconds = std::max(0.0, end - round_start_);
  for (auto it = into.rounds.rbegin(); it != into.rounds.rend() && it - into.rounds.rbegin() < 2; ++it) {
    RoundBox& r = *it;
    r.seconds = seconds;
    r.windows = static_cast<int>(std::floor(seconds / 10 + 1e-9));
    r.idle_windows = 0;
    for (int k = 0; k < r.windows; ++k) {
      const double a = round_start_ + 10.0 * k, b = a + 10;
      const auto& t = round_throws_[r.boxer];
      if (std::none_of(t.begin(), t.end(), [&](double x) { return x >= a && x < b; })) ++r.idle_windows;
    }
  }
}

void RealismMeter::add_frame(std::span<const Transform> red, std::span<const Transform> blue) {
  const std::span<const Transform> w[2] = {red, blue};
  for (int c = 0; c < 2; ++c) bodies_[c].capsules.place([&](int n) { return w[c][n]; }, caps_[c]);
  if (cut_) history_ = 0, cut_ = false;
  ++data_.frames;
  // Spacing: pelvis to pelvis on the canvas.
  const Float3 p0 = w[0][bodies_[0].pelvis].translation, p1 = w[1][bodies_[1].pelvis].translation;
  const float hips = std::hypot(p0.x - p1.x, p0.z - p1.z);
  ++data_.hips_mm[std::min<size_t>(kHipsBins - 1, static_cast<size_t>(hips * 1000))];
  // Legs through the opponent, gloves deep inside him: episodes are runs of frames.
  const bool legs = deepest_overlap(caps_[0], caps_[1], legs_pair).depth > kLegDepth;
  const bool glove = deepest_overlap(caps_[0], caps_[1], glove_pair).depth > kGloveDepth;
  data_.legs_frames += legs;
  data_.legs_episodes += legs && !legs_in_;
  data_.glove_deep_episodes += glove && !glove_in_;
  legs_in_ = legs, glove_in_ = glove;
  // The ropes: the farthest capsule extremity past the rope line.
  float rope = -1e9f;
  for (const auto& caps : caps_)
    for (const auto& k : caps)
      for (const Float3& p : {k.a, k.b}) rope = std::max(rope, std::max(std::abs(p.x), std::abs(p.z)) + k.radius - half_);
  data_.rope_worst_m = std::max<double>(data_.rope_worst_m, rope);
  data_.rope_frames += rope > kRopeSlack;
  for (int c = 0; c < 2; ++c) {
    const RealismBody& b = bodies_[c];
    // Feet: planted (low, not rising or sinking) and sliding on the canvas.
    for (size_t f = 0; f < b.foot_capsules.size() && f < 2; ++f) {
      const Float3 s = ball(caps_[c][b.foot_capsules[f]]);
      if (history_ >= 1) {
        const Float3 q = foot_prev_[c][f];
        const bool planted = s.y < kPlantedHeight && std::abs(s.y - q.y) < kPlantedVertical * dt_;
        data_.planted += planted;
        data_.sliding += planted && std::hypot(s.x - q.x, s.z - q.z) > kSlideSpeed * dt_;
      }
      foot_prev_[c][f] = s;
    }
    // Pops: pose acceleration above the clips' own 99.9th percentile.
    std::swap(rel_[c][0], rel_[c][1]);
    std::swap(rel_[c][1], rel_[c][2]);
    auto& now = rel_[c][2];
    now.resize(b.joints.size());
    const Float3 pelvis = w[c][b.pelvis].translation;
    for (size_t j = 0; j < b.joints.size(); ++j) now[j] = w[c][b.joints[j]].translation - pelvis;
    if (history_ >= 2) {
      ++data_.pose_frames;
      data_.pops += pose_acceleration(rel_[c][0], rel_[c][1], now, dt_) > b.pop_threshold;
    }
    // Facing within punching range.
    if (hips < kFacingRange) {
      ++data_.close_frames;
      data_.facing += std::abs(facing_angle(b, w[c], bodies_[1 - c], w[1 - c])) <= kFacingAngle;
    }
  }
  for (const auto& t : pending_throws_) {
    ++data_.throws;
    data_.throws_off += std::abs(facing_angle(bodies_[t.boxer], w[t.boxer], bodies_[1 - t.boxer], w[1 - t.boxer])) > kFacingAngle;
  }
  pending_throws_.clear();
  // Landed gloves, frame by frame (observe() follows them every step instead).
  if (!live_landings_)
    for (int a = 0; a < 2; ++a)
      if (landing_[a].active) follow(a, glove_distance(a, caps_[a], caps_[1 - a], landing_[a]));
  ++history_;
}

void RealismMeter::set_intentions(int corner, double recover_s, double total_s) {
  data_.recover_s[corner] = recover_s;
  data_.intention_s[corner] = total_s;
}

void RealismMeter::set_end(double clock) { end_clock_ = clock; }

void RealismMeter::observe(Bout& bout) {
  live_landings_ = true;
  if (!live_started_) live_started_ = true, next_sample_ = 0;
  for (const auto& e : realism_events(bout, frames())) {
    add_event(e);
    if (e.type == BoutEvent::Type::Punch && landing_[e.boxer].active) landing_[e.boxer].clip_start = bout.boxer(e.boxer).actor().player().clip_starts();
  }
  // Landed gloves every step, until the punch's clip ends or the glove moves away.
  for (int a = 0; a < 2; ++a) {
    Landing& l = landing_[a];
    if (!l.active) continue;
    if (bout.boxer(a).actor().player().clip_starts() != l.clip_start) {
      finish_landing(a);
      continue;
    }
    for (int c : {a, 1 - a}) {
      anim::Actor& actor = bout.boxer(c).actor();
      bodies_[c].capsules.place([&](int n) { return actor.world(n); }, caps_[c]);
    }
    follow(a, glove_distance(a, caps_[a], caps_[1 - a], l));
  }
  if (!(bout.clock() < next_sample_)) {
    bout.evaluate_for_drawing();
    for (int c = 0; c < 2; ++c) world_from_local(bodies_[c].parents, bout.boxer(c).actor().pose(), world_[c]);
    add_frame(world_[0], world_[1]);
    next_sample_ += 1.0 / 30;
  }
  for (int c = 0; c < 2; ++c) {
    const auto& s = bout.boxer(c).stats();
    set_intentions(c, s.intention_time[static_cast<int>(behaviour::Intention::Recover)], s.time);
  }
  set_end(bout.clock());
}

RealismData RealismMeter::data() const {
  RealismData d = data_;
  if (!d.rounds.empty()) close_round(end_clock_, d);
  for (const auto& l : landing_)  // landings still followed: their deepest so far
    if (l.active && l.best < 1e8f) d.landed_m.push_back(l.best);
  return d;
}

const RealismCheck* RealismReport::find(const std::string& key) const {
  for (const auto& c : checks)
    if (c.key == key) return &c;
  return nullptr;
}

bool RealismReport::pass() const {
  return std::all_of(checks.begin(), checks.end(), [](const RealismCheck& c) { return !c.measured || !c.has_target || c.pass; });
}

RealismReport realism_report(const RealismData& d) {
  RealismReport r;
  r.minutes = static_cast<double>(d.frames) * d.frame_dt / 60;
  long hips_total = 0;
  for (auto n : d.hips_mm) hips_total += n;
  for (int k = 0; k < 9; ++k) r.hips_deciles[k] = hist_quantile(d.hips_mm, hips_total, (k + 1) / 10.0);
  long in_range = 0, close = 0, clamp = 0, window = 0;
  for (size_t i = 0; i < d.hips_mm.size(); ++i) {
    if (i >= 900 && i < 1400) in_range += d.hips_mm[i];
    if (i < 800) close += d.hips_mm[i];
  }
  // The largest share within any +-1 cm window: a sliding sum over 21 bins of 1 mm.
  for (size_t i = 0; i < d.hips_mm.size(); ++i) {
    window += d.hips_mm[i];
    if (i >= 21) window -= d.hips_mm[i - 21];
    clamp = std::max(clamp, window);
  }
  std::vector<float> landed = d.landed_m;
  std::sort(landed.begin(), landed.end());
  r.landed = static_cast<long>(landed.size());
  long within = 0;
  for (float v : landed) within += v >= -0.04f - 1e-6f && v <= 0.03f + 1e-6f;
  for (int k = 0; k < 9 && !landed.empty(); ++k) {
    const size_t i = std::min(landed.size() - 1, static_cast<size_t>(std::max(0.0, std::ceil((k + 1) / 10.0 * landed.size()) - 1)));
    r.landed_deciles_cm[k] = landed[i] * 100.0;
  }
  r.rope_worst_cm = d.frames > 0 ? d.rope_worst_m * 100 : 0;
  r.rounds = d.rounds;
  // CompuBox over every round and both boxers.
  double boxer_seconds = 0;
  long thrown = 0, landed_n = 0, head = 0, knockdowns = 0, windows = 0, idle = 0;
  std::array<long, 4> thrown_by{}, landed_by{};
  for (const auto& b : d.rounds) {
    boxer_seconds += b.seconds;
    for (int p = 0; p < 4; ++p) {
      thrown_by[p] += b.thrown[p];
      landed_by[p] += b.landed_head[p] + b.landed_body[p];
      head += b.landed_head[p];
    }
    knockdowns += b.knockdowns, windows += b.windows, idle += b.idle_windows;
  }
  for (int p = 0; p < 4; ++p) thrown += thrown_by[p], landed_n += landed_by[p];
  const double rounds_boxer = boxer_seconds / 180;  // 3-minute rounds, per boxer
  const double jab = share(landed_by[0], thrown_by[0]);
  const double power = share(landed_by[1] + landed_by[2] + landed_by[3], thrown_by[1] + thrown_by[2] + thrown_by[3]);
  const double minutes = r.minutes;
  const double boxer_minutes = 2 * minutes;
  const double recover = share(d.recover_s[0] + d.recover_s[1], d.intention_s[0] + d.intention_s[1]);

  const auto add = [&](std::string key, std::string label, double value, std::string unit, std::string target, bool pass, bool measured = true,
                       bool has_target = true) {
    RealismCheck c{std::move(key), std::move(label), std::move(unit), std::move(target), value, measured, pass, has_target};
    r.checks.push_back(std::move(c));
  };
  const double in_range_pct = 100 * share(in_range, hips_total), close_pct = 100 * share(close, hips_total),
               clamp_pct = 100 * share(clamp, hips_total);
  const bool frames = hips_total > 0;
  add("hipsInRange", "hips distance within 0.9-1.4 m", in_range_pct, "%", ">= 55", in_range_pct >= 55, frames);
  add("hipsClose", "hips distance under 0.8 m", close_pct, "%", "<= 10", close_pct <= 10, frames);
  add("hipsClamp", "largest share in a +-1 cm window", clamp_pct, "%", "<= 2", clamp_pct <= 2, frames);
  const double legs_pct = 100 * share(d.legs_frames, d.frames);
  add("legsThrough", "legs through the opponent (> 1 cm)", legs_pct, "% of frames", "<= 0.5", legs_pct <= 0.5, frames);
  add("legsThroughPerMinute", "legs-through episodes", share(d.legs_episodes, minutes), "per minute", "", true, frames, false);
  const double glove_pm = share(d.glove_deep_episodes, minutes);
  add("gloveDeepPerMinute", "glove more than 4 cm inside", glove_pm, "per minute", "<= 1", glove_pm <= 1, frames);
  const double within_pct = 100 * share(within, r.landed);
  add("landedSurface", "landed punches within -4..+3 cm of the surface", within_pct, "%", ">= 90", within_pct >= 90, r.landed > 0);
  add("ropeFrames", "frames with a body part > 5 cm past the ropes", static_cast<double>(d.rope_frames), "frames", "0", d.rope_frames == 0, frames);
  add("ropeWorst", "worst excursion past the rope line", r.rope_worst_cm, "cm", "", true, frames, false);
  const double slide_pct = 100 * share(d.sliding, d.planted);
  add("footSliding", "planted foot frames sliding > 10 cm/s", slide_pct, "%", "<= 2", slide_pct <= 2, d.planted > 0);
  const double pops_pm = share(d.pops, boxer_minutes);
  add("popsPerMinute", "pops (above the clips' 99.9th percentile)", pops_pm, "per boxer-minute", "<= 10", pops_pm <= 10, d.pose_frames > 0);
  const double facing_pct = 100 * share(d.facing, d.close_frames);
  add("facing", "facing within 45 deg (within 1.6 m)", facing_pct, "% of time", ">= 85", facing_pct >= 85, d.close_frames > 0);
  const double off_pct = 100 * share(d.throws_off, d.throws);
  add("throwsOffLine", "punches thrown > 45 deg off", off_pct, "%", "<= 10", off_pct <= 10, d.throws > 0);
  const double per_round = share(thrown, rounds_boxer);
  const bool rounds = boxer_seconds > 0;
  add("thrownPerRound", "thrown per boxer per 3-min round", per_round, "punches", "40-70", per_round >= 40 && per_round <= 70, rounds);
  const double landed_pct = 100 * share(landed_n, thrown);
  add("landedShare", "landed of thrown", landed_pct, "%", "25-40", landed_pct >= 25 && landed_pct <= 40, thrown > 0);
  add("jabLanded", "jabs landed of thrown", 100 * jab, "%", "< power punches'", jab < power, thrown_by[0] > 0 && thrown > thrown_by[0]);
  add("powerLanded", "power punches landed of thrown", 100 * power, "%", "", true, thrown > thrown_by[0], false);
  const double head_pct = 100 * share(head, landed_n);
  add("headShare", "landed to the head", head_pct, "%", ">= 50", head_pct >= 50, landed_n > 0);
  const double kd = share(knockdowns, rounds_boxer / 2 * 1.0);
  add("knockdownsPerRound", "knockdowns per round", kd, "per round", "<= 0.3", kd <= 0.3, rounds);
  add("recoverShare", "recover intention of the bout", 100 * recover, "%", "<= 20", 100 * recover <= 20, d.intention_s[0] + d.intention_s[1] > 0);
  const double idle_pct = 100 * share(idle, windows);
  add("idleWindows", "10-second windows without a punch thrown", idle_pct, "%", "<= 20", idle_pct <= 20, windows > 0);
  return r;
}

}  // namespace ringside::sim
