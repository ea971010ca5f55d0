#include "ringside/anim/clip.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace ringside::anim {

int Skeleton::find(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

void Clip::build_index() {
  action_id = vocabulary::action_id(action);
  buckets.clear();
  max_node = -1;
  indexed = true;
  for (const auto& t : tracks) {
    max_node = std::max(max_node, static_cast<int>(t.node));
    indexed = indexed && t.key_count > 0 && t.first_key + t.key_count <= times.size() &&
              t.first_value + t.key_count * (t.rotation ? 4u : 3u) * (t.cubic ? 3u : 1u) <= values.size();
  }
  if (!indexed) return;
  node_tracks.assign(2 * static_cast<size_t>(max_node + 1), -1);
  for (size_t i = 0; i < tracks.size(); ++i) node_tracks[2 * tracks[i].node + (tracks[i].rotation ? 0 : 1)] = static_cast<std::int32_t>(i);
  // Unit rotation keys (quantized keys are not quite), so sampling need not normalize. (Cubic
  // tracks normalize after the Hermite evaluation; their keys stay as stored, tangents with them.)
  for (const auto& t : tracks)
    if (t.rotation && !t.cubic)
      for (std::uint32_t k = 0; k < t.key_count; ++k) {
        float* q = values.data() + t.first_value + 4 * k;
        const Quat n = normalize({q[0], q[1], q[2], q[3]});
        q[0] = n.x, q[1] = n.y, q[2] = n.z, q[3] = n.w;
      }
  // Bucket-major (all tracks' keys for one bucket side by side), so a seek reads one or two cache
  // lines of index instead of one per track.
  const size_t n = static_cast<size_t>(std::floor(duration / kBucket)) + 2;
  buckets.assign(n * tracks.size(), 0);
  for (size_t i = 0; i < tracks.size(); ++i) {
    const Track& t = tracks[i];
    const float* k = times.data() + t.first_key;
    std::uint32_t seg = 0;
    for (size_t b = 0; b < n; ++b) {
      const float at = static_cast<float>(b) * kBucket;
      while (seg + 2 < t.key_count && k[seg + 1] <= at) ++seg;
      buckets[b * tracks.size() + i] = seg;
    }
  }
}

namespace {

Error bad(const std::string& what) { return Error::usage(what); }

}  // namespace

Status SampleJob::validate() const {
  if (!skeleton || !clip) return bad("SampleJob: no skeleton or clip");
  if (output.size() < skeleton->size()) return bad("SampleJob: output holds fewer transforms than the skeleton has nodes");
  if (!std::isfinite(time)) return bad("SampleJob: time is not finite");
  if (cursor && (cursor->clip != clip || cursor->key.size() != clip->tracks.size()))
    return bad("SampleJob: the cursor was not reset for this clip");
  if (!clip->indexed) return bad("SampleJob: the clip has no index or a track without keys (call Clip::build_index)");
  if (clip->max_node >= static_cast<int>(skeleton->size())) return bad("SampleJob: the clip animates nodes the skeleton lacks");
  return {};
}

namespace {

// A CUBICSPLINE track on segment s at blend u (glTF 2.0 appendix C): keys are (in-tangent, value,
// out-tangent) triples, tangents scaled by the segment's length; rotations normalized.
inline void sample_cubic(const Track& tr, const float* k, const float* v, std::uint32_t s, float u, int comps, Transform& out) {
  const float* p0 = v + 3 * s * comps + comps;  // the value of key s
  float r[4];
  if (tr.key_count == 1 || u == 0) {
    for (int j = 0; j < comps; ++j) r[j] = p0[j];
  } else if (u == 1) {
    for (int j = 0; j < comps; ++j) r[j] = p0[3 * comps + j];
  } else {
    const float* m0 = p0 + comps;          // out-tangent of key s
    const float* p1 = p0 + 3 * comps;      // value of key s + 1
    const float* m1 = p1 - comps;          // in-tangent of key s + 1
    const float dt = k[s + 1] - k[s];
    const float u2 = u * u, u3 = u2 * u;
    const float h00 = 2 * u3 - 3 * u2 + 1, h10 = (u3 - 2 * u2 + u) * dt, h01 = -2 * u3 + 3 * u2, h11 = (u3 - u2) * dt;
    for (int j = 0; j < comps; ++j) r[j] = h00 * p0[j] + h10 * m0[j] + h01 * p1[j] + h11 * m1[j];
  }
  if (tr.rotation) out.rotation = normalize(Quat{r[0], r[1], r[2], r[3]});
  else out.translation = {r[0], r[1], r[2]};
}

// Track i of clip c at clamped time t into `out` (the node's rotation or translation).
inline void sample_track(const Clip& c, size_t i, float t, int bucket, SamplingCursor* cursor, Transform& out) {
  const Track& tr = c.tracks[i];
  const float* k = c.times.data() + tr.first_key;
  const float* v = c.values.data() + tr.first_value;
  const int comps = tr.rotation ? 4 : 3;
  float u = 0;
  std::uint32_t s = 0;
  if (tr.key_count == 1 || t <= k[0]) {
    s = 0;
    u = 0;
  } else if (t >= k[tr.key_count - 1]) {
    s = tr.key_count - 2;
    u = 1;
  } else {
    // The cursor's segment when it still holds t (sequential playback), else the bucket's.
    s = cursor ? cursor->key[i] : 0;
    if (!(k[s] <= t && t < k[s + 1])) {
      s = c.buckets[bucket * c.tracks.size() + i];
      while (k[s + 1] <= t) ++s;
    }
    if (cursor) cursor->key[i] = s;
    u = (t - k[s]) / (k[s + 1] - k[s]);
  }
  if (tr.cubic) {
    sample_cubic(tr, k, v, s, u, comps, out);
    return;
  }
  const float* a = v + s * comps;
  if (tr.key_count == 1) {
    if (tr.rotation) out.rotation = {a[0], a[1], a[2], a[3]};
    else out.translation = {a[0], a[1], a[2]};
    return;
  }
  const float* b = a + comps;
  if (tr.rotation) out.rotation = slerp({a[0], a[1], a[2], a[3]}, {b[0], b[1], b[2], b[3]}, u);
  else out.translation = lerp({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, u);
}

inline float clamp_time(const Clip& c, float t, Wrap wrap) {
  if (wrap == Wrap::Loop && c.duration > 0) {
    t = std::fmod(t, c.duration);
    if (t < 0) t += c.duration;
  }
  return std::clamp(t, 0.0f, c.duration);
}

}  // namespace

Status SampleJob::run() const {
  if (auto st = validate(); !st) return st;
  sample();
  return {};
}

void SampleJob::sample() const {
  assert(validate().ok());
  const Clip& c = *clip;
  const float t = clamp_time(c, time, wrap);
  std::copy(skeleton->rest.begin(), skeleton->rest.end(), output.begin());
  const int bucket = static_cast<int>(t * (1.0f / Clip::kBucket));
  for (size_t i = 0; i < c.tracks.size(); ++i) sample_track(c, i, t, bucket, cursor, output[c.tracks[i].node]);
}

void sample_tracks(const Clip& c, std::span<const std::uint16_t> tracks, float time, SamplingCursor* cursor,
                   std::span<Transform> output) {
  assert(c.indexed && (!cursor || cursor->clip == &c));
  const float t = clamp_time(c, time, Wrap::Clamp);
  const int bucket = static_cast<int>(t * (1.0f / Clip::kBucket));
  for (std::uint16_t i : tracks) sample_track(c, i, t, bucket, cursor, output[c.tracks[i].node]);
}

Transform sample_node(const Clip& c, int node, const Transform& rest, float time, SamplingCursor* cursor) {
  assert(c.indexed && (!cursor || cursor->clip == &c));
  Transform out = rest;
  if (node > c.max_node) return out;
  const float t = clamp_time(c, time, Wrap::Clamp);
  const int bucket = static_cast<int>(t * (1.0f / Clip::kBucket));
  for (int k = 0; k < 2; ++k)
    if (const std::int32_t i = c.node_tracks[2 * node + k]; i >= 0) sample_track(c, static_cast<size_t>(i), t, bucket, cursor, out);
  return out;
}

Status LocalToModelJob::validate() const {
  if (!skeleton) return bad("LocalToModelJob: no skeleton");
  if (local.size() < skeleton->size() || output.size() < skeleton->size())
    return bad("LocalToModelJob: the input or output span is smaller than the skeleton");
  for (size_t i = 0; i < skeleton->size(); ++i)
    if (skeleton->parents[i] >= static_cast<int>(i)) return bad("LocalToModelJob: a parent does not precede its child");
  return {};
}

Status LocalToModelJob::run() const {
  if (auto st = validate(); !st) return st;
  compute();
  return {};
}

void LocalToModelJob::compute() const {
  assert(validate().ok());
  // Each node's matrix from its local transform, times its parent's matrix (already in `output`),
  // column by column in 4-wide vectors (GCC/Clang vector extensions: SSE/NEON without intrinsics).
  using v4 = float __attribute__((vector_size(16)));
  const auto load = [](const float* p) { v4 v; std::memcpy(&v, p, 16); return v; };
  const Float4x4 root_m = to_matrix(root);
  const size_t n = skeleton->size();
  for (size_t i = 0; i < n; ++i) {
    const Float4x4 l = to_matrix(local[i]);
    const int p = skeleton->parents[i];
    const float* pm = p < 0 ? root_m.m : output[p].m;
    const v4 c0 = load(pm), c1 = load(pm + 4), c2 = load(pm + 8), c3 = load(pm + 12);
    float* o = output[i].m;
    for (int j = 0; j < 4; ++j) {
      const v4 r = c0 * l.m[4 * j] + c1 * l.m[4 * j + 1] + c2 * l.m[4 * j + 2] + c3 * l.m[4 * j + 3];
      std::memcpy(o + 4 * j, &r, 16);
    }
  }
}

Status BlendJob::validate() const {
  if (a.size() != b.size() || output.size() < a.size()) return bad("BlendJob: the poses differ in size or the output is too small");
  if (!(weight >= 0 && weight <= 1)) return bad("BlendJob: weight must be in [0, 1]");
  return {};
}

Status BlendJob::run() const {
  if (auto st = validate(); !st) return st;
  for (size_t i = 0; i < a.size(); ++i) {
    output[i].translation = lerp(a[i].translation, b[i].translation, weight);
    output[i].rotation = normalize(slerp(a[i].rotation, b[i].rotation, weight));
  }
  return {};
}

}  // namespace ringside::anim
