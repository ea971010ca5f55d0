// ringside sim --assets bout.glb --red P.xml --blue P.xml [--bouts N] [--rounds R] [--seed S] [--learn]
//              [--no-recover-punishment] [--save-adjustments DIR] [--json FILE] [--log FILE.jsonl] [--shard K/N]
// ringside sim merge A.json B.json ... -o ALL.json
// Headless bouts of two reactive boxers (runtime/behaviour, runtime/sim) and their statistics.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/annotations/xml.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::cli {

namespace {

using nlohmann::json;
using namespace ringside::behaviour;

struct SimArgs {
  std::string assets = "build/assets/bout.glb", red, blue, tree, json_out, log_out, save_dir, shard;
  int bouts = 1, rounds = 3;
  double ring_m = 6.1;
  std::uint64_t seed = 1;
  bool learn = false, no_recover_punishment = false, quiet = false, motion = false, no_foot_lock = false;
  std::vector<std::string> merge_inputs;
  std::string merge_output;
};

constexpr const char* kOutcome[] = {"landedHead", "landedBody", "blocked", "missed", "evaded"};
constexpr const char* kMethod[] = {"ko", "decision", "draw"};
const char* corner(int i) { return i == 0 ? "red" : "blue"; }

// Lints an annotation file (an error stops, with its line) and parses it.
Result<pipeline::XmlDocument> linted(const std::string& path, const char* kind, const char* what) {
  auto lint = pipeline::lint_file(path);
  if (!lint) return lint.error();
  if (lint->kind != kind) return Error::input(path, 0, 0, std::string("is not ") + what + " (root element <" + lint->kind + ">)");
  for (const auto& f : lint->findings)
    if (f.where.severity == Severity::Error) return Error{ErrorKind::BadInput, f.where};
  auto text = pipeline::read_file(path);
  if (!text) return text.error();
  return pipeline::XmlDocument::parse(std::move(text).value(), path);
}

// The profile in the runtime's plain struct (and the file's own, for --save-adjustments).
Result<BoxerProfile> load_profile(const std::string& path, pipeline::Profile* source = nullptr) {
  auto doc = linted(path, "profile", "a profile");
  if (!doc) return doc.error();
  const auto p = pipeline::read_profile(doc.value());
  if (source) *source = p;
  BoxerProfile b;
  b.name = p.name;
  b.skill = static_cast<float>(p.skill), b.style = static_cast<float>(p.style), b.strength = static_cast<float>(p.strength);
  b.energy = {static_cast<float>(p.energy.max), static_cast<float>(p.energy.start), static_cast<float>(p.energy.move_drain_per_second),
              static_cast<float>(p.energy.punch_drain), static_cast<float>(p.energy.rest_recovery_per_second),
              static_cast<float>(p.energy.land_boost), static_cast<float>(p.energy.tired)};
  b.orthodox = p.handedness != "left";
  for (const auto& a : p.adjustments)
    for (int c = 0; c < kConditionCount; ++c)
      if (vocabulary::kConditions[c] == a.condition) b.adjustments[c] = static_cast<float>(a.alpha);
  if (p.learning.present)
    b.learning = {static_cast<float>(p.learning.reward_step), static_cast<float>(p.learning.punish_step),
                  static_cast<float>(p.learning.min_alpha), static_cast<float>(p.learning.max_alpha)};
  if (auto st = b.validate(); !st) return Error::input(path, p.line, 0, st.error().where.message);
  return b;
}

Result<IntentionTree> load_tree(const std::string& path) {
  if (path.empty()) return IntentionTree::reconstructed_default();
  auto doc = linted(path, "intentionTree", "an intention tree");
  if (!doc) return doc.error();
  const auto t = pipeline::read_intention_tree(doc.value());
  IntentionTree out;
  for (const auto& n : t.nodes) {
    IntentionTree::Node m;
    m.leaf = n.leaf;
    m.then_child = n.then_child, m.else_child = n.else_child;
    if (n.leaf) {
      for (const auto& i : vocabulary::kIntentions)
        if (i.name == n.name) m.intention = i.intention;
    } else {
      for (int c = 0; c < kConditionCount; ++c)
        if (vocabulary::kConditions[c] == n.name) m.condition = c;
    }
    out.nodes.push_back(m);
  }
  if (auto st = out.validate(); !st) return Error::input(path, 0, 0, st.error().where.message);
  return out;
}

double round6(double v) { return std::round(v * 1e6) / 1e6; }

// Resident memory now, and the peak so far, in MiB (for the soak's stability check; stdout only,
// so the JSON stays a function of the inputs and the seed).
double resident_mib() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}
double peak_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

json adjustments_json(const std::array<float, kConditionCount>& a) {
  json j = json::object();
  for (int c = 0; c < kConditionCount; ++c) j[std::string(vocabulary::kConditions[c])] = round6(a[c]);
  return j;
}

json boxer_json(const BoxerStats& s, const std::array<float, kConditionCount>& adj, float energy, bool learn) {
  json punches = json::object();
  for (int p = 0; p < 4; ++p)
    punches[std::string(kPunches[p])] = {{"thrown", s.thrown[p]}, {"landedHead", s.landed_head[p]}, {"landedBody", s.landed_body[p]},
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

json bout_json_core(int index, std::uint64_t seed, const sim::BoutResult& r, bool learn);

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

json bout_json(int index, std::uint64_t seed, const sim::BoutResult& r, bool learn, bool motion) {
  json j = bout_json_core(index, seed, r, learn);
  if (motion) j["motion"] = {{"red", motion_json(r.motion[0])}, {"blue", motion_json(r.motion[1])}};
  return j;
}

json bout_json_core(int index, std::uint64_t seed, const sim::BoutResult& r, bool learn) {
  return {{"index", index},
          {"seed", seed},
          {"winner", r.winner < 0 ? "draw" : corner(r.winner)},
          {"method", kMethod[static_cast<int>(r.method)]},
          {"seconds", round6(r.time)},
          {"rounds", r.rounds},
          {"points", {round6(r.points[0]), round6(r.points[1])}},
          {"red", boxer_json(r.stats[0], r.adjustments[0], r.final_energy[0], learn)},
          {"blue", boxer_json(r.stats[1], r.adjustments[1], r.final_energy[1], learn)}};
}

// The overall summary, computed from the per-bout records only (so merged shards summarise exactly
// as one run does).
json summarize(const json& bouts) {
  json s = {{"bouts", bouts.size()}, {"wins", {{"red", 0}, {"blue", 0}, {"draw", 0}}}, {"methods", {{"ko", 0}, {"decision", 0}, {"draw", 0}}}};
  for (const char* c : {"red", "blue"}) {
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
    s[c] = {{"totals", t}, {"intentionShare", share}, {"energyMean", round6(energy_mean)}};
  }
  for (const auto& b : bouts) {
    s["wins"][b["winner"].get<std::string>()] = s["wins"][b["winner"].get<std::string>()].get<int>() + 1;
    s["methods"][b["method"].get<std::string>()] = s["methods"][b["method"].get<std::string>()].get<int>() + 1;
  }
  // Motion quality over every boxer of every bout (when measured): foot sliding per contact and per
  // second of contact, mean jitter, transition pops.
  if (!bouts.empty() && bouts[0].contains("motion")) {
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
    s["motion"] = {{"contacts", contacts},
                   {"contactSeconds", round6(seconds)},
                   {"slidingCmPerContact", round6(contacts > 0 ? sliding * 100 / contacts : 0)},
                   {"slidingCmPerSecond", round6(seconds > 0 ? sliding * 100 / seconds : 0)},
                   {"worstContactCm", round6(worst_contact)},
                   {"jitter", round6(jitter)},
                   {"worstPop", round6(worst_pop)},
                   {"meanPop", round6(starts > 0 ? pop_sum / starts : 0)}};
  }
  // Red's win rate among decided bouts, with a 95% Wilson interval.
  const double n = s["wins"]["red"].get<int>() + s["wins"]["blue"].get<int>(), k = s["wins"]["red"].get<int>();
  if (n > 0) {
    const double z = 1.96, p = k / n, d = 1 + z * z / n, c = (p + z * z / (2 * n)) / d,
                 h = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d;
    s["redWinRate"] = {{"rate", round6(p)}, {"low95", round6(c - h)}, {"high95", round6(c + h)}};
  }
  return s;
}

Status write_json(const std::string& path, const json& j) { return pipeline::write_file_atomic(path, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"); }

int run_merge(const SimArgs& a) {
  json config;
  std::map<int, json> bouts;
  int total = -1;
  for (const auto& path : a.merge_inputs) {
    auto text = pipeline::read_file(path);
    if (!text) return report(text.error());
    const json j = json::parse(text.value(), nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("config") || !j.contains("perBout") || !j["perBout"].is_array())
      return report(Error::input(path, 0, 0, "is not the --json output of `ringside sim`"));
    json c = j["config"];
    const int n = c.value("bouts", -1);
    c.erase("shard");
    if (config.is_null()) config = c, total = n;
    else if (c != config) return report(Error::input(path, 0, 0, "was run with other settings than " + a.merge_inputs.front()));
    for (const auto& b : j["perBout"]) {
      const int i = b.value("index", -1);
      if (bouts.count(i)) return report(Error::input(path, 0, 0, "holds bout " + std::to_string(i) + " a second time"));
      bouts[i] = b;
    }
  }
  if (static_cast<int>(bouts.size()) != total || (total > 0 && (bouts.begin()->first != 0 || bouts.rbegin()->first != total - 1)))
    return report(Error::input(a.merge_inputs.front(), 0, 0, "the shards hold " + std::to_string(bouts.size()) + " of the " +
                                                                  std::to_string(total) + " bouts"));
  json per = json::array();
  for (auto& [i, b] : bouts) per.push_back(b);
  json out = {{"config", config}, {"summary", summarize(per)}, {"perBout", per}};
  if (auto st = write_json(a.merge_output, out); !st) return report(st.error());
  if (!a.quiet) std::printf("merged %zu bouts from %zu files into %s\n", per.size(), a.merge_inputs.size(), a.merge_output.c_str());
  return kOk;
}

int run_sim(const SimArgs& a) {
  if (a.bouts < 1) return report(Error::usage("--bouts must be at least 1"));
  if (a.rounds < 1) return report(Error::usage("--rounds must be at least 1"));
  if (!(a.ring_m >= 2 && a.ring_m <= 20)) return report(Error::usage("--ring-m must be between 2 and 20 metres"));
  int shard_k = 1, shard_n = 1;
  if (!a.shard.empty()) {
    if (std::sscanf(a.shard.c_str(), "%d/%d", &shard_k, &shard_n) != 2 || shard_n < 1 || shard_k < 1 || shard_k > shard_n)
      return report(Error::usage("--shard takes K/N with 1 <= K <= N, e.g. 2/8"));
    if (a.learn && shard_n > 1) return report(Error::usage("--shard with --learn: a learning run is sequential (each bout learns from the one before)"));
  }
  // Outputs that cannot be written are refused before the bouts run (inputs may not be outputs).
  for (const auto* out : {&a.json_out, &a.log_out})
    if (!out->empty())
      if (auto st = pipeline::check_output(*out, {a.assets, a.red, a.blue, a.tree}); !st) return report(st.error());
  if (!a.save_dir.empty())
    for (const char* c : {"red.xml", "blue.xml"})
      if (auto st = pipeline::check_output((std::filesystem::path(a.save_dir) / c).string(), {a.red, a.blue}); !st)
        return report(st.error());
  pipeline::Profile sources[2];
  auto red = load_profile(a.red, &sources[0]);
  if (!red) return report(red.error());
  auto blue = load_profile(a.blue, &sources[1]);
  if (!blue) return report(blue.error());
  auto tree = load_tree(a.tree);
  if (!tree) return report(tree.error());
  auto asset = assets::load_bout(a.assets);
  if (!asset) return report(asset.error());

  sim::BoutConfig cfg;
  cfg.rounds = a.rounds;
  cfg.ring.half_size = static_cast<float>(a.ring_m / 2);
  cfg.learn = a.learn;
  cfg.recover_punishment = !a.no_recover_punishment;
  cfg.keep_log = !a.log_out.empty();
  cfg.measure_motion = a.motion;
  cfg.foot_locking = !a.no_foot_lock;
  BoxerProfile profiles[2] = {red.value(), blue.value()};
  json per = json::array();
  std::string log;
  const bool tty = !a.quiet && isatty(STDERR_FILENO) && a.bouts > 1;
  const auto t0 = std::chrono::steady_clock::now();
  int done = 0;
  const int mine = (a.bouts + shard_n - 1 - (shard_k - 1)) / shard_n;  // bouts this run plays
  std::vector<std::pair<int, double>> resident;  // (bouts done, MiB) at 10%, 50% and 100%
  for (int i = 0; i < a.bouts; ++i) {
    if (i % shard_n != shard_k - 1) continue;
    cfg.seed = a.seed + static_cast<std::uint64_t>(i);
    auto bout = sim::Bout::create(asset->animation, profiles[0], profiles[1], tree.value(), cfg);
    if (!bout) return report(Error::input(a.assets, 0, 0, bout.error().where.message));
    const auto r = bout->run();
    per.push_back(bout_json(i, cfg.seed, r, a.learn, a.motion));
    if (a.learn)  // the next bout starts from what this one learned
      for (int c = 0; c < 2; ++c) profiles[c].adjustments = r.adjustments[c];
    if (cfg.keep_log)
      for (const auto& e : bout->log()) {
        json j = {{"bout", i}, {"t", round6(e.time)}, {"boxer", corner(e.boxer)}};
        switch (e.type) {
          case sim::BoutEvent::Type::Intention: j["intention"] = vocabulary::kIntentions[e.intention].name; break;
          case sim::BoutEvent::Type::Action: j["action"] = asset->animation->clips[e.clip].action, j["clip"] = asset->animation->clips[e.clip].name; break;
          case sim::BoutEvent::Type::Punch:
            j["punch"] = kPunches[e.punch], j["outcome"] = kOutcome[static_cast<int>(e.outcome)];
            if (e.intention >= 0) j["intention"] = vocabulary::kIntentions[e.intention].name;
            if (e.damage > 0) j["damage"] = round6(e.damage);
            break;
          case sim::BoutEvent::Type::Knockdown: j["event"] = "knockdown"; break;
          case sim::BoutEvent::Type::GetUp: j["event"] = "getUp"; break;
          case sim::BoutEvent::Type::KO: j["event"] = "ko"; break;
          case sim::BoutEvent::Type::Round: j["event"] = "round", j["round"] = e.intention; break;
        }
        log += j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
      }
    ++done;
    for (int pct : {10, 50, 100})
      if (done == std::max(1, (mine * pct + 99) / 100) && (resident.empty() || resident.back().first != done))
        resident.push_back({done, resident_mib()});
    if (tty) std::fprintf(stderr, "\rsim: %d/%d bouts", done, mine);
  }
  if (tty) std::fprintf(stderr, "\n");
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  json config = {{"assets", std::filesystem::path(a.assets).filename().string()}, {"red", profiles[0].name}, {"blue", profiles[1].name},
                 {"bouts", a.bouts}, {"rounds", a.rounds}, {"seed", a.seed}, {"learn", a.learn},
                 {"recoverPunishment", !a.no_recover_punishment}, {"dt", cfg.dt}, {"ringMetres", a.ring_m},
                 {"footLocking", cfg.foot_locking}};
  json out = {{"config", config}, {"summary", summarize(per)}, {"perBout", per}};
  if (shard_n > 1) out["config"]["shard"] = a.shard;
  // Every output or none: each is staged as a temporary, and all are renamed into place at the end.
  pipeline::OutputSet outputs;
  if (!a.json_out.empty())
    if (auto st = outputs.add(a.json_out, out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n"); !st)
      return report(st.error());
  if (!a.log_out.empty())
    if (auto st = outputs.add(a.log_out, log); !st) return report(st.error());
  if (!a.save_dir.empty()) {
    // Each corner's profile again, with the learned adjustments: lint checks it, --red/--blue load it.
    for (int c = 0; c < 2; ++c) {
      auto p = sources[c];
      p.adjustments.clear();
      for (int k = 0; k < kConditionCount; ++k) p.adjustments.push_back({std::string(vocabulary::kConditions[k]), round6(profiles[c].adjustments[k]), 0});
      if (!p.learning.present) {
        const auto& l = profiles[c].learning;
        p.learning = {true, round6(l.reward_step), round6(l.punish_step), round6(l.min_alpha), round6(l.max_alpha), 0};
      }
      const auto path = (std::filesystem::path(a.save_dir) / (std::string(corner(c)) + ".xml")).string();
      if (auto st = outputs.add(path, pipeline::write_profile(p)); !st) return report(st.error());
    }
  }
  if (auto st = outputs.commit(); !st) return report(st.error());
  if (!a.quiet) {
    const auto& s = out["summary"];
    std::printf("sim: %d bout%s (%s vs %s), %.2f s, %.1f ms per bout\n", done, done == 1 ? "" : "s", profiles[0].name.c_str(),
                profiles[1].name.c_str(), secs, 1000 * secs / std::max(done, 1));
    std::printf("  wins    red %d, blue %d, draws %d (KO %d, decision %d)\n", s["wins"]["red"].get<int>(), s["wins"]["blue"].get<int>(),
                s["wins"]["draw"].get<int>(), s["methods"]["ko"].get<int>(), s["methods"]["decision"].get<int>());
    if (done >= 10) {
      std::printf("  memory  peak RSS %.1f MiB; resident", peak_mib());
      for (const auto& [n, mib] : resident) std::printf(" %.1f MiB after %d bouts%s", mib, n, n == done ? "\n" : ",");
    }
    if (s.contains("motion")) {
      const auto& m = s["motion"];
      std::printf("  motion  foot locking %s: sliding %.3f cm per contact (%.0f contacts), %.3f cm/s of contact; jitter %.0f m/s^3; "
                  "pops mean %.1f, worst %.1f m/s^2\n",
                  cfg.foot_locking ? "on" : "off", m["slidingCmPerContact"].get<double>(), m["contacts"].get<double>(),
                  m["slidingCmPerSecond"].get<double>(), m["jitter"].get<double>(), m["meanPop"].get<double>(),
                  m["worstPop"].get<double>());
    }
    for (const char* c : {"red", "blue"}) {
      const auto& t = s[c]["totals"];
      std::printf("  %-5s   thrown %ld, landed head %ld, body %ld, blocked %ld, missed %ld (evaded %ld), knockdowns %ld\n", c,
                  t["thrown"].get<long>(), t["landedHead"].get<long>(), t["landedBody"].get<long>(), t["blocked"].get<long>(),
                  t["missed"].get<long>() + t["evaded"].get<long>(), t["evaded"].get<long>(), t["knockdowns"].get<long>());
    }
  }
  return kOk;
}

}  // namespace

Result<BoxerProfile> load_sim_profile(const std::string& path, pipeline::Profile* source) { return load_profile(path, source); }

void add_sim(CLI::App& app, int& exit) {
  auto args = std::make_shared<SimArgs>();
  auto* cmd = app.add_subcommand("sim", "Run headless bouts of two reactive boxers and report their statistics");
  cmd->add_option("--assets", args->assets, "bout asset from `ringside pack`")->capture_default_str();
  cmd->add_option("--red", args->red, "red corner's profile XML (linted first)");
  cmd->add_option("--blue", args->blue, "blue corner's profile XML (linted first)");
  cmd->add_option("--tree", args->tree, "intention tree XML (default: the reconstructed tree of annotations/intention_tree.xml)");
  cmd->add_option("--bouts", args->bouts, "number of bouts (bout i uses seed S + i)")->capture_default_str();
  cmd->add_option("--rounds", args->rounds, "rounds per bout (3 minutes each, 1 minute rest)")->capture_default_str();
  cmd->add_option("--seed", args->seed, "first bout's seed")->capture_default_str();
  cmd->add_option("--ring-m", args->ring_m, "side of the square ring inside the ropes, metres")->capture_default_str();
  cmd->add_flag("--learn", args->learn, "learn adjustments; each bout starts from the previous bout's (sequential)");
  cmd->add_flag("--no-recover-punishment", args->no_recover_punishment, "do not punish recovering while not tired (paper 3)");
  cmd->add_option("--save-adjustments", args->save_dir, "folder for red.xml and blue.xml: the profiles with the learned adjustments");
  cmd->add_option("--json", args->json_out, "write per-bout and overall results as JSON");
  cmd->add_option("--log", args->log_out, "write every event (time, boxer, intention, action, punch outcome) as JSON lines");
  cmd->add_flag("--motion", args->motion, "measure foot sliding, jitter and transition pops (docs/clean.md)");
  cmd->add_flag("--no-foot-lock", args->no_foot_lock, "turn the runtime foot locking off");
  cmd->add_option("--shard", args->shard, "run the K-th of N deterministic slices of the batch (bouts i with i mod N = K-1)");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  cmd->footer("Exit codes: 0 ok, 1 bad input (a profile that fails lint, an asset without the required actions),\n"
              "2 bad usage, 3 I/O failure.\n"
              "Example: ringside sim --assets build/assets/bout.glb --red annotations/profiles/boxer.xml \\\n"
              "           --blue annotations/profiles/puncher.xml --bouts 100 --json build/sim.json\n"
              "Shards:  ringside sim ... --bouts 1000 --shard 3/8 --json build/part3.json; ringside sim merge build/part*.json -o build/all.json");
  auto* merge = cmd->add_subcommand("merge", "Merge the --json outputs of shards into exactly what one unsharded run writes");
  merge->add_option("inputs", args->merge_inputs, "shard JSON files")->required();
  merge->add_option("-o,--output", args->merge_output, "merged JSON to write")->required();
  merge->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  merge->callback([args, &exit] { exit = run_merge(*args); });
  cmd->callback([args, merge, &exit] {
    if (merge->parsed()) return;
    if (args->red.empty() || args->blue.empty()) {
      exit = report(Error::usage("--red and --blue profiles are required"));
      return;
    }
    exit = run_sim(*args);
  });
}

}  // namespace ringside::cli
