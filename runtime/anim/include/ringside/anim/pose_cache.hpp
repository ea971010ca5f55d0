// A caller-owned pose cache: one skeleton's evaluated transforms for the current step, and the
// scratch that evaluating them needs. An Actor composes one; a caller that plays clips with a
// ClipPlayer and the jobs without an Actor can keep one the same way. Entries are valid where
// their stamp equals the epoch, so invalidating is one increment and allocates nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "ringside/anim/clip.hpp"

namespace ringside::anim {

struct PoseCache {
  // Per node: local transforms (roots relative to the clip start) and world transforms.
  std::vector<Transform> local, world;
  std::vector<std::uint32_t> local_stamp, world_stamp;
  std::uint32_t local_epoch = 1, world_epoch = 1;
  // The whole pose: every local evaluated (full), the pose with the start applied to the roots, and
  // model matrices, each valid when its stamp equals the epoch it depends on.
  std::vector<Transform> pose;
  std::vector<Float4x4> model;
  std::uint32_t full_stamp = 0, pose_stamp = 0, model_stamp = 0;
  // Scratch: a mirrored clip's raw sample, a node's chain, the tracks a body part's chain needs.
  std::vector<Transform> sample;
  std::vector<int> chain;
  std::vector<std::uint16_t> tracks;

  // Sized for a skeleton of `nodes`, everything stale.
  explicit PoseCache(size_t nodes = 0);

  // The locals changed (time, clip): everything is stale. Only the start moved: the world is.
  void invalidate_local() { ++local_epoch, ++world_epoch; }
  void invalidate_world() { ++world_epoch; }
  bool has_local(int node) const { return local_stamp[node] == local_epoch; }
  bool has_world(int node) const { return world_stamp[node] == world_epoch; }
  bool has_full() const { return full_stamp == local_epoch; }
  bool has_model() const { return model_stamp == world_epoch; }
  bool has_pose() const { return pose_stamp == world_epoch; }
  // Every local was written (a whole pose sampled into `local`).
  void mark_full();
  // Model matrices from the locals (which must be whole: mark_full), `start` applied to the roots;
  // computed once per world epoch.
  std::span<const Float4x4> model_of(const Skeleton& skeleton, const Transform& start);
};

}  // namespace ringside::anim
