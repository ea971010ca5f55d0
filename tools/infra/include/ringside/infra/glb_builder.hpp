// Assembles a glTF 2.0 binary (GLB): JSON chunk plus one BIN buffer. Deterministic: the same calls
// give the same bytes. Binary data is referenced, not copied, until the GLB is written, so large
// curve and mesh arrays go from the caller's structs to the file in one pass; the caller keeps them
// alive until finish() or write().
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ringside/core/error.hpp"

namespace ringside::pipeline {

class GlbBuilder {
 public:
  GlbBuilder();

  nlohmann::json& doc() { return doc_; }

  // Adds a bufferView over `bytes` (referenced; 4-byte aligned in the buffer) and returns its index.
  int add_buffer_view(std::span<const std::uint8_t> bytes, int target = 0);
  // Same, over a copy the builder owns (for data the caller builds temporarily).
  int add_buffer_view_copy(std::vector<std::uint8_t> bytes, int target = 0);

  // Float accessor over `values` (referenced) of `type` ("SCALAR", "VEC3", "VEC4", ...); min/max are
  // written when asked (required for animation inputs and POSITION).
  int add_float_accessor(std::span<const float> values, const char* type, bool min_max);
  // Accessor over an existing bufferView.
  int add_accessor(int buffer_view, size_t count, int component_type, const char* type, bool normalized,
                   const std::vector<double>* min = nullptr, const std::vector<double>* max = nullptr);

  // The GLB bytes.
  std::vector<std::uint8_t> finish();
  // Writes the GLB to `path` atomically (temporary file, then rename), without concatenating it.
  Status write(const std::string& path);

 private:
  std::string header_and_json();  // 12-byte header, JSON chunk, BIN chunk header
  nlohmann::json doc_;
  std::vector<std::span<const std::uint8_t>> pieces_;  // BIN chunk contents, in order
  std::deque<std::vector<std::uint8_t>> owned_;
  size_t bin_size_ = 0;
};

int component_count(const std::string& type);
int component_size(int component_type);

}  // namespace ringside::pipeline
