// The cleaning stages of docs/clean.md.
#include "ringside/motion/clean.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/quaternion.hpp>

#include "ringside/anim/foot_lock.hpp"
#include "ringside/core/vocabulary.hpp"
#include "ringside/motion/body.hpp"
#include "ringside/motion/features.hpp"
#include "ringside/infra/format.hpp"
#include "ringside/infra/parallel.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

namespace {

constexpr double kPi = 3.14159265358979323846;

// World transforms of every node at every frame of animation 0.
struct Poses {
  double rate = 0;
  std::vector<std::vector<LocalTransform>> world;  // [frame][node]
  size_t frames() const { return world.size(); }
};

int frame_count(const Take& take) {
  if (take.animations.empty()) return 0;
  return static_cast<int>(std::lround(take.animations[0].duration() * take.frame_rate)) + 1;
}

Poses world_poses(const Take& take, int animation = 0) {
  Poses p;
  p.rate = take.frame_rate;
  const Animation& a = take.animations[animation];
  const int n = static_cast<int>(std::lround(a.duration() * take.frame_rate)) + 1;
  p.world.resize(n);
  parallel_for(n, [&](int f) {
    std::vector<LocalTransform> local;
    sample_local_pose(take, a, f / take.frame_rate, local);
    local_to_world(take, local, p.world[f]);
  });
  return p;
}

// The ball of each foot (the joint after the ankle on the leg's chain, else the chain's tip), and
// the leg's hip, knee and ankle.
struct Leg {
  int hip = -1, knee = -1, ankle = -1, ball = -1;
};
Result<std::array<Leg, 2>> legs_of(const Take& take) {
  auto roles = find_body_roles(take);
  if (!roles) return roles.error();
  std::array<Leg, 2> legs;
  for (int s = 0; s < 2; ++s) {
    const Limb& l = roles->legs[s];
    legs[s] = {l.upper, l.middle, l.lower, l.chain.back()};
    auto at = std::find(l.chain.begin(), l.chain.end(), l.lower);
    if (at != l.chain.end() && at + 1 != l.chain.end()) legs[s].ball = *(at + 1);
  }
  return legs;
}

glm::dvec3 log_q(const glm::dquat& q) {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-12) return v * 2.0;
  return v * (2.0 * std::atan2(s, q.w) / s);
}
glm::dquat exp_q(const glm::dvec3& r) {
  const double a = glm::length(r);
  if (a < 1e-12) return glm::normalize(glm::dquat(1, r.x * 0.5, r.y * 0.5, r.z * 0.5));
  const glm::dvec3 v = r * (std::sin(a * 0.5) / a);
  return glm::dquat(std::cos(a * 0.5), v.x, v.y, v.z);
}

// Windowed-sinc (Blackman) low-pass kernel, taps -m..m, unit DC gain. The half-length gives a
// transition band of about half the cutoff.
std::vector<double> lowpass_kernel(double rate, double cutoff_hz) {
  const double fc = std::clamp(cutoff_hz / rate, 1e-4, 0.49);
  const int m = std::clamp(static_cast<int>(std::ceil(2.75 / fc)), 2, 400);
  std::vector<double> h(2 * m + 1);
  double sum = 0;
  for (int j = -m; j <= m; ++j) {
    const double x = 2 * fc * j;
    const double sinc = j == 0 ? 1.0 : std::sin(kPi * x) / (kPi * x);
    const double w = 0.42 + 0.5 * std::cos(kPi * j / m) + 0.08 * std::cos(2 * kPi * j / m);
    h[j + m] = 2 * fc * sinc * w;
    sum += h[j + m];
  }
  for (auto& v : h) v /= sum;
  return h;
}

// Index k reflected into [0, n): -1 -> 1, n -> n - 2 (odd reflection is applied by the callers).
int reflect(int k, int n, bool& mirrored) {
  mirrored = false;
  if (n == 1) return 0;
  while (k < 0 || k >= n) {
    if (k < 0) k = -k, mirrored = !mirrored;
    if (k >= n) k = 2 * (n - 1) - k, mirrored = !mirrored;
  }
  return k;
}

void filter_rotations(Track& t, const std::vector<double>& h) {
  const int n = static_cast<int>(t.key_count()), m = static_cast<int>(h.size() / 2);
  std::vector<glm::dquat> q(n);
  for (int k = 0; k < n; ++k) q[k] = glm::normalize(to_dquat({t.values[4 * k], t.values[4 * k + 1], t.values[4 * k + 2], t.values[4 * k + 3]}));
  std::vector<float> out(t.values.size());
  for (int k = 0; k < n; ++k) {
    const glm::dquat inv = glm::conjugate(q[k]);
    glm::dvec3 acc(0.0);
    for (int j = -m; j <= m; ++j) {
      bool odd = false;
      const int i = reflect(k + j, n, odd);
      // Odd reflection about an end: q_e * (q_e^-1 q_i)^-1, so trends continue through the ends.
      glm::dquat s = q[i];
      if (odd) {
        const int e = k + j < 0 ? 0 : n - 1;
        s = q[e] * glm::conjugate(q[i]) * q[e];
      }
      glm::dquat d = inv * s;
      if (d.w < 0) d = -d;
      acc += h[j + m] * log_q(d);
    }
    glm::dquat r = glm::normalize(q[k] * exp_q(acc));
    if (k > 0 && glm::dot(r, glm::dquat(out[4 * k - 1], out[4 * k - 4], out[4 * k - 3], out[4 * k - 2])) < 0) r = -r;
    const Quat v = to_quat(r);
    for (int c = 0; c < 4; ++c) out[4 * k + c] = v[c];
  }
  t.values = std::move(out);
}

void filter_translations(Track& t, const std::vector<double>& h) {
  const int n = static_cast<int>(t.key_count()), m = static_cast<int>(h.size() / 2);
  std::vector<float> out(t.values.size());
  for (int k = 0; k < n; ++k)
    for (int c = 0; c < 3; ++c) {
      double acc = 0;
      for (int j = -m; j <= m; ++j) {
        bool odd = false;
        const int i = reflect(k + j, n, odd);
        double v = t.values[3 * i + c];
        if (odd) v = 2.0 * t.values[3 * (k + j < 0 ? 0 : n - 1) + c] - v;
        acc += h[j + m] * v;
      }
      out[3 * k + c] = static_cast<float>(acc);
    }
  t.values = std::move(out);
}

// RMS angle (degrees) between the rotation keys of two versions of an animation.
double rotation_residual(const Animation& a, const Animation& b) {
  double sum = 0;
  size_t count = 0;
  for (size_t i = 0; i < a.tracks.size(); ++i) {
    if (a.tracks[i].path != TrackPath::Rotation) continue;
    const auto& x = a.tracks[i].values;
    const auto& y = b.tracks[i].values;
    for (size_t k = 0; k + 3 < x.size(); k += 4) {
      const double d = std::abs(double(x[k]) * y[k] + double(x[k + 1]) * y[k + 1] + double(x[k + 2]) * y[k + 2] +
                                double(x[k + 3]) * y[k + 3]);
      const double ang = 2 * std::acos(std::min(1.0, d)) * 180 / kPi;
      sum += ang * ang;
      ++count;
    }
  }
  return count ? std::sqrt(sum / count) : 0;
}

bool is_punch(const std::string& action) {
  const vocabulary::ActionInfo* info = vocabulary::find_action(action);
  return info && info->kind == vocabulary::ActionKind::Punch;
}

// Peak fist speed (relative to the hips) of each punch clip of the take, on the striking hand.
std::vector<PunchPeak> punch_peaks(const Take& take, const CleanOptions& o, double offset) {
  std::vector<PunchPeak> out;
  if (!o.repertoire) return out;
  auto body = find_body(take);
  if (!body) return out;
  // Fist speed relative to the hips by central differences (the second-order estimate at a frame).
  const Poses p = world_poses(take);
  const int n = static_cast<int>(p.frames());
  std::vector<double> speed[2] = {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for (int k = 1; k + 1 < n; ++k)
    for (int s = 0; s < 2; ++s) {
      const auto rel = [&](int f) { return p.world[f][body->fist[s]].translation - p.world[f][body->root].translation; };
      speed[s][k] = glm::length(rel(k + 1) - rel(k - 1)) * take.frame_rate / 2;
    }
  for (const auto& c : o.repertoire->clips) {
    if (c.derived || c.take != o.take_id || !is_punch(c.action)) continue;
    int side = -1;
    double a = c.start.seconds(take.frame_rate) - offset, b = c.end.seconds(take.frame_rate) - offset;
    for (const auto& e : c.events)
      if (e.type == "impact" && !e.joint.empty()) {
        // The punch's own peak: the fist speeds up into the impact (the clip's window can hold the
        // start of the next punch).
        const double at = e.time.seconds(take.frame_rate) - offset;
        a = std::max(a, at - 0.25);
        b = std::min(b, at + 0.05);
        const int node = take.find_node(e.joint);
        if (node >= 0) {
          for (int s = 0; s < 2; ++s)
            for (int k = node; k >= 0; k = take.nodes[k].parent)
              if (k == body->shoulder[s]) side = s;
        }
      }
    double peak = 0;
    for (int k = 0; k < n; ++k) {
      const double t = k / take.frame_rate;
      if (t < a - 1e-9 || t > b + 1e-9) continue;
      for (int s = 0; s < 2; ++s)
        if (side < 0 || s == side) peak = std::max(peak, speed[s][k]);
    }
    out.push_back({c.id, peak, 0});
  }
  return out;
}

}  // namespace

CleanOptions clean_options(const CleanSpec& spec) {
  CleanOptions o;
  o.trim = spec.trim;
  o.continuity = spec.continuity;
  o.filter = spec.filter;
  o.filter_hz = spec.filter_hz;
  o.contacts = spec.contacts;
  o.lock_feet = spec.lock_feet;
  return o;
}

// --- trimming -----------------------------------------------------------------------------------

namespace {

// Per frame: mean joint speed relative to the hips, and whether the arms hold a calibration pose.
// A calibration is the ritual around a T- or A-pose: arms straight throughout (hanging, rising,
// held out to the side, lowered), so it is the run of straight-armed frames at an end of the take
// that holds at least one frame of arms out along the shoulder line.
struct FrameActivity {
  std::vector<double> speed;
  std::vector<char> straight, tpose;
};

FrameActivity frame_activity(const Take& take, const Poses& p, const BodyRoles& roles) {
  const int n = frame_count(take);
  const int hips = roles.spine.front();
  FrameActivity act{std::vector<double>(n, 0.0), std::vector<char>(n, 0), std::vector<char>(n, 0)};
  for (int f = 0; f < n; ++f) {
    const auto& w = p.world[f];
    if (f > 0) {
      const auto& q = p.world[f - 1];
      double sum = 0;
      for (size_t i = 0; i < w.size(); ++i)
        sum += glm::length((w[i].translation - w[hips].translation) - (q[i].translation - q[hips].translation));
      act.speed[f] = sum / w.size() * take.frame_rate;
    }
    const glm::dvec3 shoulders = w[roles.arms[0].upper].translation - w[roles.arms[1].upper].translation;
    bool all_straight = glm::length(shoulders) > 1e-6, all_out = all_straight;
    for (int s = 0; s < 2 && all_straight; ++s) {
      const Limb& arm = roles.arms[s];
      const glm::dvec3 sh = w[arm.upper].translation, el = w[arm.middle].translation, wr = w[arm.lower].translation;
      const double ext = glm::length(wr - sh) / (glm::length(el - sh) + glm::length(wr - el));
      const glm::dvec3 dir = glm::normalize(wr - sh);
      const double along = std::abs(glm::dot(dir, glm::normalize(shoulders)));  // 1: sideways
      const double below = -dir.y;                                              // 1: hanging down
      all_straight = ext > 0.9;
      all_out = all_out && ext > 0.95 && along > 0.75 && below < 0.8;  // out to the side, 0-55 deg below horizontal
    }
    act.straight[f] = all_straight;
    act.tpose[f] = all_straight && all_out;
  }
  act.speed[0] = n > 1 ? act.speed[1] : 0;
  return act;
}

// The calibration frames: the straight-armed runs at either end that hold a T- or A-pose.
std::vector<char> calibration_frames(const FrameActivity& act) {
  const int n = static_cast<int>(act.straight.size());
  std::vector<char> calib(n, 0);
  int lead = 0, trail = n - 1;
  while (lead < n && act.straight[lead]) ++lead;
  while (trail >= 0 && act.straight[trail]) --trail;
  if (std::any_of(act.tpose.begin(), act.tpose.begin() + lead, [](char c) { return c != 0; }))
    std::fill(calib.begin(), calib.begin() + lead, 1);
  if (trail + 1 < n && std::any_of(act.tpose.begin() + trail + 1, act.tpose.end(), [](char c) { return c != 0; }))
    std::fill(calib.begin() + trail + 1, calib.end(), 1);
  return calib;
}

// The speed averaged over frames f - half .. f + half.
std::vector<double> smoothed(const std::vector<double>& speed, int half) {
  const int n = static_cast<int>(speed.size());
  std::vector<double> out(n);
  for (int f = 0; f < n; ++f) {
    double s = 0;
    int c = 0;
    for (int j = std::max(0, f - half); j <= std::min(n - 1, f + half); ++j) s += speed[j], ++c;
    out[f] = s / c;
  }
  return out;
}

// Never cut into a clip the repertoire takes from this take.
void keep_repertoire_clips(const Take& take, const CleanOptions& o, CleanReport::Trim& trim) {
  const double source = trim_offset(take);  // clip times are the source take's
  for (const auto& c : o.repertoire->clips) {
    if (c.derived || c.take != o.take_id) continue;
    const double cs = c.start.seconds(take.frame_rate) - source, ce = c.end.seconds(take.frame_rate) - source;
    if (cs < trim.start) { trim.start = std::floor(cs * take.frame_rate + 1e-6) / take.frame_rate; trim.start_reason += "; kept from clip '" + c.id + "'"; }
    if (ce > trim.end) { trim.end = std::ceil(ce * take.frame_rate - 1e-6) / take.frame_rate; trim.end_reason += "; kept to clip '" + c.id + "'"; }
  }
  trim.start = std::max(0.0, trim.start);
  trim.end = std::min(trim.input_duration, trim.end);
}

}  // namespace

CleanReport::Trim find_trim(const Take& take, const CleanOptions& o) {
  CleanReport::Trim trim;
  const int n = frame_count(take);
  trim.input_duration = n > 1 ? (n - 1) / take.frame_rate : 0;
  trim.end = trim.input_duration;
  auto roles = find_body_roles(take);
  if (!roles || n < 3) {
    trim.start_reason = trim.end_reason = "nothing trimmed (no body found)";
    return trim;
  }
  const FrameActivity act = frame_activity(take, world_poses(take), roles.value());
  const std::vector<char> calib = calibration_frames(act);
  // Smoothed over 0.25 s so that a still moment inside the action does not count as idle.
  const int half = std::max(1, static_cast<int>(std::lround(0.125 * take.frame_rate)));
  const std::vector<double> smooth = smoothed(act.speed, half);
  const auto inactive = [&](int f) { return calib[f] || smooth[f] < o.idle_speed; };
  int first = 0, last = n - 1;
  while (first < n && inactive(first)) ++first;
  while (last > first && inactive(last)) --last;
  if (first >= last) {
    trim.start_reason = trim.end_reason = "nothing trimmed (the whole take is idle or calibration)";
    return trim;
  }
  // The margin keeps a little of the idle lead-in and run-out, never calibration frames.
  int calib_lead = 0, calib_trail = n - 1;
  while (calib_lead < n && calib[calib_lead]) ++calib_lead;
  while (calib_trail >= 0 && calib[calib_trail]) --calib_trail;
  const int margin = static_cast<int>(std::lround(o.margin_s * take.frame_rate));
  const int a = std::max(calib_lead, first - margin), b = std::min(calib_trail, last + margin);
  auto describe = [&](int from, int to) {
    int c = 0, idle = 0;
    for (int f = from; f < to; ++f) c += calib[f], idle += !calib[f];
    if (to <= from) return std::string("no calibration or idle frames");
    return std::to_string(to - from) + " frames (" + format_number((to - from) / take.frame_rate, "%.2f") + " s): " +
           std::to_string(c) + " calibration pose, " + std::to_string(idle) + " idle";
  };
  trim.start = a / take.frame_rate;
  trim.end = b / take.frame_rate;
  trim.start_reason = describe(0, a);
  trim.end_reason = describe(b + 1, n);
  if (o.repertoire) keep_repertoire_clips(take, o, trim);
  trim.applied = trim.start > 0 || trim.end < trim.input_duration;
  return trim;
}

// --- continuity, filter ------------------------------------------------------------------------

int fix_continuity(Animation& anim) {
  int flips = 0;
  for (auto& t : anim.tracks) {
    if (t.path != TrackPath::Rotation) continue;
    for (size_t k = 1; k < t.key_count(); ++k) {
      float* q = &t.values[4 * k];
      const float* p = &t.values[4 * (k - 1)];
      if (q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3] < 0) {
        for (int c = 0; c < 4; ++c) q[c] = -q[c];
        ++flips;
      }
    }
  }
  return flips;
}

void lowpass(Animation& anim, double rate, double cutoff_hz) {
  const auto h = lowpass_kernel(rate, cutoff_hz);
  parallel_for(static_cast<int>(anim.tracks.size()), [&](int i) {
    Track& t = anim.tracks[i];
    if (t.key_count() < 3) return;
    if (t.path == TrackPath::Rotation) filter_rotations(t, h);
    else filter_translations(t, h);
  });
}

// --- contacts, metrics --------------------------------------------------------------------------

std::vector<FootContact> detect_contacts(const Take& take, const CleanOptions& o) {
  std::vector<FootContact> out;
  auto legs = legs_of(take);
  if (!legs) return out;
  const Poses p = world_poses(take);
  const int n = static_cast<int>(p.frames());
  if (n < 3) return out;
  // The floor: a low percentile of the balls' heights over the take.
  std::vector<double> heights;
  for (int f = 0; f < n; ++f)
    for (int s = 0; s < 2; ++s) heights.push_back(p.world[f][(*legs)[s].ball].translation.y);
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 50, heights.end());
  const double floor = heights[heights.size() / 50];
  const int min_frames = std::max(2, static_cast<int>(std::lround(o.min_contact_s * take.frame_rate)));
  for (int s = 0; s < 2; ++s) {
    const int ball = (*legs)[s].ball;
    bool in = false;
    int start = 0;
    for (int f = 0; f <= n; ++f) {
      bool now = in;
      if (f < n) {
        const auto& a = p.world[std::max(0, f - 1)][ball].translation;
        const auto& b = p.world[std::min(n - 1, f + 1)][ball].translation;
        const double span = (std::min(n - 1, f + 1) - std::max(0, f - 1)) / take.frame_rate;
        const double v = std::hypot(b.x - a.x, b.z - a.z) / span;
        const double h = p.world[f][ball].translation.y - floor;
        now = in ? !(h > o.contact_off_height || v > o.contact_off_speed) : (h < o.contact_on_height && v < o.contact_on_speed);
      } else {
        now = false;
      }
      if (now && !in) start = f;
      if (!now && in && f - start >= min_frames)
        out.push_back({s, ball, start / take.frame_rate, (f - 1) / take.frame_rate});
      in = now;
    }
  }
  std::sort(out.begin(), out.end(), [](const FootContact& a, const FootContact& b) {
    return a.start != b.start ? a.start < b.start : a.foot < b.foot;
  });
  return out;
}

SlidingStats measure_sliding(const Take& take, const std::vector<FootContact>& contacts, int animation) {
  SlidingStats st;
  if (contacts.empty()) return st;
  const Poses p = world_poses(take, animation);
  const int n = static_cast<int>(p.frames());
  for (const auto& c : contacts) {
    const int a = std::clamp(static_cast<int>(std::lround(c.start * take.frame_rate)), 0, n - 1);
    const int b = std::clamp(static_cast<int>(std::lround(c.end * take.frame_rate)), 0, n - 1);
    double travel = 0;
    for (int f = a + 1; f <= b; ++f) {
      const auto& x = p.world[f][c.node].translation;
      const auto& y = p.world[f - 1][c.node].translation;
      travel += std::hypot(x.x - y.x, x.z - y.z);
    }
    ++st.contacts;
    st.seconds += (b - a) / take.frame_rate;
    st.travel_m += travel;
    st.worst_cm = std::max(st.worst_cm, travel * 100);
  }
  return st;
}

double measure_jitter(const Take& take, int animation) {
  const Poses p = world_poses(take, animation);
  if (p.frames() < 4) return 0;
  anim::MotionMeter meter(p.world[0].size(), static_cast<float>(1.0 / take.frame_rate));
  std::vector<anim::Float3> pos(p.world[0].size());
  for (const auto& w : p.world) {
    for (size_t i = 0; i < w.size(); ++i)
      pos[i] = {static_cast<float>(w[i].translation.x), static_cast<float>(w[i].translation.y), static_cast<float>(w[i].translation.z)};
    meter.add(pos);
  }
  return meter.jitter_rms();
}

// --- foot locking -------------------------------------------------------------------------------

Status lock_feet(Take& take, const std::vector<FootContact>& contacts, const CleanOptions& o, CleanReport& rep) {
  auto legs_r = legs_of(take);
  if (!legs_r) return legs_r.error();
  const auto legs = legs_r.value();
  Animation& anim = take.animations[0];
  for (const auto& leg : legs)
    for (int node : {leg.hip, leg.knee, leg.ankle})
      if (!anim.find(node, TrackPath::Rotation))
        return Error::input("", 0, 0, "cannot lock the feet: joint '" + take.nodes[node].name + "' has no rotation track");
  const Poses p = world_poses(take);
  const int n = static_cast<int>(p.frames());
  const double rate = take.frame_rate;
  // Per foot and frame, the horizontal correction of the ball (and so of the whole foot).
  std::vector<glm::dvec3> shift[2] = {std::vector<glm::dvec3>(n, glm::dvec3(0.0)), std::vector<glm::dvec3>(n, glm::dvec3(0.0))};
  for (size_t ci = 0; ci < contacts.size(); ++ci) {
    const auto& c = contacts[ci];
    const int a = std::clamp(static_cast<int>(std::lround(c.start * rate)), 0, n - 1);
    const int b = std::clamp(static_cast<int>(std::lround(c.end * rate)), 0, n - 1);
    const glm::dvec3 anchor = p.world[a][c.node].translation;
    for (int f = a; f <= b; ++f) {
      const glm::dvec3 at = p.world[f][c.node].translation;
      shift[c.foot][f] = {anchor.x - at.x, 0, anchor.z - at.z};
    }
    // Blend out after the contact, faster when the same foot's next contact comes sooner.
    int next = n;
    for (size_t k = ci + 1; k < contacts.size(); ++k)
      if (contacts[k].foot == c.foot) { next = static_cast<int>(std::lround(contacts[k].start * rate)); break; }
    const int blend = std::max(1, std::min(static_cast<int>(std::lround(o.lock_blend_s * rate)), next - b - 1));
    for (int f = b + 1; f <= std::min(n - 1, b + blend); ++f) {
      const double u = static_cast<double>(f - b) / (blend + 1);
      const double w = 1 - u * u * (3 - 2 * u);
      shift[c.foot][f] = shift[c.foot][b] * w;
    }
  }
  Track* rot[2][3];
  for (int s = 0; s < 2; ++s) {
    rot[s][0] = const_cast<Track*>(anim.find(legs[s].hip, TrackPath::Rotation));
    rot[s][1] = const_cast<Track*>(anim.find(legs[s].knee, TrackPath::Rotation));
    rot[s][2] = const_cast<Track*>(anim.find(legs[s].ankle, TrackPath::Rotation));
  }
  const auto f3 = [](const glm::dvec3& v) { return anim::Float3{float(v.x), float(v.y), float(v.z)}; };
  const auto dq = [](const anim::Quat& q) { return glm::dquat(q.w, q.x, q.y, q.z); };
  for (int s = 0; s < 2; ++s) {
    const Leg& leg = legs[s];
    for (int f = 0; f < n; ++f) {
      if (glm::length(shift[s][f]) < 1e-7) continue;
      const auto& w = p.world[f];
      const glm::dvec3 a = w[leg.hip].translation, b = w[leg.knee].translation, c = w[leg.ankle].translation;
      const glm::dvec3 target = c + shift[s][f];
      anim::TwoBoneSolution sol;
      const anim::Float3 pole = anim::knee_pole(f3(a), f3(b), f3(c), f3(w[leg.ball].translation));
      if (!anim::solve_two_bone(f3(a), f3(b), f3(c), f3(target), pole, sol)) continue;
      const glm::dquat rh = dq(sol.hip), rk = dq(sol.knee);
      const glm::dquat hip_w = glm::normalize(rh * w[leg.hip].rotation);
      const glm::dquat knee_w = glm::normalize(rk * rh * w[leg.knee].rotation);
      const glm::dquat parent_w = take.nodes[leg.hip].parent >= 0 ? w[take.nodes[leg.hip].parent].rotation : glm::dquat(1, 0, 0, 0);
      const glm::dquat locals[3] = {glm::conjugate(parent_w) * hip_w, glm::conjugate(hip_w) * knee_w,
                                    glm::conjugate(knee_w) * w[leg.ankle].rotation};
      // Check: where the new leg puts the ankle, and that the knee still bends the same way.
      const glm::dvec3 knee_new = a + rh * (b - a);
      const glm::dvec3 ankle_new = knee_new + rk * (rh * (c - b));
      if (sol.reached) rep.ik_worst_error_mm = std::max(rep.ik_worst_error_mm, glm::length(ankle_new - target) * 1000);
      else ++rep.ik_unreachable;
      const anim::Float3 bend = anim::knee_direction(f3(a), f3(knee_new), f3(ankle_new));
      if (anim::dot(bend, pole) < 0) ++rep.knee_flips;
      for (int j = 0; j < 3; ++j) {
        Track& t = *rot[s][j];
        const size_t k = static_cast<size_t>(f);
        if (k >= t.key_count()) continue;
        glm::dquat q = glm::normalize(locals[j]);
        const glm::dquat prev(t.values[4 * k + 3], t.values[4 * k], t.values[4 * k + 1], t.values[4 * k + 2]);
        if (glm::dot(q, prev) < 0) q = -q;
        const Quat v = to_quat(q);
        for (int cidx = 0; cidx < 4; ++cidx) t.values[4 * k + cidx] = v[cidx];
      }
    }
  }
  return {};
}

// --- the whole stage ----------------------------------------------------------------------------

std::vector<FootContact> stored_contacts(const Take& take) {
  std::vector<FootContact> out;
  if (!take.extras.contains("ringside") || !take.extras["ringside"].is_object()) return out;
  const auto& rs = take.extras["ringside"];
  if (!rs.contains("clean") || !rs["clean"].is_object() || !rs["clean"].contains("contacts")) return out;
  const auto& cs = rs["clean"]["contacts"];
  if (!cs.is_array()) return out;
  for (const auto& c : cs) {
    if (!c.is_object() || !c.contains("joint") || !c["joint"].is_string()) continue;
    FootContact fc;
    fc.foot = c.value("foot", std::string("left")) == "right" ? 1 : 0;
    fc.node = take.find_node(c["joint"].get<std::string>());
    fc.start = c.value("start", 0.0);
    fc.end = c.value("end", 0.0);
    if (fc.node >= 0 && fc.end >= fc.start) out.push_back(fc);
  }
  return out;
}

std::vector<FootContact> clip_contacts(const Take& take, int animation) {
  std::vector<FootContact> out;
  const auto& ex = take.animations[animation].extras;
  if (!ex.contains("ringside") || !ex["ringside"].is_object() || !ex["ringside"].contains("events")) return out;
  const auto& events = ex["ringside"]["events"];
  if (!events.is_array()) return out;
  std::vector<int> feet;
  for (const auto& e : events) {
    if (!e.is_object() || e.value("type", std::string()) != "contact" || !e.contains("duration") || !e["duration"].is_number() ||
        !e.contains("joint") || !e["joint"].is_string())
      continue;
    FootContact c;
    c.node = take.find_node(e["joint"].get<std::string>());
    if (c.node < 0) continue;
    auto at = std::find(feet.begin(), feet.end(), c.node);
    c.foot = at == feet.end() ? static_cast<int>(feet.size()) : static_cast<int>(at - feet.begin());
    if (at == feet.end()) feet.push_back(c.node);
    c.start = e.value("time", 0.0);
    c.end = c.start + e["duration"].get<double>();
    out.push_back(c);
  }
  return out;
}

double trim_offset(const Take& take) {
  if (!take.extras.contains("ringside") || !take.extras["ringside"].is_object()) return 0;
  const auto& rs = take.extras["ringside"];
  if (!rs.contains("clean") || !rs["clean"].is_object() || !rs["clean"].contains("trim")) return 0;
  const auto& t = rs["clean"]["trim"];
  return t.is_object() && t.contains("sourceStart") && t["sourceStart"].is_number() ? t["sourceStart"].get<double>() : 0;
}

namespace {

// Every track keyed at the take's frames (as ingest writes them): resamples any that is not.
void resample_to_frames(Take& take) {
  const double rate = take.frame_rate;
  const int n_in = frame_count(take);
  for (auto& t : take.animations[0].tracks) {
    bool grid = static_cast<int>(t.key_count()) == n_in;
    for (size_t k = 0; grid && k < t.key_count(); ++k) grid = std::abs(t.times[k] - k / rate) < 0.25 / rate;
    if (grid) continue;
    Track r = t;
    r.times.resize(n_in);
    r.values.resize(static_cast<size_t>(n_in) * components(t.path));
    for (int k = 0; k < n_in; ++k) {
      r.times[k] = static_cast<float>(k / rate);
      if (t.path == TrackPath::Rotation) {
        const Quat q = to_quat(sample_rotation(t, k / rate));
        for (int c = 0; c < 4; ++c) r.values[4 * k + c] = q[c];
      } else {
        const glm::dvec3 v = sample_translation(t, k / rate);
        for (int c = 0; c < 3; ++c) r.values[3 * k + c] = static_cast<float>(v[c]);
      }
    }
    r.storage = Storage::Float32;
    r.lattice_bits = 0;
    t = std::move(r);
  }
}

// 1. Trim: the calibration pose and the idle ends cut (find_trim), times starting at 0 again.
void trim_take(Take& take, const CleanOptions& o, int n_in, CleanReport& rep) {
  const double rate = take.frame_rate;
  if (!o.trim) {
    rep.trim.end = rep.trim.input_duration = (n_in - 1) / rate;
    rep.trim.start_reason = rep.trim.end_reason = "not trimmed (--no-trim)";
    return;
  }
  rep.trim = find_trim(take, o);
  if (!rep.trim.applied) return;
  const int a = static_cast<int>(std::lround(rep.trim.start * rate)), b = static_cast<int>(std::lround(rep.trim.end * rate));
  for (auto& t : take.animations[0].tracks) {
    const int nc = components(t.path);
    t.values = std::vector<float>(t.values.begin() + static_cast<size_t>(a) * nc, t.values.begin() + static_cast<size_t>(b + 1) * nc);
    t.times.resize(b - a + 1);
    for (int k = 0; k <= b - a; ++k) t.times[k] = static_cast<float>(k / rate);
  }
}

// Residual analysis (Winter): the residual between raw and filtered rotations against the cutoff;
// its straight high-cutoff part extrapolates to the noise at 0 Hz, and the cutoff is where the
// residual falls to that noise.
double choose_cutoff(const Animation& anim, double rate, CleanReport& rep) {
  const double nyquist = rate / 2;
  for (double fc = 2; fc <= 0.8 * nyquist + 1e-9; fc += 2) {
    Animation trial = anim;
    lowpass(trial, rate, fc);
    rep.filter.residuals.push_back({fc, rotation_residual(anim, trial)});
  }
  // Fit over the upper half of the cutoffs.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (const auto& [fc, r] : rep.filter.residuals)
    if (fc >= 0.4 * nyquist) sx += fc, sy += r, sxx += fc * fc, sxy += fc * r, ++m;
  const double slope = m > 1 ? (m * sxy - sx * sy) / (m * sxx - sx * sx) : 0;
  const double noise = m > 0 ? (sy - slope * sx) / m : 0;
  rep.filter.noise_deg = noise;
  double cutoff = rep.filter.residuals.empty() ? 0.4 * nyquist : rep.filter.residuals.back().first;
  for (const auto& [fc, r] : rep.filter.residuals)
    if (r <= noise) { cutoff = fc; break; }
  rep.filter.chosen = true;
  rep.filter.evidence = "residual analysis: noise " + format_number(noise, "%.3f") + " deg RMS (the residual's line over " +
                        format_number(0.4 * nyquist, "%.0f") + "-" + format_number(0.8 * nyquist, "%.0f") +
                        " Hz, at 0 Hz); the residual falls to it at " + format_number(cutoff, "%.0f") + " Hz";
  return cutoff;
}

// 3. Filter at the given or chosen cutoff, raised until each punch peak changes by less than the
// bound; `peaks` gets their filtered values.
void filter_take(Take& take, const CleanOptions& o, double offset, std::vector<PunchPeak>& peaks, CleanReport& rep) {
  Animation& anim = take.animations[0];
  const double rate = take.frame_rate;
  rep.filter.applied = true;
  double cutoff = o.filter_hz;
  if (!(cutoff > 0)) cutoff = choose_cutoff(anim, rate, rep);
  else rep.filter.evidence = "given with --filter-hz";
  const Animation raw = anim;
  for (int guard = 0; guard < 40; ++guard) {
    anim = raw;
    lowpass(anim, rate, cutoff);
    if (peaks.empty()) break;
    const auto after = punch_peaks(take, o, offset);
    double worst = 0;
    std::string worst_clip;
    for (size_t i = 0; i < after.size() && i < peaks.size(); ++i) {
      peaks[i].after = after[i].before;
      if (std::abs(peaks[i].change()) > worst) worst = std::abs(peaks[i].change()), worst_clip = peaks[i].clip;
    }
    if (worst < o.punch_bound || cutoff >= 0.45 * rate) break;
    const double raised = cutoff * 1.25;
    rep.filter.evidence += "; raised " + format_number(cutoff, "%.1f") + " -> " + format_number(raised, "%.1f") +
                           " Hz (punch '" + worst_clip + "' peak changed " + format_number(worst * 100, "%.1f") + "%)";
    cutoff = raised;
  }
  rep.filter.cutoff_hz = cutoff;
}

// What was done, for the take's extras.
nlohmann::json clean_extras(const Take& take, const CleanOptions& o, double offset, const CleanReport& rep) {
  nlohmann::json clean = {
      {"trim",
       {{"applied", rep.trim.applied},
        {"start", rep.trim.start},
        {"end", rep.trim.end},
        {"sourceStart", offset},
        {"inputDuration", rep.trim.input_duration},
        {"startReason", rep.trim.start_reason},
        {"endReason", rep.trim.end_reason}}},
      {"continuity", {{"applied", o.continuity}, {"flipsFixed", rep.flips_fixed}}},
      {"filter",
       {{"applied", rep.filter.applied},
        {"cutoffHz", rep.filter.cutoff_hz},
        {"chosen", rep.filter.chosen},
        {"evidence", rep.filter.evidence},
        {"jitterBefore", rep.jitter_before},
        {"jitterFiltered", rep.jitter_filtered},
        {"jitterAfter", rep.jitter_after}}},
      {"lockFeet", o.lock_feet},
  };
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : rep.contacts)
    contacts.push_back({{"foot", c.foot ? "right" : "left"}, {"joint", take.nodes[c.node].name}, {"start", c.start}, {"end", c.end}});
  clean["contacts"] = contacts;
  clean["sliding"] = {{"contacts", rep.sliding_before.contacts},
                      {"cmPerContactRaw", rep.sliding_before.cm_per_contact()},
                      {"cmPerContactCleaned", rep.sliding_after.cm_per_contact()}};
  return clean;
}

}  // namespace

Result<Take> clean_take(const Take& input, const CleanOptions& o, CleanReport* report_out) {
  CleanReport rep;
  if (input.animations.empty()) return Error::input("", 0, 0, "the take has no animation to clean");
  if (!(input.frame_rate > 0)) return Error::input("", 0, 0, "the take has no frame rate");
  if (o.filter_hz < 0 || !std::isfinite(o.filter_hz)) return Error::usage("--filter-hz must be a positive number of hertz");
  Take take = input;
  take.animations.resize(1);
  const int n_in = frame_count(take);
  resample_to_frames(take);
  const double offset_in = trim_offset(input);

  trim_take(take, o, n_in, rep);
  const double offset = offset_in + (rep.trim.applied ? rep.trim.start : 0);
  const Take unfiltered = take;  // the baseline the contacts' sliding is measured on

  // 2. Continuity.
  if (o.continuity) rep.flips_fixed = fix_continuity(take.animations[0]);

  rep.jitter_before = measure_jitter(take);
  std::vector<PunchPeak> peaks = punch_peaks(take, o, offset);
  if (o.filter) filter_take(take, o, offset, peaks, rep);
  rep.punches = peaks;
  if (!o.filter)
    for (auto& p : rep.punches) p.after = p.before;
  rep.jitter_filtered = rep.jitter_after = measure_jitter(take);

  // 4. Contacts; 5. foot locking.
  if (o.contacts || o.lock_feet) {
    rep.contacts = detect_contacts(take, o);
    rep.sliding_before = measure_sliding(unfiltered, rep.contacts);
    rep.sliding_after = measure_sliding(take, rep.contacts);
    if (o.lock_feet) {
      if (auto st = lock_feet(take, rep.contacts, o, rep); !st) return st.error();
      rep.sliding_after = measure_sliding(take, rep.contacts);
      rep.jitter_after = measure_jitter(take);
    }
  }

  if (!take.extras.contains("ringside") || !take.extras["ringside"].is_object()) take.extras["ringside"] = nlohmann::json::object();
  take.extras["ringside"]["clean"] = clean_extras(take, o, offset, rep);
  if (report_out) *report_out = std::move(rep);
  return take;
}

// --- the picture ------------------------------------------------------------------------------

Image plot_clean(const Take& before, const Take& after, const std::vector<FootContact>& contacts, double from, double to) {
  const Poses pa = world_poses(before), pb = world_poses(after);
  const double shift = trim_offset(after) - trim_offset(before), rate = after.frame_rate;
  const int nb = static_cast<int>(pb.frames()), na = static_cast<int>(pa.frames());
  // The jitteriest joint: largest RMS third difference of the raw positions.
  int joint = 0;
  double worst = -1;
  for (size_t j = 0; j < before.nodes.size(); ++j) {
    double sum = 0;
    for (int k = 3; k < na; ++k) {
      const glm::dvec3 d = pa.world[k][j].translation - 3.0 * pa.world[k - 1][j].translation + 3.0 * pa.world[k - 2][j].translation -
                           pa.world[k - 3][j].translation;
      sum += glm::dot(d, d);
    }
    if (sum > worst) worst = sum, joint = static_cast<int>(j);
  }
  const int ball = contacts.empty() ? -1 : contacts.front().node;
  const int foot = contacts.empty() ? 0 : contacts.front().foot;
  const int pps = 300, left = 130, panel_h = 150, width = left + static_cast<int>((to - from) * pps) + 10;
  Image img(width, 3 * (panel_h + 30) + 10);
  const auto series = [&](const Poses& p, int node, double t0, int n, int what, std::vector<std::pair<double, double>>& out) {
    out.clear();
    for (int k = 1; k + 1 < n; ++k) {
      const double t = k / rate - t0;
      if (t < from || t > to || node < 0) continue;
      const auto& x = p.world[k][node].translation;
      double v = x.y;
      if (what == 1) {
        const auto& a = p.world[k - 1][node].translation;
        const auto& b = p.world[k + 1][node].translation;
        v = std::hypot(b.x - a.x, b.z - a.z) * rate / 2;
      }
      out.push_back({t, v});
    }
  };
  const char* titles[3] = {"height m (jitteriest joint)", "foot ball height m", "foot ball speed m/s"};
  std::vector<std::pair<double, double>> a, b;
  for (int panel = 0; panel < 3; ++panel) {
    const int top = 8 + panel * (panel_h + 30), node = panel == 0 ? joint : ball, what = panel == 2 ? 1 : 0;
    series(pa, node, shift, na, what, a);
    series(pb, node, 0, nb, what, b);
    double lo = 1e9, hi = -1e9;
    for (const auto* s : {&a, &b})
      for (const auto& [t, v] : *s) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(hi > lo)) hi = lo + 1;
    img.fill_rect(left, top, width - 10, top + panel_h, {248, 248, 248});
    if (panel > 0)
      for (const auto& c : contacts) {
        if (c.foot != foot || c.end < from || c.start > to) continue;
        img.fill_rect(left + static_cast<int>((std::max(c.start, from) - from) * pps), top,
                      left + static_cast<int>((std::min(c.end, to) - from) * pps), top + panel_h, {220, 235, 220});
      }
    std::string title = titles[panel];
    if (panel == 0) title = after.nodes[joint].name + " " + title;
    img.text(4, top + 2, title, {0, 0, 0});
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", hi);
    img.text(4, top + 16, buf, {90, 90, 90});
    std::snprintf(buf, sizeof buf, "%.3g", lo);
    img.text(4, top + panel_h - 10, buf, {90, 90, 90});
    const auto y_of = [&](double v) { return top + panel_h - 1 - (v - lo) / (hi - lo) * (panel_h - 2); };
    const Rgb colours[2] = {{200, 60, 60}, {30, 90, 200}};
    for (int s = 0; s < 2; ++s) {
      const auto& pts = s ? b : a;
      for (size_t i = 1; i < pts.size(); ++i)
        img.line(left + (pts[i - 1].first - from) * pps, y_of(pts[i - 1].second), left + (pts[i].first - from) * pps,
                 y_of(pts[i].second), s ? 1.6 : 1.0, colours[s]);
    }
    img.text(left + 6, top + panel_h + 6, "red: raw   blue: cleaned   green: contacts", {60, 60, 60});
    for (double t = std::ceil(from); t <= to; t += 1) {
      std::snprintf(buf, sizeof buf, "%.0f s", t);
      img.text(left + static_cast<int>((t - from) * pps), top + panel_h + 18, buf, {0, 0, 0});
    }
  }
  return img;
}

}  // namespace ringside::pipeline
