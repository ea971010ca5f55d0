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
  // World transforms of every node with animation `animation` sampled at time t the way the glTF
  // specification's appendix does (LINEAR: lerp; slerp the short way round; CUBICSPLINE: the
  // Hermite polynomial, rotations normalized), keys clamped at the ends. Float and normalized integer accessors.
  struct Frame {
    V3 position;
    M3 rotation;
  };
  std::vector<Frame> world_at_time(double t, int animation = 0) const;
  double duration(int animation = 0) const;
  // Extras of the root object, as JSON text.
  std::string root_extras_json() const;

  struct Impl;
  std::shared_ptr<Impl> impl;
};

}  // namespace ref
