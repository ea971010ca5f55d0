// Reads a glTF file with tinygltf directly and poses its nodes with plain matrices, sharing no code
// with the pipeline's take reader or pose sampler.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "reference_bvh.hpp"

namespace ref {

struct GltfPoser {
  explicit GltfPoser(const std::string& path);  // throws on failure

  int node_count() const;
  const std::string& node_name(int i) const;
  int key_count(int animation = 0) const;       // keys of the first channel
  // World positions of every node with animation `animation` at key index k (no interpolation).
  std::vector<V3> world_at_key(int k, int animation = 0) const;
  // Extras of the root object, as JSON text.
  std::string root_extras_json() const;

  struct Impl;
  std::shared_ptr<Impl> impl;
};

}  // namespace ref
