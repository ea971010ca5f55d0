// Keyframe reduction and quantization of animation tracks under a world-space error budget
// (docs/simplify.md, metric in docs/error_metrics.md).
//
// Each track is reduced greedily (galloping search for the longest segment whose interpolation
// stays within the track's own tolerance: near-linear in the track length). A track's tolerance
// comes from the world budget divided by its reach (how far its subtree's virtual points lie from
// it: a hip error moves the hands), scaled by a factor found by bisection on the real world-space
// error of the whole hierarchy, so error accumulated down the chain is what is bounded.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/motion/error_metric.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

struct SimplifyOptions {
  double tolerance_m = 0.00025;   // max world-space virtual-point error
  double p99_m = 0;               // optional bound on the 99th percentile (0: none)
  double virtual_point_m = 0.03;  // as in ErrorOptions
  bool cubic = false;             // a track may take CUBICSPLINE keys (cubic.hpp: float32, or int16
                                  // rotations with quantize) where they cost fewer bytes than LINEAR
  bool quantize = false;          // rotations as normalized int8/int16 where that fits the budget
  bool meshopt = false;           // the output will be written with EXT_meshopt_compression: with
                                  // quantize, rotations go on the narrowest K-bit quaternion lattice
                                  // that fits (meshopt's QUATERNION filter), finer ones and the root
                                  // translation on float32 power-of-two grids (EXPONENTIAL filter),
                                  // dense keys are rounded for their world rotation given their
                                  // ancestors' stored ones, and sizes are estimated for its codec
};

struct SimplifyStats {
  size_t keys_before = 0, keys_after = 0;
  size_t curve_bytes_before = 0, curve_bytes_after = 0;  // accessor data: times (shared ones once) + values
  size_t raw_bytes = 0;           // 10 float32 per joint per source sample (docs/error_metrics.md)
  size_t tracks = 0, constant_tracks = 0, quantized_tracks = 0;
  double scale = 0;               // the tolerance factor the search settled on
  int iterations = 0;             // world-space evaluations
};

struct SimplifiedAnimation {
  Animation animation;
  ErrorReport error;              // the result against the source (measure_error)
  SimplifyStats stats;
};

// One track against a tolerance in its own units: radians of rotation (shortest arc) or metres.
// With `quantize` (rotations), key values are stored as normalized int8 or int16, the narrowest
// whose rounding fits the tolerance (else float32); the tolerance covers the rounding. A track
// keeps every key on the source's time array when that is smaller than reduced keys with their
// own times. Keys are source
// keys; the result is sign-continuous (consecutive key dots >= 0) so any slerp takes the short way.
Track simplify_track(const Track& track, double tolerance, bool quantize, bool meshopt = false);

// The whole animation under the world-space budget. Errors: a non-finite or non-positive
// tolerance, tracks whose node is out of range, whose times are not increasing, or whose value
// counts do not match.
Result<SimplifiedAnimation> simplify_animation(const Take& take, const Animation& source, const SimplifyOptions& options = {});

// Curve bytes as take_gltf writes them: time arrays shared between tracks counted once.
size_t curve_bytes(const std::vector<const Animation*>& animations);

// Normalized integer storage of a quaternion component: the largest integer, and the value loaders
// read back (glTF 2.0: max(s / max_int, -1)).
inline double max_int(Storage s) { return s == Storage::Norm16 ? 32767.0 : 127.0; }
inline float dequantize(int q, Storage s) {
  return std::max(static_cast<float>(q) / static_cast<float>(max_int(s)), -1.0f);
}

}  // namespace ringside::pipeline
