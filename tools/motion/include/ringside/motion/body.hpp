// The boxer's body as an implicit surface built from the skeleton's rest pose: tapered capsules along
// the limbs, ellipsoids for pelvis, belly, chest, head, gloves and shoes, joined by a smooth union.
// The same primitives later give each vertex its material region and its skin weights, so a surface
// point belongs to the bones whose shapes it lies on. Proportions come from the bone lengths and the
// standing height, limbs are found from the hierarchy and the rest positions (not from joint names),
// so any humanoid skeleton works. docs/pack.md describes the shapes.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "ringside/core/error.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

// Material regions of the boxer (one glTF material each).
enum class BodyRegion : std::uint8_t { Skin, Hair, Gloves, Trunks, Shoes };
inline constexpr int kBodyRegionCount = 5;
const char* to_string(BodyRegion r);

// One limb found in the hierarchy: the chain from where it leaves the spine to its farthest tip, and
// the three joints of its two long bones (shoulder/elbow/wrist or hip/knee/ankle).
struct Limb {
  std::vector<int> chain;      // node indices, from the limb's first node to its tip (may be an end site)
  int upper = -1, middle = -1, lower = -1;
  int side = 0;                // +1 left (+X when facing +Z), -1 right
};

struct BodyRoles {
  std::vector<int> spine;      // root .. head tip
  int neck = -1;               // the spine node the arms branch from (or just below the head)
  int head = -1;               // the spine node that carries the head
  Limb arms[2], legs[2];       // [0] left, [1] right
};

// Finds spine, arms and legs in the rest pose. Bad input when the skeleton has no two arms and two
// legs (fewer than four limbs off the spine, or none below the root).
Result<BodyRoles> find_body_roles(const Take& take);

struct BodyPrimitive {
  enum class Kind : std::uint8_t { Capsule, Ellipsoid } kind = Kind::Capsule;
  glm::dvec3 a{0.0}, b{0.0};   // capsule: axis from a to b
  double ra = 0, rb = 0;       // capsule radii at a and b
  glm::dvec3 centre{0.0};      // ellipsoid
  glm::dmat3 axes{1.0};        // ellipsoid: local x, y, z in world (columns, orthonormal)
  glm::dvec3 radii{0.0};
  int node = -1;               // the node whose rotation moves this part (its bone's start)
  // Region: `below` where the split coordinate (capsule: t along a->b; ellipsoid: local y / radius)
  // is under `split`, else `above`.
  BodyRegion below = BodyRegion::Skin, above = BodyRegion::Skin;
  double split = 2;
  glm::dvec3 box_lo{0.0}, box_hi{0.0};  // bounds of the part, grown by the blend radius
};

// A hit volume of one body part (anim::BodyPart order), a capsule a-b (a sphere when a == b) in the
// rest pose's world space, moving with `node`.
struct BodyHitVolume {
  int part = 0;
  int node = -1;
  glm::dvec3 a{0.0}, b{0.0};
  double radius = 0;
};

struct BodyShape {
  std::vector<BodyPrimitive> parts;
  std::vector<BodyHitVolume> hit_volumes;          // from the same shapes: head, chest, pelvis, fists, feet
  std::array<int, 7> part_nodes{-1, -1, -1, -1, -1, -1, -1};  // the node of each anim::BodyPart
  double height = 0;           // standing height of the rest pose, metres
  double blend = 0;            // smooth-union radius, metres
  double weight_falloff = 0;   // skin weights fall to zero this far beyond the nearest part, metres
  glm::dvec3 lo{0.0}, hi{0.0}; // bounds of the whole body
};

// Designs the body for the take's rest pose (rest rotations included).
Result<BodyShape> design_body(const Take& take, const BodyRoles& roles);

// Left/right node pairs for mirroring: the limbs' chains node by node, then any other off-spine
// node with the node nearest its reflection on the other side (within 5% of the height, mutual).
// Nodes in no pair are on the midline (the spine, the head) or have no partner.
std::vector<std::pair<int, int>> mirror_pairs(const Take& take, const BodyRoles& roles);

// What the runtime needs of the body, for a bout asset's extras.ringside.body: the body parts' node
// names, hit volumes in their nodes' frames, and the mirror pairs (docs/pack.md, "Body").
nlohmann::json body_extras(const Take& take, const BodyRoles& roles, const BodyShape& body);

// Signed field of the body at p: negative inside, about the distance to the surface near it.
double body_field(const BodyShape& body, const glm::dvec3& p);
// Distance-like value of one part at p (negative inside).
double part_field(const BodyPrimitive& part, const glm::dvec3& p);
// The region of the part nearest to p.
BodyRegion region_at(const BodyShape& body, const glm::dvec3& p);
// Skin influences at p: up to four (node, weight) pairs, weights > 0 summing to 1, largest first,
// ties broken by node index. Parts within `weight_falloff` of the nearest one share the weight with
// a smooth kernel, so weights change smoothly across joints.
std::vector<std::pair<int, double>> influences_at(const BodyShape& body, const glm::dvec3& p);

}  // namespace ringside::pipeline
