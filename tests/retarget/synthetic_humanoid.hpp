// Synthetic humanoid skeletons for the retarget tests: proportions, spine length, hip bones, fingers,
// T- or A-pose arms and the bone axes (rest rotations) are all chosen, so two skeletons can differ in
// exactly one way. Facing +Z, left +X, Y up, metres, feet on y = 0.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take.hpp"

namespace synthetic {

using ringside::pipeline::Node;
using ringside::pipeline::Take;

struct Shape {
  double thigh = 0.42, shin = 0.42, ankle = 0.08, hip_half = 0.09;
  int spine = 2;
  double torso = 0.5, neck = 0.1, head = 0.22;
  double clavicle = 0.17, upper_arm = 0.29, forearm = 0.26, hand = 0.08;
  bool hip_bone = false, fingers = false, a_pose = false;
  double rest_twist = 0;     // each joint's rest rotation: this many radians about a joint-dependent axis
  bool numbered = false;     // node names n0, n1, ... (nothing to read from names)
};

struct Builder {
  Take take;
  std::vector<glm::dvec3> world;
  const Shape& shape;
  explicit Builder(const Shape& s) : shape(s) {}
  int add(const std::string& name, int parent, glm::dvec3 p, bool end = false) {
    Node n;
    n.name = shape.numbered ? "n" + std::to_string(take.nodes.size()) : name;
    n.parent = parent;
    n.end_site = end;
    take.nodes.push_back(n);
    world.push_back(p);
    return static_cast<int>(take.nodes.size()) - 1;
  }
  // Local rest transforms from the world positions, with the chosen rest rotations.
  void finish() {
    std::vector<glm::dquat> w(take.nodes.size(), glm::dquat(1, 0, 0, 0));
    for (size_t i = 0; i < take.nodes.size(); ++i) {
      Node& n = take.nodes[i];
      if (!n.end_site && shape.rest_twist != 0) {
        const glm::dvec3 axis = glm::normalize(glm::dvec3(std::sin(1.3 * i + 0.2), std::cos(0.7 * i + 1.0), std::sin(2.1 * i + 0.5) + 0.1));
        w[i] = glm::angleAxis(shape.rest_twist * (0.5 + 0.5 * std::sin(0.9 * i)), axis);
      }
      const glm::dquat up = n.parent >= 0 ? w[n.parent] : glm::dquat(1, 0, 0, 0);
      const glm::dvec3 from = n.parent >= 0 ? world[n.parent] : glm::dvec3(0.0);
      const glm::dvec3 t = glm::conjugate(up) * (world[i] - from);
      n.translation = {float(t.x), float(t.y), float(t.z)};
      n.rotation = ringside::pipeline::to_quat(glm::normalize(glm::conjugate(up) * w[i]));
    }
  }
};

inline double hips_height(const Shape& s) { return s.ankle + s.shin + s.thigh + 0.05; }

inline Take humanoid(const Shape& s) {
  Builder b(s);
  const double H = hips_height(s);
  const int hips = b.add("Hips", -1, {0, H, 0});
  for (int side : {+1, -1}) {
    const std::string p = side > 0 ? "Left" : "Right";
    const double x = side * s.hip_half;
    int at = hips;
    if (s.hip_bone) at = b.add(p + "HipBone", at, {x * 0.5, H - 0.02, 0});
    at = b.add(p + "UpLeg", at, {x, H - 0.05, 0});
    at = b.add(p + "Knee", at, {x, H - 0.05 - s.thigh, 0});
    at = b.add(p + "Ankle", at, {x, s.ankle, 0});
    at = b.add(p + "Toes", at, {x, 0.02, 0.12});
    b.add(p + "ToesEnd", at, {x, 0.02, 0.18}, true);
  }
  int chest = hips;
  for (int k = 1; k <= s.spine; ++k) chest = b.add("Spine" + std::to_string(k), chest, {0, H + s.torso * k / s.spine, 0});
  const double yc = H + s.torso;
  const int neck = b.add("Neck", chest, {0, yc + s.neck, 0});
  const int head = b.add("Head", neck, {0, yc + s.neck + 0.05, 0});
  b.add("HeadEnd", head, {0, yc + s.neck + 0.05 + s.head, 0}, true);
  for (int side : {+1, -1}) {
    const std::string p = side > 0 ? "Left" : "Right";
    const glm::dvec3 dir = s.a_pose ? glm::dvec3(side * std::sqrt(0.5), -std::sqrt(0.5), 0) : glm::dvec3(side, 0, 0);
    int at = b.add(p + "Collar", chest, {side * 0.02, yc, 0});
    glm::dvec3 pos(side * (0.02 + s.clavicle), yc, 0);
    at = b.add(p + "Shoulder", at, pos);
    at = b.add(p + "Elbow", at, pos += dir * s.upper_arm);
    const int wrist = b.add(p + "Wrist", at, pos += dir * s.forearm);
    if (s.fingers) {
      at = b.add(p + "FingerBase", wrist, pos + dir * (s.hand * 0.5));
      at = b.add(p + "Fingers", at, pos + dir * s.hand);
      b.add(p + "FingersEnd", at, pos + dir * (s.hand + 0.02), true);
      at = b.add(p + "Thumb", wrist, pos + dir * (s.hand * 0.3) + glm::dvec3(0, 0, 0.03));
      b.add(p + "ThumbEnd", at, pos + dir * (s.hand * 0.5) + glm::dvec3(0, 0, 0.05), true);
    } else {
      b.add(p + "WristEnd", wrist, pos + dir * s.hand, true);
    }
  }
  b.finish();
  b.take.frame_rate = 50;
  return b.take;
}

}  // namespace synthetic
