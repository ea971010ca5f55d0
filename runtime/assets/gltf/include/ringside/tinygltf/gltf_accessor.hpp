// Reading any glTF accessor (float or integer, normalized or not) as floats, for the runtime's asset
// loader and the pipeline's readers. Private to the targets that link ringside_tinygltf: the
// runtime's public headers never include tinygltf.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace ringside::assets {

// Reads accessor `index` as floats (normalized integers are mapped to [-1, 1] / [0, 1]).
inline bool read_accessor(const tinygltf::Model& m, int index, int want_components, std::vector<float>& out,
                   std::string& err) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size())) { err = "accessor index out of range"; return false; }
  const auto& acc = m.accessors[index];
  const int nc = tinygltf::GetNumComponentsInType(acc.type);
  if (nc != want_components) { err = "accessor " + std::to_string(index) + " has the wrong type"; return false; }
  if (acc.bufferView < 0 || acc.bufferView >= static_cast<int>(m.bufferViews.size())) {
    err = "accessor " + std::to_string(index) + " has no bufferView";
    return false;
  }
  const auto& view = m.bufferViews[acc.bufferView];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size())) { err = "bad buffer index"; return false; }
  const auto& buf = m.buffers[view.buffer].data;
  const int csize = tinygltf::GetComponentSizeInBytes(acc.componentType);
  if (csize <= 0) { err = "accessor " + std::to_string(index) + " has an unknown component type"; return false; }
  // Every size below is bounded by the buffer before it is multiplied, so nothing can wrap: a count
  // near 2^62 is refused here rather than overflowing stride * (count - 1).
  const size_t elem = static_cast<size_t>(csize) * nc;
  const size_t stride = view.byteStride ? view.byteStride : elem;
  const size_t view_end = view.byteOffset + view.byteLength;
  if (stride < elem || view.byteOffset > buf.size() || view.byteLength > buf.size() - view.byteOffset ||
      acc.byteOffset > view.byteLength || view_end > buf.size()) {
    err = "accessor " + std::to_string(index) + " lies outside its buffer view or buffer";
    return false;
  }
  const size_t room = view.byteLength - acc.byteOffset;  // bytes the accessor may read
  if (acc.count > 0 && (room < elem || acc.count - 1 > (room - elem) / stride)) {
    err = "accessor " + std::to_string(index) + " reads past its buffer (" + std::to_string(acc.count) + " elements)";
    return false;
  }
  const size_t start = view.byteOffset + acc.byteOffset;
  out.resize(acc.count * nc);
  for (size_t i = 0; i < acc.count; ++i) {
    const unsigned char* p = buf.data() + start + i * stride;
    for (int c = 0; c < nc; ++c) {
      const unsigned char* q = p + c * csize;
      float v = 0;
      switch (acc.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { std::memcpy(&v, q, 4); break; }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
          std::int16_t s; std::memcpy(&s, q, 2);
          v = acc.normalized ? std::max(s / 32767.0f, -1.0f) : s; break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t s; std::memcpy(&s, q, 2);
          v = acc.normalized ? s / 65535.0f : s; break;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
          std::int8_t s; std::memcpy(&s, q, 1);
          v = acc.normalized ? std::max(s / 127.0f, -1.0f) : s; break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = acc.normalized ? *q / 255.0f : *q; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          std::uint32_t s; std::memcpy(&s, q, 4);
          v = static_cast<float>(s); break;  // indices: exact below 2^24 vertices
        }
        default: err = "accessor " + std::to_string(index) + " has an unsupported component type"; return false;
      }
      out[i * nc + c] = v;
    }
  }
  return true;
}

}  // namespace ringside::assets
