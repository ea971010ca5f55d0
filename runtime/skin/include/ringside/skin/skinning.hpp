// Linear blend skinning on the CPU over caller-owned spans: positions and normals by up to four
// joints per vertex. The loop is straight-line float arithmetic per vertex (the blended matrix is
// built once and applied to the position and the normal), which the compiler vectorises; the same
// palette feeds the viewer's GPU path.
#pragma once

#include <cstdint>
#include <span>

#include "ringside/anim/math.hpp"
#include "ringside/core/error.hpp"

namespace ringside::skin {

using anim::Float4x4;

// palette[j] = model[skin_joints[j]] * inverse_bind[j].
struct PaletteJob {
  std::span<const Float4x4> model;         // per skeleton node
  std::span<const std::uint16_t> joints;   // skin joint -> node
  std::span<const Float4x4> inverse_bind;  // per skin joint
  std::span<Float4x4> output;              // per skin joint

  Status validate() const;
  Status run() const;
};

struct SkinningJob {
  std::span<const Float4x4> palette;
  std::span<const float> positions;        // 3 per vertex
  std::span<const float> normals;          // 3 per vertex, or empty
  std::span<const std::uint16_t> joints;   // 4 per vertex, indices into palette
  std::span<const float> weights;          // 4 per vertex, summing to 1
  std::span<float> out_positions;          // 3 per vertex
  std::span<float> out_normals;            // 3 per vertex when normals are given

  Status validate() const;
  Status run() const;
};

}  // namespace ringside::skin
