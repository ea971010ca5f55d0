#include "ringside/motion/cubic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "longest_segment.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

namespace {

using Vec = std::array<double, 4>;

// How a stored number reads back: float32, or (rotations with --quantize) normalized int16, for the
// values and the tangents alike (glTF stores them in one accessor). A tangent outside [-1, 1] per
// second is clamped, and the check then tells whether the segment still holds.
double stored_number(double x, Storage storage) {
  if (storage != Storage::Norm16) return static_cast<float>(x);
  return std::max(std::lround(std::clamp(x, -1.0, 1.0) * 32767.0) / 32767.0, -1.0);
}

// A track's source samples in double precision (rotations unit and sign-continuous) and its key
// values as they will be stored.
struct Series {
  int c = 3;
  bool rotation = false;
  Storage storage = Storage::Float32;
  std::vector<double> t;
  std::vector<Vec> v, stored;
};

Series series_of(const Track& track, Storage storage) {
  Series s;
  s.storage = storage;
  s.c = components(track.path);
  s.rotation = track.path == TrackPath::Rotation;
  const size_t n = track.key_count();
  s.t.assign(track.times.begin(), track.times.end());
  s.v.resize(n);
  s.stored.resize(n);
  for (size_t k = 0; k < n; ++k) {
    Vec x{0, 0, 0, 0};
    for (int j = 0; j < s.c; ++j) x[j] = track.values[k * s.c + j];
    if (s.rotation) {
      const double len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
      for (auto& e : x) e /= len;
      if (k > 0 && x[0] * s.v[k - 1][0] + x[1] * s.v[k - 1][1] + x[2] * s.v[k - 1][2] + x[3] * s.v[k - 1][3] < 0)
        for (auto& e : x) e = -e;
    }
    s.v[k] = x;
    for (int j = 0; j < s.c; ++j) s.stored[k][j] = stored_number(x[j], storage);
  }
  return s;
}

// The distance between a sampled value p and source sample i: the rotation angle (p normalized,
// the short way) or the translation's length.
double error_at(const Series& s, size_t i, const Vec& p) {
  const Vec& q = s.v[i];
  if (!s.rotation) return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  const glm::dquat a = glm::normalize(glm::dquat(p[3], p[0], p[1], p[2]));
  const glm::dquat e = glm::conjugate(a) * glm::dquat(q[3], q[0], q[1], q[2]);
  return 2 * std::atan2(std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z), std::abs(e.w));
}

// One Hermite segment's tangents, per second, as stored.
struct Segment {
  Vec out{0, 0, 0, 0};  // the start key's out-tangent
  Vec in{0, 0, 0, 0};   // the end key's in-tangent
};

// Fits the segment from key a to key b; true when it holds every source sample in [a, b] within
// `tol`. Weighted least squares on the two tangents, with a faint pull towards the chord (the
// LINEAR segment) so that short segments stay determined; samples that break the tolerance weigh
// more on the next pass.
bool fit_segment(const Series& s, size_t a, size_t b, double tol, Segment& seg) {
  const double dt = s.t[b] - s.t[a];
  const size_t inner = b - a - 1;
  std::vector<double> w(inner, 1.0), err(b - a + 1);
  std::vector<std::array<double, 4>> basis(inner);
  for (size_t i = 0; i < inner; ++i) hermite_basis((s.t[a + 1 + i] - s.t[a]) / dt, basis[i].data());
  const Vec& ka = s.stored[a];
  const Vec& kb = s.stored[b];
  constexpr int kPasses = 8;
  for (int pass = 0; pass < kPasses; ++pass) {
    constexpr double kChordPull = 1e-7;
    double a11 = kChordPull, a12 = 0, a22 = kChordPull;
    Vec b1{}, b2{};
    for (int j = 0; j < s.c; ++j) b1[j] = b2[j] = kChordPull * (kb[j] - ka[j]);
    for (size_t i = 0; i < inner; ++i) {
      const auto& h = basis[i];
      a11 += w[i] * h[1] * h[1];
      a12 += w[i] * h[1] * h[3];
      a22 += w[i] * h[3] * h[3];
      for (int j = 0; j < s.c; ++j) {
        const double r = s.v[a + 1 + i][j] - h[0] * ka[j] - h[2] * kb[j];
        b1[j] += w[i] * h[1] * r;
        b2[j] += w[i] * h[3] * r;
      }
    }
    const double det = a11 * a22 - a12 * a12;
    for (int j = 0; j < s.c; ++j) {
      seg.out[j] = stored_number((b1[j] * a22 - b2[j] * a12) / det / dt, s.storage);
      seg.in[j] = stored_number((a11 * b2[j] - a12 * b1[j]) / det / dt, s.storage);
    }
    // The check, with the stored numbers, as pose.hpp samples them.
    double worst = 0;
    for (size_t i = a; i <= b; ++i) {
      double h[4];
      hermite_basis((s.t[i] - s.t[a]) / dt, h);
      Vec p{0, 0, 0, 0};
      for (int j = 0; j < s.c; ++j) p[j] = h[0] * ka[j] + h[1] * dt * seg.out[j] + h[2] * kb[j] + h[3] * dt * seg.in[j];
      err[i - a] = error_at(s, i, p);
      worst = std::max(worst, err[i - a]);
    }
    if (worst <= tol) return true;
    if (inner == 0) return false;
    for (size_t i = 0; i < inner; ++i) {
      const double x = err[i + 1] / tol;
      if (x > 0.5) w[i] *= 1 + 4 * x * x;
    }
  }
  return false;
}

}  // namespace

Result<Track> fit_cubic_track(const Track& track, double tolerance, Storage storage) {
  const auto bad = [](const std::string& what) { return Error::input("", 0, 0, "cubic fit: " + what); };
  if (!(tolerance > 0) || !std::isfinite(tolerance)) return Error::usage("cubic fit: the tolerance must be a positive number");
  if (track.cubic()) return bad("the track is already CUBICSPLINE");
  if (const char* problem = track_keys_problem(track)) return bad(std::string("the track") + problem);

  if (storage == Storage::Norm8 || (storage == Storage::Norm16 && track.path != TrackPath::Rotation))
    return Error::usage("cubic fit: only rotations may be stored as normalized int16, and none as int8");
  const Series s = series_of(track, storage);
  const size_t n = s.t.size();
  Track out;
  out.node = track.node;
  out.path = track.path;
  out.storage = storage;
  // Constant within tolerance: the first key, LINEAR.
  bool constant = true;
  for (size_t i = 0; i < n && constant; ++i) constant = error_at(s, i, s.stored[0]) <= tolerance;
  if (constant) {
    out.times = {track.times[0]};
    for (int j = 0; j < s.c; ++j) out.values.push_back(static_cast<float>(s.stored[0][j]));
    return out;
  }
  out.interpolation = Interpolation::CubicSpline;
  auto push_key = [&](size_t k, const Vec& in, const Vec& outgoing) {
    out.times.push_back(track.times[k]);
    for (int j = 0; j < s.c; ++j) {
      out.values.push_back(static_cast<float>(s.stored[k][j]));
      out.in_tangents.push_back(static_cast<float>(in[j]));
      out.out_tangents.push_back(static_cast<float>(outgoing[j]));
    }
  };
  // Greedy, as the LINEAR reduction: from key a, gallop to the first segment that fails, then
  // bisect between the last that held and it.
  Vec in_of_a{0, 0, 0, 0};
  size_t a = 0;
  Segment seg;
  while (a + 1 < n) {
    Segment good_seg;
    if (!fit_segment(s, a, a + 1, tolerance, good_seg)) {
      if (storage != Storage::Float32)
        return bad("the storage's range or rounding breaks the tolerance between keys " + std::to_string(a) + " and " + std::to_string(a + 1));
      // Two adjacent keys always hold (the chord); float rounding aside, keep the chord.
      for (int j = 0; j < s.c; ++j) good_seg.out[j] = good_seg.in[j] = static_cast<float>((s.stored[a + 1][j] - s.stored[a][j]) / (s.t[a + 1] - s.t[a]));
    }
    // The last segment that fits is the answer's: keep its tangents.
    const size_t good = longest_fitting_end(a, n, [&](size_t from, size_t end) {
      if (!fit_segment(s, from, end, tolerance, seg)) return false;
      good_seg = seg;
      return true;
    });
    push_key(a, in_of_a, good_seg.out);
    in_of_a = good_seg.in;
    a = good;
  }
  push_key(n - 1, in_of_a, Vec{0, 0, 0, 0});
  return out;
}

double cubic_track_bytes(const Track& track) {
  return track.key_count() * 4.0 +
         static_cast<double>(track.values.size() + track.in_tangents.size() + track.out_tangents.size()) * value_bytes(track.storage);
}

}  // namespace ringside::pipeline
