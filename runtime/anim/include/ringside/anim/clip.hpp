// KeyFrameAnim-style clips (paper 2.1.2) and the jobs that sample them. A clip holds per-node
// tracks of keys (LINEAR: slerp for rotations, lerp for translations; or glTF CUBICSPLINE); sampling writes a
// whole-skeleton local pose into a caller-owned span and allocates nothing. Each track has a
// bucket index over time (one entry per 10 ms) so that seeking to any time costs the same as
// playing forward; a cursor remembers the last key per track so sequential playback skips even
// the index. Jobs validate their inputs and say what is wrong (ozz-animation's habit).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ringside/anim/math.hpp"
#include "ringside/anim/skeleton.hpp"
#include "ringside/core/error.hpp"
#include "ringside/core/vocabulary.hpp"

namespace ringside::anim {

struct Track {
  std::uint16_t node = 0;
  bool rotation = true;                 // rotation (4 floats per key) or translation (3)
  std::uint32_t first_key = 0;          // into Clip::times
  std::uint32_t key_count = 0;
  std::uint32_t first_value = 0;        // into Clip::values
  // glTF CUBICSPLINE: each key holds in-tangent, value, out-tangent (3 × 4 or 3 × 3 floats, tangents
  // per second); sampled as a Hermite segment, rotations normalized. Else LINEAR, one value per key.
  bool cubic = false;
};

enum class EventType : std::uint8_t { Impact, Contact, Other };

// What an impact aims at (the repertoire's `target`); None for other events.
enum class HitTarget : std::uint8_t { None, Head, Body };

struct ClipEvent {
  EventType type = EventType::Other;
  float time = 0;       // seconds from the clip's start
  int node = -1;        // the joint it concerns (the striking node of an impact), or -1
  HitTarget target = HitTarget::None;
  float duration = 0;   // a foot contact's length in seconds (0: an instant)
};

struct Clip {
  std::string name;
  std::string action;
  std::string hand;  // punches: "lead" or "rear" (the repertoire's `hand`), else empty
  std::optional<vocabulary::ActionId> action_id;  // `action` resolved (build_index): none outside the vocabulary
  float duration = 0;                   // seconds
  std::vector<Track> tracks;
  std::vector<float> times;             // all tracks' key times, track after track
  std::vector<float> values;
  std::vector<std::uint32_t> buckets;   // per 10 ms bucket, per track: the key segment at its start
  std::vector<std::int32_t> node_tracks;  // per node to max_node: rotation track, translation track (-1: none)
  std::vector<float> attributes;        // weight per behaviour attribute (vocabulary order)
  std::vector<ClipEvent> events;        // by time
  int max_node = -1;                    // largest node a track animates (build_index sets it)
  bool indexed = false;                 // build_index ran and every track has keys

  static constexpr float kBucket = 0.01f;
  // Builds the bucket index and resolves action_id; call after filling tracks, times and values.
  void build_index();
};

// Per-track key hints for one clip, owned by the caller (one per playing clip).
struct SamplingCursor {
  const Clip* clip = nullptr;
  std::vector<std::uint32_t> key;  // last segment start per track
  void reset(const Clip& c) {
    clip = &c;
    key.assign(c.tracks.size(), 0);
  }
};

enum class Wrap : std::uint8_t { Clamp, Loop };

// Samples `clip` at `time` seconds into `output` (one Transform per skeleton node): nodes without a
// track keep their rest transform.
struct SampleJob {
  const Skeleton* skeleton = nullptr;
  const Clip* clip = nullptr;
  float time = 0;
  Wrap wrap = Wrap::Clamp;
  SamplingCursor* cursor = nullptr;  // optional; must have been reset() for this clip
  std::span<Transform> output;

  Status validate() const;
  Status run() const;  // validates, then samples
  void sample() const;  // samples inputs the caller has validated once (asserts in debug builds)
};

// Only the given tracks of `clip` at `time` seconds (clamped), into `output` (indexed by node; other
// nodes untouched). For the few chains a query needs; inputs as for SampleJob::sample().
void sample_tracks(const Clip& clip, std::span<const std::uint16_t> tracks, float time, SamplingCursor* cursor,
                   std::span<Transform> output);

// One node's local transform in `clip` at `time` seconds (clamped): its tracks over `rest`. For
// queries that need a few nodes, not the pose; the clip must be indexed (asserted, not checked).
Transform sample_node(const Clip& clip, int node, const Transform& rest, float time, SamplingCursor* cursor = nullptr);

// The paper's API in milliseconds: the pose of `clip` at `ms` into `output` (SampleJob underneath).
inline Status sample_ms(const Skeleton& skeleton, const Clip& clip, double ms, std::span<Transform> output,
                        SamplingCursor* cursor = nullptr, Wrap wrap = Wrap::Clamp) {
  return SampleJob{&skeleton, &clip, static_cast<float>(ms / 1000.0), wrap, cursor, output}.run();
}

// Local to model space: output[i] = output[parent] * local[i], with `root` applied to roots.
struct LocalToModelJob {
  const Skeleton* skeleton = nullptr;
  std::span<const Transform> local;
  Transform root;  // actor placement
  std::span<Float4x4> output;

  Status validate() const;
  Status run() const;
  void compute() const;  // for inputs the caller has validated once (asserts in debug builds)
};

// Per-node blend of two local poses: slerp rotations, lerp translations; weight 0 gives `a`.
struct BlendJob {
  std::span<const Transform> a, b;
  float weight = 0;
  std::span<Transform> output;

  Status validate() const;
  Status run() const;
};

}  // namespace ringside::anim
