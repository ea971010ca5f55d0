#include "ringside/simreport/realism.hpp"

#include <cmath>
#include <cstdio>

#include "ringside/simreport/report.hpp"

namespace ringside::simreport {

using nlohmann::json;
using sim::BoutEvent;
using sim::CapsuleGroup;

namespace {

constexpr const char* kPunchNames[4] = {"jab", "cross", "hook", "uppercut"};
constexpr const char* kGroups[] = {"head", "torso", "arm", "leg", "glove"};
constexpr const char* kEventTypes[] = {"intention", "action", "punch", "knockdown", "getUp", "ko", "round", "throw"};
constexpr const char* kOutcomes[] = {"landedHead", "landedBody", "blocked", "missed", "evaded"};

template <size_t N>
int index_of(const char* const (&names)[N], const std::string& s) {
  for (size_t i = 0; i < N; ++i)
    if (s == names[i]) return static_cast<int>(i);
  return -1;
}

json four(const std::array<int, 4>& v) {
  json j = json::object();
  for (int p = 0; p < 4; ++p) j[kPunchNames[p]] = v[p];
  return j;
}

json f3(anim::Float3 v) { return {v.x, v.y, v.z}; }
anim::Float3 read3(const json& j) { return {j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>()}; }

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

json realism_json(const sim::RealismReport& r) {
  json checks = json::object();
  for (const auto& c : r.checks) {
    json e = {{"label", c.label}, {"unit", c.unit}, {"value", c.measured ? json(round6(c.value)) : json(nullptr)}};
    if (c.has_target) e["target"] = c.target, e["pass"] = c.measured ? json(c.pass) : json(nullptr);
    checks[c.key] = e;
  }
  json deciles = json::array(), landed = json::array(), rounds = json::array();
  for (double v : r.hips_deciles) deciles.push_back(round6(v));
  for (double v : r.landed_deciles_cm) landed.push_back(round6(v));
  for (const auto& b : r.rounds)
    rounds.push_back({{"round", b.round}, {"boxer", corner_name(b.boxer)}, {"seconds", round6(b.seconds)}, {"thrown", four(b.thrown)},
                      {"landedHead", four(b.landed_head)}, {"landedBody", four(b.landed_body)}, {"knockdowns", b.knockdowns},
                      {"windows", b.windows}, {"idleWindows", b.idle_windows}});
  return {{"minutes", round6(r.minutes)}, {"pass", r.pass()}, {"measures", checks}, {"hipsDecilesMetres", deciles},
          {"landedPunches", r.landed}, {"landedDecilesCm", landed}, {"compubox", rounds}};
}

std::string realism_table(const sim::RealismReport& r, const std::string& title) {
  std::string o = title + " (" + fmt("%.1f", r.minutes) + " min of frames)\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-50s %12s %-16s %-18s %s\n", "measure", "value", "unit", "target", "");
  o += line;
  for (const auto& c : r.checks) {
    const std::string value = c.measured ? fmt(c.unit == "frames" ? "%.0f" : "%.2f", c.value) : "n/a";
    const char* verdict = !c.has_target ? "" : !c.measured ? "n/a" : c.pass ? "PASS" : "FAIL";
    std::snprintf(line, sizeof line, "  %-50s %12s %-16s %-18s %s\n", c.label.c_str(), value.c_str(), c.unit.c_str(), c.target.c_str(), verdict);
    o += line;
  }
  o += "  hips distance deciles (m)  ";
  for (double v : r.hips_deciles) o += " " + fmt("%.2f", v);
  o += "\n  landed glove to surface deciles (cm, " + std::to_string(r.landed) + " punches) ";
  if (r.landed > 0)
    for (double v : r.landed_deciles_cm) o += " " + fmt("%.1f", v);
  o += "\n  CompuBox            thrown (jab cross hook upper)   landed head         landed body         landed   KD  idle 10 s\n";
  for (const auto& b : r.rounds) {
    const int t = b.thrown_total(), l = b.landed_total();
    std::snprintf(line, sizeof line,
                  "  round %-2d %-5s %5.0f s %4d (%3d %3d %3d %3d)   %3d %3d %3d %3d     %3d %3d %3d %3d     %5.1f%%  %2d  %d/%d\n", b.round,
                  corner_name(b.boxer), b.seconds, t, b.thrown[0], b.thrown[1], b.thrown[2], b.thrown[3], b.landed_head[0], b.landed_head[1],
                  b.landed_head[2], b.landed_head[3], b.landed_body[0], b.landed_body[1], b.landed_body[2], b.landed_body[3],
                  t ? 100.0 * l / t : 0.0, b.knockdowns, b.idle_windows, b.windows);
    o += line;
  }
  o += std::string("  overall: ") + (r.pass() ? "PASS" : "FAIL") + "\n";
  return o;
}

json realism_extras(const ReplayRealism& r) {
  json corners = json::array();
  for (int c = 0; c < 2; ++c) {
    const auto& b = r.bodies[c];
    json caps = json::array();
    for (const auto& k : b.capsules.capsules) {
      json e = {{"group", kGroups[static_cast<int>(k.group)]}, {"node", k.node}, {"radius", k.radius}};
      if (k.node_b >= 0) e["nodeB"] = k.node_b;
      else e["a"] = f3(k.a), e["b"] = f3(k.b);
      caps.push_back(e);
    }
    corners.push_back({{"performer", b.performer}, {"nodes", r.nodes[c]}, {"parents", b.parents}, {"pelvis", b.pelvis}, {"head", b.head},
                       {"joints", b.joints}, {"footCapsules", b.foot_capsules}, {"aimOffset", b.aim_offset},
                       {"popThreshold", b.pop_threshold}, {"capsules", caps}, {"recoverSeconds", r.recover_s[c]},
                       {"intentionSeconds", r.intention_s[c]}});
  }
  json events = json::array();
  for (const auto& e : r.events) {
    json j = {{"type", kEventTypes[static_cast<int>(e.type)]}, {"frame", e.frame}, {"t", e.time}, {"boxer", e.boxer}};
    if (e.type == BoutEvent::Type::Round) j["round"] = e.round;
    if (e.type == BoutEvent::Type::Throw || e.type == BoutEvent::Type::Punch) j["punch"] = e.punch;
    if (e.type == BoutEvent::Type::Punch) j["outcome"] = kOutcomes[static_cast<int>(e.outcome)];
    if (e.striker >= 0) j["striker"] = e.striker;
    events.push_back(j);
  }
  return {{"frameSeconds", r.frame_dt}, {"ringHalfSize", r.ring_half_size}, {"clock", r.clock}, {"corners", corners}, {"events", events}};
}

Result<ReplayRealism> parse_realism_extras(const json& j) {
  ReplayRealism r;
  try {
    r.frame_dt = j.at("frameSeconds").get<float>();
    r.ring_half_size = j.at("ringHalfSize").get<float>();
    r.clock = j.at("clock").get<double>();
    const auto& corners = j.at("corners");
    if (!corners.is_array() || corners.size() != 2) return Error::usage("extras.ringside.realism: two corners expected");
    for (int c = 0; c < 2; ++c) {
      const auto& e = corners[c];
      auto& b = r.bodies[c];
      b.performer = e.at("performer").get<std::string>();
      r.nodes[c] = e.at("nodes").get<std::vector<std::string>>();
      b.parents = e.at("parents").get<std::vector<int>>();
      b.pelvis = e.at("pelvis").get<int>(), b.head = e.at("head").get<int>();
      b.joints = e.at("joints").get<std::vector<int>>();
      b.foot_capsules = e.at("footCapsules").get<std::vector<int>>();
      b.aim_offset = e.at("aimOffset").get<float>(), b.pop_threshold = e.at("popThreshold").get<float>();
      r.recover_s[c] = e.at("recoverSeconds").get<double>(), r.intention_s[c] = e.at("intentionSeconds").get<double>();
      const int n = static_cast<int>(r.nodes[c].size());
      const auto in = [n](int v) { return v >= 0 && v < n; };
      if (static_cast<int>(b.parents.size()) != n || !in(b.pelvis) || !in(b.head))
        return Error::usage("extras.ringside.realism: a corner's nodes, parents, pelvis or head do not agree");
      for (int p = 0; p < n; ++p)
        if (b.parents[p] >= p) return Error::usage("extras.ringside.realism: parents must precede children");
      for (int v : b.joints)
        if (!in(v)) return Error::usage("extras.ringside.realism: a joint outside the skeleton");
      for (const auto& k : e.at("capsules")) {
        sim::BodyCapsule cap;
        const int g = index_of(kGroups, k.at("group").get<std::string>());
        if (g < 0) return Error::usage("extras.ringside.realism: unknown capsule group");
        cap.group = static_cast<CapsuleGroup>(g);
        cap.node = k.at("node").get<int>();
        cap.radius = k.at("radius").get<float>();
        if (k.contains("nodeB")) cap.node_b = k["nodeB"].get<int>();
        else cap.a = read3(k.at("a")), cap.b = read3(k.at("b"));
        if (!in(cap.node) || (cap.node_b >= 0 && !in(cap.node_b))) return Error::usage("extras.ringside.realism: a capsule outside the skeleton");
        b.capsules.capsules.push_back(cap);
      }
      for (int f : b.foot_capsules)
        if (f < 0 || f >= static_cast<int>(b.capsules.capsules.size())) return Error::usage("extras.ringside.realism: a foot capsule out of range");
    }
    for (const auto& e : j.at("events")) {
      sim::RealismEvent ev;
      const int t = index_of(kEventTypes, e.at("type").get<std::string>());
      if (t < 0) return Error::usage("extras.ringside.realism: unknown event type");
      ev.type = static_cast<BoutEvent::Type>(t);
      ev.frame = e.at("frame").get<int>(), ev.time = e.at("t").get<double>(), ev.boxer = e.at("boxer").get<int>();
      if (ev.boxer < 0 || ev.boxer > 1) return Error::usage("extras.ringside.realism: an event's boxer is 0 or 1");
      ev.round = e.value("round", 0), ev.punch = e.value("punch", -1), ev.striker = e.value("striker", -1);
      if (ev.punch < -1 || ev.punch > 3) return Error::usage("extras.ringside.realism: an event's punch type is out of range");
      if (e.contains("outcome")) {
        const int o = index_of(kOutcomes, e["outcome"].get<std::string>());
        if (o < 0) return Error::usage("extras.ringside.realism: unknown punch outcome");
        ev.outcome = static_cast<sim::PunchOutcome>(o);
      }
      if (ev.striker >= static_cast<int>(r.nodes[ev.boxer].size())) return Error::usage("extras.ringside.realism: a striker outside the skeleton");
      r.events.push_back(ev);
    }
  } catch (const json::exception& e) {
    return Error::usage(std::string("extras.ringside.realism is malformed: ") + e.what());
  }
  return r;
}

}  // namespace ringside::simreport

// ---- the meter's sums of one bout, carried by --realism shards for `sim merge` ----
namespace ringside::simreport {

namespace {
constexpr size_t kMaxHipsBins = 100000, kMaxLanded = 1000000, kMaxRoundBoxes = 4 * 64;
constexpr const char* kLongs[] = {"frames", "legsFrames", "legsEpisodes", "gloveDeepEpisodes", "ropeFrames", "planted", "sliding",
                                  "poseFrames", "pops", "closeFrames", "facing", "throws", "throwsOff"};
std::array<long*, 13> longs_of(sim::RealismData& d) {
  return {&d.frames, &d.legs_frames, &d.legs_episodes, &d.glove_deep_episodes, &d.rope_frames, &d.planted, &d.sliding,
          &d.pose_frames, &d.pops, &d.close_frames, &d.facing, &d.throws, &d.throws_off};
}
bool whole(const json& j, long max) { return j.is_number_integer() && j.get<std::int64_t>() >= 0 && j.get<std::int64_t>() <= max; }
bool finite(const json& j) { return j.is_number() && std::isfinite(j.get<double>()); }
bool four_counts(const json& j) {
  if (!j.is_array() || j.size() != 4) return false;
  for (const auto& v : j)
    if (!whole(v, 1000000000)) return false;
  return true;
}
}  // namespace

json realism_data_json(const sim::RealismData& d) {
  json j = json::object();
  auto longs = longs_of(const_cast<sim::RealismData&>(d));
  for (size_t i = 0; i < longs.size(); ++i) j[kLongs[i]] = *longs[i];
  j["frameDt"] = d.frame_dt;
  j["hipsBins"] = d.hips_mm.size();
  json hips = json::array();  // [bin, count] of the bins that count
  for (size_t i = 0; i < d.hips_mm.size(); ++i)
    if (d.hips_mm[i]) hips.push_back({i, d.hips_mm[i]});
  j["hips"] = hips;
  j["landedM"] = d.landed_m;
  j["ropeWorstM"] = d.rope_worst_m;
  json rounds = json::array();
  for (const auto& r : d.rounds)
    rounds.push_back({{"round", r.round}, {"boxer", r.boxer}, {"seconds", r.seconds}, {"thrown", r.thrown}, {"landedHead", r.landed_head},
                      {"landedBody", r.landed_body}, {"knockdowns", r.knockdowns}, {"windows", r.windows}, {"idleWindows", r.idle_windows}});
  j["rounds"] = rounds;
  j["recoverS"] = d.recover_s;
  j["intentionS"] = d.intention_s;
  j["bouts"] = d.bouts;
  return j;
}

std::string parse_realism_data(const json& j, sim::RealismData& d, const std::string& name) {
  if (!j.is_object()) return name + " is not an object";
  auto longs = longs_of(d);
  for (size_t i = 0; i < longs.size(); ++i) {
    if (!j.contains(kLongs[i]) || !whole(j[kLongs[i]], 1000000000000L)) return name + "." + kLongs[i] + " is not a count";
    *longs[i] = j[kLongs[i]].get<long>();
  }
  if (!j.contains("frameDt") || !finite(j["frameDt"]) || !(j["frameDt"].get<double>() > 0)) return name + ".frameDt is not a positive number";
  d.frame_dt = j["frameDt"].get<double>();
  if (!j.contains("hipsBins") || !whole(j["hipsBins"], kMaxHipsBins)) return name + ".hipsBins is not a count up to " + std::to_string(kMaxHipsBins);
  d.hips_mm.assign(j["hipsBins"].get<size_t>(), 0);
  if (!j.contains("hips") || !j["hips"].is_array()) return name + ".hips is not a list of [bin, count]";
  for (const auto& h : j["hips"]) {
    if (!h.is_array() || h.size() != 2 || !whole(h[0], static_cast<long>(d.hips_mm.size()) - 1) || !whole(h[1], 4000000000L))
      return name + ".hips holds " + h.dump().substr(0, 40) + ", not [bin, count] with a bin below hipsBins";
    d.hips_mm[h[0].get<size_t>()] = h[1].get<std::uint32_t>();
  }
  if (!j.contains("landedM") || !j["landedM"].is_array() || j["landedM"].size() > kMaxLanded) return name + ".landedM is not a list of distances";
  d.landed_m.clear();
  for (const auto& v : j["landedM"]) {
    if (!finite(v) || std::fabs(v.get<double>()) > 100) return name + ".landedM holds " + v.dump().substr(0, 40) + ", not a distance in metres";
    d.landed_m.push_back(v.get<float>());
  }
  if (!j.contains("ropeWorstM") || !finite(j["ropeWorstM"])) return name + ".ropeWorstM is not a number";
  d.rope_worst_m = j["ropeWorstM"].get<double>();
  if (!j.contains("rounds") || !j["rounds"].is_array() || j["rounds"].size() > kMaxRoundBoxes) return name + ".rounds is not a list of rounds";
  d.rounds.clear();
  for (const auto& r : j["rounds"]) {
    if (!r.is_object() || !r.contains("round") || !whole(r["round"], 64) || !r.contains("boxer") || !whole(r["boxer"], 1) || !r.contains("seconds") ||
        !finite(r["seconds"]) || !r.contains("thrown") || !four_counts(r["thrown"]) || !r.contains("landedHead") || !four_counts(r["landedHead"]) ||
        !r.contains("landedBody") || !four_counts(r["landedBody"]))
      return name + ".rounds holds a round that is not {round, boxer, seconds, thrown, landedHead, landedBody, ...}";
    for (const char* k : {"knockdowns", "windows", "idleWindows"})
      if (!r.contains(k) || !whole(r[k], 1000000000)) return name + ".rounds holds a round whose " + k + " is not a count";
    sim::RoundBox b;
    b.round = r["round"].get<int>(), b.boxer = r["boxer"].get<int>(), b.seconds = r["seconds"].get<double>();
    for (int p = 0; p < 4; ++p)
      b.thrown[p] = r["thrown"][p].get<int>(), b.landed_head[p] = r["landedHead"][p].get<int>(), b.landed_body[p] = r["landedBody"][p].get<int>();
    b.knockdowns = r["knockdowns"].get<int>(), b.windows = r["windows"].get<int>(), b.idle_windows = r["idleWindows"].get<int>();
    d.rounds.push_back(b);
  }
  for (const char* k : {"recoverS", "intentionS"})
    if (!j.contains(k) || !j[k].is_array() || j[k].size() != 2 || !finite(j[k][0]) || !finite(j[k][1])) return name + "." + k + " is not two numbers";
  for (int c = 0; c < 2; ++c) d.recover_s[c] = j["recoverS"][c].get<double>(), d.intention_s[c] = j["intentionS"][c].get<double>();
  if (!j.contains("bouts") || !whole(j["bouts"], 1)) return name + ".bouts is not 1 (one bout's sums)";
  d.bouts = j["bouts"].get<int>();
  return "";
}

}  // namespace ringside::simreport
