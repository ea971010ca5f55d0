#include "ringside/simreport/report.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "ringside/infra/file_io.hpp"

namespace ringside::simreport {

using nlohmann::json;
using namespace ringside::behaviour;

namespace {

constexpr const char* kOutcome[] = {"landedHead", "landedBody", "blocked", "missed", "evaded"};
constexpr const char* kMethod[] = {"ko", "decision", "draw", "tko"};

json adjustments_json(const std::array<float, kConditionCount>& a) {
  json j = json::object();
  for (int c = 0; c < kConditionCount; ++c) j[std::string(vocabulary::kConditions[c].name)] = round6(a[c]);
  return j;
}

json boxer_json(const BoxerStats& s, const std::array<float, kConditionCount>& adj, float energy, bool learn) {
  json punches = json::object();
  for (int p = 0; p < 4; ++p)
    punches[std::string(vocabulary::action_name(kPunches[p]))] = {{"thrown", s.thrown[p]}, {"landedHead", s.landed_head[p]}, {"landedBody", s.landed_body[p]},
                                          {"blocked", s.blocked[p]}, {"missed", s.missed[p]}, {"evaded", s.evaded[p]}};
  json intentions = json::object();
  for (int i = 0; i < kIntentionCount; ++i)
    intentions[std::string(vocabulary::kIntentions[i].name)] = s.time > 0 ? round6(s.intention_time[i] / s.time) : 0.0;
  json j = {{"punches", punches},
            {"hitsTaken", s.hits_taken},
            {"knockdowns", s.knockdowns},
            {"intentionShare", intentions},
            {"energy", {{"min", round6(s.energy_min)}, {"mean", s.time > 0 ? round6(s.energy_sum / s.time) : 0.0},
                        {"tiredSeconds", round6(s.tired_time)}, {"final", round6(energy)}}},
            {"apartShare", s.time > 0 ? round6(s.apart_time / s.time) : 0.0},
            {"decisions", s.decisions}};
  if (learn) j["adjustments"] = adjustments_json(adj);
  return j;
}

json motion_json(const sim::MotionStats& m) {
  return {{"contacts", m.contacts},
          {"contactSeconds", round6(m.contact_s)},
          {"slidingMetres", round6(m.sliding_m)},
          {"worstContactCm", round6(m.worst_contact_cm)},
          {"jitter", round6(m.jitter)},
          {"worstPop", round6(m.worst_pop)},
          {"meanPop", round6(m.mean_pop)},
          {"clipStarts", m.clip_starts}};
}

// One corner's totals over every bout: punches by outcome, hits taken, knockdowns, mean intention
// shares and mean energy.
json corner_summary(const json& bouts, const char* c) {
  json t = {{"thrown", 0}, {"landedHead", 0}, {"landedBody", 0}, {"blocked", 0}, {"missed", 0}, {"evaded", 0},
            {"hitsTaken", 0}, {"knockdowns", 0}};
  json share = json::object();
  double energy_mean = 0;
  for (const auto& b : bouts) {
    for (const auto& [punch, v] : b[c]["punches"].items())
      for (const auto& [k, n] : v.items()) t[k] = t[k].get<long>() + n.get<long>();
    t["hitsTaken"] = t["hitsTaken"].get<long>() + b[c]["hitsTaken"].get<long>();
    t["knockdowns"] = t["knockdowns"].get<long>() + b[c]["knockdowns"].get<long>();
    for (const auto& [k, v] : b[c]["intentionShare"].items()) share[k] = share.value(k, 0.0) + v.get<double>() / bouts.size();
    energy_mean += b[c]["energy"]["mean"].get<double>() / bouts.size();
  }
  for (auto& [k, v] : share.items()) v = round6(v.get<double>());
  return {{"totals", t}, {"intentionShare", share}, {"energyMean", round6(energy_mean)}};
}

// Per performer, over every corner he played (records tagged by tag_performers): corners played,
// wins, and the totals of corner_summary.
json performer_summary(const json& bouts) {
  json out = json::object();
  for (const auto& b : bouts)
    for (const char* c : {"red", "blue"}) {
      if (!b[c].contains("performer")) continue;
      const std::string id = b[c]["performer"].get<std::string>();
      if (!out.contains(id))
        out[id] = {{"corners", 0}, {"wins", 0},
                   {"totals", {{"thrown", 0}, {"landedHead", 0}, {"landedBody", 0}, {"blocked", 0}, {"missed", 0}, {"evaded", 0},
                               {"hitsTaken", 0}, {"knockdowns", 0}}}};
      auto& p = out[id];
      p["corners"] = p["corners"].get<long>() + 1;
      if (b["winner"].get<std::string>() == c) p["wins"] = p["wins"].get<long>() + 1;
      auto& t = p["totals"];
      for (const auto& [punch, v] : b[c]["punches"].items())
        for (const auto& [k, n] : v.items()) t[k] = t[k].get<long>() + n.get<long>();
      t["hitsTaken"] = t["hitsTaken"].get<long>() + b[c]["hitsTaken"].get<long>();
      t["knockdowns"] = t["knockdowns"].get<long>() + b[c]["knockdowns"].get<long>();
    }
  return out;
}

// Motion quality over every boxer of every bout: foot sliding per contact and per second of
// contact, mean jitter, transition pops.
json motion_summary(const json& bouts) {
  double contacts = 0, seconds = 0, sliding = 0, jitter = 0, worst_pop = 0, pop_sum = 0, starts = 0, worst_contact = 0;
  for (const auto& b : bouts)
    for (const char* c : {"red", "blue"}) {
      const auto& m = b["motion"][c];
      contacts += m["contacts"].get<double>();
      seconds += m["contactSeconds"].get<double>();
      sliding += m["slidingMetres"].get<double>();
      worst_contact = std::max(worst_contact, m["worstContactCm"].get<double>());
      jitter += m["jitter"].get<double>() / (2.0 * bouts.size());
      worst_pop = std::max(worst_pop, m["worstPop"].get<double>());
      pop_sum += m["meanPop"].get<double>() * m["clipStarts"].get<double>();
      starts += m["clipStarts"].get<double>();
    }
  return {{"contacts", contacts},
          {"contactSeconds", round6(seconds)},
          {"slidingCmPerContact", round6(contacts > 0 ? sliding * 100 / contacts : 0)},
          {"slidingCmPerSecond", round6(seconds > 0 ? sliding * 100 / seconds : 0)},
          {"worstContactCm", round6(worst_contact)},
          {"jitter", round6(jitter)},
          {"worstPop", round6(worst_pop)},
          {"meanPop", round6(starts > 0 ? pop_sum / starts : 0)}};
}

// Red's win rate among `decided` bouts with a 95% Wilson interval.
json win_rate(double red_wins, double decided) {
  const double z = 1.96, p = red_wins / decided, d = 1 + z * z / decided, c = (p + z * z / (2 * decided)) / d,
               h = z * std::sqrt(p * (1 - p) / decided + z * z / (4 * decided * decided)) / d;
  return {{"rate", round6(p)}, {"low95", round6(c - h)}, {"high95", round6(c + h)}};
}

// Reads one shard's --json output and adds its bouts to `bouts`; the first shard sets `config`.
Status add_shard(const std::string& path, const std::string& first, json& config, int& total, std::map<int, json>& bouts) {
  auto text = pipeline::read_file(path);
  if (!text) return text.error();
  const json j = json::parse(text.value(), nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("config") || !j.contains("perBout") || !j["perBout"].is_array())
    return Error::input(path, 0, 0, "is not the --json output of `ringside sim`");
  json c = j["config"];
  const int n = c.value("bouts", -1);
  c.erase("shard");
  if (config.is_null()) config = c, total = n;
  else if (c != config) return Error::input(path, 0, 0, "was run with other settings than " + first);
  for (const auto& b : j["perBout"]) {
    const int i = b.value("index", -1);
    if (bouts.count(i)) return Error::input(path, 0, 0, "holds bout " + std::to_string(i) + " a second time");
    bouts[i] = b;
  }
  return {};
}

}  // namespace

double round6(double v) { return std::round(v * 1e6) / 1e6; }

const char* corner_name(int corner) { return corner == 0 ? "red" : "blue"; }

json bout_json(int index, std::uint64_t seed, const sim::BoutResult& r, bool learn, bool motion) {
  json j = {{"index", index},
            {"seed", seed},
            {"winner", r.winner < 0 ? "draw" : corner_name(r.winner)},
            {"method", kMethod[static_cast<int>(r.method)]},
            {"seconds", round6(r.time)},
            {"rounds", r.rounds},
            {"points", {round6(r.points[0]), round6(r.points[1])}},
            {"red", boxer_json(r.stats[0], r.adjustments[0], r.final_energy[0], learn)},
            {"blue", boxer_json(r.stats[1], r.adjustments[1], r.final_energy[1], learn)}};
  if (motion) j["motion"] = {{"red", motion_json(r.motion[0])}, {"blue", motion_json(r.motion[1])}};
  return j;
}

json summarize(const json& bouts) {
  json s = {{"bouts", bouts.size()}, {"wins", {{"red", 0}, {"blue", 0}, {"draw", 0}}}, {"methods", {{"ko", 0}, {"decision", 0}, {"draw", 0}, {"tko", 0}}}};
  for (const char* c : {"red", "blue"}) s[c] = corner_summary(bouts, c);
  for (const auto& b : bouts) {
    s["wins"][b["winner"].get<std::string>()] = s["wins"][b["winner"].get<std::string>()].get<int>() + 1;
    s["methods"][b["method"].get<std::string>()] = s["methods"][b["method"].get<std::string>()].get<int>() + 1;
  }
  if (!bouts.empty() && bouts[0].contains("motion")) s["motion"] = motion_summary(bouts);
  if (!bouts.empty() && bouts[0]["red"].contains("performer")) s["byPerformer"] = performer_summary(bouts);
  const double decided = s["wins"]["red"].get<int>() + s["wins"]["blue"].get<int>();
  if (decided > 0) s["redWinRate"] = win_rate(s["wins"]["red"].get<int>(), decided);
  return s;
}

void tag_performers(json& record, const std::array<std::string, 2>& performers) {
  for (int c = 0; c < 2; ++c) record[corner_name(c)]["performer"] = performers[c];
}

json event_json(const sim::BoutEvent& e, int bout, const anim::AnimationSet& animation) {
  json j = {{"bout", bout}, {"t", round6(e.time)}, {"boxer", corner_name(e.boxer)}};
  switch (e.type) {
    case sim::BoutEvent::Type::Intention: j["intention"] = vocabulary::kIntentions[e.intention].name; break;
    case sim::BoutEvent::Type::Action: j["action"] = animation.clips[e.clip].action, j["clip"] = animation.clips[e.clip].name; break;
    case sim::BoutEvent::Type::Punch:
      j["punch"] = vocabulary::action_name(kPunches[e.punch]), j["outcome"] = kOutcome[static_cast<int>(e.outcome)];
      if (e.intention >= 0) j["intention"] = vocabulary::kIntentions[e.intention].name;
      if (e.damage > 0) j["damage"] = round6(e.damage);
      break;
    case sim::BoutEvent::Type::Knockdown: j["event"] = "knockdown"; break;
    case sim::BoutEvent::Type::GetUp: j["event"] = "getUp"; break;
    case sim::BoutEvent::Type::KO: j["event"] = "ko"; break;
    case sim::BoutEvent::Type::Round: j["event"] = "round", j["round"] = e.intention; break;
    case sim::BoutEvent::Type::Throw: j["event"] = "throw", j["punch"] = vocabulary::action_name(kPunches[e.punch]); break;
  }
  return j;
}

Result<json> merge_shards(const std::vector<std::string>& paths) {
  if (paths.empty()) return Error::usage("no shard files to merge");
  json config;
  std::map<int, json> bouts;
  int total = -1;
  for (const auto& path : paths)
    if (auto st = add_shard(path, paths.front(), config, total, bouts); !st) return st.error();
  if (static_cast<int>(bouts.size()) != total || (total > 0 && (bouts.begin()->first != 0 || bouts.rbegin()->first != total - 1)))
    return Error::input(paths.front(), 0, 0, "the shards hold " + std::to_string(bouts.size()) + " of the " +
                                                 std::to_string(total) + " bouts");
  json per = json::array();
  for (auto& [i, b] : bouts) per.push_back(b);
  return json{{"config", config}, {"summary", summarize(per)}, {"perBout", per}};
}

std::string report_text(const json& report) { return report.dump(2, ' ', false, json::error_handler_t::replace) + "\n"; }

}  // namespace ringside::simreport
