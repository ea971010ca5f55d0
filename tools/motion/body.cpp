#include "ringside/motion/body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

const char* to_string(BodyRegion r) {
  switch (r) {
    case BodyRegion::Skin: return "skin";
    case BodyRegion::Hair: return "hair";
    case BodyRegion::Gloves: return "gloves";
    case BodyRegion::Trunks: return "trunks";
    case BodyRegion::Shoes: return "shoes";
  }
  return "?";
}

namespace {

std::vector<glm::dvec3> rest_positions(const Take& take) {
  std::vector<LocalTransform> local, world;
  rest_local_pose(take, local);
  local_to_world(take, local, world);
  std::vector<glm::dvec3> out(world.size());
  for (size_t i = 0; i < world.size(); ++i) out[i] = world[i].translation;
  return out;
}

std::vector<int> path_from_root(const Take& take, int node) {
  std::vector<int> path;
  for (int n = node; n >= 0; n = take.nodes[n].parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  return path;
}

// The farthest leaf below `start` (inclusive), measured from `from`.
int farthest_leaf(const std::vector<std::vector<int>>& children, const std::vector<glm::dvec3>& pos, int start,
                  const glm::dvec3& from) {
  int best = start;
  double best_d = -1;
  std::vector<int> stack{start};
  while (!stack.empty()) {
    int n = stack.back();
    stack.pop_back();
    if (children[n].empty()) {
      double d = glm::distance(pos[n], from);
      if (d > best_d + 1e-12) best_d = d, best = n;
    }
    for (auto it = children[n].rbegin(); it != children[n].rend(); ++it) stack.push_back(*it);
  }
  return best;
}

double chain_length(const std::vector<int>& chain, const std::vector<glm::dvec3>& pos) {
  double L = 0;
  for (size_t i = 1; i < chain.size(); ++i) L += glm::distance(pos[chain[i - 1]], pos[chain[i]]);
  return L;
}

}  // namespace

Result<BodyRoles> find_body_roles(const Take& take) {
  if (take.nodes.empty()) return Error::input("", 0, 0, "the skeleton has no nodes");
  const auto pos = rest_positions(take);
  const auto children = take.child_lists();
  const double height = rest_height(take);
  if (!(height > 0.3)) return Error::input("", 0, 0, "the rest pose is " + std::to_string(height) + " m tall: not a standing humanoid");

  BodyRoles roles;
  // The head tip is the highest leaf; the spine is the path to it.
  int head_tip = -1;
  for (size_t i = 0; i < take.nodes.size(); ++i)
    if (children[i].empty() && (head_tip < 0 || pos[i].y > pos[head_tip].y + 1e-9)) head_tip = static_cast<int>(i);
  roles.spine = path_from_root(take, head_tip);
  // A static node above the motion root (a `Root` at the origin above the hips) is not body.
  if (auto at = std::find(roles.spine.begin(), roles.spine.end(), take.root()); at != roles.spine.end())
    roles.spine.erase(roles.spine.begin(), at);
  if (roles.spine.size() < 3) return Error::input("", 0, 0, "the skeleton's spine (root to the highest tip) has fewer than three nodes");
  std::vector<char> on_spine(take.nodes.size(), 0);
  for (int n : roles.spine) on_spine[n] = 1;
  roles.head = take.nodes[head_tip].parent;

  // Limbs leave the spine; each is the chain to its farthest leaf. The two long bones in a row are
  // upper arm + forearm (or thigh + shin).
  const glm::dvec3 root = pos[roles.spine.front()];
  struct Candidate { Limb limb; double length; bool leg; };
  std::vector<Candidate> cands;
  for (int s : roles.spine) {
    for (int c : children[s]) {
      if (on_spine[c]) continue;
      int tip = farthest_leaf(children, pos, c, pos[s]);
      Limb limb;
      for (int n : path_from_root(take, tip))
        if (std::find(limb.chain.begin(), limb.chain.end(), n) == limb.chain.end() &&
            (n == c || !limb.chain.empty()))
          limb.chain.push_back(n);
      if (limb.chain.size() < 3) continue;
      const double L = chain_length(limb.chain, pos);
      if (L < 0.2 * height) continue;  // a short appendage (a tail, a prop), not a limb
      // The longest two bones in a row; a clavicle (or pelvis bone) before them can be nearly as long
      // as the pair after it, so of pairs within 10% of the longest the one nearest the tip wins.
      std::vector<double> pair;
      for (size_t i = 0; i + 2 < limb.chain.size(); ++i)
        pair.push_back(glm::distance(pos[limb.chain[i]], pos[limb.chain[i + 1]]) +
                       glm::distance(pos[limb.chain[i + 1]], pos[limb.chain[i + 2]]));
      const double best = *std::max_element(pair.begin(), pair.end());
      size_t at = 0;
      for (size_t i = 0; i < pair.size(); ++i)
        if (pair[i] >= 0.9 * best) at = i;
      limb.upper = limb.chain[at];
      limb.middle = limb.chain[at + 1];
      limb.lower = limb.chain[at + 2];
      const glm::dvec3 t = pos[tip];
      limb.side = t.x >= root.x ? +1 : -1;
      const bool leg = t.y < root.y - 0.25 * height;
      cands.push_back({limb, L, leg});
    }
  }
  bool found[2][2] = {{false, false}, {false, false}};
  double best_len[2][2] = {{0, 0}, {0, 0}};
  for (const auto& cd : cands) {
    const int kind = cd.leg ? 1 : 0, side = cd.limb.side > 0 ? 0 : 1;
    if (found[kind][side] && cd.length <= best_len[kind][side]) continue;
    (cd.leg ? roles.legs : roles.arms)[side] = cd.limb;
    found[kind][side] = true;
    best_len[kind][side] = cd.length;
  }
  const char* names[2][2] = {{"left arm", "right arm"}, {"left leg", "right leg"}};
  for (int k = 0; k < 2; ++k)
    for (int s = 0; s < 2; ++s)
      if (!found[k][s])
        return Error::input("", 0, 0, std::string("cannot find the ") + names[k][s] +
                            " in the skeleton (a limb off the spine reaching " + (k ? "down" : "sideways") + " on that side)");
  // The arms branch from the shoulder base.
  roles.neck = take.nodes[roles.arms[0].chain.front()].parent;
  return roles;
}

namespace {

glm::dvec3 lerp(const glm::dvec3& a, const glm::dvec3& b, double t) { return a + (b - a) * t; }

BodyPrimitive capsule(glm::dvec3 a, glm::dvec3 b, double ra, double rb, int node, BodyRegion below = BodyRegion::Skin,
                      BodyRegion above = BodyRegion::Skin, double split = 2) {
  BodyPrimitive p;
  p.kind = BodyPrimitive::Kind::Capsule;
  p.a = a, p.b = b, p.ra = ra, p.rb = rb, p.node = node, p.below = below, p.above = above, p.split = split;
  return p;
}

BodyPrimitive ellipsoid(glm::dvec3 centre, const glm::dmat3& axes, glm::dvec3 radii, int node,
                        BodyRegion below = BodyRegion::Skin, BodyRegion above = BodyRegion::Skin, double split = 2) {
  BodyPrimitive p;
  p.kind = BodyPrimitive::Kind::Ellipsoid;
  p.centre = centre, p.axes = axes, p.radii = radii, p.node = node, p.below = below, p.above = above, p.split = split;
  return p;
}

// An orthonormal frame whose y axis is `y` and whose z axis is as close to `z_hint` as possible.
glm::dmat3 frame_y(glm::dvec3 y, glm::dvec3 z_hint) {
  y = glm::normalize(y);
  glm::dvec3 x = glm::cross(y, z_hint);
  if (glm::length(x) < 1e-6) x = glm::cross(y, glm::dvec3(0, 0, 1));
  if (glm::length(x) < 1e-6) x = glm::cross(y, glm::dvec3(1, 0, 0));
  x = glm::normalize(x);
  return glm::dmat3(x, y, glm::cross(x, y));
}

void set_box(BodyPrimitive& p, double margin) {
  if (p.kind == BodyPrimitive::Kind::Capsule) {
    const double r = std::max(p.ra, p.rb) + margin;
    p.box_lo = glm::min(p.a, p.b) - r;
    p.box_hi = glm::max(p.a, p.b) + r;
  } else {
    glm::dvec3 ext(0.0);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) ext[i] += std::abs(p.axes[j][i]) * p.radii[j];
    p.box_lo = p.centre - ext - margin;
    p.box_hi = p.centre + ext + margin;
  }
}

// The spine node whose bone carries height y (the last spine node at or below it).
int spine_node_at(const BodyRoles& roles, const std::vector<glm::dvec3>& pos, double y) {
  int n = roles.spine.front();
  for (int s : roles.spine)
    if (pos[s].y <= y) n = s;
  return n;
}

// The point of the spine polyline at height y.
glm::dvec3 spine_point_at(const BodyRoles& roles, const std::vector<glm::dvec3>& pos, double y) {
  for (size_t i = 1; i < roles.spine.size(); ++i) {
    const auto &a = pos[roles.spine[i - 1]], &b = pos[roles.spine[i]];
    if (b.y >= y && b.y > a.y) return lerp(a, b, std::clamp((y - a.y) / (b.y - a.y), 0.0, 1.0));
  }
  const auto& top = pos[roles.spine.back()];
  return {top.x, y, top.z};
}

}  // namespace

namespace {

// The rest pose's torso, which every part below is placed by: positions, scale (for a 1.75 m
// boxer), the hips' and shoulders' heights, and the torso frame (x to the boxer's left, y up the
// spine, z forward).
struct TorsoFrame {
  const Take& take;
  const BodyRoles& roles;
  std::vector<glm::dvec3> pos;
  double s = 1, shoulder_half = 0, hip_half = 0, hip_y = 0, shoulder_y = 0, spine_len = 0;
  glm::dvec3 top_pt{0}, fwd{0};
  glm::dmat3 torso{1};

  TorsoFrame(const Take& t, const BodyRoles& r) : take(t), roles(r), pos(rest_positions(t)) {}
};

Status torso_frame(TorsoFrame& t, double height) {
  const auto& roles = t.roles;
  const auto& pos = t.pos;
  const double s = t.s = height / 1.75;
  const auto& L = roles.arms[0];
  const auto& R = roles.arms[1];
  const glm::dvec3 ls = pos[L.upper], rs = pos[R.upper];
  const glm::dvec3 lh = pos[roles.legs[0].upper], rh = pos[roles.legs[1].upper];
  t.shoulder_half = 0.5 * glm::distance(ls, rs);
  t.hip_half = 0.5 * glm::distance(lh, rh);
  t.hip_y = 0.5 * (lh.y + rh.y), t.shoulder_y = 0.5 * (ls.y + rs.y);
  const glm::dvec3 pelvis_pt = spine_point_at(roles, pos, t.hip_y);
  t.top_pt = spine_point_at(roles, pos, t.shoulder_y);
  glm::dvec3 up = t.top_pt - pelvis_pt;
  if (glm::length(up) < 0.1 * s) return Error::input("", 0, 0, "the shoulders are not above the hips in the rest pose");
  glm::dvec3 left = ls - rs;
  left -= glm::normalize(up) * glm::dot(left, glm::normalize(up));
  t.fwd = glm::normalize(glm::cross(left, up));
  t.torso = frame_y(up, t.fwd);
  t.spine_len = glm::length(up);
  return {};
}

void add_torso(const TorsoFrame& t, BodyShape& body) {
  const auto& take = t.take;
  const auto& roles = t.roles;
  const auto& pos = t.pos;
  const auto& torso = t.torso;
  const double s = t.s, hip_half = t.hip_half, shoulder_half = t.shoulder_half, spine_len = t.spine_len, hip_y = t.hip_y,
               shoulder_y = t.shoulder_y;
  auto& P = body.parts;
  // Torso: pelvis (trunks), belly (trunks below the waistband), chest, shoulder girdle.
  struct Slice { double f, rx, ry, rz, fwd; BodyRegion below, above; double split; };
  const Slice slices[] = {
      {0.02, 1.30 * hip_half, 0.22 * spine_len, 0.106 * s, -0.010 * s, BodyRegion::Trunks, BodyRegion::Trunks, 2},
      {0.24, 0.74 * shoulder_half, 0.27 * spine_len, 0.094 * s, -0.004 * s, BodyRegion::Trunks, BodyRegion::Skin, -0.1},
      {0.44, 0.78 * shoulder_half, 0.27 * spine_len, 0.098 * s, 0.000 * s, BodyRegion::Skin, BodyRegion::Skin, 2},
      {0.63, 0.86 * shoulder_half, 0.27 * spine_len, 0.108 * s, 0.006 * s, BodyRegion::Skin, BodyRegion::Skin, 2},
      {0.80, 0.92 * shoulder_half, 0.24 * spine_len, 0.112 * s, 0.008 * s, BodyRegion::Skin, BodyRegion::Skin, 2},
      {0.95, 0.86 * shoulder_half, 0.12 * spine_len, 0.090 * s, -0.006 * s, BodyRegion::Skin, BodyRegion::Skin, 2},
  };
  glm::dvec3 slice_c[6];
  for (int k = 0; k < 6; ++k) {
    const auto& sl = slices[k];
    const double y = hip_y + sl.f * (shoulder_y - hip_y);
    slice_c[k] = spine_point_at(roles, pos, y) + torso[2] * sl.fwd;
    P.push_back(ellipsoid(slice_c[k], torso, {sl.rx, sl.ry, sl.rz}, spine_node_at(roles, pos, y), sl.below, sl.above, sl.split));
  }
  // Hit volumes of the trunk: the pelvis over the first two slices, the chest over the middle three;
  // radii are the slices' mean half-width and depth (a capsule between a torso's width and depth).
  const auto mean_r = [&](int k) { return 0.5 * (slices[k].rx + slices[k].rz); };
  const int pelvis_node = take.nodes[roles.legs[0].chain.front()].parent >= 0 ? take.nodes[roles.legs[0].chain.front()].parent
                                                                               : roles.spine.front();
  const int chest_node = spine_node_at(roles, pos, hip_y + slices[4].f * (shoulder_y - hip_y));
  body.part_nodes = {roles.head, chest_node, pelvis_node, roles.arms[0].lower, roles.arms[1].lower, roles.legs[0].lower,
                     roles.legs[1].lower};
  body.hit_volumes.push_back({2, pelvis_node, slice_c[0], slice_c[1], 0.5 * (mean_r(0) + mean_r(1))});
  body.hit_volumes.push_back({1, chest_node, slice_c[2], slice_c[4], (mean_r(2) + mean_r(3) + mean_r(4)) / 3});
}

void add_head(const TorsoFrame& t, BodyShape& body) {
  const auto& roles = t.roles;
  const auto& pos = t.pos;
  const auto& torso = t.torso;
  const double s = t.s, shoulder_y = t.shoulder_y;
  const glm::dvec3 top_pt = t.top_pt;
  auto& P = body.parts;
  // Neck and head (with jaw and nose so that the face reads from a distance; hair on top).
  const int head = roles.head;
  const glm::dvec3 head_pos = pos[head], head_tip = pos[roles.spine.back()];
  glm::dvec3 head_c = glm::distance(head_pos, head_tip) > 0.1 * s ? lerp(head_pos, head_tip, 0.5)
                                                                   : head_pos + torso[1] * (0.09 * s);
  head_c += torso[2] * (0.008 * s);
  const int neck_node = spine_node_at(roles, pos, shoulder_y);
  P.push_back(capsule(top_pt, head_pos + torso[1] * (0.02 * s), 0.062 * s, 0.054 * s, neck_node));
  P.push_back(ellipsoid(head_c, torso, {0.080 * s, 0.104 * s, 0.094 * s}, head, BodyRegion::Skin, BodyRegion::Hair, 0.42));
  body.hit_volumes.push_back({0, head, head_c, head_c, 0.093 * s});
  P.push_back(ellipsoid(head_c + torso[1] * (-0.045 * s) + torso[2] * (0.022 * s), torso, {0.058 * s, 0.050 * s, 0.068 * s}, head));
  P.push_back(ellipsoid(head_c + torso[2] * (0.086 * s) + torso[1] * (-0.008 * s), torso, {0.013 * s, 0.022 * s, 0.020 * s}, head));
}

void add_arms(const TorsoFrame& t, BodyShape& body) {
  const auto& take = t.take;
  const auto& roles = t.roles;
  const auto& pos = t.pos;
  const auto& torso = t.torso;
  const double s = t.s;
  const glm::dvec3 top_pt = t.top_pt, fwd = t.fwd;
  auto& P = body.parts;
  // Arms: collar, deltoid, upper arm, forearm (cuff at the wrist), glove with a thumb.
  for (int side = 0; side < 2; ++side) {
    const auto& arm = roles.arms[side];
    const auto &sh = pos[arm.upper], &el = pos[arm.middle], &wr = pos[arm.lower];
    const int first = arm.chain.front();
    if (first != arm.upper) {
      int collar = take.nodes[arm.upper].parent;
      P.push_back(capsule(lerp(top_pt, sh, 0.25), sh, 0.062 * s, 0.056 * s, collar));
    }
    P.push_back(ellipsoid(sh, torso, glm::dvec3(0.060 * s), arm.upper));
    P.push_back(capsule(sh, el, 0.054 * s, 0.045 * s, arm.upper));
    P.push_back(capsule(el, wr, 0.045 * s, 0.036 * s, arm.middle, BodyRegion::Skin, BodyRegion::Gloves, 0.86));
    const int tip = arm.chain.back();
    glm::dvec3 d = glm::distance(pos[tip], wr) > 0.02 * s ? pos[tip] - wr : wr - el;
    d = glm::normalize(d);
    const glm::dmat3 hand = frame_y(d, fwd);  // y along the hand, z forward (knuckles across)
    const glm::dvec3 glove_c = wr + d * (0.085 * s);
    P.push_back(capsule(wr - d * (0.035 * s), wr + d * (0.03 * s), 0.046 * s, 0.052 * s, arm.lower, BodyRegion::Gloves, BodyRegion::Gloves));
    P.push_back(ellipsoid(glove_c, hand, {0.058 * s, 0.082 * s, 0.064 * s}, arm.lower, BodyRegion::Gloves, BodyRegion::Gloves));
    body.hit_volumes.push_back({3 + side, arm.lower, glove_c, glove_c, 0.070 * s});
    P.push_back(ellipsoid(glove_c + hand[2] * (0.045 * s) - d * (0.012 * s), hand, {0.028 * s, 0.040 * s, 0.030 * s}, arm.lower,
                          BodyRegion::Gloves, BodyRegion::Gloves));
  }
}

void add_legs(const TorsoFrame& t, BodyShape& body) {
  const auto& roles = t.roles;
  const auto& pos = t.pos;
  const double s = t.s;
  const glm::dvec3 fwd = t.fwd;
  auto& P = body.parts;
  // Legs: thigh (trunks at the top), shin (boots at the bottom), shoe of heel, mid-foot and toe cap.
  for (int side = 0; side < 2; ++side) {
    const auto& leg = roles.legs[side];
    const auto &hp = pos[leg.upper], &kn = pos[leg.middle], &an = pos[leg.lower];
    P.push_back(capsule(hp, kn, 0.090 * s, 0.060 * s, leg.upper, BodyRegion::Trunks, BodyRegion::Skin, 0.42));
    P.push_back(capsule(kn, an, 0.058 * s, 0.042 * s, leg.middle, BodyRegion::Skin, BodyRegion::Shoes, 0.74));
    const int tip = leg.chain.back();
    // The toe joint: the first node after the ankle in the chain, if the chain goes on.
    const auto at = std::find(leg.chain.begin(), leg.chain.end(), leg.lower);
    const int toe = (at + 1 != leg.chain.end() && *(at + 1) != tip) ? *(at + 1) : leg.lower;
    glm::dvec3 horiz = pos[tip] - an;
    horiz.y = 0;
    if (glm::length(horiz) < 0.05 * s) horiz = fwd * (0.2 * s);
    const double foot_len = glm::length(horiz);
    const glm::dvec3 fdir = glm::normalize(horiz);
    const double sole = std::min({pos[tip].y, pos[toe].y, an.y - 0.06 * s}) - 0.02 * s;
    const glm::dmat3 foot = glm::dmat3(glm::normalize(glm::cross(glm::dvec3(0, 1, 0), fdir)), glm::dvec3(0, 1, 0), fdir);
    const glm::dvec3 ground{an.x, sole, an.z};
    P.push_back(capsule(an + glm::dvec3(0, 0.05 * s, 0), ground + glm::dvec3(0, 0.05 * s, 0), 0.046 * s, 0.050 * s, leg.lower,
                        BodyRegion::Shoes, BodyRegion::Shoes));
    P.push_back(ellipsoid(ground + fdir * (-0.015 * s) + glm::dvec3(0, 0.045 * s, 0), foot, {0.045 * s, 0.047 * s, 0.062 * s},
                          leg.lower, BodyRegion::Shoes, BodyRegion::Shoes));
    const double toe_at = toe != leg.lower ? glm::length(glm::dvec3(pos[toe].x - an.x, 0, pos[toe].z - an.z)) : 0.6 * foot_len;
    P.push_back(ellipsoid(ground + fdir * (0.5 * toe_at) + glm::dvec3(0, 0.040 * s, 0), foot,
                          {0.046 * s, 0.040 * s, 0.5 * toe_at + 0.03 * s}, leg.lower, BodyRegion::Shoes, BodyRegion::Shoes));
    const double cap = std::max(foot_len - toe_at, 0.04 * s);
    P.push_back(ellipsoid(ground + fdir * (toe_at + 0.35 * cap) + glm::dvec3(0, 0.030 * s, 0), foot,
                          {0.044 * s, 0.030 * s, 0.55 * cap + 0.01 * s}, toe, BodyRegion::Shoes, BodyRegion::Shoes));
    body.hit_volumes.push_back({5 + side, leg.lower, ground + fdir * (-0.015 * s) + glm::dvec3(0, 0.045 * s, 0),
                                ground + fdir * (toe_at + 0.35 * cap) + glm::dvec3(0, 0.040 * s, 0), 0.045 * s});
  }
}

}  // namespace

Result<BodyShape> design_body(const Take& take, const BodyRoles& roles) {
  TorsoFrame frame(take, roles);
  BodyShape body;
  body.height = rest_height(take);
  if (auto st = torso_frame(frame, body.height); !st) return st.error();
  const double s = frame.s;  // proportions are for a 1.75 m boxer
  body.blend = 0.025 * s;
  body.weight_falloff = 0.035 * s;
  add_torso(frame, body);
  add_head(frame, body);
  add_arms(frame, body);
  add_legs(frame, body);

  const double margin = 2 * std::max(body.blend, body.weight_falloff);
  body.lo = glm::dvec3(std::numeric_limits<double>::infinity());
  body.hi = -body.lo;
  for (auto& p : body.parts) {
    set_box(p, margin);
    body.lo = glm::min(body.lo, p.box_lo);
    body.hi = glm::max(body.hi, p.box_hi);
  }
  return body;
}

double part_field(const BodyPrimitive& p, const glm::dvec3& x) {
  if (p.kind == BodyPrimitive::Kind::Capsule) {
    const glm::dvec3 ba = p.b - p.a, pa = x - p.a;
    const double bb = glm::dot(ba, ba);
    const double t = bb > 0 ? std::clamp(glm::dot(pa, ba) / bb, 0.0, 1.0) : 0.0;
    return glm::length(pa - ba * t) - (p.ra + (p.rb - p.ra) * t);
  }
  const glm::dvec3 q = glm::transpose(p.axes) * (x - p.centre);
  const double k0 = glm::length(q / p.radii);
  const double k1 = glm::length(q / (p.radii * p.radii));
  if (k1 <= 0) return -std::min({p.radii.x, p.radii.y, p.radii.z});
  return k0 * (k0 - 1.0) / k1;
}

namespace {

bool in_box(const BodyPrimitive& p, const glm::dvec3& x) {
  return x.x >= p.box_lo.x && x.x <= p.box_hi.x && x.y >= p.box_lo.y && x.y <= p.box_hi.y && x.z >= p.box_lo.z &&
         x.z <= p.box_hi.z;
}

double split_coordinate(const BodyPrimitive& p, const glm::dvec3& x) {
  if (p.kind == BodyPrimitive::Kind::Capsule) {
    const glm::dvec3 ba = p.b - p.a;
    const double bb = glm::dot(ba, ba);
    return bb > 0 ? std::clamp(glm::dot(x - p.a, ba) / bb, 0.0, 1.0) : 0.0;
  }
  const glm::dvec3 q = glm::transpose(p.axes) * (x - p.centre);
  return q.y / p.radii.y;
}

}  // namespace

double body_field(const BodyShape& body, const glm::dvec3& x) {
  const double outside = 2 * std::max(body.blend, body.weight_falloff);
  const double k = body.blend;
  double f = outside;
  for (const auto& p : body.parts) {
    if (!in_box(p, x)) continue;
    const double d = part_field(p, x);
    const double h = std::max(k - std::abs(f - d), 0.0) / k;  // polynomial smooth minimum
    f = std::min(f, d) - h * h * k * 0.25;
  }
  return f;
}

BodyRegion region_at(const BodyShape& body, const glm::dvec3& x) {
  const BodyPrimitive* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& p : body.parts) {
    if (!in_box(p, x)) continue;
    const double d = part_field(p, x);
    if (d < best_d) best_d = d, best = &p;
  }
  if (!best) return BodyRegion::Skin;
  return split_coordinate(*best, x) < best->split ? best->below : best->above;
}

std::vector<std::pair<int, double>> influences_at(const BodyShape& body, const glm::dvec3& x) {
  std::vector<std::pair<int, double>> d;  // (node, field) of parts near x
  double dmin = std::numeric_limits<double>::infinity();
  for (const auto& p : body.parts) {
    if (!in_box(p, x)) continue;
    const double f = part_field(p, x);
    d.emplace_back(p.node, f);
    dmin = std::min(dmin, f);
  }
  std::vector<std::pair<int, double>> w;
  const double c = body.weight_falloff;
  for (const auto& [node, f] : d) {
    const double u = std::clamp((f - dmin) / c, 0.0, 1.0);
    const double k = (1 - u) * (1 - u) * (1 - u);
    if (k <= 0) continue;
    const int n = node;  // C++20 lambdas may not capture a structured binding in clang 14
    auto it = std::find_if(w.begin(), w.end(), [n](const auto& e) { return e.first == n; });
    if (it == w.end()) w.emplace_back(node, k);
    else it->second += k;
  }
  if (w.empty()) {  // outside every part's reach: the nearest bone's node
    const BodyPrimitive* best = &body.parts.front();
    double bd = std::numeric_limits<double>::infinity();
    for (const auto& p : body.parts) {
      const double f = part_field(p, x);
      if (f < bd) bd = f, best = &p;
    }
    return {{best->node, 1.0}};
  }
  std::sort(w.begin(), w.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  if (w.size() > 4) w.resize(4);
  double sum = 0;
  for (const auto& e : w) sum += e.second;
  for (auto& e : w) e.second /= sum;
  return w;
}

}  // namespace ringside::pipeline

namespace ringside::pipeline {

std::vector<std::pair<int, int>> mirror_pairs(const Take& take, const BodyRoles& roles) {
  const auto pos = rest_positions(take);
  const size_t n = take.nodes.size();
  std::vector<int> partner(n, -1);
  std::vector<char> midline(n, 0);
  for (int s : roles.spine) midline[s] = 1;
  const auto pair_chains = [&](const Limb& l, const Limb& r) {
    for (size_t k = 0; k < std::min(l.chain.size(), r.chain.size()); ++k)
      if (partner[l.chain[k]] < 0 && partner[r.chain[k]] < 0) partner[l.chain[k]] = r.chain[k], partner[r.chain[k]] = l.chain[k];
  };
  pair_chains(roles.arms[0], roles.arms[1]);
  pair_chains(roles.legs[0], roles.legs[1]);
  // The rest (fingers, thumbs, extra end sites): nearest reflection on the other side, mutual.
  const double tol = 0.05 * rest_height(take);
  const double mid_x = pos[roles.spine.front()].x;
  const auto nearest = [&](size_t i) {
    const glm::dvec3 m{2 * mid_x - pos[i].x, pos[i].y, pos[i].z};
    int best = -1;
    double best_d = tol;
    for (size_t j = 0; j < n; ++j) {
      if (j == i || midline[j] || partner[j] >= 0 || (pos[j].x - mid_x) * (pos[i].x - mid_x) >= 0) continue;
      const double d = glm::distance(m, pos[j]);
      if (d < best_d) best_d = d, best = static_cast<int>(j);
    }
    return best;
  };
  for (size_t i = 0; i < n; ++i) {
    if (midline[i] || partner[i] >= 0) continue;
    const int j = nearest(i);
    if (j >= 0 && nearest(static_cast<size_t>(j)) == static_cast<int>(i)) partner[i] = j, partner[j] = static_cast<int>(i);
  }
  std::vector<std::pair<int, int>> pairs;
  for (size_t i = 0; i < n; ++i)
    if (partner[i] > static_cast<int>(i)) {
      // Left first: the node at +X (the boxer's left when facing +Z).
      const int a = static_cast<int>(i), b = partner[i];
      pairs.emplace_back(pos[a].x >= pos[b].x ? a : b, pos[a].x >= pos[b].x ? b : a);
    }
  return pairs;
}

nlohmann::json body_extras(const Take& take, const BodyRoles& roles, const BodyShape& body) {
  static constexpr const char* kPartNames[7] = {"head", "chest", "pelvis", "leftFist", "rightFist", "leftFoot", "rightFoot"};
  std::vector<LocalTransform> local, world;
  rest_local_pose(take, local);
  local_to_world(take, local, world);
  const auto to_node = [&](int node, const glm::dvec3& p) {
    const glm::dvec3 d = glm::conjugate(world[node].rotation) * (p - world[node].translation);
    const auto r = [](double v) { return std::round(v * 1e6) / 1e6; };  // micrometres: stable text
    return nlohmann::json::array({r(d.x), r(d.y), r(d.z)});
  };
  nlohmann::json parts = nlohmann::json::object();
  for (int p = 0; p < 7; ++p) parts[kPartNames[p]] = take.nodes[body.part_nodes[p]].name;
  nlohmann::json volumes = nlohmann::json::array();
  for (const auto& v : body.hit_volumes)
    volumes.push_back({{"part", kPartNames[v.part]}, {"node", take.nodes[v.node].name}, {"a", to_node(v.node, v.a)},
                       {"b", to_node(v.node, v.b)}, {"radius", std::round(v.radius * 1e6) / 1e6}});
  nlohmann::json mirror = nlohmann::json::array();
  for (const auto& [l, r] : mirror_pairs(take, roles)) mirror.push_back({take.nodes[l].name, take.nodes[r].name});
  return {{"parts", parts}, {"hitVolumes", volumes}, {"mirror", mirror}};
}

}  // namespace ringside::pipeline
