// A recorded bout as one glTF scene (a replay): the ring, both skinned boxers in their looks, and
// their motion baked into one animation, so that Blender, three.js or any glTF viewer plays it.
// Plain glTF (no Draco), validator-clean.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/core/error.hpp"

namespace ringside::pipeline {

struct ReplayRecording {
  float frame_dt = 1.0f / 30;
  std::array<std::string, 2> names{"red", "blue"};
  std::array<assets::ActorLook, 2> looks;
  // Per corner, per frame: the actor's local pose (roots in world space), Actor::pose().
  std::array<std::vector<std::vector<anim::Transform>>, 2> poses;
  // More of extras.ringside (an object): what `ringside bout --export` records for the realism
  // meter ("realism": each corner's body, the bout's events; docs/realism.md).
  nlohmann::json extras;
};

// Each corner with his performer's skeleton and mesh (corners[0] red, [1] blue; one performer or two).
Result<std::vector<std::uint8_t>> write_replay(std::array<const assets::Performer*, 2> corners, const ReplayRecording& recording,
                                               float ring_half_size);
// Both corners as the asset's first performer.
Result<std::vector<std::uint8_t>> write_replay(const assets::BoutAsset& asset, const ReplayRecording& recording, float ring_half_size);

}  // namespace ringside::pipeline
