#include "ringside/skin/skinning.hpp"

#include <cmath>

namespace ringside::skin {

Status PaletteJob::validate() const {
  if (joints.size() != inverse_bind.size() || output.size() < joints.size())
    return Error::usage("PaletteJob: joints, inverse binds and output differ in size");
  for (auto j : joints)
    if (j >= model.size()) return Error::usage("PaletteJob: a skin joint is outside the model matrices");
  return {};
}

Status PaletteJob::run() const {
  if (auto st = validate(); !st) return st;
  for (size_t j = 0; j < joints.size(); ++j) output[j] = model[joints[j]] * inverse_bind[j];
  return {};
}

Status SkinningJob::validate() const {
  const size_t n = positions.size() / 3;
  if (positions.size() % 3) return Error::usage("SkinningJob: positions are not 3 floats per vertex");
  if (!normals.empty() && normals.size() != positions.size()) return Error::usage("SkinningJob: normals and positions differ in count");
  if (joints.size() != 4 * n || weights.size() != 4 * n) return Error::usage("SkinningJob: joints or weights are not 4 per vertex");
  if (out_positions.size() < positions.size() || (!normals.empty() && out_normals.size() < normals.size()))
    return Error::usage("SkinningJob: an output span is too small");
  for (auto j : joints)
    if (j >= palette.size()) return Error::usage("SkinningJob: a joint index is outside the palette");
  return {};
}

Status SkinningJob::run() const {
  if (auto st = validate(); !st) return st;
  const size_t n = positions.size() / 3;
  const bool with_normals = !normals.empty();
  const float* p = positions.data();
  const float* nr = normals.data();
  const std::uint16_t* jj = joints.data();
  const float* ww = weights.data();
  float* op = out_positions.data();
  float* on = out_normals.data();
  const Float4x4* pal = palette.data();
  for (size_t v = 0; v < n; ++v) {
    // Blend the (3x4 part of the) four matrices, then transform.
    float m[12];
    const float* a = pal[jj[4 * v]].m;
    const float w0 = ww[4 * v];
    for (int k = 0; k < 12; ++k) m[k] = a[k + (k / 3)] * w0;  // columns 0..3, rows 0..2
    for (int i = 1; i < 4; ++i) {
      const float w = ww[4 * v + i];
      if (w == 0) continue;
      const float* b = pal[jj[4 * v + i]].m;
      for (int k = 0; k < 12; ++k) m[k] += b[k + (k / 3)] * w;
    }
    const float x = p[3 * v], y = p[3 * v + 1], z = p[3 * v + 2];
    op[3 * v] = m[0] * x + m[3] * y + m[6] * z + m[9];
    op[3 * v + 1] = m[1] * x + m[4] * y + m[7] * z + m[10];
    op[3 * v + 2] = m[2] * x + m[5] * y + m[8] * z + m[11];
    if (with_normals) {
      const float a0 = nr[3 * v], a1 = nr[3 * v + 1], a2 = nr[3 * v + 2];
      float q0 = m[0] * a0 + m[3] * a1 + m[6] * a2, q1 = m[1] * a0 + m[4] * a1 + m[7] * a2, q2 = m[2] * a0 + m[5] * a1 + m[8] * a2;
      const float inv = 1.0f / std::sqrt(q0 * q0 + q1 * q1 + q2 * q2 + 1e-30f);
      on[3 * v] = q0 * inv, on[3 * v + 1] = q1 * inv, on[3 * v + 2] = q2 * inv;
    }
  }
  return {};
}

}  // namespace ringside::skin
