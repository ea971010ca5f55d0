// Retargeting between performers: a clip captured on one skeleton played on another (docs/retarget.md).
// Joints are paired by body role (motion/body.hpp finds spine, arms and legs geometrically, so no
// joint names are compared); rotations are transferred in world-aligned terms (each source joint's
// rotation away from its rest, in world, applied to the target joint's rest after the two rest
// bones are aligned), root height and travel are scaled by the legs' ratio, planted feet are locked
// by two-bone IK and each glove is brought to the source's impact point (relative to its shoulder,
// in arm lengths) at the clip's impact events. Every retargeted clip is measured.
#pragma once

#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

struct RetargetOptions {
  bool lock_feet = true;    // pin each planted foot (contact events, else detected) by leg IK
  bool keep_impact = true;  // arm IK so that the glove reaches the source's impact point
  // The arm IK blends in and out over this long before and after each impact, seconds.
  double impact_blend_s = 0.15;
};

struct RetargetMapping {
  std::string source, target, role;  // joint pairs mapped; role e.g. "spine 1/3", "left arm upper"
};

struct RetargetClipMetrics {
  std::string clip;
  double max_foot_slide_m = 0;         // largest slide of a planted foot per contact (target)
  double source_foot_slide_m = 0;      // same, measured on the source clip
  double glove_path_error = 0;         // |target glove - source glove| / arm length, at the impact (fraction)
  int knee_flips = 0, elbow_flips = 0; // frames where a knee/elbow bends the wrong way
  double leg_scale = 1;                // target leg length / source leg length
  int contacts = 0, impacts = 0;       // what the figures above were measured over
};

struct RetargetReport {
  std::vector<RetargetMapping> mapped;
  std::vector<std::string> dropped;    // source joints with no target (fingers, extra spine...)
  std::vector<std::string> unmapped;   // target joints given their rest rotation
  std::vector<RetargetClipMetrics> clips;
};

// The joint pairing alone (what retarget_clip reports in mapped / dropped / unmapped). Bad input
// when either skeleton has no two arms and two legs.
Result<RetargetReport> retarget_mapping(const Take& source, const Take& target);

// A clip (Animation over source.nodes) played on target's skeleton. The result is an Animation over
// target.nodes with the same name and extras, events' joint names mapped to the target's joints,
// extras.ringside.retargeted = {from: <source performer/take id if known>, clip: name} set. Keyed at
// the source's frame rate. With `report`, the mapping is stored and the clip's metrics appended.
Result<Animation> retarget_clip(const Take& source, const Animation& clip, const Take& target,
                                const RetargetOptions& options, RetargetReport* report = nullptr);

}  // namespace ringside::pipeline
