#include "ringside/mocap/pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ringside::pipeline {

glm::dquat to_dquat(const Quat& q) { return glm::dquat(q[3], q[0], q[1], q[2]); }
Quat to_quat(const glm::dquat& q) {
  return {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z), static_cast<float>(q.w)};
}

namespace {

// Index i of the key interval [times[i], times[i+1]] holding t, and the blend factor.
void locate(const std::vector<float>& times, double t, size_t& i, double& u) {
  const size_t n = times.size();
  if (n == 1 || t <= times.front()) { i = 0; u = 0; return; }
  if (t >= times.back()) { i = n - 1; u = 0; return; }
  auto it = std::upper_bound(times.begin(), times.end(), static_cast<float>(t));
  // upper_bound on float(t) may land one late/early when t is not representable; fix up in double.
  size_t k = static_cast<size_t>(it - times.begin());
  k = std::clamp<size_t>(k, 1, n - 1);
  while (k > 1 && t < times[k - 1]) --k;
  while (k < n - 1 && t >= times[k]) ++k;
  i = k - 1;
  double t0 = times[i], t1 = times[i + 1];
  u = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
}

// glTF CUBICSPLINE between keys i and i + 1 at blend u, component by component (c of them).
void cubic_segment(const Track& track, size_t i, double u, int c, double* out) {
  const double dt = static_cast<double>(track.times[i + 1]) - track.times[i];
  double h[4];
  hermite_basis(u, h);
  for (int k = 0; k < c; ++k)
    out[k] = h[0] * track.values[i * c + k] + h[1] * dt * track.out_tangents[i * c + k] +
             h[2] * track.values[(i + 1) * c + k] + h[3] * dt * track.in_tangents[(i + 1) * c + k];
}

}  // namespace

void hermite_basis(double u, double h[4]) {
  const double u2 = u * u, u3 = u2 * u;
  h[0] = 2 * u3 - 3 * u2 + 1;  // start value
  h[1] = u3 - 2 * u2 + u;      // start out-tangent (times the interval)
  h[2] = -2 * u3 + 3 * u2;     // end value
  h[3] = u3 - u2;              // end in-tangent (times the interval)
}

glm::dvec3 sample_translation(const Track& track, double t) {
  size_t i;
  double u;
  locate(track.times, t, i, u);
  if (track.cubic() && u != 0) {
    double r[3];
    cubic_segment(track, i, u, 3, r);
    return {r[0], r[1], r[2]};
  }
  const float* v = track.values.data() + i * 3;
  glm::dvec3 a(v[0], v[1], v[2]);
  if (u == 0) return a;
  glm::dvec3 b(v[3], v[4], v[5]);
  return a + (b - a) * u;
}

glm::dquat sample_rotation(const Track& track, double t) {
  size_t i;
  double u;
  locate(track.times, t, i, u);
  const float* v = track.values.data() + i * 4;
  glm::dquat a(v[3], v[0], v[1], v[2]);
  if (u == 0) return glm::normalize(a);
  if (track.cubic()) {
    double r[4];
    cubic_segment(track, i, u, 4, r);
    return glm::normalize(glm::dquat(r[3], r[0], r[1], r[2]));
  }
  glm::dquat b(v[7], v[4], v[5], v[6]);
  return slerp_shortest(a, b, u);
}

glm::dquat slerp_shortest(const glm::dquat& a, glm::dquat b, double u) {
  // Shortest arc: slerp towards whichever of b and -b is nearer.
  double d = glm::dot(a, b);
  if (d < 0) { b = -b; d = -d; }
  const double la = glm::length(a), lb = glm::length(b);
  const double c = la > 0 && lb > 0 ? d / (la * lb) : 1.0;  // cosine of the half angle
  glm::dquat r;
  if (c > 0.9999995) {
    r = a * (1 - u) + b * u;
  } else {
    double theta = std::acos(std::min(c, 1.0));
    double s = std::sin(theta);
    r = (a / la) * (std::sin((1 - u) * theta) / s) + (b / lb) * (std::sin(u * theta) / s);
  }
  return glm::normalize(r);
}

void rest_local_pose(const Take& take, std::vector<LocalTransform>& out) {
  out.resize(take.nodes.size());
  for (size_t i = 0; i < take.nodes.size(); ++i) {
    const auto& n = take.nodes[i];
    out[i].translation = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
    out[i].rotation = to_dquat(n.rotation);
  }
}

void sample_local_pose(const Take& take, const Animation& anim, double t, std::vector<LocalTransform>& out) {
  rest_local_pose(take, out);
  for (const auto& tr : anim.tracks) {
    if (tr.times.empty()) continue;
    if (tr.path == TrackPath::Rotation) out[tr.node].rotation = sample_rotation(tr, t);
    else out[tr.node].translation = sample_translation(tr, t);
  }
}

void local_to_world(const Take& take, const std::vector<LocalTransform>& local,
                    std::vector<LocalTransform>& world) {
  world.resize(local.size());
  for (size_t i = 0; i < local.size(); ++i) {
    int p = take.nodes[i].parent;
    if (p < 0) {
      world[i] = local[i];
    } else {
      world[i].translation = world[p].translation + world[p].rotation * local[i].translation;
      world[i].rotation = world[p].rotation * local[i].rotation;
    }
  }
}

double rest_height(const Take& take) {
  std::vector<LocalTransform> local, world;
  rest_local_pose(take, local);
  local_to_world(take, local, world);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& w : world) {
    lo = std::min(lo, w.translation.y);
    hi = std::max(hi, w.translation.y);
  }
  return world.empty() ? 0.0 : hi - lo;
}

}  // namespace ringside::pipeline
