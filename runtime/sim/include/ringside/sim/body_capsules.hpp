// A boxer's body as capsules for body-to-body contact (docs/realism.md, "Bodies"): the head, chest
// and pelvis hit volumes the asset carries, plus the upper and lower arm and the thigh and shin of
// each side, found on the skeleton (up the chain from the fist to the chest and from the foot to
// the pelvis, the two longest bones of each). Built once per animation set; placed each step from
// node world transforms (any evaluation path: Actor::world(), model matrices, a replay's poses).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "ringside/anim/animation_set.hpp"

namespace ringside::sim {

enum class CapsuleGroup : std::uint8_t { Head, Torso, Arm, Leg, Glove };

struct BodyCapsule {
  CapsuleGroup group = CapsuleGroup::Torso;
  int node = -1;          // the frame of a and b (a hit volume), or the joint at a
  int node_b = -1;        // a bone's far joint (-1: b is in node's frame)
  anim::Float3 a, b;      // in node's frame (b unused when node_b >= 0)
  float radius = 0;
};

struct WorldCapsule {
  anim::Float3 a, b;
  float radius = 0;
  CapsuleGroup group = CapsuleGroup::Torso;
};

struct BodyCapsules {
  std::vector<BodyCapsule> capsules;
  std::vector<int> nodes;  // every node whose world transform placing them needs (ascending)
  // From the set's body parts, hit volumes and skeleton (rest pose); empty without body parts.
  static BodyCapsules build(const anim::AnimationSet& set);
  // Places every capsule from `world(node)`, into out (resized to capsules.size()).
  void place(const std::function<anim::Transform(int)>& world, std::vector<WorldCapsule>& out) const;
};

// Closest points between segments [p0, p1] and [q0, q1]: the distance, and the points (optional).
float segment_distance(anim::Float3 p0, anim::Float3 p1, anim::Float3 q0, anim::Float3 q1, anim::Float3* on_p = nullptr,
                       anim::Float3* on_q = nullptr);

// The deepest overlap between two bodies' capsules (radius sum less distance, > 0 when they
// interpenetrate), which groups, and the direction on the canvas from body A's point to body B's.
struct Overlap {
  float depth = -1e9f;
  CapsuleGroup a = CapsuleGroup::Torso, b = CapsuleGroup::Torso;
  anim::Float3 normal{0, 0, 1};
};
// Only pairs whose groups `count(a, b)` accepts (default: all).
Overlap deepest_overlap(std::span<const WorldCapsule> a, std::span<const WorldCapsule> b,
                        bool (*count)(CapsuleGroup, CapsuleGroup) = nullptr);

}  // namespace ringside::sim
