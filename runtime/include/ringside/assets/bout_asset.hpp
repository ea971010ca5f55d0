// Loading Ringside's glTF assets into runtime structures. load_bout() reads a bout asset (from
// `ringside pack`, Draco or plain): skeleton, skinned mesh with its levels of detail and materials,
// clips with their repertoire data. load_animation_set() reads any Ringside glTF with animations
// (take.glb, clips.glb, bout.glb) for playback without a mesh. Files that are not what is asked for
// get a clear error; nothing here touches OpenGL.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/anim/actor.hpp"
#include "ringside/core/error.hpp"

namespace ringside::assets {

struct Material {
  std::string name;
  std::array<float, 4> base_color{1, 1, 1, 1};
  float metallic = 0, roughness = 1;
};

struct MeshPart {
  int material = 0;
  std::vector<std::uint32_t> indices;
};

struct MeshLod {
  std::vector<float> positions, normals;  // 3 per vertex
  std::vector<std::uint16_t> joints;      // 4 per vertex, skin joint indices
  std::vector<float> weights;             // 4 per vertex
  std::vector<MeshPart> parts;
  size_t vertex_count() const { return positions.size() / 3; }
  size_t triangle_count() const;
};

struct SkinnedMesh {
  std::vector<MeshLod> lods;                   // finest first
  std::vector<std::uint16_t> skin_joints;      // skeleton node per skin joint
  std::vector<anim::Float4x4> inverse_bind;    // per skin joint
  std::vector<Material> materials;
};

// Everything actors share: one skeleton, clip set and repertoire, one mesh.
struct BoutAsset {
  anim::AnimationSet animation;
  SkinnedMesh mesh;
};

Result<anim::AnimationSet> load_animation_set(const std::string& path);
Result<anim::AnimationSet> load_animation_set_memory(std::string_view bytes, const std::string& name);
Result<BoutAsset> load_bout(const std::string& path);
Result<BoutAsset> load_bout_memory(std::string_view bytes, const std::string& name);

// An actor over the asset, with its own copy of the materials' colours.
anim::Actor make_actor(const BoutAsset& asset, const anim::ActorOptions& options = {});

}  // namespace ringside::assets
