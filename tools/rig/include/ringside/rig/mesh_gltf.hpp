// Writes a skinned mesh into a glTF document that already holds the skeleton (take_gltf.hpp's
// add_take): materials, one primitive per material, the skin with its inverse bind matrices, and a
// node "<name>" at the scene root that binds them. Coarser levels of detail go to nodes outside the
// scene referenced by the MSFT_lod extension (optional for loaders, which simply show the finest).
// With Draco, every primitive is compressed by KHR_draco_mesh_compression (positions, normals and
// UVs quantised; joint indices and weights are integers, so Draco keeps them exactly).
#pragma once

#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/infra/glb_builder.hpp"
#include "ringside/rig/skinned_mesh.hpp"

namespace ringside::pipeline {

struct MeshWriteOptions {
  bool draco = true;
  int position_bits = 14;  // over the mesh's extent: 1.9 m / 2^14 = 0.12 mm
  int normal_bits = 10;
  int uv_bits = 12;
  int draco_speed = 3;     // Draco encoder/decoder speed 0 (smallest) .. 10 (fastest)
  bool lods = true;        // write lods[1..] behind MSFT_lod
};

struct MeshWriteStats {
  size_t vertex_bytes = 0;   // attribute and index bytes written (compressed with Draco)
  size_t vertices = 0, triangles = 0;
};

// `lods[0]` is the mesh shown; all levels must use the same skin. The skeleton's nodes are the first
// nodes of the document (Take node order), `root` its root.
Status add_skinned_mesh(GlbBuilder& b, const std::vector<SkinnedMesh>& lods, const std::string& name,
                        const MeshWriteOptions& options, MeshWriteStats* stats = nullptr);

}  // namespace ringside::pipeline
