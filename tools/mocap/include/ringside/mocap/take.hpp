// The pipeline's in-memory model of a glTF animation asset: a node hierarchy with rest transforms
// and animations made of keyframe tracks. It is what ingest produces, what simplify and segment
// transform, and what take.glb stores (take_gltf.hpp). glTF conventions: +Y up, metres, +Z forward,
// quaternions (x, y, z, w), times in seconds, LINEAR interpolation (slerp / lerp) unless a track
// says CUBICSPLINE (simplify --cubic: Hermite segments, glTF 2.0 appendix C).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ringside::pipeline {

using Vec3 = std::array<float, 3>;
using Quat = std::array<float, 4>;  // x, y, z, w

struct Node {
  std::string name;
  int parent = -1;               // parents precede children
  Vec3 translation{0, 0, 0};     // rest (bind) offset from the parent, metres
  Quat rotation{0, 0, 0, 1};     // rest rotation
  bool end_site = false;         // a BVH End Site: a bone tip with no channels of its own
};

enum class TrackPath { Translation, Rotation };

inline int components(TrackPath p) { return p == TrackPath::Rotation ? 4 : 3; }
const char* to_string(TrackPath p);

// How a track's values are stored in glTF: float32, or (rotations only, glTF 2.0 core) normalized
// int16 / int8, in which case `values` hold the dequantized numbers s / 32767 or s / 127 exactly.
enum class Storage { Float32, Norm16, Norm8 };
int value_bytes(Storage s);  // bytes per component

// How a track is sampled between keys: LINEAR (slerp / lerp) or glTF CUBICSPLINE (a Hermite
// segment per key interval from each key's value and out-tangent and the next key's in-tangent,
// tangents in units per second, so scaled by the key interval; rotations normalized afterwards).
enum class Interpolation { Linear, CubicSpline };

struct Track {
  int node = 0;
  TrackPath path = TrackPath::Rotation;
  std::vector<float> times;      // seconds, strictly increasing
  std::vector<float> values;     // times.size() * components(path)
  Storage storage = Storage::Float32;
  int lattice_bits = 0;          // Norm16 values on meshopt's K-bit quaternion lattice (meshopt.hpp), 0: not
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> in_tangents{}, out_tangents{};  // CUBICSPLINE only: as `values`, per second; else empty

  bool cubic() const { return interpolation == Interpolation::CubicSpline; }

  size_t key_count() const { return times.size(); }
};

// What is wrong with a track's keys (none, a value count that is not the keys', times that do not
// increase, a value that is not finite), as the words that follow "the track" or "a track" in a
// message ("'s key times are not increasing", " has no keys"); nullptr when nothing is.
const char* track_keys_problem(const Track& track);

struct Animation {
  std::string name;
  std::vector<Track> tracks;
  nlohmann::json extras = nlohmann::json::object();

  double duration() const;       // last key time over all tracks
  const Track* find(int node, TrackPath path) const;
};

struct Take {
  std::vector<Node> nodes;
  std::vector<Animation> animations;
  double frame_rate = 0;         // source sampling rate in Hz
  nlohmann::json extras = nlohmann::json::object();  // stored under the glTF root's extras
  // The node whose translation carries the travel (root motion): the hierarchy's root, or a joint
  // below a static root (a `Root` at the origin above `Hips`). Stored as extras.ringside.motionRoot.
  int motion_root = 0;

  int root() const {
    if (nodes.empty()) return -1;
    return motion_root >= 0 && motion_root < static_cast<int>(nodes.size()) ? motion_root : 0;
  }
  int joint_count() const;       // nodes that are not end sites
  std::vector<int> children(int node) const;
  // Children of every node, and the roots (parent -1), in node order.
  std::vector<std::vector<int>> child_lists(std::vector<int>* roots = nullptr) const;
  int find_node(const std::string& name) const;
};

}  // namespace ringside::pipeline
