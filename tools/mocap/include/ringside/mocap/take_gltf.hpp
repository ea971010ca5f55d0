// Take <-> glTF 2.0 binary. Nodes become the glTF node hierarchy (End Sites marked in node extras),
// animations become glTF animations with LINEAR samplers, Take::extras goes to the root's extras.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

class GlbBuilder;
// Adds the take's nodes (first, in Take order), scene, animations and extras to a document. With
// `pool`, all animation accessors of one component type share a bufferView (smaller JSON; the bout
// asset); without, each accessor has its own (what the meshopt stage expects).
void add_take(GlbBuilder& b, const Take& take, bool pool = false);

// The last check before a take is written: every rest translation and rotation, key time and key
// value is finite (glTF readers and the runtime would turn a NaN into a broken pose). The error is
// BadInput at `path_for_messages` and names the node and channel. write_take_glb(take, path) calls
// it; callers of the in-memory writer call it themselves (naming their input).
Status check_finite(const Take& take, const std::string& path_for_messages);

std::vector<std::uint8_t> write_take_glb(const Take& take);
// Writes the take atomically to `path` without building the GLB in memory.
Status write_take_glb(const Take& take, const std::string& path);

struct WriteOptions {
  bool meshopt = false;  // compress with EXT_meshopt_compression (lossless; meshopt.hpp)
};
Status write_take_glb(const Take& take, const std::string& path, const WriteOptions& options);

// Reads any glTF 2.0 file (GLB or JSON) into a Take: all nodes (reordered so that parents precede
// children), all animations' translation and rotation channels (float or normalized integer
// accessors), and the ringside extras when present.
Result<Take> read_take_gltf(const std::string& path);
Result<Take> read_take_gltf_memory(std::string_view bytes, const std::string& path_for_messages);

}  // namespace ringside::pipeline
