// Loading glTF safely: the one way Ringside (runtime loader, pipeline readers, mesh import) turns
// bytes into a tinygltf::Model. Private to the targets that link ringside_tinygltf.
//
// What it adds to tinygltf (docs/reliability.md):
//   - JSON nested deeper than kMaxJsonDepth is refused before tinygltf's recursive parser sees it;
//   - a JSON syntax error names its line and column;
//   - external buffer URIs resolve against the document's own folder and must stay inside it: no
//     absolute paths, no `..` escape (also percent-encoded), no schemes, regular files only, within
//     the input size limit; a document read from memory may name no external file at all;
//   - KHR_draco_mesh_compression is decoded here, with every index the extension names checked
//     (tinygltf's own decoder trusts them), into plain buffer views as tinygltf would.
#pragma once

#include <string>
#include <string_view>

#include <tiny_gltf.h>

#include "ringside/core/error.hpp"

namespace ringside::assets {

inline constexpr int kMaxJsonDepth = 128;     // real glTF nests < 10 deep; extras a few more
inline constexpr size_t kMaxGltfNodes = 1 << 16;  // a skeleton plus meshes, with room to spare

struct GltfLoadOptions {
  // Folder that external URIs resolve in; empty: the document may not reference external files.
  std::string base_dir;
  bool store_extras_json = true;  // extras and extensions kept as JSON text (as the readers use)
};

// Parses a .glb or .gltf held in `bytes` (named `path` in diagnostics).
Result<tinygltf::Model> load_gltf(std::string_view bytes, const std::string& path, const GltfLoadOptions& options);

// The folder of `path` ("." for a bare file name): the base_dir for a document read from `path`.
std::string folder_of(const std::string& path);

}  // namespace ringside::assets
