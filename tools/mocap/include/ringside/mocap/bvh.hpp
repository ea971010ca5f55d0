// BVH (Biovision hierarchy) files as they are written: the hierarchy and the raw channel numbers,
// in the file's own axes and units. Conversion to glTF conventions is ingest's job (ingest.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/core/error.hpp"

namespace ringside::pipeline {

// Limits (docs/reliability.md): real skeletons have tens to a few hundred joints, and capture runs
// from 24 Hz to 1 kHz; a file beyond these is refused with its line, before it costs time or memory.
inline constexpr size_t kMaxBvhJoints = 4096;
inline constexpr double kMinFrameTime = 1e-5;  // 100 kHz
inline constexpr double kMaxFrameTime = 10;    // one frame per 10 s

enum class BvhChannel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

const char* to_string(BvhChannel c);
inline bool is_rotation(BvhChannel c) { return c >= BvhChannel::Xrotation; }
// 0, 1, 2 for X, Y, Z.
inline int channel_axis(BvhChannel c) { return static_cast<int>(c) % 3; }

struct BvhJoint {
  std::string name;
  int parent = -1;                      // index into BvhFile::joints; -1 for the root
  std::array<double, 3> offset{};       // rest offset from the parent, file units
  std::vector<BvhChannel> channels;     // in file order
  int first_channel = 0;                // index of channels[0] within a motion frame
  int line = 0;                         // line of the JOINT/ROOT keyword

  bool has_position() const;
  bool has_rotation() const;
  // Rotation channels in file order; a BVH rotation is R = R(c0) * R(c1) * R(c2) applied to
  // column vectors (the first listed axis is outermost).
  std::vector<BvhChannel> rotation_order() const;
};

struct BvhEndSite {
  int parent = -1;
  std::array<double, 3> offset{};
  int line = 0;
};

struct BvhFile {
  std::string path;
  std::vector<BvhJoint> joints;         // parents precede children (depth-first file order)
  std::vector<BvhEndSite> end_sites;
  int channel_count = 0;                // values per frame
  int frame_count = 0;
  double frame_time = 0;                // seconds
  int first_frame_line = 0;             // line of the first motion frame
  // frame_count * channel_count values, row-major. float keeps 7 significant digits, more than the
  // 10 um / 1e-5 deg that BVH exporters write, at half the memory of double; ingest converts in double.
  std::vector<float> motion;
  std::vector<Diagnostic> warnings;     // e.g. motion lines beyond the declared frame count

  const float* frame(int f) const { return motion.data() + static_cast<size_t>(f) * channel_count; }
  double duration() const { return frame_count > 0 ? (frame_count - 1) * frame_time : 0.0; }
};

struct BvhReadOptions {
  // Motion lines beyond the declared "Frames:" count are ignored with a warning (as assimp, Blender
  // and three.js read them; Boxing_Toes.bvh has one); strict makes them an error.
  bool strict = false;
  // Large takes are parsed by two threads; 1 forces a serial parse (same result), 0 = automatic.
  int threads = 0;
};

// Parses BVH text. `path` is used only in diagnostics. Accepts any rotation order per joint,
// position channels anywhere in a joint's list, six-channel joints, End Site, tabs, CRLF,
// scientific notation and trailing blanks. Rejects (with path:line:col) truncated files,
// unknown channels, wrong value counts, non-numeric or non-finite values, missing MOTION,
// zero frames and fewer motion lines than declared (more lines: see BvhReadOptions::strict).
Result<BvhFile> parse_bvh(std::string_view text, const std::string& path, const BvhReadOptions& options = {});

// Reads and parses a file (Io error if it cannot be read).
Result<BvhFile> read_bvh(const std::string& path, const BvhReadOptions& options = {});

}  // namespace ringside::pipeline
