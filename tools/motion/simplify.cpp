#include "ringside/motion/simplify.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "ringside/mesh/meshopt.hpp"
#include "ringside/motion/cubic.hpp"
#include "ringside/infra/parallel.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

namespace {

glm::dquat quat_of(const float* v) { return glm::dquat(v[3], v[0], v[1], v[2]); }

// Rotation angle between two (not necessarily unit) quaternions, the short way; atan2 keeps it
// accurate for the tiny angles the budget is about.
double angle_between(const glm::dquat& a, const glm::dquat& b) {
  glm::dquat e = glm::conjugate(a) * b;
  const double v = std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
  return 2 * std::atan2(v, std::abs(e.w));
}

// A track's samples in double precision, rotations sign-continuous and unit length.
struct Samples {
  std::vector<double> t;
  std::vector<glm::dquat> q;
  std::vector<glm::dvec3> p;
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

// The values a loader reads back for a stored rotation key.
// How rotation values are stored: a glTF component type, and for meshopt's filter its lattice.
struct Encoding {
  Storage storage = Storage::Float32;
  int lattice_bits = 0;
};

std::array<float, 4> stored(const glm::dquat& q, Encoding e) {
  const Storage storage = e.storage;
  std::array<float, 4> v = {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z), static_cast<float>(q.w)};
  if (e.lattice_bits) return quat_lattice(v, e.lattice_bits);
  if (storage != Storage::Float32)
    for (auto& c : v) c = dequantize(static_cast<int>(std::lround(std::clamp(static_cast<double>(c), -1.0, 1.0) * max_int(storage))), storage);
  return v;
}

// Greedy reduction: from each key, the longest segment (galloping then bisection) whose
// interpolation stays within `fits`. Returns the kept sample indices.
template <class Fits>
std::vector<size_t> reduce(size_t n, Fits&& fits) {
  std::vector<size_t> keys{0};
  size_t a = 0;
  while (a + 1 < n) {
    size_t good = a + 1, bad = 0, step = 2;
    while (true) {
      const size_t cand = std::min(a + step, n - 1);
      if (cand == good) break;
      if (fits(a, cand)) {
        good = cand;
        if (cand == n - 1) break;
        step *= 2;
      } else {
        bad = cand;
        break;
      }
    }
    if (bad)
      while (bad - good > 1) {
        const size_t mid = good + (bad - good) / 2;
        (fits(a, mid) ? good : bad) = mid;
      }
    keys.push_back(good);
    a = good;
  }
  return keys;
}

// Keys of a rotation track within `tol` radians with values stored as `storage`, every source key
// when `dense`. `ok` is false when the storage's rounding alone breaks the tolerance.
Track reduce_rotation(const Track& track, const Samples& s, double tol, Encoding storage, bool dense, bool& ok) {
  const size_t n = s.t.size();
  std::vector<std::array<float, 4>> enc(n);
  for (size_t k = 0; k < n; ++k) enc[k] = stored(s.q[k], storage);
  ok = true;
  auto fits = [&](size_t a, size_t b) {
    const glm::dquat qa = quat_of(enc[a].data()), qb = quat_of(enc[b].data());
    const double span = s.t[b] - s.t[a];
    for (size_t i = a; i <= b; ++i) {
      const glm::dquat r = slerp_shortest(qa, qb, (s.t[i] - s.t[a]) / span);
      if (angle_between(r, s.q[i]) > tol) return false;
    }
    return true;
  };
  Track out;
  out.node = track.node;
  out.path = track.path;
  out.storage = storage.storage;
  out.lattice_bits = storage.lattice_bits;
  // Constant within tolerance: one key (the mean rotation, or the first).
  glm::dquat mean(0, 0, 0, 0);
  for (const auto& q : s.q) mean += q;
  for (const glm::dquat c : {glm::normalize(mean), s.q[0]}) {
    const auto v = stored(c, storage);
    const glm::dquat cq = glm::normalize(quat_of(v.data()));
    bool constant = true;
    for (size_t i = 0; i < n && constant; ++i) constant = angle_between(cq, s.q[i]) <= tol;
    if (constant) {
      out.times = {track.times[0]};
      out.values.assign(v.begin(), v.end());
      return out;
    }
  }
  if (storage.storage != Storage::Float32)
    for (size_t k = 0; k + 1 < n; ++k)
      if (!fits(k, k + 1)) { ok = false; return out; }
  std::vector<size_t> keys(n);
  for (size_t k = 0; k < n; ++k) keys[k] = k;
  if (!dense) keys = reduce(n, fits);
  for (size_t k : keys) {
    out.times.push_back(track.times[k]);
    auto v = enc[k];
    // Sign-continuous keys: loaders that slerp without the shortest-arc test still go the short way.
    if (out.values.size() >= 4) {
      const float* p = &out.values[out.values.size() - 4];
      if (p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + p[3] * v[3] < 0)
        for (auto& c : v) c = -c;
    }
    out.values.insert(out.values.end(), v.begin(), v.end());
  }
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

// Bytes a track adds to the file: its own key times (unless every source key is kept: those times
// are shared with the other dense tracks) and its values. For meshopt's codec, an estimate: K-bit
// lattice values take about (3K + 2) bits, irregular key times about 1.5 bytes.
double track_cost(const Track& t, size_t source_keys, bool meshopt) {
  if (t.cubic()) return cubic_track_bytes(t);
  const bool shared = t.key_count() == source_keys && source_keys > 1;
  if (meshopt && t.lattice_bits)
    return t.key_count() * ((3.0 * t.lattice_bits + 2) / 8 + (shared ? 0.0 : 1.5));
  const double values = static_cast<double>(t.values.size()) * value_bytes(t.storage);
  return shared ? values : values + t.key_count() * 4.0;
}

// The cheapest encoding of a track within its tolerance: the narrowest storage that fits (with
// quantize: int8, int16, then float32; for meshopt, K-bit lattices), as reduced keys with their
// own times or as every source key on the shared time array.
Track best_track(const Track& track, const Samples& s, double tol, bool quantize, bool meshopt) {
  if (track.path == TrackPath::Translation) {
    Track sparse = reduce_translation(track, s, tol, false);
    return track_cost(sparse, track.key_count(), meshopt) < track_cost(track, track.key_count(), meshopt) ? sparse : track;
  }
  std::vector<Encoding> encodings;
  if (quantize && meshopt)
    for (int bits = 4; bits <= 16; ++bits) encodings.push_back({Storage::Norm16, bits});
  else if (quantize)
    encodings = {{Storage::Norm8, 0}, {Storage::Norm16, 0}};
  encodings.push_back({Storage::Float32, 0});
  Track best;
  double best_cost = 1e300;
  for (Encoding e : encodings) {
    bool ok = true;
    for (bool dense : {false, true}) {
      if (meshopt && !dense) continue;  // irregular key times cost meshopt's codec more than they save
      Track t = reduce_rotation(track, s, tol, e, dense, ok);
      if (!ok) break;
      const double cost = track_cost(t, track.key_count(), meshopt);
      if (cost < best_cost) { best_cost = cost; best = std::move(t); }
      if (best.key_count() == 1) return best;
    }
    if (ok && meshopt) break;  // wider lattices only cost more
  }
  return best;
}

Status check_animation(const Take& take, const Animation& a) {
  auto bad = [&](const std::string& what) {
    return Status(Error::input("", 0, 0, "animation '" + a.name + "': " + what));
  };
  for (const auto& t : a.tracks) {
    if (t.node < 0 || t.node >= static_cast<int>(take.nodes.size())) return bad("a track targets a node out of range");
    if (t.times.empty()) return bad("a track has no keys");
    if (t.values.size() != t.times.size() * components(t.path)) return bad("a track's value count does not match its keys");
    for (size_t k = 1; k < t.times.size(); ++k)
      if (!(t.times[k] > t.times[k - 1])) return bad("a track's key times are not increasing");
    for (float v : t.values)
      if (!std::isfinite(v)) return bad("a track has a non-finite value");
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
  SimplifiedAnimation best;
  int iterations = 0;
  double pass = 0, fail = 0;  // the largest passing and smallest failing common scale so far
  bool have = false;

  Simplifier(const Take& t, const Animation& a, const SimplifyOptions& o)
      : take(t), source(a), opt(o), duration(a.duration()), reach(reaches(t, a, o.virtual_point_m)), samples(a.tracks.size()) {
    for (size_t i = 0; i < samples.size(); ++i) samples[i] = samples_of(source.tracks[i]);
    eo.virtual_point_m = opt.virtual_point_m;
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

  // The world-space error of a candidate track set; true when it meets the budget.
  bool evaluate(SimplifiedAnimation& out) const {
    out.animation.name = source.name;
    out.animation.extras = source.extras;
    keep_length(out.animation);
    out.error = measure_error(take, source, out.animation, eo);
    return out.error.overall.max_mm <= opt.tolerance_m * 1000 && (opt.p99_m == 0 || out.error.overall.p99_mm <= opt.p99_m * 1000);
  }

  // Every track at common scale `s` (in parallel); kept as the best when it meets the budget.
  bool keep(double s) {
    ++iterations;
    SimplifiedAnimation trial;
    trial.animation.tracks.assign(source.tracks.size(), Track{});
    parallel_for(static_cast<int>(source.tracks.size()), [&](int i) { trial.animation.tracks[i] = make_track(i, s); });
    if (evaluate(trial)) {
      pass = s;
      best.animation = std::move(trial.animation);
      best.error = trial.error;
      have = true;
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
          trial.animation.tracks = current;
          trial.animation.tracks[i] = candidate;
          ++iterations;
          if (!evaluate(trial)) break;
          current[i] = std::move(candidate);
          scale[i] *= factor;
          best.animation = std::move(trial.animation);
          best.error = trial.error;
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
