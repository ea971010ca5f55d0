// `ringside segment --repertoire`: cut a take into clips, make each clip's root motion relative to an
// identity start (X/Z translation and yaw; paper 2.1.2), and derive clips (mirror, yaw warp, retime).
#pragma once

#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

// The root's motion over a clip, in the clip's own frame (it starts at the origin facing +Z).
struct RootMotion {
  double dx = 0, dz = 0;   // net horizontal displacement, metres
  double turn = 0;         // net yaw, degrees (positive turns towards the boxer's left, +X)
  double duration = 0;     // seconds
};

// Yaw of a rotation about +Y (swing-twist: the twist angle), radians.
double yaw_of(const Quat& q);

// Samples every track of `source` at the take's frames in [start, end] seconds, times from 0, and
// makes the root's X/Z translation and yaw relative to the first frame. Errors when the range holds
// fewer than two frames or lies outside the animation.
Result<Animation> cut_clip(const Take& take, const Animation& source, double start, double end, const std::string& name);
// Mirror across the body's sagittal plane: x -> -x, left and right joints swapped by name. Needs a
// left/right partner for every sided joint that has a track.
Result<Animation> mirror_clip(const Take& take, const Animation& clip, const std::string& name);
// Adds yaw to the root progressively (in proportion to elapsed time) so that the clip turns
// `degrees` more in total: a step becomes a turning step.
Animation yaw_warp_clip(const Take& take, const Animation& clip, double degrees, const std::string& name);
// Plays the clip `factor` times as long.
Animation retime_clip(const Animation& clip, double factor, const std::string& name);

RootMotion root_motion(const Take& take, const Animation& clip);

// The manifest entry a take was ingested from (matched by the source sha256 ingest stored), or null.
const ManifestTake* manifest_take_of(const Take& take, const Manifest& manifest);

struct SegmentReport {
  std::string take_id;
  int captured = 0, derived = 0;
  std::vector<Diagnostic> warnings;
};

// Cuts and derives every clip of `repertoire` that belongs to the take (matched by the sha256 that
// ingest stored against the manifest), and returns a Take whose animations are the clips, each with
// its action, attributes, events (times relative to the clip) and root motion in extras.
Result<Take> segment_take(const Take& take, const Repertoire& repertoire, const Manifest& manifest,
                          SegmentReport* report = nullptr);

}  // namespace ringside::pipeline
