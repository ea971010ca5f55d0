// The CMU subject 13 clips of the shipped repertoire (docs/annotations.md), cut from the takes cleaned
// as pack cleans them: every punch's impact lies where its fist is farthest from the shoulder (and
// has slowed from its peak speed), on the hand its `hand` says, and the repertoire holds at least
// three captured clips of each of jab, cross, hook, uppercut, guard and stepping across its two
// performers. Each punch's measured shape (extension, the fist's path, the hips' turn) is printed:
// those are the figures the clips' types were checked against.
//
// RINGSIDE_CLIPS_REPERTOIRE=path runs the same checks on another repertoire (a draft under review).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>

#include "ringside/annotations/annotations.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take_files.hpp"
#include "ringside/motion/clean.hpp"
#include "ringside/motion/features.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/motion/suggest.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string repertoire_path() {
  const char* env = std::getenv("RINGSIDE_CLIPS_REPERTOIRE");
  return env && *env ? std::string(env) : source_path("annotations/repertoire.xml");
}

const Repertoire& repertoire() {
  static const Repertoire rep = [] {
    auto text = read_file(repertoire_path());
    EXPECT_TRUE(text.ok()) << repertoire_path();
    auto doc = XmlDocument::parse(std::move(text).value(), repertoire_path());
    return read_repertoire(doc);
  }();
  return rep;
}

const Manifest& manifest() {
  static const Manifest m = [] {
    auto loaded = load_manifest(repertoire().manifest_path());
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error().format());
    return loaded.ok() ? std::move(loaded).value() : Manifest{};
  }();
  return m;
}

// A take ingested and cleaned as `ringside pack` does (tools/pack/pack.cpp, ingest_and_clean).
struct Cleaned {
  Take take;
  BodyMap body;
  Features f;
  double offset = 0;  // the trim: clip times are the source take's
};

const Cleaned& cleaned(const std::string& id) {
  static std::map<std::string, Cleaned> cache;
  if (auto it = cache.find(id); it != cache.end()) return it->second;
  Cleaned& c = cache[id];
  const ManifestTake* mt = manifest().find(id);
  EXPECT_NE(mt, nullptr) << id;
  if (!mt) return c;
  TakeFileOptions to;
  to.amc_rate = mt->frame_rate;
  auto take = ingest_take_files({mt->skeleton, mt->path}, to);
  EXPECT_TRUE(take.ok()) << (take.ok() ? "" : take.error().format());
  if (!take.ok()) return c;
  CleanOptions co = clean_options(mt->clean);
  co.repertoire = &repertoire();
  co.take_id = id;
  auto clean = clean_take(take.value(), co);
  EXPECT_TRUE(clean.ok()) << (clean.ok() ? "" : clean.error().format());
  if (!clean.ok()) return c;
  c.take = std::move(clean).value();
  auto body = find_body(c.take);
  EXPECT_TRUE(body.ok());
  if (!body.ok()) return c;
  c.body = body.value();
  c.f = compute_features(c.take, c.body);
  c.offset = trim_offset(c.take);
  return c;
}

bool is_punch(const std::string& a) { return a == "jab" || a == "cross" || a == "hook" || a == "uppercut"; }

std::vector<const ClipSpec*> cmu_clips() {
  std::vector<const ClipSpec*> out;
  for (const auto& c : repertoire().clips)
    if (!c.derived && c.take.rfind("cmu_13_", 0) == 0) out.push_back(&c);
  return out;
}

// A punch measured on the cleaned take around its impact event.
struct PunchShape {
  int hand = -1;                  // the impact joint's fist: 0 left, 1 right
  double impact = 0;              // seconds of the cleaned take
  double onset = 0, farthest = 0, fastest = 0;
  double ext_onset = 0, ext_impact = 0, ext_max = 0;
  double speed_impact = 0, speed_max = 0;  // fist speed relative to the hips, m/s
  double forward = 0, inward = 0, rise = 0;  // the fist's path onset -> impact, heading frame at onset, m
  double turn = 0;                // hips' heading change onset -> impact, degrees
  double above_hips = 0;          // fist height above the root at impact, m
  // The fist's path relative to its shoulder, onset -> impact: chord over path length (1: a straight
  // line), and the chord along the arm's direction at impact (1: the fist travels along the arm,
  // a straight punch; a hook's fist arrives from the side, an uppercut's from below).
  double line = 0, along = 0, up_share = 0;
  double highest = 0;             // when the fist is highest in the clip, seconds
  double lift = 0;                // the fist's height at impact over its lowest before it in the clip, m
};

glm::dvec3 fist_rel(const Cleaned& c, int hand, double t, int from) {
  std::vector<LocalTransform> local, world;
  sample_local_pose(c.take, c.take.animations[0], t, local);
  local_to_world(c.take, local, world);
  return world[c.body.fist[hand]].translation - world[from].translation;
}
glm::dvec3 fist_rel_root(const Cleaned& c, int hand, double t) { return fist_rel(c, hand, t, c.body.root); }

PunchShape measure(const Cleaned& c, const ClipSpec& clip) {
  PunchShape s;
  const double rate = c.take.frame_rate;
  const ClipEvent* impact = nullptr;
  for (const auto& e : clip.events)
    if (e.type == "impact") impact = &e;
  if (!impact) return s;
  for (int h = 0; h < 2; ++h) {
    const int fist = c.body.fist[h];
    if (c.take.nodes[fist].parent >= 0 && c.take.nodes[c.take.nodes[fist].parent].name == impact->joint) s.hand = h;
    if (c.take.nodes[fist].name == impact->joint) s.hand = h;
  }
  if (s.hand < 0) return s;
  const auto& ext = c.f.extension[s.hand];
  const auto& spd = c.f.fist_speed[s.hand];
  const int n = static_cast<int>(c.f.size());
  auto frame = [&](double t) { return std::clamp(static_cast<int>(std::lround((t - c.offset) * rate)), 0, n - 1); };
  const int a = frame(clip.start.seconds(rate)), b = frame(clip.end.seconds(rate)), i = frame(impact->time.seconds(rate));
  s.impact = i / rate;
  int onset = i, far = i, fast = i, top = i;
  for (int k = std::max(a, i - static_cast<int>(0.5 * rate)); k <= i; ++k)
    if (ext[k] < ext[onset]) onset = k;
  for (int k = a; k <= b; ++k) {
    if (ext[k] > ext[far]) far = k;
    if (c.f.fist_height[s.hand][k] > c.f.fist_height[s.hand][top]) top = k;
    if (k <= i + static_cast<int>(0.1 * rate) && k >= onset && spd[k] > spd[fast]) fast = k;
  }
  s.onset = onset / rate;
  s.farthest = far / rate;
  s.highest = top / rate;
  double low = c.f.fist_height[s.hand][i];
  for (int k = a; k <= i; ++k) low = std::min(low, c.f.fist_height[s.hand][k]);
  s.lift = c.f.fist_height[s.hand][i] - low;
  s.fastest = fast / rate;
  s.ext_onset = ext[onset];
  s.ext_impact = ext[i];
  s.ext_max = ext[far];
  s.speed_impact = spd[i];
  s.speed_max = spd[fast];
  const double h = c.f.heading[onset] * kPi / 180;
  const glm::dvec3 d = fist_rel_root(c, s.hand, i / rate) - fist_rel_root(c, s.hand, onset / rate);
  const double left = d.x * std::cos(h) - d.z * std::sin(h);
  s.forward = d.x * std::sin(h) + d.z * std::cos(h);
  s.inward = s.hand == 0 ? -left : left;  // towards the other side of the body
  s.rise = d.y;
  s.turn = c.f.heading[i] - c.f.heading[onset];
  s.above_hips = c.f.fist_height[s.hand][i] - c.f.root_height[i];
  const int sh = c.body.shoulder[s.hand];
  double path = 0;
  glm::dvec3 prev = fist_rel(c, s.hand, onset / rate, sh);
  const glm::dvec3 first = prev;
  for (int k = onset + 1; k <= i; ++k) {
    const glm::dvec3 p = fist_rel(c, s.hand, k / rate, sh);
    path += glm::length(p - prev);
    prev = p;
  }
  const glm::dvec3 chord = prev - first;
  if (path > 1e-6 && glm::length(prev) > 1e-6) {
    s.line = glm::length(chord) / path;
    s.along = glm::dot(chord, glm::normalize(prev)) / glm::length(chord);
    s.up_share = chord.y / glm::length(chord);
  }
  return s;
}

}  // namespace

// Every CMU punch: the impact is at the fist's farthest reach (within 0.05 s; an uppercut's: its
// highest point), the fist has slowed
// to under 70% of its peak speed there (it arrives, it does not fly through), and the hand is the
// one the clip's `hand` names for an orthodox performer (left lead).
TEST(CmuClips, PunchImpactsAreWhereTheFistIsFarthestAndOnTheNamedHand) {
  int punches = 0;
  std::printf("%-16s %-8s %-4s %-5s %6s %6s %6s %5s %5s %5s %6s %6s %6s %6s %6s\n", "clip", "action", "hand", "fist",
              "impact", "far", "fast", "e0", "ei", "emax", "v_i", "v_max", "fwd", "inward", "rise");
  for (const ClipSpec* clip : cmu_clips()) {
    if (!is_punch(clip->action)) continue;
    const Cleaned& c = cleaned(clip->take);
    ASSERT_FALSE(c.take.nodes.empty());
    const PunchShape s = measure(c, *clip);
    ASSERT_GE(s.hand, 0) << clip->id << ": no impact event on a fist's joint";
    ++punches;
    std::printf("%-16s %-8s %-4s %-5s %6.2f %6.2f %6.2f %5.2f %5.2f %5.2f %6.2f %6.2f %+6.2f %+6.2f %+6.2f  turn %+4.0f  up %+.2f  line %.2f along %.2f upshare %+.2f\n",
                clip->id.c_str(), clip->action.c_str(), clip->hand.c_str(), s.hand == 0 ? "left" : "right",
                s.impact + c.offset, s.farthest + c.offset, s.fastest + c.offset, s.ext_onset, s.ext_impact, s.ext_max,
                s.speed_impact, s.speed_max, s.forward, s.inward, s.rise, s.turn, s.above_hips, s.line, s.along, s.up_share);
    // An uppercut's fist is farthest along its path, upwards, at the top; the others' farthest from
    // the shoulder.
    const double at = clip->action == "uppercut" ? s.highest : s.farthest;
    EXPECT_LE(std::abs(s.impact - at), 0.05 + 1e-9)
        << clip->id << ": impact at " << s.impact + c.offset << " s, the fist is farthest at " << at + c.offset << " s";
    EXPECT_LT(s.speed_impact, 0.7 * s.speed_max) << clip->id << ": the fist is still at full speed at the impact";
    if (clip->action == "uppercut")
      EXPECT_GE(s.lift, 0.2) << clip->id << ": the fist hardly rises";
    else
      EXPECT_GE(s.ext_impact - s.ext_onset, 0.2) << clip->id << ": the arm hardly extends";
    // Orthodox: the left hand leads.
    EXPECT_EQ(clip->hand, s.hand == 0 ? "lead" : "rear") << clip->id;
  }
  EXPECT_GE(punches, 12);
}

// At least three captured clips of jab, cross, hook, uppercut, guard and steps across the two
// performers (issue 22); the counts per action per performer are printed.
TEST(CmuClips, EveryStrikeGuardAndStepHasThreeCapturedClipsAcrossThePerformers) {
  std::map<std::string, std::map<std::string, int>> count;  // action -> performer -> clips
  for (const auto& c : repertoire().clips) {
    if (c.derived) continue;
    const std::string performer = c.take.rfind("cmu_13_", 0) == 0 ? "cmu_13" : c.take;
    count[c.action][performer]++;
  }
  for (const auto& [action, per] : count) {
    std::printf("%-18s", action.c_str());
    for (const auto& [who, n] : per) std::printf(" %s %d", who.c_str(), n);
    std::printf("\n");
  }
  auto total = [&](const std::string& action) {
    int n = 0;
    for (const auto& [who, k] : count[action]) n += k;
    return n;
  };
  for (const char* a : {"jab", "cross", "hook", "uppercut", "guard"}) EXPECT_GE(total(a), 3) << a;
  for (const char* a : {"step_forward", "step_back", "step_left", "step_right"}) EXPECT_GE(total(a), 3) << a;
  EXPECT_GE(count["jab"]["cmu_13"] + count["cross"]["cmu_13"] + count["hook"]["cmu_13"] + count["uppercut"]["cmu_13"], 12);
}

// The CMU clips cut from the cleaned takes: every one is cut, and a step moves the root.
TEST(CmuClips, SegmentCutsEveryCmuClipFromTheCleanedTakes) {
  std::set<std::string> want;
  for (const ClipSpec* c : cmu_clips()) want.insert(c->id);
  ASSERT_FALSE(want.empty());
  std::set<std::string> got;
  for (const char* id : {"cmu_13_17", "cmu_13_18"}) {
    const Cleaned& c = cleaned(id);
    ASSERT_FALSE(c.take.nodes.empty());
    auto clips = segment_take(c.take, repertoire(), manifest());
    ASSERT_TRUE(clips.ok()) << clips.error().format();
    for (const auto& a : clips->animations) {
      got.insert(a.name);
      const auto& rs = a.extras["ringside"];
      const std::string action = rs["action"].get<std::string>();
      if (is_punch(action)) {
        EXPECT_TRUE(rs.contains("hand")) << a.name << ": the hand is carried into the clip";
      }
      if (action.rfind("step_", 0) == 0) {
        EXPECT_GE(std::hypot(rs["rootMotion"]["dx"].get<double>(), rs["rootMotion"]["dz"].get<double>()), 0.05) << a.name;
      }
    }
  }
  EXPECT_EQ(got, want);
}

// Suggest on the cleaned CMU take finds the orthodox lead from the feet (its guard alone said right)
// and names the hands of its punches: jabs lead, crosses rear.
TEST(CmuClips, SuggestFindsTheOrthodoxLeadHandFromTheFeet) {
  const Cleaned& c = cleaned("cmu_13_17");
  ASSERT_FALSE(c.take.nodes.empty());
  SuggestReport sr;
  auto clips = suggest_clips(c.take, c.body, c.f, "cmu_13_17", &sr);
  EXPECT_EQ(sr.lead_hand, 0);
  int jabs = 0, crosses = 0;
  for (const auto& x : clips) {
    if (x.action == "jab") { EXPECT_EQ(x.hand, "lead") << x.id; ++jabs; }
    if (x.action == "cross") { EXPECT_EQ(x.hand, "rear") << x.id; ++crosses; }
    if (x.action == "hook" || x.action == "uppercut") {
      EXPECT_FALSE(x.hand.empty()) << x.id;
    }
  }
  EXPECT_GT(jabs, 0);
  EXPECT_GT(crosses, 0);
}
