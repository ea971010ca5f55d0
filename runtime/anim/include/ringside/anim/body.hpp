// What the runtime knows of the body beyond the skeleton, baked into bout.glb by `ringside pack`
// (found once, by the pipeline's body-role finder): the nodes of the body parts that perception and
// hit tests ask about, hit volumes (capsules, spheres when both ends coincide) in their node's frame,
// and the left/right node map that mirrors a clip into the other stance.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "ringside/anim/math.hpp"

namespace ringside::anim {

enum class BodyPart : std::uint8_t { Head, Chest, Pelvis, LeftFist, RightFist, LeftFoot, RightFoot };
inline constexpr int kBodyPartCount = 7;
inline constexpr std::string_view kBodyPartNames[kBodyPartCount] = {"head", "chest", "pelvis", "leftFist",
                                                                    "rightFist", "leftFoot", "rightFoot"};

// A capsule from a to b with `radius`, in the frame of `node` (a == b: a sphere).
struct HitVolume {
  BodyPart part = BodyPart::Head;
  int node = -1;
  Float3 a, b;
  float radius = 0;
};

struct Body {
  std::array<int, kBodyPartCount> nodes{-1, -1, -1, -1, -1, -1, -1};
  std::vector<HitVolume> volumes;
  std::vector<std::int16_t> mirror;  // per skeleton node: its left/right partner (itself on the midline)

  int node(BodyPart p) const { return nodes[static_cast<int>(p)]; }
  bool has_parts() const {
    for (int n : nodes)
      if (n < 0) return false;
    return true;
  }
};

// The reflection across the sagittal (YZ) plane, applied to a local transform: x -> -x for
// translations, (x, y, z, w) -> (x, -y, -z, w) for rotations. Applied to every node of a pose (with
// left and right swapped), it reflects the whole posed skeleton, since M (A B) M = (M A M)(M B M).
inline Transform reflect(const Transform& t) {
  return {{-t.translation.x, t.translation.y, t.translation.z}, {t.rotation.x, -t.rotation.y, -t.rotation.z, t.rotation.w}};
}

}  // namespace ringside::anim
