#include "ringside/anim/pose_cache.hpp"

#include <algorithm>
#include <cassert>

namespace ringside::anim {

PoseCache::PoseCache(size_t nodes)
    : local(nodes), world(nodes), local_stamp(nodes, 0), world_stamp(nodes, 0), pose(nodes), model(nodes), sample(nodes), chain(nodes) {
  tracks.reserve(2 * nodes);
}

void PoseCache::mark_full() {
  std::fill(local_stamp.begin(), local_stamp.end(), local_epoch);
  full_stamp = local_epoch;
}

std::span<const Float4x4> PoseCache::model_of(const Skeleton& skeleton, const Transform& start) {
  assert(has_full());
  if (!has_model()) {
    LocalToModelJob{&skeleton, local, start, model}.compute();
    model_stamp = world_epoch;
  }
  return model;
}

}  // namespace ringside::anim
