// Retargeting between performers (docs/retarget.md): the joint pairing by body role, the
// world-aligned rotation transfer, the root scaled by the legs, foot locking and the impact IK, and
// the metrics of every retargeted clip.
#include "ringside/retarget/retarget.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "ringside/anim/foot_lock.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/motion/body.hpp"
#include "ringside/motion/clean.hpp"
#include "ringside/motion/segment.hpp"

namespace ringside::pipeline {

namespace {

// Limbs bent less than this (the angle between their two bones) have no meaningful bend direction.
constexpr double kMinBendRad = 15 * 3.14159265358979323846 / 180;

using Pose = std::vector<LocalTransform>;

// One side of the retarget: a skeleton, its body roles and rest pose, and its proportions.
struct Skeleton {
  const Take* take = nullptr;
  BodyRoles roles;
  Pose rest_local, rest_world;
  double leg_length = 0;       // rest height of the pelvis centre (between the hips) above the feet's lowest point
  double arm_length[2] = {0, 0};
};

// Where the legs leave the body: the midpoint of the two hip joints (the legs' upper joints).
glm::dvec3 pelvis_centre(const BodyRoles& roles, const std::vector<LocalTransform>& world) {
  return (world[roles.legs[0].upper].translation + world[roles.legs[1].upper].translation) * 0.5;
}

Result<Skeleton> skeleton_of(const Take& take, const std::string& which) {
  auto roles = find_body_roles(take);
  if (!roles) {
    Error e = roles.error();
    e.where.message = "the " + which + " skeleton: " + e.where.message;
    return e;
  }
  Skeleton s;
  s.take = &take;
  s.roles = std::move(roles).value();
  rest_local_pose(take, s.rest_local);
  local_to_world(take, s.rest_local, s.rest_world);
  const double pelvis = pelvis_centre(s.roles, s.rest_world).y;
  double floor = pelvis;
  for (const auto& leg : s.roles.legs)
    for (int n : leg.chain) floor = std::min(floor, s.rest_world[n].translation.y);
  s.leg_length = pelvis - floor;
  for (int a = 0; a < 2; ++a) {
    const Limb& l = s.roles.arms[a];
    s.arm_length[a] = glm::distance(s.rest_world[l.upper].translation, s.rest_world[l.middle].translation) +
                      glm::distance(s.rest_world[l.middle].translation, s.rest_world[l.lower].translation);
  }
  if (!(s.leg_length > 0.1) || !(s.arm_length[0] > 0.05) || !(s.arm_length[1] > 0.05))
    return Error::input("", 0, 0, "the " + which + " skeleton: its legs or arms have no length in the rest pose");
  return s;
}

// Target joint -> source joint, with the role and the far ends of both rest bones (for aligning
// the rest poses), -1 where there is none.
struct Pairing {
  std::vector<int> source_of, target_end, source_end;
  std::vector<std::string> role;
  explicit Pairing(size_t n) : source_of(n, -1), target_end(n, -1), source_end(n, -1), role(n) {}
  void pair(int t, int s, int t_end, int s_end, std::string r) {
    if (source_of[t] >= 0) return;
    source_of[t] = s, target_end[t] = t_end, source_end[t] = s_end, role[t] = std::move(r);
  }
};

int next_in(const std::vector<int>& chain, size_t i) { return i + 1 < chain.size() ? chain[i + 1] : -1; }
size_t index_in(const std::vector<int>& chain, int node) {
  return static_cast<size_t>(std::find(chain.begin(), chain.end(), node) - chain.begin());
}

// Arc-length fractions of spine[a..b] in the rest pose.
std::vector<double> fractions(const Skeleton& s, size_t a, size_t b) {
  std::vector<double> f{0};
  for (size_t i = a + 1; i <= b; ++i)
    f.push_back(f.back() + glm::distance(s.rest_world[s.roles.spine[i - 1]].translation, s.rest_world[s.roles.spine[i]].translation));
  for (auto& x : f) x = f.back() > 0 ? x / f.back() : 0;
  return f;
}

// The spine resampled by proportion: root and neck (where the arms branch) and head pair with
// each other; the joints between pair with the source joint at the nearest fraction of the segment.
void pair_spine(const Skeleton& src, const Skeleton& tgt, Pairing& p) {
  const auto& ss = src.roles.spine;
  const auto& ts = tgt.roles.spine;
  const size_t sk[3] = {0, index_in(ss, src.roles.neck), index_in(ss, src.roles.head)};
  const size_t tk[3] = {0, index_in(ts, tgt.roles.neck), index_in(ts, tgt.roles.head)};
  const char* names[3] = {"root", "chest", "head"};
  for (int k = 0; k < 3; ++k)
    p.pair(ts[tk[k]], ss[sk[k]], next_in(ts, tk[k]), next_in(ss, sk[k]), names[k]);
  for (int seg = 0; seg < 2; ++seg) {
    const auto fs = fractions(src, sk[seg], sk[seg + 1]);
    const auto ft = fractions(tgt, tk[seg], tk[seg + 1]);
    for (size_t i = 1; i + 1 < ft.size(); ++i) {
      size_t best = 0;
      for (size_t j = 1; j < fs.size(); ++j)
        if (std::abs(fs[j] - ft[i]) < std::abs(fs[best] - ft[i])) best = j;
      const size_t ti = tk[seg] + i, si = sk[seg] + best;
      p.pair(ts[ti], ss[si], next_in(ts, ti), next_in(ss, si),
             std::string(seg == 0 ? "spine " : "neck ") + std::to_string(i) + "/" + std::to_string(ft.size() - 1));
    }
  }
}

// A limb: the joints before the upper one paired from the upper one back (clavicle, hip bone),
// upper / middle / lower, then the joints after the lower one (hand, toe, fingers) while both have them.
void pair_limb(const Skeleton& src, const Skeleton& tgt, const Limb& sl, const Limb& tl, const std::string& name, Pairing& p) {
  const auto& sc = sl.chain;
  const auto& tc = tl.chain;
  const size_t su = index_in(sc, sl.upper), tu = index_in(tc, tl.upper);
  const char* parts[3] = {"upper", "middle", "lower"};
  for (size_t k = 0; k < 3; ++k) p.pair(tc[tu + k], sc[su + k], next_in(tc, tu + k), next_in(sc, su + k), name + " " + parts[k]);
  for (size_t k = 1; k <= std::min(su, tu); ++k)
    p.pair(tc[tu - k], sc[su - k], tc[tu - k + 1], sc[su - k + 1], name + " root " + std::to_string(k));
  for (size_t k = 3; tu + k < tc.size() && su + k < sc.size(); ++k) {
    if (tgt.take->nodes[tc[tu + k]].end_site || src.take->nodes[sc[su + k]].end_site) break;
    p.pair(tc[tu + k], sc[su + k], next_in(tc, tu + k), next_in(sc, su + k), name + " end " + std::to_string(k - 2));
  }
}

Pairing pair_skeletons(const Skeleton& src, const Skeleton& tgt) {
  Pairing p(tgt.take->nodes.size());
  pair_spine(src, tgt, p);
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    pair_limb(src, tgt, src.roles.arms[s], tgt.roles.arms[s], std::string(sides[s]) + " arm", p);
    pair_limb(src, tgt, src.roles.legs[s], tgt.roles.legs[s], std::string(sides[s]) + " leg", p);
  }
  return p;
}

void describe_pairing(const Skeleton& src, const Skeleton& tgt, const Pairing& p, RetargetReport& r) {
  r.mapped.clear(), r.dropped.clear(), r.unmapped.clear();
  std::vector<char> used(src.take->nodes.size(), 0);
  for (size_t t = 0; t < p.source_of.size(); ++t) {
    if (tgt.take->nodes[t].end_site) continue;
    if (p.source_of[t] < 0) {
      r.unmapped.push_back(tgt.take->nodes[t].name);
      continue;
    }
    used[p.source_of[t]] = 1;
    r.mapped.push_back({src.take->nodes[p.source_of[t]].name, tgt.take->nodes[t].name, p.role[t]});
  }
  for (size_t s = 0; s < used.size(); ++s)
    if (!used[s] && !src.take->nodes[s].end_site) r.dropped.push_back(src.take->nodes[s].name);
}

// An orthonormal frame (as a rotation) whose y axis is `up` and whose x axis is as near `side` as can be.
glm::dquat frame_of(glm::dvec3 up, glm::dvec3 side) {
  up = glm::normalize(up);
  glm::dvec3 z = glm::cross(side, up);
  if (glm::length(z) < 1e-9) z = glm::cross(glm::dvec3(1, 0, 0), up);
  z = glm::normalize(z);
  return glm::quat_cast(glm::dmat3(glm::cross(up, z), up, z));
}

glm::dquat between(glm::dvec3 u, glm::dvec3 v) {
  const double lu = glm::length(u), lv = glm::length(v);
  if (lu < 1e-9 || lv < 1e-9) return {1, 0, 0, 0};
  u /= lu, v /= lv;
  const double d = glm::dot(u, v);
  if (d < -1 + 1e-9) {
    glm::dvec3 axis = glm::cross(u, glm::dvec3(1, 0, 0));
    if (glm::length(axis) < 1e-6) axis = glm::cross(u, glm::dvec3(0, 1, 0));
    return glm::angleAxis(3.14159265358979323846, glm::normalize(axis));
  }
  return glm::normalize(glm::dquat(1 + d, glm::cross(u, v)));
}

// Per target joint, the world rotation that takes its rest bone onto the paired source rest bone
// (identity when unpaired); the root's aligns the whole frame (up the spine, across the hips).
std::vector<glm::dquat> rest_alignment(const Skeleton& src, const Skeleton& tgt, const Pairing& p) {
  std::vector<glm::dquat> c(p.source_of.size(), glm::dquat(1, 0, 0, 0));
  const auto pos_s = [&](int n) { return src.rest_world[n].translation; };
  const auto pos_t = [&](int n) { return tgt.rest_world[n].translation; };
  for (size_t t = 0; t < c.size(); ++t) {
    const int s = p.source_of[t];
    if (s < 0 || p.target_end[t] < 0 || p.source_end[t] < 0) continue;
    c[t] = between(pos_t(p.target_end[t]) - pos_t(static_cast<int>(t)), pos_s(p.source_end[t]) - pos_s(s));
  }
  const int rt = tgt.roles.spine.front(), rs = src.roles.spine.front();
  const glm::dquat fs = frame_of(pos_s(src.roles.neck) - pos_s(rs), pos_s(src.roles.legs[0].upper) - pos_s(src.roles.legs[1].upper));
  const glm::dquat ft = frame_of(pos_t(tgt.roles.neck) - pos_t(rt), pos_t(tgt.roles.legs[0].upper) - pos_t(tgt.roles.legs[1].upper));
  c[rt] = glm::normalize(fs * glm::conjugate(ft));
  return c;
}

Status check_clip(const Take& source, const Animation& clip) {
  const std::string who = "clip '" + clip.name + "'";
  if (clip.tracks.empty()) return Error::input("", 0, 0, who + " has no tracks");
  if (!(source.frame_rate > 0)) return Error::input("", 0, 0, "the source take has no frame rate");
  for (const auto& t : clip.tracks) {
    if (t.node < 0 || t.node >= static_cast<int>(source.nodes.size()))
      return Error::input("", 0, 0, who + " animates node " + std::to_string(t.node) + ", but the source skeleton has " +
                                        std::to_string(source.nodes.size()) + " nodes: the clip is over another skeleton");
    if (source.nodes[t.node].end_site)
      return Error::input("", 0, 0, who + " animates '" + source.nodes[t.node].name +
                                        "', an End Site of the source skeleton: the clip is over another skeleton");
    if (t.times.empty() || t.values.size() != t.times.size() * components(t.path))
      return Error::input("", 0, 0, who + ": a track of '" + source.nodes[t.node].name + "' has " +
                                        std::to_string(t.values.size()) + " values for " + std::to_string(t.times.size()) + " keys");
  }
  return {};
}

struct Frames {
  double rate = 0;
  std::vector<Pose> world;  // [frame][node]
  size_t size() const { return world.size(); }
};

Frames world_frames(const Take& take, const Animation& anim, double rate) {
  Frames f;
  f.rate = rate;
  const size_t n = static_cast<size_t>(std::lround(anim.duration() * rate)) + 1;
  f.world.resize(n);
  Pose local;
  for (size_t k = 0; k < n; ++k) {
    sample_local_pose(take, anim, k / rate, local);
    local_to_world(take, local, f.world[k]);
  }
  return f;
}

// The floor under the source clip: a low percentile of its feet's lowest point, frame by frame.
double clip_floor(const Skeleton& src, const Frames& f) {
  std::vector<double> low;
  for (const auto& w : f.world) {
    double y = w[src.roles.spine.front()].translation.y;
    for (const auto& leg : src.roles.legs)
      for (int n : leg.chain) y = std::min(y, w[n].translation.y);
    low.push_back(y);
  }
  std::nth_element(low.begin(), low.begin() + low.size() / 50, low.end());
  return low[low.size() / 50];
}

void put(Track& t, size_t k, const glm::dquat& q) {
  glm::dquat v = glm::normalize(q);
  if (k > 0) {
    const float* p = &t.values[(k - 1) * 4];
    if (p[0] * v.x + p[1] * v.y + p[2] * v.z + p[3] * v.w < 0) v = -v;
  }
  const Quat x = to_quat(v);
  std::copy(x.begin(), x.end(), t.values.begin() + static_cast<long>(k * 4));
}
glm::dquat get(const Track& t, size_t k) { return glm::dquat(t.values[k * 4 + 3], t.values[k * 4], t.values[k * 4 + 1], t.values[k * 4 + 2]); }

// The transfer itself, frame by frame: paired joints take the source's world rotation away from
// its rest applied to their aligned rest; the others keep their rest rotation; the root is placed
// so that the pelvis centre (between the hips) follows the source's, scaled by the legs about the
// floor and the clip's start.
Animation transfer(const Skeleton& src, const Skeleton& tgt, const Pairing& p, const Frames& sf, double leg_scale, const Animation& clip) {
  const Take& target = *tgt.take;
  const size_t n = target.nodes.size(), frames = sf.size();
  const auto align = rest_alignment(src, tgt, p);
  const int root_t = tgt.roles.spine.front();
  const double floor = clip_floor(src, sf);
  const glm::dvec3 start = pelvis_centre(src.roles, sf.world[0]);
  Animation out;
  out.name = clip.name;
  std::vector<float> times(frames);
  for (size_t k = 0; k < frames; ++k) times[k] = static_cast<float>(k / sf.rate);
  std::vector<int> track_of(n, -1);
  for (size_t j = 0; j < n; ++j) {
    if (target.nodes[j].end_site) continue;
    track_of[j] = static_cast<int>(out.tracks.size());
    out.tracks.push_back({static_cast<int>(j), TrackPath::Rotation, times, std::vector<float>(frames * 4)});
  }
  Track root_track{root_t, TrackPath::Translation, times, std::vector<float>(frames * 3)};
  Pose w(n);
  for (size_t k = 0; k < frames; ++k) {
    const Pose& ws = sf.world[k];
    for (size_t j = 0; j < n; ++j) {
      const int parent = target.nodes[j].parent;
      const LocalTransform up = parent >= 0 ? w[parent] : LocalTransform{};
      const int s = p.source_of[j];
      if (s >= 0)
        w[j].rotation = glm::normalize(ws[s].rotation * glm::conjugate(src.rest_world[s].rotation) * align[j] * tgt.rest_world[j].rotation);
      else
        w[j].rotation = up.rotation * tgt.rest_local[j].rotation;
      if (track_of[j] >= 0) put(out.tracks[track_of[j]], k, glm::conjugate(up.rotation) * w[j].rotation);
      // The root at the origin for now: placed below once the pelvis centre is known.
      w[j].translation = static_cast<int>(j) == root_t ? glm::dvec3(0.0) : up.translation + up.rotation * tgt.rest_local[j].translation;
    }
    const glm::dvec3 at = pelvis_centre(src.roles, ws);
    const glm::dvec3 goal(start.x + leg_scale * (at.x - start.x), floor + leg_scale * (at.y - floor), start.z + leg_scale * (at.z - start.z));
    const int parent = target.nodes[root_t].parent;
    const LocalTransform up = parent >= 0 ? w[parent] : LocalTransform{};
    const glm::dvec3 local = glm::conjugate(up.rotation) * (goal - pelvis_centre(tgt.roles, w) - up.translation);
    for (int c = 0; c < 3; ++c) root_track.values[k * 3 + c] = static_cast<float>(local[c]);
  }
  out.tracks.push_back(std::move(root_track));
  return out;
}

// The node on a limb's chain just after its lower joint (the ball of the foot), else the lower joint.
int ball_of(const Limb& l) {
  const size_t i = index_in(l.chain, l.lower);
  return i + 1 < l.chain.size() ? l.chain[i + 1] : l.lower;
}
int leg_with(const Skeleton& s, int node) {
  for (int leg = 0; leg < 2; ++leg)
    if (std::find(s.roles.legs[leg].chain.begin(), s.roles.legs[leg].chain.end(), node) != s.roles.legs[leg].chain.end()) return leg;
  return -1;
}
int arm_with(const Skeleton& s, int node) {
  for (int arm = 0; arm < 2; ++arm)
    if (std::find(s.roles.arms[arm].chain.begin(), s.roles.arms[arm].chain.end(), node) != s.roles.arms[arm].chain.end()) return arm;
  return -1;
}

const nlohmann::json* clip_events(const Animation& clip) {
  const auto& ex = clip.extras;
  if (!ex.is_object() || !ex.contains("ringside") || !ex["ringside"].is_object()) return nullptr;
  const auto& rs = ex["ringside"];
  return rs.contains("events") && rs["events"].is_array() ? &rs["events"] : nullptr;
}

// The source clip's foot contacts: its contact events with a duration, else detected from the feet's
// height and speed (clean's rule); `target` gets the same contacts on the target's balls of the feet.
void contacts_of(const Skeleton& src, const Skeleton& tgt, const Take& source_clip, std::vector<FootContact>& source,
                 std::vector<FootContact>& target) {
  source.clear(), target.clear();
  if (const auto* events = clip_events(source_clip.animations[0]))
    for (const auto& e : *events) {
      if (!e.is_object() || e.value("type", std::string()) != "contact" || !e.contains("duration") || !e["duration"].is_number() ||
          !e.contains("joint") || !e["joint"].is_string() || !e.contains("time") || !e["time"].is_number())
        continue;
      const int node = source_clip.find_node(e["joint"].get<std::string>());
      const int leg = node >= 0 ? leg_with(src, node) : -1;
      if (leg < 0) continue;
      const double t0 = e["time"].get<double>();
      source.push_back({leg, node, t0, t0 + e["duration"].get<double>()});
    }
  if (source.empty()) source = detect_contacts(source_clip, CleanOptions{});
  std::sort(source.begin(), source.end(), [](const FootContact& a, const FootContact& b) { return a.start < b.start; });
  for (const auto& c : source) target.push_back({c.foot, ball_of(tgt.roles.legs[c.foot]), c.start, c.end});
}

struct Impact {
  int arm = 0;
  double time = 0;
};
std::vector<Impact> impacts_of(const Skeleton& src, const Animation& clip) {
  std::vector<Impact> out;
  if (const auto* events = clip_events(clip))
    for (const auto& e : *events) {
      if (!e.is_object() || e.value("type", std::string()) != "impact" || !e.contains("joint") || !e["joint"].is_string() ||
          !e.contains("time") || !e["time"].is_number())
        continue;
      const int node = src.take->find_node(e["joint"].get<std::string>());
      const int arm = node >= 0 ? arm_with(src, node) : -1;
      if (arm >= 0) out.push_back({arm, e["time"].get<double>()});
    }
  return out;
}

glm::dvec3 d3(const anim::Float3& v) { return {v.x, v.y, v.z}; }
anim::Float3 f3(const glm::dvec3& v) { return {float(v.x), float(v.y), float(v.z)}; }
glm::dquat dq(const anim::Quat& q) { return glm::dquat(q.w, q.x, q.y, q.z); }

// The bend direction of a limb (its middle joint's offset from the upper-lower line, unit) and
// whether it is bent enough for that direction to mean something.
glm::dvec3 bend_of(const Pose& w, const Limb& l, bool& bent) {
  const glm::dvec3 a = w[l.upper].translation, b = w[l.middle].translation, c = w[l.lower].translation;
  const glm::dvec3 u = b - a, v = c - b;
  const double cosang = glm::dot(u, v) / std::max(1e-12, glm::length(u) * glm::length(v));
  bent = std::acos(std::clamp(cosang, -1.0, 1.0)) >= kMinBendRad;
  return d3(anim::knee_direction(f3(a), f3(b), f3(c)));
}

// Where the glove of `arm` should be at frame k: the source glove relative to its shoulder, in arm
// lengths, from the target's shoulder.
glm::dvec3 glove_goal(const Skeleton& src, const Skeleton& tgt, int arm, const Pose& ws, const Pose& wt) {
  const Limb& sl = src.roles.arms[arm];
  const Limb& tl = tgt.roles.arms[arm];
  return wt[tl.upper].translation +
         (ws[sl.lower].translation - ws[sl.upper].translation) * (tgt.arm_length[arm] / src.arm_length[arm]);
}

// Arm IK around one impact: the glove follows the source's normalised path, fully at the impact,
// blended out over options.impact_blend_s on either side; the hand keeps its world orientation.
void reach_impact(const Skeleton& src, const Skeleton& tgt, const Frames& sf, const Impact& imp, double blend, Take& out) {
  Animation& anim = out.animations[0];
  const Limb& l = tgt.roles.arms[imp.arm];
  Track* tr[3];
  for (int i = 0; i < 3; ++i) tr[i] = const_cast<Track*>(anim.find(i == 0 ? l.upper : i == 1 ? l.middle : l.lower, TrackPath::Rotation));
  // An arm whose lower joint is its tip (an End Site, no hand joint) has no track to turn the hand
  // with: the glove is left as the transfer put it.
  if (!tr[0] || !tr[1] || !tr[2]) return;
  const long k0 = std::max(0L, std::lround((imp.time - blend) * sf.rate));
  const long k1 = std::min(static_cast<long>(sf.size()) - 1, std::lround((imp.time + blend) * sf.rate));
  Pose local, w;
  for (long k = k0; k <= k1; ++k) {
    const double u = std::clamp(1 - std::abs(k / sf.rate - imp.time) / std::max(blend, 1e-6), 0.0, 1.0);
    const double weight = u * u * (3 - 2 * u);
    if (weight <= 0) continue;
    sample_local_pose(out, anim, k / sf.rate, local);
    local_to_world(out, local, w);
    const glm::dvec3 a = w[l.upper].translation, b = w[l.middle].translation, c = w[l.lower].translation;
    bool bent = false;
    glm::dvec3 pole = bend_of(w, l, bent);
    if (glm::length(pole) < 0.5) pole = bend_of(sf.world[k], src.roles.arms[imp.arm], bent);
    if (glm::length(pole) < 0.5) pole = {0, -1, 0};
    anim::TwoBoneSolution sol;
    if (!anim::solve_two_bone(f3(a), f3(b), f3(c), f3(glove_goal(src, tgt, imp.arm, sf.world[k], w)), f3(pole), sol)) continue;
    const glm::dquat rh = glm::slerp(glm::dquat(1, 0, 0, 0), dq(sol.hip), weight);
    const glm::dquat rk = glm::slerp(glm::dquat(1, 0, 0, 0), dq(sol.knee), weight);
    const int parent = out.nodes[l.upper].parent;
    const glm::dquat up = parent >= 0 ? w[parent].rotation : glm::dquat(1, 0, 0, 0);
    const glm::dquat upper_w = glm::normalize(rh * w[l.upper].rotation);
    const glm::dquat middle_w = glm::normalize(rk * rh * w[l.middle].rotation);
    const size_t key = static_cast<size_t>(k);
    put(*tr[0], key, glm::conjugate(up) * upper_w);
    put(*tr[1], key, glm::conjugate(upper_w) * middle_w);
    put(*tr[2], key, glm::conjugate(middle_w) * w[l.lower].rotation);
    // Keep the signs continuous with the next key too.
    for (Track* t : tr)
      if (key + 1 < t->key_count() && glm::dot(get(*t, key), get(*t, key + 1)) < 0)
        for (int c2 = 0; c2 < 4; ++c2) t->values[key * 4 + c2] = -t->values[key * 4 + c2];
  }
}

// Frames where a knee (or elbow) of the target bends against the source's bend, both being bent.
void count_flips(const Skeleton& src, const Skeleton& tgt, const Frames& sf, const Frames& tf, RetargetClipMetrics& m) {
  for (size_t k = 0; k < std::min(sf.size(), tf.size()); ++k) {
    bool knee = false, elbow = false;
    for (int s = 0; s < 2; ++s) {
      bool bs = false, bt = false;
      const glm::dvec3 ks = bend_of(sf.world[k], src.roles.legs[s], bs), kt = bend_of(tf.world[k], tgt.roles.legs[s], bt);
      if (bs && bt && glm::dot(ks, kt) < 0) knee = true;
      const glm::dvec3 es = bend_of(sf.world[k], src.roles.arms[s], bs), et = bend_of(tf.world[k], tgt.roles.arms[s], bt);
      if (bs && bt && glm::dot(es, et) < 0) elbow = true;
    }
    m.knee_flips += knee;
    m.elbow_flips += elbow;
  }
}

double glove_error(const Skeleton& src, const Skeleton& tgt, const Frames& sf, const Frames& tf, const Impact& imp) {
  const size_t k = static_cast<size_t>(std::clamp(std::lround(imp.time * sf.rate), 0L, static_cast<long>(std::min(sf.size(), tf.size())) - 1));
  const Limb& sl = src.roles.arms[imp.arm];
  const Limb& tl = tgt.roles.arms[imp.arm];
  const glm::dvec3 s = (sf.world[k][sl.lower].translation - sf.world[k][sl.upper].translation) / src.arm_length[imp.arm];
  const glm::dvec3 t = (tf.world[k][tl.lower].translation - tf.world[k][tl.upper].translation) / tgt.arm_length[imp.arm];
  return glm::length(t - s);
}

// The target joint that stands for a source joint: its pair, else its nearest paired ancestor's.
std::string target_name(const Skeleton& src, const Skeleton& tgt, const Pairing& p, const std::string& source_joint) {
  for (int s = src.take->find_node(source_joint); s >= 0; s = src.take->nodes[s].parent)
    for (size_t t = 0; t < p.source_of.size(); ++t)
      if (p.source_of[t] == s) return tgt.take->nodes[t].name;
  return source_joint;
}

std::string source_id(const Take& source) {
  const auto& ex = source.extras;
  if (!ex.is_object() || !ex.contains("ringside") || !ex["ringside"].is_object()) return "";
  const auto& rs = ex["ringside"];
  if (rs.contains("take") && rs["take"].is_object() && rs["take"].contains("id") && rs["take"]["id"].is_string())
    return rs["take"]["id"].get<std::string>();
  if (rs.contains("performer") && rs["performer"].is_string()) return rs["performer"].get<std::string>();
  if (rs.contains("source") && rs["source"].is_object() && rs["source"].contains("path") && rs["source"]["path"].is_string())
    return std::filesystem::path(rs["source"]["path"].get<std::string>()).stem().string();
  return "";
}

void write_extras(const Skeleton& src, const Skeleton& tgt, const Pairing& p, const Animation& clip, double leg_scale, Take& out) {
  Animation& anim = out.animations[0];
  anim.extras = clip.extras.is_object() ? clip.extras : nlohmann::json::object();
  if (!anim.extras.contains("ringside") || !anim.extras["ringside"].is_object()) anim.extras["ringside"] = nlohmann::json::object();
  auto& rs = anim.extras["ringside"];
  if (rs.contains("events") && rs["events"].is_array())
    for (auto& e : rs["events"])
      if (e.is_object() && e.contains("joint") && e["joint"].is_string())
        e["joint"] = target_name(src, tgt, p, e["joint"].get<std::string>());
  if (rs.contains("rootMotion") && rs["rootMotion"].is_object()) {
    const RootMotion m = root_motion(out, anim);
    rs["rootMotion"]["dx"] = std::round(m.dx * 1e6) / 1e6;
    rs["rootMotion"]["dz"] = std::round(m.dz * 1e6) / 1e6;
  }
  const std::string from = source_id(*src.take);
  rs["retargeted"] = {{"from", from.empty() ? nlohmann::json(nullptr) : nlohmann::json(from)},
                      {"clip", clip.name},
                      {"legScale", std::round(leg_scale * 1e6) / 1e6}};
}

}  // namespace

Result<RetargetReport> retarget_mapping(const Take& source, const Take& target) {
  auto src = skeleton_of(source, "source");
  if (!src) return src.error();
  auto tgt = skeleton_of(target, "target");
  if (!tgt) return tgt.error();
  RetargetReport r;
  describe_pairing(src.value(), tgt.value(), pair_skeletons(src.value(), tgt.value()), r);
  return r;
}

Result<Animation> retarget_clip(const Take& source, const Animation& clip, const Take& target, const RetargetOptions& options,
                                RetargetReport* report) {
  if (auto st = check_clip(source, clip); !st) return st.error();
  auto src_r = skeleton_of(source, "source");
  if (!src_r) return src_r.error();
  auto tgt_r = skeleton_of(target, "target");
  if (!tgt_r) return tgt_r.error();
  const Skeleton& src = src_r.value();
  const Skeleton& tgt = tgt_r.value();
  const Pairing pairing = pair_skeletons(src, tgt);
  const double leg_scale = tgt.leg_length / src.leg_length;
  const double rate = source.frame_rate;

  Take src_clip{source.nodes, {clip}, rate, source.extras, source.motion_root};
  const Frames sf = world_frames(source, clip, rate);
  Take out{target.nodes, {transfer(src, tgt, pairing, sf, leg_scale, clip)}, rate, target.extras, target.motion_root};
  write_extras(src, tgt, pairing, clip, leg_scale, out);

  std::vector<FootContact> contacts_s, contacts_t;
  contacts_of(src, tgt, src_clip, contacts_s, contacts_t);
  if (options.lock_feet && !contacts_t.empty()) {
    CleanReport cr;
    if (auto st = lock_feet(out, contacts_t, CleanOptions{}, cr); !st) return st.error();
  }
  const auto impacts = impacts_of(src, clip);
  if (options.keep_impact)
    for (const auto& imp : impacts) reach_impact(src, tgt, sf, imp, options.impact_blend_s, out);

  if (report) {
    describe_pairing(src, tgt, pairing, *report);
    RetargetClipMetrics m;
    m.clip = clip.name;
    m.leg_scale = leg_scale;
    m.contacts = static_cast<int>(contacts_t.size());
    m.impacts = static_cast<int>(impacts.size());
    m.max_foot_slide_m = measure_sliding(out, contacts_t, 0).worst_cm / 100;
    m.source_foot_slide_m = measure_sliding(src_clip, contacts_s, 0).worst_cm / 100;
    const Frames tf = world_frames(out, out.animations[0], rate);
    for (const auto& imp : impacts) m.glove_path_error = std::max(m.glove_path_error, glove_error(src, tgt, sf, tf, imp));
    count_flips(src, tgt, sf, tf, m);
    report->clips.push_back(std::move(m));
  }
  return std::move(out.animations[0]);
}

}  // namespace ringside::pipeline
