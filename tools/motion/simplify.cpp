#include "ringside/motion/simplify.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "ringside/mesh/meshopt.hpp"
#include "ringside/motion/cubic.hpp"
#include "longest_segment.hpp"
#include "ringside/infra/parallel.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

namespace {

glm::dquat quat_of(const float* v) { return glm::dquat(v[3], v[0], v[1], v[2]); }

// The parts of conj(r)·q: the rotation from r to q is more than `tol` radians exactly when
// |vector|² > tan²(tol / 2) · scalar², whatever r's length (no atan2, no normalization).
struct Relative {
  double vector2, scalar2;
};
Relative relative(const glm::dquat& r, const glm::dquat& q) {
  const double w = r.w * q.w + r.x * q.x + r.y * q.y + r.z * q.z;
  const double x = r.w * q.x - r.x * q.w - (r.y * q.z - r.z * q.y);
  const double y = r.w * q.y - r.y * q.w - (r.z * q.x - r.x * q.z);
  const double z = r.w * q.z - r.z * q.w - (r.x * q.y - r.y * q.x);
  return {x * x + y * y + z * z, w * w};
}
bool farther_than(const glm::dquat& r, const glm::dquat& q, double tan_half_tol) {
  const Relative e = relative(r, q);
  return e.vector2 > tan_half_tol * tan_half_tol * e.scalar2;
}
double half_angle_tan2(const glm::dquat& r, const glm::dquat& q) {
  const Relative e = relative(r, q);
  return e.scalar2 > 0 ? e.vector2 / e.scalar2 : 1e300;
}

// A track's samples in double precision, rotations sign-continuous and unit length.
struct Encoding;
struct Samples {
  std::vector<double> t;
  std::vector<glm::dquat> q;
  std::vector<glm::dvec3> p;
  // The rotations as stored in each encoding tried so far: the search tries the same encodings at
  // many tolerances. Each track's Samples is used by one thread at a time.
  struct Stored {
    std::vector<std::array<float, 4>> values;
    double worst_rounding = 0;  // the largest tan²(angle / 2) between a stored and a source rotation
  };
  mutable std::map<int, Stored> stored_as;
  const Stored& encoded(const Encoding& e) const;
};

Samples samples_of(const Track& track) {
  Samples s;
  const size_t n = track.key_count();
  s.t.assign(track.times.begin(), track.times.end());
  if (track.path == TrackPath::Rotation) {
    s.q.resize(n);
    for (size_t k = 0; k < n; ++k) {
      glm::dquat q = glm::normalize(quat_of(&track.values[4 * k]));
      if (k > 0 && glm::dot(q, s.q[k - 1]) < 0) q = -q;
      s.q[k] = q;
    }
  } else {
    s.p.resize(n);
    for (size_t k = 0; k < n; ++k) s.p[k] = glm::dvec3(track.values[3 * k], track.values[3 * k + 1], track.values[3 * k + 2]);
  }
  return s;
}

// How rotation values are stored: a glTF component type, for meshopt's filter its lattice, and
// for float32 under meshopt optionally a grid of 2^-grid_bits (the low mantissa bits then zero,
// which the codec's byte-wise deltas store for almost nothing).
struct Encoding {
  Storage storage = Storage::Float32;
  int lattice_bits = 0;
  int grid_bits = 0;
};

float on_grid(double v, int grid_bits) {
  const double scale = std::ldexp(1.0, grid_bits);
  return static_cast<float>(std::round(v * scale) / scale);
}

// The coarsest grid 2^-g (g <= 24) that every value of a float32 track lies on, or 0.
int grid_bits_of(const std::vector<float>& values) {
  for (int g = 0; g <= 24; ++g) {
    const double scale = std::ldexp(1.0, g);
    bool all = true;
    for (size_t i = 0; i < values.size() && all; ++i) {
      const double x = static_cast<double>(values[i]) * scale;
      all = x == std::round(x);
    }
    if (all) return g;
  }
  return 0;
}

std::array<float, 4> stored(const glm::dquat& q, Encoding e) {
  const Storage storage = e.storage;
  std::array<float, 4> v = {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z), static_cast<float>(q.w)};
  if (e.lattice_bits) return quat_lattice(v, e.lattice_bits);
  if (e.grid_bits) {
    const double c[4] = {q.x, q.y, q.z, q.w};
    for (int i = 0; i < 4; ++i) v[i] = on_grid(c[i], e.grid_bits);
    return v;
  }
  if (storage != Storage::Float32)
    for (auto& c : v) c = dequantize(static_cast<int>(std::lround(std::clamp(static_cast<double>(c), -1.0, 1.0) * max_int(storage))), storage);
  return v;
}

const Samples::Stored& Samples::encoded(const Encoding& e) const {
  auto [it, fresh] = stored_as.try_emplace(static_cast<int>(e.storage) * 64 + e.lattice_bits + 4096 * e.grid_bits);
  if (fresh) {
    Stored& st = it->second;
    st.values.resize(q.size());
    for (size_t k = 0; k < q.size(); ++k) {
      st.values[k] = stored(q[k], e);
      st.worst_rounding = std::max(st.worst_rounding, half_angle_tan2(quat_of(st.values[k].data()), q[k]));
    }
  }
  return it->second;
}

// Greedy reduction: from each key, the longest segment (galloping then bisection) whose
// interpolation stays within `fits`. Returns the kept sample indices, or nothing once more than
// `max_keys` would be kept (the caller has a cheaper choice by then).
template <class Fits>
std::vector<size_t> reduce(size_t n, Fits&& fits, size_t max_keys = SIZE_MAX) {
  std::vector<size_t> keys{0};
  size_t a = 0;
  while (a + 1 < n) {
    if (keys.size() >= max_keys) return {};
    const size_t good = longest_fitting_end(a, n, fits);
    keys.push_back(good);
    a = good;
  }
  return keys;
}

// Slerp between two stored keys (as slerp_shortest, neither need be unit), set up once per segment
// so that checking a segment's samples costs one sine and cosine each; and the test "more than
// `tol` radians from a unit rotation" without atan2: the angle between r and q exceeds tol exactly
// when |vector part of conj(r)·q| > tan(tol / 2) · |its scalar part|, whatever r's length.
class SegmentCheck {
 public:
  SegmentCheck(const glm::dquat& a, glm::dquat b) {
    double d = glm::dot(a, b);
    if (d < 0) { b = -b; d = -d; }
    const double la = glm::length(a), lb = glm::length(b);
    const double c = la > 0 && lb > 0 ? d / (la * lb) : 1.0;
    if (c > 0.9999995) {  // as slerp_shortest: nearly equal keys blend linearly
      linear_ = true;
      a_ = a;
      b_ = b;
    } else {
      theta_ = std::acos(std::min(c, 1.0));
      a_ = a / la;
      b_ = b / lb;
      sin_ = std::sin(theta_);
      cos_ = std::cos(theta_);
    }
  }
  // The interpolated rotation at u in [0, 1], not normalized.
  glm::dquat at(double u) const {
    if (linear_) return a_ * (1 - u) + b_ * u;
    const double su = std::sin(u * theta_), cu = std::cos(u * theta_);
    return a_ * (sin_ * cu - cos_ * su) + b_ * su;  // sin((1-u)θ) and sin(uθ), both over sin θ's scale
  }

 private:
  bool linear_ = false;
  double theta_ = 0, sin_ = 0, cos_ = 0;
  glm::dquat a_, b_;
};


// A rotation track reduced within `tol` radians with values stored as `storage`: `sparse` (greedy
// keys; one key when the track is constant within tol) and, unless the track is constant, `dense`
// (every source key). `ok` is false when the storage's rounding alone breaks the tolerance.
struct RotationCandidates {
  bool ok = true;
  Track sparse, dense;
};

RotationCandidates reduce_rotation(const Track& track, const Samples& s, double tol, Encoding storage, bool want_sparse,
                                   size_t max_sparse_keys = SIZE_MAX) {
  const size_t n = s.t.size();
  const Samples::Stored& stored_values = s.encoded(storage);
  const std::vector<std::array<float, 4>>& enc = stored_values.values;
  RotationCandidates out;
  // Angles above a half turn cannot be told from their complement by the test: every sample fits.
  const double tan_half = tol < 3.14159 ? std::tan(tol / 2) : 1e300;
  // A segment's ends are its keys: within tol when every stored value is (checked once here).
  const bool ends_fit = stored_values.worst_rounding <= tan_half * tan_half;
  auto fits = [&](size_t a, size_t b) {
    const SegmentCheck seg(quat_of(enc[a].data()), quat_of(enc[b].data()));
    const double span = s.t[b] - s.t[a];
    const size_t first = ends_fit ? a + 1 : a, last = ends_fit ? b - 1 : b;
    for (size_t i = first; i <= last; ++i)
      if (farther_than(seg.at((s.t[i] - s.t[a]) / span), s.q[i], tan_half)) return false;
    return true;
  };
  Track base;
  base.node = track.node;
  base.path = track.path;
  base.storage = storage.storage;
  base.lattice_bits = storage.lattice_bits;
  // Constant within tolerance: one key (the mean rotation, or the first).
  glm::dquat mean(0, 0, 0, 0);
  for (const auto& q : s.q) mean += q;
  for (const glm::dquat c : {glm::normalize(mean), s.q[0]}) {
    const auto v = stored(c, storage);
    const glm::dquat cq = glm::normalize(quat_of(v.data()));
    bool constant = true;
    for (size_t i = 0; i < n && constant; ++i) constant = !farther_than(cq, s.q[i], tan_half);
    if (constant) {
      out.sparse = base;
      out.sparse.times = {track.times[0]};
      out.sparse.values.assign(v.begin(), v.end());
      return out;
    }
  }
  // Every kept key is within tol of its sample only when the rounding is.
  if ((storage.storage != Storage::Float32 || storage.grid_bits) && !ends_fit) {
    out.ok = false;
    return out;
  }
  auto keep = [&](const std::vector<size_t>& keys) {
    Track t = base;
    for (size_t k : keys) {
      t.times.push_back(track.times[k]);
      auto v = enc[k];
      // Sign-continuous keys: loaders that slerp without the shortest-arc test still go the short way.
      if (t.values.size() >= 4) {
        const float* p = &t.values[t.values.size() - 4];
        if (p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3] * v[3] < 0)
          for (auto& c : v) c = -c;
      }
      t.values.insert(t.values.end(), v.begin(), v.end());
    }
    return t;
  };
  std::vector<size_t> all(n);
  for (size_t k = 0; k < n; ++k) all[k] = k;
  out.dense = keep(all);
  if (want_sparse)
    if (auto keys = reduce(n, fits, max_sparse_keys); !keys.empty()) out.sparse = keep(keys);
  return out;
}

Track reduce_translation(const Track& track, const Samples& s, double tol, bool dense) {
  const size_t n = s.t.size();
  Track out;
  out.node = track.node;
  out.path = track.path;
  glm::dvec3 mean(0);
  for (const auto& p : s.p) mean += p / static_cast<double>(n);
  for (const glm::dvec3 c : {mean, s.p[0]}) {
    const glm::dvec3 cf(static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z));
    bool constant = true;
    for (size_t i = 0; i < n && constant; ++i) constant = glm::length(cf - s.p[i]) <= tol;
    if (constant) {
      out.times = {track.times[0]};
      out.values = {static_cast<float>(cf.x), static_cast<float>(cf.y), static_cast<float>(cf.z)};
      return out;
    }
  }
  auto fits = [&](size_t a, size_t b) {
    const double span = s.t[b] - s.t[a];
    for (size_t i = a + 1; i < b; ++i) {
      const double u = (s.t[i] - s.t[a]) / span;
      if (glm::length(s.p[a] + (s.p[b] - s.p[a]) * u - s.p[i]) > tol) return false;
    }
    return true;
  };
  if (dense) return track;
  for (size_t k : reduce(n, fits)) {
    out.times.push_back(track.times[k]);
    out.values.insert(out.values.end(), track.values.begin() + 3 * k, track.values.begin() + 3 * k + 3);
  }
  return out;
}

// The share of a translation track's tolerance its grid's rounding may take. A translation error
// moves every point below the node by the same amount at every sample, so it raises the 99th
// percentile as much as the maximum; measured on Boxing_Toes at 0.32 mm / p99 0.09 mm, shares of
// 0.15-0.25 gave the smallest file (278,436 bytes; 1.0: 324,592, 0.5: 299,564).
constexpr double kTranslationGridShare = 0.25;

// Every key of a translation track on the coarsest grid of 2^-g metres (g <= 24) that keeps each
// within `tol`; empty when none does.
Track grid_translation(const Track& track, const Samples& s, double tol) {
  for (int g = 4; g <= 24; ++g) {
    Track t = track;
    bool fits = true;
    for (size_t k = 0; k < s.p.size() && fits; ++k) {
      const glm::dvec3 p(on_grid(s.p[k].x, g), on_grid(s.p[k].y, g), on_grid(s.p[k].z, g));
      fits = glm::length(p - s.p[k]) <= tol;
      for (int c = 0; c < 3; ++c) t.values[3 * k + c] = static_cast<float>(p[c]);
    }
    if (fits) return t;
  }
  return {};
}

// Bytes a track adds to the file: its own key times (unless every source key is kept: those times
// are shared with the other dense tracks) and its values. For meshopt's codec, an estimate: K-bit
// lattice values take about (3K + 2) bits, irregular key times about 1.5 bytes.
double track_cost(const Track& t, size_t source_keys, bool meshopt) {
  if (t.cubic()) return cubic_track_bytes(t);
  const bool shared = t.key_count() == source_keys && source_keys > 1;
  if (meshopt && t.lattice_bits)
    return t.key_count() * ((3.0 * t.lattice_bits + 2) / 8 + (shared ? 0.0 : 1.5));
  // Float32 on a grid of 2^-g: about g - 5 bits per component's delta (frame-to-frame steps of
  // about 2^-7 of the unit), rotations one more byte than the lattice at the same bits.
  if (meshopt && t.storage == Storage::Float32 && t.key_count() > 1)
    if (const int g = grid_bits_of(t.values); g > 0) {
      const double per_key = t.path == TrackPath::Rotation ? (3.0 * g + 2) / 8 + 1 : 3.0 * std::max(1, g - 5) / 8;
      return t.key_count() * (per_key + (shared ? 0.0 : 1.5));
    }
  const double values = static_cast<double>(t.values.size()) * value_bytes(t.storage);
  return shared ? values : values + t.key_count() * 4.0;
}

// The cheapest encoding of a track within its tolerance: the narrowest storage that fits (with
// quantize: int8, int16, then float32; for meshopt, K-bit lattices), as reduced keys with their
// own times or as every source key on the shared time array.
Track best_track(const Track& track, const Samples& s, double tol, bool quantize, bool meshopt) {
  if (track.path == TrackPath::Translation) {
    Track sparse = reduce_translation(track, s, tol, false);
    Track dense = track;
    if (meshopt && sparse.key_count() > 1)
      if (Track grid = grid_translation(track, s, tol * kTranslationGridShare); !grid.times.empty()) dense = std::move(grid);
    return track_cost(sparse, track.key_count(), meshopt) < track_cost(dense, track.key_count(), meshopt) ? sparse : dense;
  }
  std::vector<Encoding> encodings;
  if (quantize && meshopt) {
    for (int bits = 4; bits <= 16; ++bits) encodings.push_back({Storage::Norm16, bits});
    for (int grid = 17; grid <= 24; ++grid) encodings.push_back({Storage::Float32, 0, grid});
  }
  else if (quantize)
    encodings = {{Storage::Norm8, 0}, {Storage::Norm16, 0}};
  encodings.push_back({Storage::Float32, 0});
  Track best;
  double best_cost = 1e300;
  for (Encoding e : encodings) {
    // Irregular key times cost meshopt's codec more than they save: its tracks stay dense.
    // Reduced keys carry their own times: they win only while cheaper than every key on the
    // shared times and than the best so far (the same choice as reducing fully, sooner).
    const double per_key = 4.0 * value_bytes(e.storage) + 4, dense_cost = 4.0 * value_bytes(e.storage) * track.key_count();
    size_t max_keys = 0;
    while (max_keys < track.key_count() && (max_keys + 1) * per_key < best_cost && (max_keys + 1) * per_key <= dense_cost) ++max_keys;
    RotationCandidates c = reduce_rotation(track, s, tol, e, !meshopt, max_keys);
    if (!c.ok) continue;
    if (c.dense.times.empty()) return c.sparse;  // constant: one key
    for (Track* t : {&c.sparse, &c.dense}) {
      if (t->times.empty()) continue;
      const double cost = track_cost(*t, track.key_count(), meshopt);
      if (cost < best_cost) { best_cost = cost; best = std::move(*t); }
    }
    if (meshopt) break;  // wider lattices only cost more
  }
  return best;
}

Status check_animation(const Take& take, const Animation& a) {
  auto bad = [&](const std::string& what) {
    return Status(Error::input("", 0, 0, "animation '" + a.name + "': " + what));
  };
  for (const auto& t : a.tracks) {
    if (t.node < 0 || t.node >= static_cast<int>(take.nodes.size())) return bad("a track targets a node out of range");
    if (const char* problem = track_keys_problem(t)) return bad(std::string("a track") + problem);
  }
  return {};
}

// Distance from each node to the farthest point of its subtree (descendant nodes and their virtual
// points) over the source motion: how far a rotation error at the node is carried.
std::vector<double> reaches(const Take& take, const Animation& source, double d) {
  const size_t nodes = take.nodes.size();
  std::vector<double> reach(nodes, d);
  const double duration = source.duration();
  const int frames = take.frame_rate > 0 ? static_cast<int>(duration * take.frame_rate) + 1 : 1;
  const int stride = std::max(1, frames / 200);
  std::vector<LocalTransform> local, world;
  for (int f = 0; f < frames; f += stride) {
    sample_local_pose(take, source, frames > 1 ? std::min(duration, f / take.frame_rate) : 0.0, local);
    local_to_world(take, local, world);
    for (size_t k = 0; k < nodes; ++k)
      for (int a = take.nodes[k].parent; a >= 0; a = take.nodes[a].parent)
        reach[a] = std::max(reach[a], glm::length(world[k].translation - world[a].translation) + d);
  }
  return reach;
}

}  // namespace

Track simplify_track(const Track& track, double tolerance, bool quantize, bool meshopt) {
  return best_track(track, samples_of(track), tolerance, quantize, meshopt);
}

size_t curve_bytes(const std::vector<const Animation*>& animations) {
  std::map<std::vector<float>, bool> times;
  size_t bytes = 0;
  for (const Animation* a : animations)
    for (const auto& t : a->tracks) {
      if (times.emplace(t.times, true).second) bytes += t.times.size() * 4;
      bytes += t.values.size() * value_bytes(t.storage);
      bytes += (t.in_tangents.size() + t.out_tangents.size()) * value_bytes(t.storage);  // CUBICSPLINE tangents
    }
  return bytes;
}

namespace {

// One animation's search for the fewest keys under the budget: per-track tolerances are a common
// scale times the tolerance (over each joint's reach for rotations), the error is measured in world
// space (measure_error).
struct Simplifier {
  const Take& take;
  const Animation& source;
  const SimplifyOptions& opt;
  double duration;
  std::vector<double> reach;
  std::vector<Samples> samples;
  ErrorOptions eo;
  // Every candidate is measured against the last accepted one: a candidate that loosens one track
  // re-measures only that track's subtree.
  IncrementalError metric;
  SimplifiedAnimation best;
  int iterations = 0;
  double pass = 0, fail = 0;  // the largest passing and smallest failing common scale so far
  bool have = false;

  Simplifier(const Take& t, const Animation& a, const SimplifyOptions& o)
      : take(t), source(a), opt(o), duration(a.duration()), reach(reaches(t, a, o.virtual_point_m)), samples(a.tracks.size()),
        eo(error_options(o)), metric(t, a, eo, o.tolerance_m * 1000, o.p99_m * 1000) {
    for (size_t i = 0; i < samples.size(); ++i) samples[i] = samples_of(source.tracks[i]);
  }

  static ErrorOptions error_options(const SimplifyOptions& o) {
    ErrorOptions e;
    e.virtual_point_m = o.virtual_point_m;
    return e;
  }

  Track make_track(size_t i, double s) const {
    const Track& t = source.tracks[i];
    const double tol = s * opt.tolerance_m / (t.path == TrackPath::Translation ? 1.0 : reach[t.node]);
    Track linear = best_track(t, samples[i], tol, opt.quantize, opt.meshopt);
    // --cubic (cubic.hpp): CUBICSPLINE keys where they cost fewer bytes than the LINEAR ones.
    if (!opt.cubic || linear.key_count() <= 2) return linear;
    for (Storage st : {Storage::Norm16, Storage::Float32}) {
      if (st == Storage::Norm16 && !(opt.quantize && t.path == TrackPath::Rotation)) continue;
      auto cubic = fit_cubic_track(t, tol, st);
      if (cubic && track_cost(*cubic, t.key_count(), opt.meshopt) < track_cost(linear, t.key_count(), opt.meshopt))
        linear = std::move(cubic).value();
    }
    return linear;
  }

  // Under --meshopt every rotation track is dense, so a key may be any point of its lattice: each
  // key is rounded from the local rotation that puts its node's world rotation where the source's
  // is, given the stored rotations of its ancestors (parents precede children). A parent's rounding
  // then turns its subtree no further: errors stop compounding down the chain, and the same
  // budget allows coarser lattices. Only for takes whose rotation tracks share the source times.
  // `from_node` >= 0: only that node's subtree is re-rounded (the other tracks already hold
  // compensated keys).
  void compensate(std::vector<Track>& tracks, int from_node = -1) {
    if (!opt.meshopt || !opt.quantize || tracks.size() != source.tracks.size()) return;
    const size_t nodes = take.nodes.size();
    if (!compensation_ready) prepare_compensation();
    const size_t n = compensated_keys;
    if (n < 2) return;
    std::vector<char> redo(nodes, from_node < 0), needed(nodes, from_node < 0);
    if (from_node >= 0) {
      for (size_t j = 0; j < nodes; ++j) {
        const int p = take.nodes[j].parent;
        redo[j] = static_cast<int>(j) == from_node || (p >= 0 && redo[p]);
        needed[j] = redo[j];
      }
      // The subtree's ancestors give it their stored world rotations; other nodes are not needed.
      for (int a = take.nodes[from_node].parent; a >= 0; a = take.nodes[a].parent) needed[a] = 1;
    }
    // Keys are independent given the stored ancestors, so chunks of keys run in parallel; the
    // signs are made continuous afterwards.
    const int chunks = static_cast<int>(std::min<size_t>(n, 16));
    parallel_for(chunks, [&](int c) {
      std::vector<glm::dquat> stored_world(nodes);
      for (size_t k = n * c / chunks, end = n * (c + 1) / chunks; k < end; ++k) {
        const glm::dquat* ws_row = &source_world_rotation[k * nodes];
        for (size_t j = 0; j < nodes; ++j) {
          if (!needed[j]) continue;
          const int p = take.nodes[j].parent;
          const glm::dquat wq = p >= 0 ? stored_world[p] : glm::dquat(1, 0, 0, 0);
          const int i = rotation_of[j];
          if (i < 0) {
            stored_world[j] = wq * to_dquat(take.nodes[j].rotation);
            continue;
          }
          Track& t = tracks[i];
          glm::dquat stored_local;
          if (redo[j] && t.lattice_bits && t.key_count() == n) {
            const glm::dquat ws = p >= 0 ? ws_row[p] : glm::dquat(1, 0, 0, 0);
            const glm::dquat target = glm::conjugate(wq) * ws * samples[i].q[k];
            const auto v = quat_lattice({static_cast<float>(target.x), static_cast<float>(target.y), static_cast<float>(target.z),
                                         static_cast<float>(target.w)}, t.lattice_bits);
            std::copy(v.begin(), v.end(), t.values.begin() + 4 * k);
            stored_local = glm::normalize(quat_of(v.data()));
          } else {
            const size_t key = t.key_count() == n ? k : 0;
            stored_local = glm::normalize(quat_of(&t.values[4 * key]));
          }
          stored_world[j] = wq * stored_local;
        }
      }
    });
    // Sign-continuous keys, as reduce_rotation keeps them.
    for (size_t j = 0; j < nodes; ++j) {
      const int i = rotation_of[j];
      if (i < 0 || !redo[j] || !tracks[i].lattice_bits || tracks[i].key_count() != n) continue;
      float* v = tracks[i].values.data();
      for (size_t k = 1; k < n; ++k) {
        const float* prev = v + 4 * (k - 1);
        float* cur = v + 4 * k;
        if (prev[0] * cur[0] + prev[1] * cur[1] + prev[2] * cur[2] + prev[3] * cur[3] < 0)
          for (int c = 0; c < 4; ++c) cur[c] = -cur[c];
      }
    }
  }

  // The source's world rotations at every key, once; compensation needs every rotation track on
  // the same times.
  void prepare_compensation() {
    compensation_ready = true;
    const size_t nodes = take.nodes.size();
    rotation_of.assign(nodes, -1);
    const std::vector<float>* times = nullptr;
    for (size_t i = 0; i < source.tracks.size(); ++i) {
      const Track& src = source.tracks[i];
      if (src.path != TrackPath::Rotation) continue;
      if (times && src.times != *times) return;
      times = &src.times;
      rotation_of[src.node] = static_cast<int>(i);
    }
    if (!times) return;
    const size_t n = times->size();
    source_world_rotation.resize(n * nodes);
    for (size_t k = 0; k < n; ++k)
      for (size_t j = 0; j < nodes; ++j) {
        const int p = take.nodes[j].parent;
        const glm::dquat wp = p >= 0 ? source_world_rotation[k * nodes + p] : glm::dquat(1, 0, 0, 0);
        const int i = rotation_of[j];
        source_world_rotation[k * nodes + j] = wp * (i >= 0 ? samples[i].q[k] : to_dquat(take.nodes[j].rotation));
      }
    compensated_keys = n;
  }

  bool compensation_ready = false;
  size_t compensated_keys = 0;
  std::vector<int> rotation_of;
  std::vector<glm::dquat> source_world_rotation;  // [key * nodes + node]

  // Keeps the clip's length: some track must still end at the source's last key.
  void keep_length(Animation& anim) const {
    bool ends = false;
    for (const auto& t : anim.tracks) ends = ends || t.times.back() >= duration;
    if (ends || anim.tracks.empty()) return;
    for (size_t i = 0; i < source.tracks.size(); ++i) {
      const Track& src = source.tracks[i];
      if (src.times.back() < duration) continue;
      Track& t = anim.tracks[i];
      const int c = components(t.path);
      std::vector<float> v(src.values.end() - c, src.values.end());
      if (t.storage != Storage::Float32) {
        auto q = stored(glm::normalize(quat_of(v.data())), Encoding{t.storage, t.lattice_bits});
        v.assign(q.begin(), q.end());
      }
      t.times.push_back(src.times.back());
      t.values.insert(t.values.end(), v.begin(), v.end());
      break;
    }
  }

  // Whether a candidate track set meets the world-space budget (its error report is made once, for
  // the result, by finish()).
  bool evaluate(SimplifiedAnimation& out) {
    out.animation.name = source.name;
    out.animation.extras = source.extras;
    keep_length(out.animation);
    return metric.try_candidate(out.animation);
  }

  // The best candidate becomes the one later candidates are measured against.
  void accept(SimplifiedAnimation&& trial) {
    metric.accept();
    best.animation = std::move(trial.animation);
    have = true;
  }

  void finish() { best.error = metric.report(); }

  // Every track at common scale `s` (in parallel); kept as the best when it meets the budget.
  bool keep(double s) {
    ++iterations;
    SimplifiedAnimation trial;
    trial.animation.tracks.assign(source.tracks.size(), Track{});
    parallel_for(static_cast<int>(source.tracks.size()), [&](int i) { trial.animation.tracks[i] = make_track(i, s); });
    compensate(trial.animation.tracks);
    if (evaluate(trial)) {
      pass = s;
      accept(std::move(trial));
      return true;
    }
    fail = s;
    return false;
  }

  // 1. The largest common scale that meets the budget: grow or shrink by halves, then bisect.
  Status common_scale() {
    double s = 1.0;
    if (keep(s)) {
      while (iterations < 8 && keep(s *= 2)) {}
    } else {
      while (iterations < 40 && !keep(s /= 2)) {}
    }
    if (!have) return Error::input("", 0, 0, "animation '" + source.name + "': no reduction meets the budget");
    if (fail > 0)
      for (int k = 0; k < 6; ++k) keep(std::sqrt(pass * fail));
    return {};
  }

  double cost(const Track& t, size_t i) const { return track_cost(t, source.tracks[i].key_count(), opt.meshopt); }

  // 2. Per track: loosen one track at a time while the whole still meets the budget, the
  //    costliest tracks first (a leaf with slack takes what the hips cannot).
  void loosen_per_track() {
    std::vector<Track> current(source.tracks.size());
    for (size_t i = 0; i < current.size(); ++i) current[i] = make_track(i, pass);
    std::vector<double> scale(source.tracks.size(), pass);
    std::vector<size_t> order(source.tracks.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return cost(current[x], x) > cost(current[y], y); });
    for (double factor : {2.0, 1.4}) {
      for (size_t i : order) {
        if (current[i].key_count() == 1) continue;
        for (int step = 0; step < 3; ++step) {
          Track candidate = make_track(i, scale[i] * factor);
          if (cost(candidate, i) >= cost(current[i], i)) break;
          SimplifiedAnimation trial;
          // The accepted tracks hold compensated keys: only the loosened track's subtree changes.
          const bool in_step = best.animation.tracks.size() == current.size() &&
                               std::equal(current.begin(), current.end(), best.animation.tracks.begin(),
                                          [](const Track& a, const Track& b) { return a.times == b.times && a.lattice_bits == b.lattice_bits; });
          trial.animation.tracks = in_step ? best.animation.tracks : current;
          trial.animation.tracks[i] = candidate;
          compensate(trial.animation.tracks, in_step ? source.tracks[i].node : -1);
          ++iterations;
          if (!evaluate(trial)) break;
          current[i] = std::move(candidate);
          scale[i] *= factor;
          accept(std::move(trial));
        }
      }
    }
  }
};

}  // namespace

Result<SimplifiedAnimation> simplify_animation(const Take& take, const Animation& source, const SimplifyOptions& opt) {
  if (!(opt.tolerance_m > 0) || !std::isfinite(opt.tolerance_m))
    return Error::usage("the tolerance must be a positive number of millimetres");
  if (!(opt.p99_m >= 0) || !std::isfinite(opt.p99_m)) return Error::usage("the 99th-percentile bound must be >= 0");
  if (!(opt.virtual_point_m > 0) || !std::isfinite(opt.virtual_point_m))
    return Error::usage("the virtual point distance must be positive");
  if (auto st = check_animation(take, source); !st) return st.error();

  Simplifier search(take, source, opt);
  SimplifiedAnimation& best = search.best;
  best.stats.keys_before = 0;
  for (const auto& t : source.tracks) best.stats.keys_before += t.key_count();
  best.stats.tracks = source.tracks.size();
  best.stats.curve_bytes_before = curve_bytes({&source});
  const size_t frames = take.frame_rate > 0 ? static_cast<size_t>(std::floor(search.duration * take.frame_rate + 1e-6)) + 1 : 1;
  best.stats.raw_bytes = static_cast<size_t>(take.joint_count()) * frames * 40;

  if (auto st = search.common_scale(); !st) return st.error();
  search.loosen_per_track();
  search.finish();
  best.stats.scale = search.pass;
  best.stats.iterations = search.iterations;
  for (const auto& t : best.animation.tracks) {
    best.stats.keys_after += t.key_count();
    best.stats.constant_tracks += t.key_count() == 1;
    best.stats.quantized_tracks += t.storage != Storage::Float32;
  }
  best.stats.curve_bytes_after = curve_bytes({&best.animation});
  return std::move(best);
}

}  // namespace ringside::pipeline
