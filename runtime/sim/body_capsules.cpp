#include "ringside/sim/body_capsules.hpp"

#include <algorithm>
#include <cmath>

namespace ringside::sim {

using anim::BodyPart;
using anim::Float3;
using anim::Transform;

namespace {

// Rest-pose model positions of every node.
std::vector<Float3> rest_positions(const anim::Skeleton& s) {
  std::vector<Transform> world(s.size());
  std::vector<Float3> out(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    world[i] = s.parents[i] < 0 ? s.rest[i] : world[s.parents[i]] * s.rest[i];
    out[i] = world[i].translation;
  }
  return out;
}

// The two longest bones on the chain from `from` up to (not past) `stop`, nearest first:
// (child joint, parent joint) pairs. A limb's forearm and upper arm, or shin and thigh.
std::vector<std::pair<int, int>> long_bones(const anim::Skeleton& s, const std::vector<Float3>& rest, int from, int stop) {
  // The two longest by a plain pass (first found wins a tie), then put back in chain order.
  int best[2] = {-1, -1};
  float len[2] = {-1, -1};
  int index = 0, at[2] = {-1, -1};
  for (int n = from; n >= 0 && n != stop && s.parents[n] >= 0 && s.parents[n] != stop; n = s.parents[n], ++index) {
    const float l = length(rest[n] - rest[s.parents[n]]);
    if (l > len[0]) best[1] = best[0], len[1] = len[0], at[1] = at[0], best[0] = n, len[0] = l, at[0] = index;
    else if (l > len[1]) best[1] = n, len[1] = l, at[1] = index;
  }
  std::vector<std::pair<int, int>> out;
  for (int k : {at[0] <= at[1] ? 0 : 1, at[0] <= at[1] ? 1 : 0})
    if (best[k] >= 0) out.push_back({best[k], s.parents[best[k]]});
  return out;
}

}  // namespace

BodyCapsules BodyCapsules::build(const anim::AnimationSet& set) {
  BodyCapsules out;
  const auto& body = set.body;
  if (!body.has_parts()) return out;
  // Stature from the head volume (0.093 m on a 1.75 m boxer, tools/motion/body.cpp).
  float s = 1;
  for (const auto& v : body.volumes)
    if (v.part == BodyPart::Head && v.radius > 0) s = v.radius / 0.093f;
  for (const auto& v : body.volumes) {
    CapsuleGroup g = CapsuleGroup::Torso;
    switch (v.part) {
      case BodyPart::Head: g = CapsuleGroup::Head; break;
      case BodyPart::Chest: case BodyPart::Pelvis: g = CapsuleGroup::Torso; break;
      case BodyPart::LeftFist: case BodyPart::RightFist: g = CapsuleGroup::Glove; break;
      case BodyPart::LeftFoot: case BodyPart::RightFoot: g = CapsuleGroup::Leg; break;
    }
    out.capsules.push_back({g, v.node, -1, v.a, v.b, v.radius});
  }
  const auto rest = rest_positions(set.skeleton);
  const int chest = body.node(BodyPart::Chest), pelvis = body.node(BodyPart::Pelvis);
  const float arm_r[2] = {0.045f * s, 0.055f * s}, leg_r[2] = {0.055f * s, 0.075f * s};  // nearer bone first
  for (BodyPart fist : {BodyPart::LeftFist, BodyPart::RightFist}) {
    const auto bones = long_bones(set.skeleton, rest, body.node(fist), chest);
    for (size_t k = 0; k < bones.size(); ++k)
      out.capsules.push_back({CapsuleGroup::Arm, bones[k].first, bones[k].second, {}, {}, arm_r[std::min<size_t>(k, 1)]});
  }
  for (BodyPart foot : {BodyPart::LeftFoot, BodyPart::RightFoot}) {
    const auto bones = long_bones(set.skeleton, rest, body.node(foot), pelvis);
    for (size_t k = 0; k < bones.size(); ++k)
      out.capsules.push_back({CapsuleGroup::Leg, bones[k].first, bones[k].second, {}, {}, leg_r[std::min<size_t>(k, 1)]});
  }
  for (const auto& c : out.capsules) {
    out.nodes.push_back(c.node);
    if (c.node_b >= 0) out.nodes.push_back(c.node_b);
  }
  std::sort(out.nodes.begin(), out.nodes.end());
  out.nodes.erase(std::unique(out.nodes.begin(), out.nodes.end()), out.nodes.end());
  return out;
}

void BodyCapsules::place(const std::function<Transform(int)>& world, std::vector<WorldCapsule>& out) const {
  out.resize(capsules.size());
  for (size_t i = 0; i < capsules.size(); ++i) {
    const BodyCapsule& c = capsules[i];
    const Transform w = world(c.node);
    out[i].group = c.group;
    out[i].radius = c.radius;
    if (c.node_b >= 0) {
      out[i].a = w.translation;
      out[i].b = world(c.node_b).translation;
    } else {
      out[i].a = w.translation + rotate(w.rotation, c.a);
      out[i].b = w.translation + rotate(w.rotation, c.b);
    }
  }
}

float segment_distance(Float3 p0, Float3 p1, Float3 q0, Float3 q1, Float3* on_p, Float3* on_q) {
  // Closest points of two segments (Ericson, Real-Time Collision Detection 5.1.9), clamped.
  const Float3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const float a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  constexpr float eps = 1e-10f;
  float s = 0, t = 0;
  if (a <= eps && e <= eps) {
    s = t = 0;
  } else if (a <= eps) {
    t = std::clamp(f / e, 0.0f, 1.0f);
  } else {
    const float c = dot(d1, r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0f, 1.0f);
    } else {
      const float b = dot(d1, d2), denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0f, 1.0f) : 0.0f;
      t = (b * s + f) / e;
      if (t < 0) t = 0, s = std::clamp(-c / a, 0.0f, 1.0f);
      else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0f, 1.0f);
    }
  }
  const Float3 cp = p0 + d1 * s, cq = q0 + d2 * t;
  if (on_p) *on_p = cp;
  if (on_q) *on_q = cq;
  return length(cp - cq);
}

Overlap deepest_overlap(std::span<const WorldCapsule> a, std::span<const WorldCapsule> b, bool (*count)(CapsuleGroup, CapsuleGroup)) {
  Overlap best;
  for (const auto& x : a)
    for (const auto& y : b) {
      if (count && !count(x.group, y.group)) continue;
      // Bounding spheres first: most pairs are far apart.
      const Float3 cx = (x.a + x.b) * 0.5f, cy = (y.a + y.b) * 0.5f;
      const float reach = 0.5f * (length(x.b - x.a) + length(y.b - y.a)) + x.radius + y.radius;
      if (reach - length(cx - cy) <= best.depth) continue;  // cannot beat the deepest so far
      Float3 px, py;
      const float depth = x.radius + y.radius - segment_distance(x.a, x.b, y.a, y.b, &px, &py);
      if (depth <= best.depth) continue;
      best.depth = depth, best.a = x.group, best.b = y.group;
      Float3 n{py.x - px.x, 0, py.z - px.z};
      const float l = std::hypot(n.x, n.z);
      best.normal = l > 1e-6f ? n * (1 / l) : Float3{0, 0, 1};
    }
  return best;
}

}  // namespace ringside::sim
