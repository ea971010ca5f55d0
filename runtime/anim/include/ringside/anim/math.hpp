// The runtime's small float math: vectors, quaternions (x, y, z, w), rigid transforms and
// column-major 4x4 matrices. Inline and branch-light so the sampling and skinning loops stay in
// registers; the offline pipeline uses double-precision glm instead.
#pragma once

#include <cmath>

namespace ringside::anim {

struct Float3 {
  float x = 0, y = 0, z = 0;
};
struct Quat {
  float x = 0, y = 0, z = 0, w = 1;
};
// A joint's transform: rotate, then translate.
struct Transform {
  Float3 translation;
  Quat rotation;
};
struct Float4x4 {
  float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // column-major
};

inline Float3 operator+(Float3 a, Float3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Float3 operator-(Float3 a, Float3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Float3 operator*(Float3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
inline float dot(Float3 a, Float3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Float3 cross(Float3 a, Float3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline float length(Float3 a) { return std::sqrt(dot(a, a)); }
inline Float3 lerp(Float3 a, Float3 b, float t) { return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t}; }

inline float dot(Quat a, Quat b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
inline Quat conjugate(Quat q) { return {-q.x, -q.y, -q.z, q.w}; }
inline Quat normalize(Quat q) {
  const float n = std::sqrt(dot(q, q));
  return n > 0 ? Quat{q.x / n, q.y / n, q.z / n, q.w / n} : Quat{};
}
inline Quat operator*(Quat a, Quat b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
inline Float3 rotate(Quat q, Float3 v) {
  const Float3 u{q.x, q.y, q.z};
  const Float3 t = cross(u, v) * 2.0f;
  return v + t * q.w + cross(u, t);
}
inline Transform operator*(const Transform& parent, const Transform& child) {
  return {parent.translation + rotate(parent.rotation, child.translation), parent.rotation * child.rotation};
}
inline Transform inverse(const Transform& t) {
  const Quat r = conjugate(t.rotation);
  return {rotate(r, t.translation) * -1.0f, r};
}

// Rotation by `radians` about +Y, and the yaw (twist about +Y) of a rotation.
inline Quat yaw_rotation(float radians) { return {0, std::sin(radians * 0.5f), 0, std::cos(radians * 0.5f)}; }
inline float yaw_of(Quat q) { return 2.0f * std::atan2(q.y, q.w); }

// Shortest-arc spherical interpolation. Eberly's polynomial form (no trigonometry): the series in
// (cos - 1) is cut after as many terms as float precision needs for the keys' angle (2 terms up to
// 3.6 degrees apart, 3 to 11, 4 to 23, all 8 with Eberly's end correction to 60), exact trigonometric
// slerp beyond that. Float-accurate (2e-7) throughout.
inline Quat slerp(Quat a, Quat b, float t) {
  float x = dot(a, b);
  const float sign = x >= 0 ? 1.0f : -1.0f;
  x *= sign;
  float ca, cb;
  if (x > 0.866f) {
    constexpr float mu = 1.85298109240830f;
    constexpr float u[8] = {1.f / 3, 1.f / 10, 1.f / 21, 1.f / 36, 1.f / 55, 1.f / 78, 1.f / 105, mu / 136};
    constexpr float v[8] = {1.f / 3, 2.f / 5, 3.f / 7, 4.f / 9, 5.f / 11, 6.f / 13, 7.f / 15, mu * 8 / 17};
    const float xm1 = x - 1, d = 1 - t, t2 = t * t, d2 = d * d;
    const int terms = x > 0.9995f ? 2 : x > 0.9953f ? 3 : x > 0.98f ? 4 : 8;
    float bt = 1, bd = 1;
    for (int i = terms - 1; i >= 0; --i) {
      const float ui = u[i], vi = v[i];
      bt = 1 + (ui * t2 - vi) * xm1 * bt;
      bd = 1 + (ui * d2 - vi) * xm1 * bd;
    }
    ca = d * bd;
    cb = t * bt;
  } else {
    const float theta = std::acos(x > 1 ? 1.0f : x), s = std::sin(theta);
    ca = std::sin((1 - t) * theta) / s;
    cb = std::sin(t * theta) / s;
  }
  cb *= sign;
  return {ca * a.x + cb * b.x, ca * a.y + cb * b.y, ca * a.z + cb * b.z, ca * a.w + cb * b.w};
}

inline Float4x4 to_matrix(const Transform& t) {
  const Quat& q = t.rotation;
  const float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  Float4x4 m;
  m.m[0] = 1 - 2 * (yy + zz), m.m[1] = 2 * (xy + wz), m.m[2] = 2 * (xz - wy), m.m[3] = 0;
  m.m[4] = 2 * (xy - wz), m.m[5] = 1 - 2 * (xx + zz), m.m[6] = 2 * (yz + wx), m.m[7] = 0;
  m.m[8] = 2 * (xz + wy), m.m[9] = 2 * (yz - wx), m.m[10] = 1 - 2 * (xx + yy), m.m[11] = 0;
  m.m[12] = t.translation.x, m.m[13] = t.translation.y, m.m[14] = t.translation.z, m.m[15] = 1;
  return m;
}
inline Float4x4 operator*(const Float4x4& a, const Float4x4& b) {
  Float4x4 r;
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      r.m[c * 4 + row] = a.m[row] * b.m[c * 4] + a.m[4 + row] * b.m[c * 4 + 1] + a.m[8 + row] * b.m[c * 4 + 2] +
                         a.m[12 + row] * b.m[c * 4 + 3];
  return r;
}

}  // namespace ringside::anim
