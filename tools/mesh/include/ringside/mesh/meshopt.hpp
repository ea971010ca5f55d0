// EXT_meshopt_compression (meshoptimizer's codecs): gltfpack -c/-cc writes it and three.js,
// Babylon.js and gltfpack read it. On input, decoding turns such a GLB into a plain one (one BIN
// buffer, the extension gone) that any glTF reader, ours included, then loads; on output it is
// Ringside's optional lossless stage after simplify (docs/simplify.md).
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "ringside/core/error.hpp"

namespace ringside::pipeline {

// True when the GLB's JSON uses EXT_meshopt_compression.
bool uses_meshopt(std::string_view glb);
// The same asset as a plain GLB with every compressed bufferView decoded (ATTRIBUTES, TRIANGLES,
// INDICES modes; OCTAHEDRAL, QUATERNION, EXPONENTIAL filters).
Result<std::string> decode_meshopt(std::string_view glb, const std::string& path_for_messages);

// EXT_meshopt_compression on output, lossless with respect to `glb`: every bufferView that one
// accessor reads is compressed (ATTRIBUTES mode); a normalized int16 VEC4 view whose values all lie
// on meshopt's K-bit quaternion lattice (quat_lattice) is stored with the QUATERNION filter at the
// smallest such K. Decoding gives back exactly the same accessor values.
Result<std::string> encode_meshopt(std::string_view glb, const std::string& path_for_messages);

// The rotation a loader reads back after meshopt's K-bit QUATERNION filter (4 <= bits <= 16), as
// normalized int16 values s / 32767.
std::array<float, 4> quat_lattice(const std::array<float, 4>& xyzw, int bits);

}  // namespace ringside::pipeline
