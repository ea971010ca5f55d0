// The Acclaim (ASF/AMC) forward kinematics written for the tests with plain row-major 3x3 matrices,
// independent of the pipeline's quaternions and Euler channels: a bone's world rotation is its
// parent's times C * M * C^-1 (C its axis, M its AMC rotation, both "XYZ": X applied first), and it
// ends its length along its direction from where it starts.
#pragma once

#include <array>
#include <cmath>

struct M3 {
  double m[3][3];
};

inline M3 mul(const M3& a, const M3& b) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
  return r;
}

inline M3 transpose(const M3& a) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
  return r;
}

inline M3 rot(int axis, double deg) {
  const double a = deg * 3.14159265358979323846 / 180, c = std::cos(a), s = std::sin(a);
  if (axis == 0) return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  if (axis == 1) return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

// Acclaim "XYZ" (X applied first) = BVH "Zrotation Yrotation Xrotation": Rz * Ry * Rx.
inline M3 xyz(double x, double y, double z) { return mul(rot(2, z), mul(rot(1, y), rot(0, x))); }

// The (x, y, z) degrees of a rotation matrix as xyz() composes them.
inline std::array<double, 3> xyz_angles(const M3& r) {
  constexpr double k = 180 / 3.14159265358979323846;
  const double z = std::atan2(r.m[1][0], r.m[0][0]);
  const double y = std::atan2(-r.m[2][0], std::hypot(r.m[0][0], r.m[1][0]));
  const double sz = std::sin(z), cz = std::cos(z);
  const double x = std::atan2(sz * r.m[0][2] - cz * r.m[1][2], cz * r.m[1][1] - sz * r.m[0][1]);
  return {x * k, y * k, z * k};
}

inline std::array<double, 3> apply(const M3& a, const std::array<double, 3>& v) {
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = a.m[i][0] * v[0] + a.m[i][1] * v[1] + a.m[i][2] * v[2];
  return r;
}

// Rotations applied in the order given, about fixed axes: {(x, a), (z, b)} is Rz(b) * Rx(a).
inline M3 applied_in_order(const std::array<int, 3>& axes, const std::array<double, 3>& deg) {
  M3 r = rot(0, 0);
  for (int i = 0; i < 3; ++i) r = mul(rot(axes[i], deg[i]), r);
  return r;
}

// The angles of `r` for applied_in_order(axes, angles): conjugated by the signed permutation that
// takes axes[0], axes[1], axes[2] to x, y, +-z (a proper rotation), the order is x, y, z.
inline std::array<double, 3> angles_in_order(const M3& r, const std::array<int, 3>& axes) {
  const bool even = (axes[0] + 1) % 3 == axes[1];
  M3 p{};
  p.m[0][axes[0]] = 1;
  p.m[1][axes[1]] = 1;
  p.m[2][axes[2]] = even ? 1 : -1;
  const auto a = xyz_angles(mul(p, mul(r, transpose(p))));
  return {a[0], a[1], even ? a[2] : -a[2]};
}
