// Loading Ringside's glTF assets into runtime structures. load_bout() reads a bout asset (from
// `ringside pack`, Draco or plain): per performer his skeleton, skinned mesh with its levels of
// detail and materials, clips with their repertoire data. load_animation_set() reads any Ringside glTF with animations
// (take.glb, clips.glb, bout.glb) for playback without a mesh. Files that are not what is asked for
// get a clear error; nothing here touches OpenGL.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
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

// The bout asset format this runtime reads (extras.ringside.formatVersion, written by `ringside pack`).
// 3: one skeleton, mesh and clip set per performer (extras.ringside.performers, docs/pack.md).
inline constexpr int kBoutFormatVersion = 3;

// One performer of the asset: his skeleton, clips, repertoire and body description (an
// AnimationSet), his skinned mesh in his own proportions, and the stance he was captured in.
// Shared pointers, so that a BoutAsset can be moved or dropped while actors still play it.
struct Performer {
  std::string id;
  std::shared_ptr<const anim::AnimationSet> animation;
  std::shared_ptr<const SkinnedMesh> mesh;
};

// Every performer of a bout (at least one; the first is the default for a corner that names none).
struct BoutAsset {
  std::vector<Performer> performers;
  int format_version = 0;
  // The performer with this id; nullptr when there is none.
  const Performer* find(std::string_view id) const;
  // The performer with this id, the first one for "", an error naming the ids there are otherwise.
  Result<const Performer*> performer(std::string_view id) const;
};

Result<anim::AnimationSet> load_animation_set(const std::string& path);
Result<anim::AnimationSet> load_animation_set_memory(std::string_view bytes, const std::string& name);
Result<BoutAsset> load_bout(const std::string& path);
Result<BoutAsset> load_bout_memory(std::string_view bytes, const std::string& name);

// How one actor looks: its own copy of the materials' colours (a profile recolours them). Render
// state belongs here and in the viewer, not in the animation layer.
struct ActorLook {
  std::vector<std::array<float, 4>> colours;  // per material of the performer's mesh, linear RGBA
};
ActorLook default_look(const Performer& performer);

// An actor over a performer (anim::Actor::create over his shared animation set).
Result<anim::Actor> make_actor(const Performer& performer, const anim::ActorOptions& options = {});

}  // namespace ringside::assets
