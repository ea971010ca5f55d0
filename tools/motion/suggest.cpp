#include "ringside/motion/suggest.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

#include "ringside/infra/format.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> smooth(const std::vector<double>& v, int half) {
  std::vector<double> out(v.size());
  double sum = 0;
  int n = 0;
  // Centred moving average over 2*half+1 samples.
  for (int i = 0; i < static_cast<int>(v.size()) + half; ++i) {
    if (i < static_cast<int>(v.size())) { sum += v[i]; ++n; }
    if (i - 2 * half - 1 >= 0) { sum -= v[i - 2 * half - 1]; --n; }
    if (i - half >= 0 && i - half < static_cast<int>(v.size())) out[i - half] = sum / n;
  }
  return out;
}

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

std::string fmt(double v, const char* f = "%.2f") { return format_number(v, f); }

struct Range {
  int a, b;  // frame indices, inclusive
};

// True when r shares more than `fraction` of its length, or more than `frames`, with a taken range.
bool overlaps(const Range& r, const std::vector<Range>& taken, double fraction, int frames = 1 << 30) {
  for (const auto& t : taken) {
    int lo = std::max(r.a, t.a), hi = std::min(r.b, t.b);
    if (hi > lo && ((hi - lo) > fraction * (r.b - r.a) || hi - lo > frames)) return true;
  }
  return false;
}

// The nearest local minimum of v before (dir -1) or after (dir +1) i, within `limit` samples.
int local_min(const std::vector<double>& v, int i, int dir, int limit) {
  const int n = static_cast<int>(v.size());
  int best = i;
  for (int k = i + dir, steps = 0; k >= 0 && k < n && steps < limit; k += dir, ++steps) {
    if (v[k] < v[best]) best = k;
    else if (v[k] > v[best] * 1.15 + 1e-3) break;  // rising again: the minimum is behind
  }
  return best;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

}  // namespace

int striking_hand(const Features& f, double start, double end) {
  const size_t a = static_cast<size_t>(std::max(0.0, start * f.rate)), b = std::min(f.size(), static_cast<size_t>(end * f.rate) + 1);
  double best[2] = {0, 0};
  for (int s = 0; s < 2; ++s)
    for (size_t i = a; i < b; ++i) best[s] = std::max(best[s], f.extension[s][i]);
  return best[1] > best[0] ? 1 : 0;
}

std::vector<ClipAttribute> measure_attributes(const Features& f, const BodyMap&, double start, double end,
                                              const std::string& action, const MoveContext& ctx) {
  const size_t a = static_cast<size_t>(std::max(0.0, std::round(start * f.rate)));
  const size_t b = std::min(f.size(), static_cast<size_t>(std::round(end * f.rate)) + 1);
  std::vector<ClipAttribute> out;
  if (b <= a + 1) return out;
  const bool punch = action == "jab" || action == "cross" || action == "hook" || action == "uppercut";
  const bool locomotion = action.rfind("step_", 0) == 0 || action.rfind("turn_", 0) == 0;
  // Smooth only the clip's neighbourhood: weighing every clip of a long take stays linear.
  const size_t lo = a >= 8 ? a - 8 : 0, hi = std::min(f.size(), b + 8);
  auto local = [&](const std::vector<double>& v, int half) {
    return smooth(std::vector<double>(v.begin() + lo, v.begin() + hi), half);  // index i - lo
  };
  const auto fs0 = local(f.fist_speed[0], 3), fs1 = local(f.fist_speed[1], 3), rs = local(f.root_speed, 5),
             bs = local(f.body_speed, 3);
  double peak_fist = 0, peak_root = 0, peak_body = 0, max_ext = 0;
  int guard = 0;
  // A fist is "up" (guarding) when it is at least 0.30 m above the hips: measured against the root,
  // not the floor, so that a crouched guard still counts.
  for (size_t i = a; i < b; ++i) {
    const int s = ctx.striking_hand;
    const size_t j = i - lo;
    peak_fist = std::max(peak_fist, s == 0 ? fs0[j] : s == 1 ? fs1[j] : std::max(fs0[j], fs1[j]));
    peak_root = std::max(peak_root, rs[j]);
    peak_body = std::max(peak_body, bs[j]);
    if (s >= 0) max_ext = std::max(max_ext, f.extension[s][i]);
    bool up[2];
    for (int k = 0; k < 2; ++k) up[k] = f.fist_height[k][i] - f.root_height[i] >= 0.30;
    guard += (s == 0 ? up[1] : s == 1 ? up[0] : (up[0] && up[1])) ? 1 : 0;
  }
  const double guard_fraction = double(guard) / double(b - a);
  double energetic;
  std::string src;
  if (punch) { energetic = clamp01(peak_fist / 8.0); src = "peak fist speed " + fmt(peak_fist) + " m/s / 8"; }
  else if (locomotion) { energetic = clamp01(peak_root / 1.2); src = "peak root speed " + fmt(peak_root) + " m/s / 1.2"; }
  else { energetic = clamp01(peak_body / 1.0); src = "peak body speed " + fmt(peak_body) + " m/s / 1.0"; }
  const int line = 0;
  out.push_back({"energetic", src, energetic, line});
  out.push_back({"tired", "1 - energetic", 1 - energetic, line});
  out.push_back({"defensive", "guard fraction " + fmt(guard_fraction), guard_fraction, line});
  if (punch) {
    const double offensive = clamp01((max_ext - 0.6) / 0.4);
    out.push_back({"offensive", "arm extension " + fmt(max_ext) + ": (e - 0.6) / 0.4", offensive, line});
    const double powerful = clamp01((peak_fist - 4.0) / 5.0);
    out.push_back({"powerful", "peak fist speed " + fmt(peak_fist) + " m/s: (v - 4) / 5", powerful, line});
  } else {
    out.push_back({"offensive", "not a punch", 0.0, line});
  }
  out.push_back({"skilled", "guard kept by the other hand(s): " + fmt(guard_fraction), guard_fraction, line});
  out.push_back({"amateur", "1 - skilled", 1 - guard_fraction, line});
  for (auto& x : out) x.weight = std::round(x.weight * 1000) / 1000;
  return out;
}

namespace {

// One take's suggestion in progress: the clips found so far and the frame ranges they (and the
// calibration and the time on the canvas) already take. Each step below finds one kind of move.
struct Suggester {
  const Take& take;
  const BodyMap& body;
  const Features& f;
  const std::string& take_id;
  SuggestReport rep;
  std::vector<ClipSpec> clips;
  std::vector<Range> taken;
  int n = static_cast<int>(f.size());
  double rate = f.rate;
  double standing = 0;

  Suggester(const Take& t, const BodyMap& b, const Features& features, const std::string& id)
      : take(t), body(b), f(features), take_id(id) {}

  double t_of(int i) const { return i / rate; }
  int frame(double t) const { return std::clamp(static_cast<int>(std::lround(t * rate)), 0, n - 1); }

  ClipSpec* add(Range r, const std::string& kind, const std::string& note) {
    ClipSpec c;
    c.action = kind;
    c.take = take_id;
    c.start = {std::round(t_of(r.a) * 100) / 100, false};
    c.end = {std::round(t_of(r.b) * 100) / 100, false};
    c.note = note;
    clips.push_back(c);
    taken.push_back(r);
    return &clips.back();
  }

  void measure_standing() {
    std::vector<double> heights(f.root_height);
    std::nth_element(heights.begin(), heights.begin() + n / 2, heights.end());
    rep.standing_height = heights[n / 2];
    standing = rep.standing_height;
  }

  // Calibration T-pose near the start: both arms straight out.
  void find_calibration() {
    for (int i = 0; i < std::min(n, static_cast<int>(5 * rate)); ++i)
      if (f.extension[0][i] > 0.95 && f.extension[1][i] > 0.95) {
        int j = i;
        while (j < n && (f.extension[0][j] > 0.8 || f.extension[1][j] > 0.8)) ++j;
        rep.calibration_end = t_of(j);
        taken.push_back({0, j});
        break;
      }
  }

  // Lead hand: the arm held more extended in guard (both arms bent, standing).
  void find_lead_hand() {
    double held[2] = {0, 0};
    for (int i = 0; i < n; ++i)
      if (f.extension[0][i] < 0.7 && f.extension[1][i] < 0.7 && f.root_height[i] > standing - 0.15) {
        held[0] += f.extension[0][i];
        held[1] += f.extension[1][i];
      }
    rep.lead_hand = held[1] > held[0] ? 1 : 0;
  }

  // Falls and getting up: the root drops below half the standing height, and rises again.
  void find_falls() {
    for (int i = 0; i < n; ++i) {
      if (f.root_height[i] >= 0.5 * standing) continue;
      int a = i;
      while (a > 0 && f.root_height[a] < standing - 0.08) --a;
      int low_end = i;
      while (low_end < n - 1 && f.root_height[low_end + 1] < 0.5 * standing) ++low_end;
      double low = *std::min_element(f.root_height.begin() + i, f.root_height.begin() + low_end + 1);
      int b = i;
      while (b < low_end && f.root_height[b] > low + 0.05) ++b;
      add({a, b}, "fall", "root height " + fmt(f.root_height[a]) + " m -> " + fmt(f.root_height[b]) + " m");
      int d = low_end;
      while (d < n - 1 && f.root_height[d] < standing - 0.08) ++d;
      // The rise: from where the root last leaves the floor to standing again.
      int rise = low_end;
      while (rise > b && f.root_height[rise - 1] >= low + 0.05) --rise;
      taken.push_back({b, rise});  // lying on the canvas: no clip
      add({rise, d}, "get_up", "root height " + fmt(f.root_height[rise]) + " m -> " + fmt(f.root_height[d]) + " m");
      i = d;
    }
  }

  // The onset and end of the extension peak at `i`: the lowest extension within 0.5 s before and
  // 0.6 s after.
  std::pair<int, int> peak_span(const std::vector<double>& e, int i) const {
    int lo = std::max(0, i - static_cast<int>(0.5 * rate)), hi = std::min(n - 1, i + static_cast<int>(0.6 * rate));
    int a = static_cast<int>(std::min_element(e.begin() + lo, e.begin() + i) - e.begin());
    int b = static_cast<int>(std::min_element(e.begin() + i, e.begin() + hi + 1) - e.begin());
    return {a, b};
  }

  // Extension peaks of either arm, one per punch, in frame order: (frame, hand).
  std::vector<std::pair<int, int>> punch_peaks(const std::vector<double>* ext[2]) const {
    std::vector<std::pair<int, int>> peaks;
    for (int s = 0; s < 2; ++s) {
      const auto& e = *ext[s];
      for (int i = 1; i + 1 < n; ++i) {
        if (!(e[i] >= 0.8 && e[i] >= e[i - 1] && e[i] > e[i + 1])) continue;
        const auto [a, b] = peak_span(e, i);
        if (e[i] - e[a] < 0.25 || e[i] - e[b] < 0.15) continue;
        // One peak per punch: skip if a higher peak of this arm lies within 0.15 s.
        bool higher = false;
        for (int k = std::max(0, i - static_cast<int>(0.15 * rate)); k <= std::min(n - 1, i + static_cast<int>(0.15 * rate)); ++k)
          if (e[k] > e[i]) higher = true;
        if (!higher) peaks.push_back({i, s});
      }
    }
    std::sort(peaks.begin(), peaks.end());
    return peaks;
  }

  // Punches: extension peaks of either arm, with their impact event.
  void find_punches() {
    auto ext0 = smooth(f.extension[0], 2), ext1 = smooth(f.extension[1], 2);
    const std::vector<double>* ext[2] = {&ext0, &ext1};
    for (auto [i, s] : punch_peaks(ext)) {
      const auto& e = *ext[s];
      const auto span = peak_span(e, i);
      const int a = span.first, b = span.second;
      Range r{std::max(0, a - 3), std::min(n - 1, b + 3)};
      if (overlaps(r, taken, 0.6)) continue;
      // Kind of punch from the fist's path between onset and impact, in the hips' heading frame.
      const double rise = f.fist_height[s][i] - f.fist_height[s][a];
      const double turn = std::abs(f.heading[i] - f.heading[a]);
      std::string kind;
      if (rise > 0.15 && e[i] < 0.95) kind = "uppercut";
      else if (turn > 25 && e[i] < 0.95) kind = "hook";
      else kind = s == rep.lead_hand ? "jab" : "cross";
      const std::string hand = s == 0 ? "left" : "right";
      ClipSpec* c = add(r, kind, hand + " hand: extension " + fmt(e[a]) + " -> " + fmt(e[i]) + ", fist rise " + fmt(rise) +
                                     " m, hip turn " + fmt(turn, "%.0f") + " deg");
      c->hand = s == rep.lead_hand ? "lead" : "rear";
      ClipEvent ev;
      ev.type = "impact";
      ev.time = {std::round(t_of(i) * 100) / 100, false};
      ev.joint = take.nodes[take.nodes[body.fist[s]].parent].name;  // the wrist that carries the fist
      ev.target = f.fist_height[s][i] - f.root_height[i] >= 0.35 ? "head" : "body";
      c->events.push_back(ev);
    }
  }

  // Stance: the mean direction of the punches relative to the hips' heading.
  void measure_stance() {
    double sx = 0, sz = 0;
    std::vector<LocalTransform> local, world;
    for (const auto& c : clips)
      for (const auto& e : c.events) {
        if (e.type != "impact") continue;
        const int i = frame(e.time.value);
        sample_local_pose(take, take.animations[0], f.time[i], local);
        local_to_world(take, local, world);
        const int hand = take.nodes[take.nodes[body.fist[0]].parent].name == e.joint ? 0 : 1;
        glm::dvec3 d = world[body.fist[hand]].translation - world[body.root].translation;
        const double h = f.heading[i] * kPi / 180;
        const double fwd = d.x * std::sin(h) + d.z * std::cos(h), left = d.x * std::cos(h) - d.z * std::sin(h);
        const double len = std::hypot(fwd, left);
        if (len > 1e-6) { sz += fwd / len; sx += left / len; }
      }
    rep.stance_offset = (sx == 0 && sz == 0) ? 0.0 : std::atan2(sx, sz) * 180 / kPi;
  }

  // Lead hand, again, from the feet once the punches' direction is known: the side of the foot that
  // stands further towards the punches (mean over standing frames) leads. It overrides the guard
  // measure when the two disagree (a square, frontal guard holds both arms alike), and the straight
  // punches are renamed: the lead hand's jab, the rear hand's cross.
  void find_lead_foot() {
    if (clips.empty() || body.foot[0] < 0 || body.foot[1] < 0) return;
    std::vector<LocalTransform> local, world;
    double ahead = 0;
    for (int i = 0; i < n; i += 2) {
      if (f.root_height[i] < standing - 0.15) continue;
      sample_local_pose(take, take.animations[0], f.time[i], local);
      local_to_world(take, local, world);
      const glm::dvec3 d = world[body.foot[0]].translation - world[body.foot[1]].translation;
      const double h = (f.heading[i] + rep.stance_offset) * kPi / 180;
      ahead += d.x * std::sin(h) + d.z * std::cos(h);
    }
    const int lead = ahead > 0 ? 0 : 1;
    if (lead == rep.lead_hand) return;
    rep.lead_hand = lead;
    for (auto& c : clips) {
      if (c.hand.empty()) continue;
      c.hand = c.hand == "lead" ? "rear" : "lead";
      if (c.action == "jab" || c.action == "cross") c.action = c.hand == "lead" ? "jab" : "cross";
    }
  }

  // Turns: the hips' heading changes by 20 deg or more, at a peak rate of 45 deg/s or more; the turn
  // runs between the neighbouring minima of the turning rate.
  void find_turns() {
    const int tenth = static_cast<int>(0.1 * rate);
    auto heading = smooth(f.heading, 5);
    std::vector<double> omega(n, 0.0);
    for (int i = 1; i < n; ++i) omega[i] = std::abs(heading[i] - heading[i - 1]) * rate;
    omega = smooth(omega, 3);
    for (int i = 1; i + 1 < n; ++i) {
      if (!(omega[i] >= 45 && omega[i] >= omega[i - 1] && omega[i] > omega[i + 1])) continue;
      const int a = local_min(omega, i, -1, static_cast<int>(0.8 * rate)), b = local_min(omega, i, +1, static_cast<int>(0.8 * rate));
      const double delta = heading[b] - heading[a];
      if (std::abs(delta) < 20 || b - a < 2 * tenth) continue;
      Range r{a, b};
      if (overlaps(r, taken, 0.3, tenth)) continue;
      const std::string side = delta > 0 ? "left" : "right";
      add(r, "turn_" + side + (std::abs(delta) >= 60 ? "_large" : "_small"), "heading change " + fmt(delta, "%+.0f") + " deg");
    }
  }

  // Steps: a peak of root speed of 0.3 m/s or more, between the neighbouring speed minima, moving the
  // root 0.08 m or more.
  void find_steps() {
    const int tenth = static_cast<int>(0.1 * rate);
    auto speed = smooth(f.root_speed, 6);
    const Track* root_track = take.animations[0].find(take.root(), TrackPath::Translation);
    for (int i = 1; i + 1 < n && root_track; ++i) {
      if (!(speed[i] >= 0.3 && speed[i] >= speed[i - 1] && speed[i] > speed[i + 1])) continue;
      const int a = local_min(speed, i, -1, static_cast<int>(0.6 * rate)), b = local_min(speed, i, +1, static_cast<int>(0.6 * rate));
      Range r{a, b};
      if (b - a < 2 * tenth || overlaps(r, taken, 0.3, tenth)) continue;
      const glm::dvec3 p0(root_track->values[a * 3], 0, root_track->values[a * 3 + 2]);
      const glm::dvec3 p1(root_track->values[b * 3], 0, root_track->values[b * 3 + 2]);
      const glm::dvec3 d = p1 - p0;
      if (std::hypot(d.x, d.z) < 0.08) continue;
      // Direction, in the hips' heading frame at the step's start.
      const double h = (f.heading[a] + rep.stance_offset) * kPi / 180;
      const double fwd = d.x * std::sin(h) + d.z * std::cos(h), left = d.x * std::cos(h) - d.z * std::sin(h);
      std::string kind = std::abs(fwd) >= std::abs(left) ? (fwd > 0 ? "step_forward" : "step_back")
                                                         : (left > 0 ? "step_left" : "step_right");
      add(r, kind, "root travel " + fmt(std::hypot(d.x, d.z)) + " m (towards the punches " + fmt(fwd, "%+.2f") + ", to their left " +
                       fmt(left, "%+.2f") + ")");
    }
  }

  // Guard: what is left, in pieces of 0.8-2 s with a quiet body.
  void find_guard() {
    std::sort(taken.begin(), taken.end(), [](const Range& x, const Range& y) { return x.a < y.a; });
    auto bspeed = smooth(f.body_speed, 5);
    int cursor = 0;
    std::vector<Range> gaps;
    for (const auto& t : taken) {
      if (t.a > cursor) gaps.push_back({cursor, t.a});
      cursor = std::max(cursor, t.b);
    }
    if (cursor < n - 1) gaps.push_back({cursor, n - 1});
    for (const auto& g : gaps)
      for (int a = g.a; a + static_cast<int>(0.8 * rate) <= g.b; a += static_cast<int>(2 * rate)) {
        int b = std::min(g.b, a + static_cast<int>(2 * rate));
        double mean = std::accumulate(bspeed.begin() + a, bspeed.begin() + b, 0.0) / (b - a);
        if (mean > 0.6 || f.root_height[a] < standing - 0.15) continue;
        add({a, b}, "guard", "mean body speed " + fmt(mean) + " m/s");
      }
  }

  // Foot contacts in every clip: a foot landing (height falls below 3 cm after being above 5 cm).
  void add_contacts() {
    for (auto& c : clips) {
      const int a = frame(c.start.value), b = frame(c.end.value);
      for (int s = 0; s < 2; ++s) {
        bool lifted = f.foot_height[s][a] > 0.05;
        for (int i = a + 1; i <= b; ++i) {
          if (f.foot_height[s][i] > 0.05) lifted = true;
          if (lifted && f.foot_height[s][i] < 0.03 && f.foot_height[s][i - 1] >= 0.03) {
            ClipEvent ev;
            ev.type = "contact";
            ev.time = {std::round(t_of(i) * 100) / 100, false};
            ev.joint = take.nodes[take.nodes[body.foot[s]].parent].name;
            c.events.push_back(ev);
            lifted = false;
          }
        }
      }
      std::sort(c.events.begin(), c.events.end(), [](const ClipEvent& x, const ClipEvent& y) { return x.time.value < y.time.value; });
    }
  }

  // Order by time, name by action and count, weigh.
  void name_and_weigh() {
    std::sort(clips.begin(), clips.end(), [](const ClipSpec& x, const ClipSpec& y) { return x.start.value < y.start.value; });
    std::map<std::string, int> count;
    for (auto& c : clips) {
      char id[64];
      std::snprintf(id, sizeof id, "%s_%02d", c.action.c_str(), ++count[c.action]);
      c.id = id;
      MoveContext ctx;
      if (c.action == "jab" || c.action == "cross" || c.action == "hook" || c.action == "uppercut")
        ctx.striking_hand = striking_hand(f, c.start.value, c.end.value);
      c.attributes = measure_attributes(f, body, c.start.value, c.end.value, c.action, ctx);
    }
  }
};

}  // namespace

std::vector<ClipSpec> suggest_clips(const Take& take, const BodyMap& body, const Features& f, const std::string& take_id,
                                    SuggestReport* report_out) {
  Suggester s{take, body, f, take_id};
  if (s.n < 10) return {};
  s.measure_standing();
  s.find_calibration();
  s.find_lead_hand();
  s.find_falls();
  s.find_punches();
  s.measure_stance();
  s.find_lead_foot();
  s.find_turns();
  s.find_steps();
  s.find_guard();
  s.add_contacts();
  s.name_and_weigh();
  if (report_out) *report_out = s.rep;
  return std::move(s.clips);
}

std::string repertoire_xml(const std::vector<ClipSpec>& clips, const std::string& manifest, bool draft,
                           const std::string& description) {
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<repertoire version=\"1\" manifest=\"" + escape(manifest) + "\"" + (draft ? " draft=\"true\"" : "") + ">\n";
  if (!description.empty()) o += "  <description>" + escape(description) + "</description>\n";
  auto t = [](const ClipTime& x) { return x.frames ? fmt(x.value, "%.0f") + "f" : fmt(x.value); };
  for (const auto& c : clips) {
    if (c.derived) {
      o += "  <derivedClip id=\"" + c.id + "\" from=\"" + c.from + "\" action=\"" + c.action + "\" method=\"" + c.method + "\"";
      if (c.angle) o += " angle=\"" + fmt(*c.angle, "%g") + "\"";
      if (c.factor) o += " factor=\"" + fmt(*c.factor, "%g") + "\"";
    } else {
      o += "  <clip id=\"" + c.id + "\" take=\"" + c.take + "\" start=\"" + t(c.start) + "\" end=\"" + t(c.end) +
           "\" action=\"" + c.action + "\"" +
           (c.hand.empty() ? "" : " hand=\"" + c.hand + "\"");
    }
    if (c.attributes.empty() && c.events.empty() && c.note.empty()) {
      o += "/>\n";
      continue;
    }
    o += ">\n";
    for (const auto& a : c.attributes)
      o += "    <attribute name=\"" + a.name + "\" weight=\"" + fmt(a.weight, "%g") + "\"" +
           (a.source.empty() ? "" : " source=\"" + escape(a.source) + "\"") + "/>\n";
    for (const auto& e : c.events) {
      o += "    <event type=\"" + e.type + "\" time=\"" + t(e.time) + "\"";
      if (!e.joint.empty()) o += " joint=\"" + escape(e.joint) + "\"";
      if (!e.target.empty()) o += " target=\"" + e.target + "\"";
      o += "/>\n";
    }
    if (!c.note.empty()) o += "    <note>" + escape(c.note) + "</note>\n";
    o += c.derived ? "  </derivedClip>\n" : "  </clip>\n";
  }
  o += "</repertoire>\n";
  return o;
}

}  // namespace ringside::pipeline
