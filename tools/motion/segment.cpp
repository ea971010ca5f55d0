#include "ringside/motion/segment.hpp"

#include "ringside/motion/clean.hpp"
#include "ringside/infra/format.hpp"

#include <cmath>
#include <map>
#include <set>

#include "ringside/mocap/naming.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dquat yaw_quat(double radians) { return glm::dquat(std::cos(radians / 2), 0, std::sin(radians / 2), 0); }

void put(std::vector<float>& v, size_t k, const glm::dvec3& p) {
  v[k * 3] = static_cast<float>(p.x);
  v[k * 3 + 1] = static_cast<float>(p.y);
  v[k * 3 + 2] = static_cast<float>(p.z);
}
void put(std::vector<float>& v, size_t k, const glm::dquat& q) {
  v[k * 4] = static_cast<float>(q.x);
  v[k * 4 + 1] = static_cast<float>(q.y);
  v[k * 4 + 2] = static_cast<float>(q.z);
  v[k * 4 + 3] = static_cast<float>(q.w);
}
glm::dvec3 get3(const std::vector<float>& v, size_t k) { return {v[k * 3], v[k * 3 + 1], v[k * 3 + 2]}; }
glm::dquat get4(const std::vector<float>& v, size_t k) { return {v[k * 4 + 3], v[k * 4], v[k * 4 + 1], v[k * 4 + 2]}; }

// Keeps quaternion signs continuous along a track.
void continuous(Track& t) {
  if (t.path != TrackPath::Rotation) return;
  for (size_t k = 1; k < t.key_count(); ++k) {
    float* p = &t.values[(k - 1) * 4];
    float* q = &t.values[k * 4];
    if (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0)
      for (int c = 0; c < 4; ++c) q[c] = -q[c];
  }
}

Track* find_track(Animation& a, int node, TrackPath path) {
  for (auto& t : a.tracks)
    if (t.node == node && t.path == path) return &t;
  return nullptr;
}

}  // namespace

double yaw_of(const Quat& q) {
  double y = std::atan2(static_cast<double>(q[1]), static_cast<double>(q[3])) * 2;
  while (y > kPi) y -= 2 * kPi;
  while (y <= -kPi) y += 2 * kPi;
  return y;
}

Result<Animation> cut_clip(const Take& take, const Animation& source, double start, double end, const std::string& name) {
  const double rate = take.frame_rate;
  if (!(rate > 0)) return Error::input("", 0, 0, "the take has no frame rate");
  const long k0 = std::lround(start * rate), k1 = std::lround(end * rate);
  const double duration = source.duration();
  if (k0 < 0 || k1 > std::lround(duration * rate) || k1 - k0 < 1)
    return Error::input("", 0, 0, "clip '" + name + "': " + std::to_string(start) + "-" + std::to_string(end) +
                                      " s does not cover two frames inside the take (0-" + std::to_string(duration) + " s)");
  Animation clip;
  clip.name = name;
  const size_t n = static_cast<size_t>(k1 - k0 + 1);
  std::vector<float> times(n);
  for (size_t k = 0; k < n; ++k) times[k] = static_cast<float>(k / rate);
  for (const auto& src : source.tracks) {
    Track t;
    t.node = src.node;
    t.path = src.path;
    t.times = times;
    t.values.resize(n * components(src.path));
    for (size_t k = 0; k < n; ++k) {
      const double at = (k0 + static_cast<long>(k)) / rate;
      if (src.path == TrackPath::Rotation) put(t.values, k, sample_rotation(src, at));
      else put(t.values, k, sample_translation(src, at));
    }
    continuous(t);
    clip.tracks.push_back(std::move(t));
  }
  // Root motion relative to an identity start: remove the first frame's X/Z and yaw.
  const int root = take.root();
  Track* rt = find_track(clip, root, TrackPath::Translation);
  Track* rr = find_track(clip, root, TrackPath::Rotation);
  const double yaw0 = rr ? yaw_of({rr->values[0], rr->values[1], rr->values[2], rr->values[3]}) : 0.0;
  const glm::dquat undo = yaw_quat(-yaw0);
  if (rt) {
    const glm::dvec3 p0 = get3(rt->values, 0);
    for (size_t k = 0; k < n; ++k) put(rt->values, k, undo * (get3(rt->values, k) - glm::dvec3(p0.x, 0, p0.z)));
  }
  if (rr) {
    for (size_t k = 0; k < n; ++k) put(rr->values, k, glm::normalize(undo * get4(rr->values, k)));
    continuous(*rr);
  }
  return clip;
}

Result<Animation> mirror_clip(const Take& take, const Animation& clip, const std::string& name) {
  Animation out;
  out.name = name;
  out.extras = clip.extras;
  for (const auto& src : clip.tracks) {
    const std::string& joint = take.nodes[src.node].name;
    int target = src.node;
    if (side_of(joint) != 0) {
      target = take.find_node(mirror_name(joint));
      if (target < 0) return Error::input("", 0, 0, "cannot mirror: joint '" + joint + "' has no partner '" + mirror_name(joint) + "'");
    }
    Track t = src;
    t.node = target;
    const int nc = components(src.path);
    for (size_t k = 0; k < t.key_count(); ++k) {
      float* v = &t.values[k * nc];
      if (src.path == TrackPath::Rotation) { v[1] = -v[1]; v[2] = -v[2]; }
      else v[0] = -v[0];
    }
    out.tracks.push_back(std::move(t));
  }
  // Keep the take's track order (by node), so that mirroring twice gives the original exactly.
  std::stable_sort(out.tracks.begin(), out.tracks.end(), [&](const Track& a, const Track& b) {
    auto rank = [&](const Track& t) {
      for (size_t i = 0; i < clip.tracks.size(); ++i)
        if (clip.tracks[i].node == t.node && clip.tracks[i].path == t.path) return i;
      return clip.tracks.size();
    };
    return rank(a) < rank(b);
  });
  return out;
}

Animation yaw_warp_clip(const Take& take, const Animation& clip, double degrees, const std::string& name) {
  Animation out = clip;
  out.name = name;
  const double T = clip.duration();
  const double total = degrees * kPi / 180;
  for (auto& t : out.tracks) {
    if (t.node != take.root()) continue;
    for (size_t k = 0; k < t.key_count(); ++k) {
      const glm::dquat turn = yaw_quat(T > 0 ? total * t.times[k] / T : total);
      if (t.path == TrackPath::Rotation) put(t.values, k, glm::normalize(turn * get4(t.values, k)));
      else {
        glm::dvec3 p = get3(t.values, k);
        glm::dvec3 flat = turn * glm::dvec3(p.x, 0, p.z);
        put(t.values, k, glm::dvec3(flat.x, p.y, flat.z));
      }
    }
    continuous(t);
  }
  return out;
}

Animation retime_clip(const Animation& clip, double factor, const std::string& name) {
  Animation out = clip;
  out.name = name;
  for (auto& t : out.tracks)
    for (auto& time : t.times) time = static_cast<float>(time * factor);
  return out;
}

RootMotion root_motion(const Take& take, const Animation& clip) {
  RootMotion m;
  m.duration = clip.duration();
  if (const Track* t = clip.find(take.root(), TrackPath::Translation); t && t->key_count()) {
    m.dx = t->values[(t->key_count() - 1) * 3];
    m.dz = t->values[(t->key_count() - 1) * 3 + 2];
  }
  if (const Track* r = clip.find(take.root(), TrackPath::Rotation); r && r->key_count()) {
    const float* q = &r->values[(r->key_count() - 1) * 4];
    m.turn = yaw_of({q[0], q[1], q[2], q[3]}) * 180 / kPi;
  }
  return m;
}

const ManifestTake* manifest_take_of(const Take& take, const Manifest& manifest) {
  if (!take.extras.contains("ringside") || !take.extras["ringside"].contains("source")) return nullptr;
  const std::string sha = take.extras["ringside"]["source"].value("sha256", "");
  for (const auto& t : manifest.takes)
    if (!sha.empty() && t.sha256 == sha) return &t;
  return nullptr;
}

namespace {

Error at_clip(Error e, const Repertoire& rep, const ClipSpec& c) {
  e.where.path = rep.path;
  e.where.line = c.line;
  return e;
}

// Mirroring assumes a symmetric skeleton: a warning that says how far the rest pose is from one.
void warn_if_asymmetric(const Take& take, const Repertoire& rep, const ClipSpec& c, SegmentReport& report) {
  double worst = 0;
  std::string worst_joint;
  for (const auto& node : take.nodes) {
    if (side_of(node.name) <= 0) continue;
    int partner = take.find_node(mirror_name(node.name));
    if (partner < 0) continue;
    const auto& a = node.translation;
    const auto& b = take.nodes[partner].translation;
    double d = std::sqrt(double(a[0] + b[0]) * (a[0] + b[0]) + double(a[1] - b[1]) * (a[1] - b[1]) +
                         double(a[2] - b[2]) * (a[2] - b[2]));
    if (d > worst) { worst = d; worst_joint = node.name; }
  }
  if (worst > 1e-3)
    report.warnings.push_back({rep.path, c.line, 0, Severity::Warning,
                               "derived clip '" + c.id + "': the skeleton is not symmetric (the rest offsets of '" +
                                   worst_joint + "' and its partner differ by " + std::to_string(worst * 1000).substr(0, 5) +
                                   " mm from mirror images), so the mirror is approximate"});
}

// One take's clips in progress: the captured clips cut, then the derived ones made from them.
struct Segmenter {
  const Take& take;
  const Repertoire& rep;
  const ManifestTake& mt;
  const Animation& source;
  SegmentReport& report;
  Take out;
  double offset = 0;                             // a cleaned take starts where clean trimmed it
  std::vector<FootContact> contacts;             // ... and carries the foot contacts it found
  std::map<std::string, size_t> done;            // clip id -> index in out.animations
  std::map<std::string, const ClipSpec*> spec_of;

  Segmenter(const Take& t, const Repertoire& r, const ManifestTake& m, SegmentReport& sr)
      : take(t), rep(r), mt(m), source(t.animations[0]), report(sr), offset(trim_offset(t)), contacts(stored_contacts(t)) {
    out.nodes = take.nodes;
    out.motion_root = take.motion_root;
    out.frame_rate = take.frame_rate;
    out.extras["ringside"] = {{"kind", "clips"},
                              {"formatVersion", 1},
                              {"take", {{"id", mt.id}, {"sha256", mt.sha256}}},
                              {"repertoire", rep.path}};
    for (const auto& c : rep.clips) spec_of[c.id] = &c;
  }

  // The clip's events: clean's foot contacts within a captured clip (take time = source time -
  // offset), then the annotated ones, re-timed by `time_scale` and mirrored when `mirror_of` is set.
  nlohmann::json clip_events(const ClipSpec& c, const std::string& mirror_of, double time_scale) const {
    nlohmann::json events = nlohmann::json::array();
    const double start = c.derived ? 0.0 : c.start.seconds(take.frame_rate);
    if (!c.derived) {
      const double a = start - offset, b = c.end.seconds(take.frame_rate) - offset;
      for (const auto& fc : contacts) {
        const double s0 = std::max(a, fc.start), s1 = std::min(b, fc.end);
        if (s1 < s0) continue;
        // Microseconds are plenty (frames are 10 ms); a duration marks it as detected, not annotated.
        events.push_back({{"type", "contact"},
                          {"time", round_to(s0 - a, 1e-6)},
                          {"duration", round_to(s1 - s0, 1e-6)},
                          {"joint", take.nodes[fc.node].name}});
      }
    }
    for (const auto& e : c.events) {
      nlohmann::json j = {{"type", e.type}, {"time", round_to((e.time.seconds(take.frame_rate) - start) * time_scale, 1e-6)}};
      if (!e.joint.empty()) j["joint"] = mirror_of.empty() ? e.joint : mirror_name(e.joint);
      if (!e.target.empty()) j["target"] = e.target;
      if (!e.name.empty()) j["name"] = e.name;
      events.push_back(j);
    }
    return events;
  }

  // The clip's "ringside" extras: action, attributes (a derived clip without its own inherits its
  // source's), events, root motion, and where it came from.
  void describe(const ClipSpec& c, Animation& anim, const ClipSpec* inherit_from, const std::string& mirror_of, double time_scale) const {
    nlohmann::json attrs = nlohmann::json::object();
    const ClipSpec& a = (c.attributes.empty() && inherit_from) ? *inherit_from : c;
    for (const auto& x : a.attributes) attrs[x.name] = x.weight;
    RootMotion m = root_motion(take, anim);
    nlohmann::json rs = {{"clip", c.id},
                         {"action", c.action},
                         {"attributes", attrs},
                         {"events", clip_events(c, mirror_of, time_scale)},
                         {"rootMotion", {{"dx", round_to(m.dx, 1e-6)}, {"dz", round_to(m.dz, 1e-6)}, {"turnDegrees", round_to(m.turn, 1e-4)}, {"duration", round_to(m.duration, 1e-6)}}}};
    // The punching hand (lead or rear), a derived clip's from its captured source.
    const ClipSpec* h = &c;
    for (int depth = 0; h && h->hand.empty() && h->derived && depth < 64; ++depth) {
      auto it = spec_of.find(h->from);
      h = it == spec_of.end() ? nullptr : it->second;
    }
    if (h && !h->hand.empty()) rs["hand"] = h->hand;
    if (c.derived) {
      nlohmann::json d = {{"from", c.from}, {"method", c.method}};
      if (c.angle) d["angle"] = *c.angle;
      if (c.factor) d["factor"] = *c.factor;
      rs["derived"] = d;
    } else {
      rs["source"] = {{"take", c.take}, {"start", c.start.seconds(take.frame_rate)}, {"end", c.end.seconds(take.frame_rate)}};
    }
    anim.extras["ringside"] = rs;
  }

  // Captured clips of this take, cut where the repertoire says.
  Status cut_captured() {
    for (const auto& c : rep.clips) {
      if (c.derived || c.take != mt.id) continue;
      const double a = c.start.seconds(take.frame_rate) - offset, b = c.end.seconds(take.frame_rate) - offset;
      if (a < -0.5 / take.frame_rate || b > source.duration() + 0.5 / take.frame_rate)
        return Error::input(rep.path, c.line, 0,
                            "clip '" + c.id + "' (" + format_number(a + offset, "%.2f") + "-" + format_number(b + offset, "%.2f") +
                                " s) lies outside the cleaned take, which keeps " + format_number(offset, "%.2f") + "-" +
                                format_number(offset + source.duration(), "%.2f") + " s of the source: trim less");
      auto clip = cut_clip(take, source, std::max(0.0, a), std::min(source.duration(), b), c.id);
      if (!clip) return at_clip(clip.error(), rep, c);
      describe(c, clip.value(), nullptr, "", 1.0);
      done[c.id] = out.animations.size();
      out.animations.push_back(std::move(clip).value());
      ++report.captured;
    }
    return {};
  }

  // One derived clip from its (already made) source clip; its events come from the source clip,
  // re-timed or mirrored like the motion.
  Status derive(const ClipSpec& c) {
    const Animation& src = out.animations[done[c.from]];
    Animation anim;
    std::string mirrored;
    double scale = 1;
    ClipSpec described = c;
    const ClipSpec* from = spec_of[c.from];
    described.events.clear();
    nlohmann::json src_events = src.extras["ringside"]["events"];
    if (c.method == "mirror") {
      warn_if_asymmetric(take, rep, c, report);
      auto m = mirror_clip(take, src, c.id);
      if (!m) return at_clip(m.error(), rep, c);
      anim = std::move(m).value();
      mirrored = c.from;
    } else if (c.method == "yawWarp") {
      anim = yaw_warp_clip(take, src, c.angle.value_or(0), c.id);
    } else {
      scale = c.factor.value_or(1);
      anim = retime_clip(src, scale, c.id);
    }
    anim.extras = nlohmann::json::object();
    describe(described, anim, from, mirrored, scale);
    nlohmann::json ev = nlohmann::json::array();
    for (auto e : src_events) {
      e["time"] = round_to(e["time"].get<double>() * scale, 1e-6);
      if (e.contains("duration")) e["duration"] = round_to(e["duration"].get<double>() * scale, 1e-6);
      if (!mirrored.empty() && e.contains("joint")) e["joint"] = mirror_name(e["joint"].get<std::string>());
      ev.push_back(e);
    }
    anim.extras["ringside"]["events"] = ev;
    done[c.id] = out.animations.size();
    out.animations.push_back(std::move(anim));
    ++report.derived;
    return {};
  }

  // Derived clips (possibly chained) until no more can be made.
  Status derive_all() {
    for (bool progress = true; progress;) {
      progress = false;
      for (const auto& c : rep.clips) {
        if (!c.derived || done.count(c.id) || !done.count(c.from)) continue;
        if (auto st = derive(c); !st) return st;
        progress = true;
      }
    }
    return {};
  }
};

}  // namespace

Result<Take> segment_take(const Take& take, const Repertoire& rep, const Manifest& manifest, SegmentReport* report_out) {
  SegmentReport report;
  const ManifestTake* mt = manifest_take_of(take, manifest);
  if (!mt)
    return Error::input("", 0, 0, "the take's source is not in the manifest " + manifest.path +
                                      " (no take there has the sha256 that ingest recorded): ingest a take the manifest lists");
  report.take_id = mt->id;
  if (take.animations.empty()) return Error::input("", 0, 0, "the take has no animation");
  Segmenter s(take, rep, *mt, report);
  if (auto st = s.cut_captured(); !st) return st.error();
  if (auto st = s.derive_all(); !st) return st.error();
  if (report_out) *report_out = std::move(report);
  return std::move(s.out);
}

}  // namespace ringside::pipeline
