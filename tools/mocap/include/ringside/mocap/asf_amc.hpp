// Acclaim ASF (skeleton) and AMC (motion) files, the CMU motion-capture database's native format, as
// they are written: bones with their direction, length, local axes and degrees of freedom, and the
// motion's numbers per frame, in the file's own units. asf_amc_to_bvh() turns a pair into the same
// hierarchy-and-channels model a BVH file gives, so ingest (ingest.hpp) converts both one way and
// every later stage sees one kind of take. docs/ingest.md, "ASF/AMC", gives the conventions.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/mocap/bvh.hpp"

namespace ringside::pipeline {

// A degree of freedom: translation or rotation along a local axis, or `l` (bone stretch).
enum class AsfDof : std::uint8_t { Tx, Ty, Tz, Rx, Ry, Rz, L };
const char* to_string(AsfDof d);
inline bool is_rotation(AsfDof d) { return d == AsfDof::Rx || d == AsfDof::Ry || d == AsfDof::Rz; }
inline bool is_translation(AsfDof d) { return d == AsfDof::Tx || d == AsfDof::Ty || d == AsfDof::Tz; }

// An Euler order as ASF writes it ("XYZ"): the axes in the order the rotations are applied, about
// fixed axes; as a column-vector matrix, XYZ is Rz * Ry * Rx.
using AsfAxisOrder = std::array<int, 3>;  // 0, 1, 2 for X, Y, Z

struct AsfBone {
  std::string name;
  int id = 0;
  int parent = -1;                     // index into AsfSkeleton::bones; -1: the root
  std::array<double, 3> direction{};   // unit vector, in the skeleton's (global) axes
  double length = 0;                   // file length units
  std::array<double, 3> axis{};        // the bone's local frame as Euler angles, file angle units
  AsfAxisOrder axis_order{0, 1, 2};
  // In the order an AMC line gives their values, which is also the order the rotations are applied
  // (about fixed axes: "rx ry rz" is Rz * Ry * Rx); `axis_order` orders only the axis frame C.
  std::vector<AsfDof> dofs;
  int line = 0;                        // line of the bone's `begin`
};

struct AsfSkeleton {
  std::string path;
  std::string name;
  double mass = 1;
  double length = 1;                   // `:units length`: file lengths are inches times this
  bool degrees = true;                 // `:units angle deg` (or `rad`)
  // `:root order`: the root's AMC values, in order, and the order its rotations are applied.
  std::vector<AsfDof> root_order;
  AsfAxisOrder root_axis{0, 1, 2};     // `:root axis`: the order of the preset orientation's rotations
  std::array<double, 3> root_position{};     // preset offsets of all the root's motion: p = position + O * T
  std::array<double, 3> root_orientation{};  // O, and W = O * M
  int root_line = 0;
  std::vector<AsfBone> bones;          // parents precede children (in `:hierarchy` order)

  // Metres per file length unit: an inch over `:units length`.
  double metres_per_unit() const { return 0.0254 / length; }
  // Values per AMC frame: the root's and every bone's degrees of freedom.
  int channel_count() const;
  int find_bone(std::string_view name) const;
};

struct AmcMotion {
  std::string path;
  int frame_count = 0;
  int first_frame_number = 1;          // the number of the first frame (CMU numbers from 1)
  int first_frame_line = 0;
  bool degrees = true;                 // `:DEGREES` / `:RADIANS`, else the skeleton's unit
  // frame_count * channel_count values, row-major: each frame holds the root's values in
  // `:root order`, then each bone's in bone order and dof order (whatever order the lines came in).
  std::vector<float> values;
  int channel_count = 0;

  const float* frame(int f) const { return values.data() + static_cast<size_t>(f) * channel_count; }
};

// Parses ASF text. `path` is used only in diagnostics. Accepts CRLF, comments, any section order
// the format allows and bones in any order before `:hierarchy`. Rejects (with path:line:col) unknown
// units, unit vectors that are not, negative lengths, unknown or repeated dofs, `dof l` (bone
// stretch) and translations below the root, bones the hierarchy does not place, cycles, and more
// than kMaxBvhJoints bones.
Result<AsfSkeleton> parse_asf(std::string_view text, const std::string& path);
// Parses AMC text against its skeleton. Frames are numbered consecutively; each gives the root and
// every bone with dofs exactly once, each with as many finite numbers as it has dofs.
Result<AmcMotion> parse_amc(std::string_view text, const std::string& path, const AsfSkeleton& skeleton);

// Reads and parses files (Io error if one cannot be read).
Result<AsfSkeleton> read_asf(const std::string& path);
Result<AmcMotion> read_amc(const std::string& path, const AsfSkeleton& skeleton);

// The pair as a BVH hierarchy with channels in the skeleton's (global) axes: a joint per bone at the
// bone's start (the root first), each bone's length along its direction as its children's OFFSET
// and as an End Site on leaves, and per frame the bone's rotation C * M * C^-1 (C its axis, M its
// AMC rotation, composed in its dof line's order) as Z, Y, X rotation channels in degrees; the root's
// O * M with its preset offsets. `frame_rate` in Hz (AMC files do not say).
Result<BvhFile> asf_amc_to_bvh(const AsfSkeleton& skeleton, const AmcMotion& motion, double frame_rate);

}  // namespace ringside::pipeline
