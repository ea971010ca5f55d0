// ringside sim [--assets bout.glb] [--red P.xml] [--blue P.xml] [--tree T.xml] [--tuning T.xml] [--bouts N] [--rounds R] [--seed S] [--learn]
//              [--no-recover-punishment] [--save-adjustments DIR] [--json FILE] [--log FILE.jsonl] [--shard K/N]
// ringside sim merge A.json B.json ... -o ALL.json
// Headless bouts of two reactive boxers (runtime/behaviour, runtime/sim) and their statistics.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <limits>
#include <optional>
#include <tuple>

#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "corners.hpp"
#include "defaults.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/sim/bout.hpp"
#include "ringside/sim/realism.hpp"
#include "ringside/simreport/profiles.hpp"
#include "ringside/simreport/realism.hpp"
#include "ringside/simreport/report.hpp"

namespace ringside::cli {

namespace {

using nlohmann::json;
using namespace ringside::behaviour;

struct SimArgs {
  std::string assets = kDefaultAssets, red = shipped_profile("boxer"), blue = shipped_profile("puncher"), tree = shipped_tree(),
              tuning = shipped_tuning(), json_out, log_out, save_dir, shard;
  std::array<std::string, 2> performers;  // --red-performer, --blue-performer
  int bouts = 1, rounds = 3, realism_frames = 0;
  double ring_m = 6.1;
  std::uint64_t seed = 1;
  bool learn = false, no_recover_punishment = false, quiet = false, motion = false, no_foot_lock = false, realism = false;
  std::vector<std::string> merge_inputs;
  std::string merge_output;
  bool json_given = false, log_given = false, save_given = false, shard_given = false;  // an option given, even as ''
};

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

int run_merge(const SimArgs& a) {
  const std::string outputs[] = {a.merge_output};
  if (auto st = pipeline::check_outputs(outputs, a.merge_inputs); !st) return report(st.error());
  // Streamed into the staged output: memory holds one record per shard, whatever the bouts.
  pipeline::OutputSet set;
  auto out = set.open(a.merge_output);
  if (!out) return report(out.error());
  auto merged = simreport::merge_shards_streamed(a.merge_inputs, [&](std::string_view text) { return set.append(out.value(), text); });
  if (!merged) return report(merged.error());
  if (auto st = set.commit(); !st) return report(st.error());
  if (!a.quiet) std::printf("merged %ld bouts from %zu files into %s\n", merged.value(), a.merge_inputs.size(), a.merge_output.c_str());
  return kOk;
}

// The numbers checked before anything is read: counts, the ring, --shard's K/N.
Status check_sim_args(const SimArgs& a, int& shard_k, int& shard_n) {
  for (const auto& [given, value, name] : {std::tuple{a.json_given, &a.json_out, "--json"}, {a.log_given, &a.log_out, "--log"},
                                           {a.save_given, &a.save_dir, "--save-adjustments"}})
    if (given && value->empty()) return Error::usage(std::string(name) + " names no file: give it a path, or leave it out");
  if (a.bouts < 1) return Error::usage("--bouts must be at least 1");
  if (a.bouts > simreport::kMaxBouts)
    return Error::usage("--bouts " + std::to_string(a.bouts) + " is more than " + std::to_string(simreport::kMaxBouts) +
                        " per run: split the batch with --shard K/N and `ringside sim merge`");
  if (a.rounds < 1) return Error::usage("--rounds must be at least 1");
  if (a.rounds > simreport::kMaxRounds)
    return Error::usage("--rounds " + std::to_string(a.rounds) + " is more than " + std::to_string(simreport::kMaxRounds) +
                        ", the most a bout is scheduled for");
  if (static_cast<long>(a.bouts) * a.rounds > simreport::kMaxBoutRounds)
    return Error::usage("--bouts x --rounds is " + std::to_string(static_cast<long>(a.bouts) * a.rounds) + ", more than " +
                        std::to_string(simreport::kMaxBoutRounds) + " rounds per run (about a day of one core): split it with --shard K/N");
  if (a.seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(a.bouts))
    return Error::usage("--seed " + std::to_string(a.seed) + " + the bouts overflows a seed (a negative --seed wraps to one): give a smaller seed");
  if (a.realism_frames < 0 || (a.realism_frames > 0 && !a.realism)) return Error::usage("--realism-frames takes a count of frames, with --realism");
  if (!(a.ring_m >= 2 && a.ring_m <= 20)) return Error::usage("--ring-m must be between 2 and 20 metres");
  if (!a.shard.empty()) {
    if (!simreport::parse_shard(a.shard, shard_k, shard_n))
      return Error::usage("--shard takes K/N with 1 <= K <= N <= " + std::to_string(simreport::kMaxShards) + ", e.g. 2/8 (not '" + printable(a.shard) + "')");
    if (a.learn && shard_n > 1) return Error::usage("--shard with --learn: a learning run is sequential (each bout learns from the one before)");
  } else if (a.shard_given) {
    return Error::usage("--shard takes K/N with 1 <= K <= N, e.g. 2/8 (not '')");
  }
  // Outputs that cannot be written, two that name one file and outputs that are inputs are refused
  // before the bouts run.
  std::vector<std::string> outputs = {a.json_out, a.log_out};
  if (!a.save_dir.empty())
    for (const char* c : {"red.xml", "blue.xml"}) outputs.push_back((std::filesystem::path(a.save_dir) / c).string());
  const std::string inputs[] = {a.assets, a.red, a.blue, a.tree, a.tuning};
  return pipeline::check_outputs(outputs, inputs);
}

// What a run reads: both profiles (and their files' own form), the tree, the tuning, the asset.
struct SimInputs {
  pipeline::Profile sources[2];
  BoxerProfile profiles[2];
  IntentionTree tree;
  simreport::Tuning tuning;
  assets::BoutAsset asset;
  Corners corners{};  // the performer each corner plays (into `asset`)
};

Status load_sim_inputs(const SimArgs& a, SimInputs& in) {
  auto red = simreport::load_profile(a.red, &in.sources[0]);
  if (!red) return red.error();
  auto blue = simreport::load_profile(a.blue, &in.sources[1]);
  if (!blue) return blue.error();
  auto tree = simreport::load_tree(a.tree);
  if (!tree) return tree.error();
  auto tuning = simreport::load_tuning(a.tuning);
  if (!tuning) return tuning.error();
  auto asset = assets::load_bout(a.assets);
  if (!asset) return asset.error();
  in.profiles[0] = std::move(red).value(), in.profiles[1] = std::move(blue).value();
  in.tree = std::move(tree).value();
  in.tuning = tuning.value();
  in.asset = std::move(asset).value();
  auto corners = corner_performers(in.asset, a.assets, a.performers, {&in.profiles[0], &in.profiles[1]});
  if (!corners) return corners.error();
  in.corners = corners.value();
  return {};
}

sim::BoutConfig bout_config(const SimArgs& a, const SimInputs& in) {
  sim::BoutConfig cfg;
  cfg.rules = in.tuning.rules;
  cfg.tuning = in.tuning.behaviour;
  cfg.rounds = a.rounds;
  cfg.ring.half_size = static_cast<float>(a.ring_m / 2);
  cfg.learn = a.learn;
  cfg.recover_punishment = !a.no_recover_punishment;
  cfg.keep_log = !a.log_out.empty();
  cfg.measure_motion = a.motion;
  cfg.foot_locking = !a.no_foot_lock;
  return cfg;
}

// What the bouts of this run (this shard) gave, accumulated as they finish: the records and the
// log go straight to their staged outputs, so nothing here grows with the bouts.
struct SimRun {
  std::optional<simreport::SummaryBuilder> summary;
  int done = 0;
  double seconds = 0;
  std::vector<std::pair<int, double>> resident;  // (bouts done, MiB) at 10%, 50% and 100%
  std::optional<sim::RealismData> realism;       // --realism: every bout's meter, merged
};

// The staged outputs of a run, written as the bouts finish (docs/reliability.md "Memory at scale").
struct SimOutputs {
  pipeline::OutputSet set;
  std::optional<size_t> json, log;
};

// Plays the bout to its end; with a meter, observing it before the first step and after each.
// --realism-frames: only until the meter has that many frames (a replay's span).
sim::BoutResult play(sim::Bout& bout, sim::RealismMeter* meter, int frames) {
  if (!meter) return bout.run();
  meter->observe(bout);
  while (!bout.finished() && (frames <= 0 || meter->frames() < frames)) {
    bout.step();
    meter->observe(bout);
  }
  return bout.result();
}

// The config of the report: the settings of the run (less the bouts' results).
json sim_config(const SimArgs& a, const sim::BoutConfig& cfg, const SimInputs& in, int shard_n) {
  json config = {{"assets", std::filesystem::path(a.assets).filename().string()}, {"red", in.profiles[0].name}, {"blue", in.profiles[1].name},
                 {"bouts", a.bouts}, {"rounds", a.rounds}, {"seed", a.seed}, {"learn", a.learn},
                 {"recoverPunishment", !a.no_recover_punishment}, {"dt", cfg.dt}, {"ringMetres", a.ring_m},
                 {"footLocking", cfg.foot_locking}};
  if (shard_n > 1) config["shard"] = a.shard;
  if (a.realism) config["realism"] = true;
  if (a.realism_frames > 0) config["realismFrames"] = a.realism_frames;
  if (in.asset.performers.size() > 1) config["performers"] = {{"red", in.corners[0]->id}, {"blue", in.corners[1]->id}};
  return config;
}

// Plays this shard's bouts (bout i with seed S + i); with --learn each starts from what the one
// before learned, so `in.profiles` ends with the learned adjustments. Each bout's record and log
// lines are appended to the staged outputs as it finishes, and added into the summary.
Status play_bouts(const SimArgs& a, int shard_k, int shard_n, sim::BoutConfig cfg, SimInputs& in, SimRun& run, SimOutputs& out) {
  const bool tty = !a.quiet && isatty(STDERR_FILENO) && a.bouts > 1;
  const auto t0 = std::chrono::steady_clock::now();
  const int mine = static_cast<int>(simreport::shard_bouts(a.bouts, shard_k, shard_n));  // bouts this run plays
  run.summary.emplace(static_cast<size_t>(mine));
  std::string log;
  for (int i = shard_k - 1; i < a.bouts; i += shard_n) {
    cfg.seed = a.seed + static_cast<std::uint64_t>(i);
    auto bout = sim::Bout::create(corner_sets(in.corners), in.profiles[0], in.profiles[1], in.tree, cfg);
    if (!bout) return Error::input(a.assets, 0, 0, bout.error().where.message);
    std::optional<sim::RealismMeter> meter;
    if (a.realism) meter.emplace(sim::RealismMeter::for_bout(bout.value(), {in.corners[0]->id, in.corners[1]->id}));
    const auto r = play(bout.value(), meter ? &*meter : nullptr, a.realism_frames);
    json record = simreport::bout_json(i, cfg.seed, r, a.learn, a.motion);
    // Statistics per performer where the asset has several (one performer: the records as before).
    if (in.asset.performers.size() > 1) simreport::tag_performers(record, {in.corners[0]->id, in.corners[1]->id});
    if (meter) {
      const auto data = meter->data();
      record["realism"] = simreport::realism_json(sim::realism_report(data));
      if (run.realism) run.realism->merge(data);
      else run.realism = data;
    }
    run.summary->add(record);
    if (out.json) {
      // A shard's records carry the meter's sums too, so `sim merge` recomputes summary.realism.
      if (meter && shard_n > 1) record["realismData"] = simreport::realism_data_json(meter->data());
      if (auto st = out.set.append(*out.json, simreport::report_record(record, run.done == 0)); !st) return st;
    }
    if (a.learn)  // the next bout starts from what this one learned
      for (int c = 0; c < 2; ++c) in.profiles[c].adjustments = r.adjustments[c];
    if (out.log) {
      log.clear();
      for (const auto& e : bout->log())
        log += simreport::event_json(e, i, *in.corners[e.boxer]->animation).dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
      if (auto st = out.set.append(*out.log, log); !st) return st;
    }
    ++run.done;
    for (int pct : {10, 50, 100})
      if (run.done == std::max(1, (mine * pct + 99) / 100) && (run.resident.empty() || run.resident.back().first != run.done))
        run.resident.push_back({run.done, resident_mib()});
    if (tty) std::fprintf(stderr, "\rsim: %d/%d bouts", run.done, mine);
  }
  if (tty) std::fprintf(stderr, "\n");
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {};
}

json sim_summary(const SimRun& run) {
  json s = run.summary->result();
  if (run.realism) s["realism"] = simreport::realism_json(sim::realism_report(*run.realism));
  return s;
}

// Every output or none: the report's tail, the learned profiles, then all renamed into place.
Status finish_sim_outputs(const SimArgs& a, const json& summary, const SimInputs& in, const SimRun& run, SimOutputs& out) {
  if (out.json)
    if (auto st = out.set.append(*out.json, simreport::report_tail(summary, run.done > 0)); !st) return st;
  if (!a.save_dir.empty())
    // Each corner's profile again, with the learned adjustments: lint checks it, --red/--blue load it.
    for (int c = 0; c < 2; ++c) {
      const auto path = (std::filesystem::path(a.save_dir) / (std::string(simreport::corner_name(c)) + ".xml")).string();
      if (auto st = out.set.add(path, pipeline::write_profile(simreport::with_learned_adjustments(in.sources[c], in.profiles[c]))); !st)
        return st;
    }
  return out.set.commit();
}

void print_sim_summary(const json& s, const sim::BoutConfig& cfg, const SimInputs& in, const SimRun& run) {
  const int done = run.done;
  std::printf("sim: %d bout%s (%s vs %s), %.2f s, %.1f ms per bout\n", done, done == 1 ? "" : "s", in.profiles[0].name.c_str(),
              in.profiles[1].name.c_str(), run.seconds, 1000 * run.seconds / std::max(done, 1));
  std::printf("  wins    red %d, blue %d, draws %d (KO %d, TKO %d, decision %d)\n", s["wins"]["red"].get<int>(), s["wins"]["blue"].get<int>(),
              s["wins"]["draw"].get<int>(), s["methods"]["ko"].get<int>(), s["methods"].value("tko", 0), s["methods"]["decision"].get<int>());
  if (done >= 10) {
    std::printf("  memory  peak RSS %.1f MiB; resident", peak_mib());
    for (const auto& [n, mib] : run.resident) std::printf(" %.1f MiB after %d bouts%s", mib, n, n == done ? "\n" : ",");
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
  // Two performers: the same figures per performer (whichever corner he fought in).
  if (s.contains("byPerformer"))
    for (const auto& [id, p] : s["byPerformer"].items()) {
      const auto& t = p["totals"];
      std::printf("  %-12s %d corners, %d wins: thrown %ld, landed head %ld, body %ld, hits taken %ld, knockdowns %ld\n", id.c_str(),
                  p["corners"].get<int>(), p["wins"].get<int>(), t["thrown"].get<long>(), t["landedHead"].get<long>(),
                  t["landedBody"].get<long>(), t["hitsTaken"].get<long>(), t["knockdowns"].get<long>());
    }
}

int run_sim(const SimArgs& a) {
  int shard_k = 1, shard_n = 1;
  if (auto st = check_sim_args(a, shard_k, shard_n); !st) return report(st.error());
  if (auto st = check_default_assets(a.assets); !st) return report(st.error());
  SimInputs in;
  if (auto st = load_sim_inputs(a, in); !st) return report(st.error());
  const auto cfg = bout_config(a, in);
  // The outputs are staged before the first bout and written as the bouts finish.
  SimOutputs out;
  if (!a.json_out.empty()) {
    auto j = out.set.open(a.json_out);
    if (!j) return report(j.error());
    out.json = j.value();
    if (auto st = out.set.append(*out.json, simreport::report_head(sim_config(a, cfg, in, shard_n))); !st) return report(st.error());
  }
  if (!a.log_out.empty()) {
    auto l = out.set.open(a.log_out);
    if (!l) return report(l.error());
    out.log = l.value();
  }
  SimRun run;
  if (auto st = play_bouts(a, shard_k, shard_n, cfg, in, run, out); !st) return report(st.error());
  const json summary = sim_summary(run);
  if (auto st = finish_sim_outputs(a, summary, in, run, out); !st) return report(st.error());
  if (!a.quiet) print_sim_summary(summary, cfg, in, run);
  if (!a.quiet && run.realism)
    std::fputs(simreport::realism_table(sim::realism_report(*run.realism), "realism: " + std::to_string(run.done) + " bout" +
                                                                               (run.done == 1 ? "" : "s")).c_str(), stdout);
  return kOk;
}

}  // namespace

void add_sim(CLI::App& app, int& exit) {
  auto args = std::make_shared<SimArgs>();
  auto* cmd = app.add_subcommand("sim", "Run headless bouts of two reactive boxers and report their statistics");
  cmd->add_option("--assets", args->assets, "bout asset from `ringside pack`")->capture_default_str();
  cmd->add_option("--red", args->red, "red corner's profile XML (linted first; default: the shipped boxer.xml)");
  cmd->add_option("--blue", args->blue, "blue corner's profile XML (linted first; default: the shipped puncher.xml)");
  cmd->add_option("--red-performer", args->performers[0], "the performer red plays (an id `ringside inspect BOUT.glb` lists; default: the profile's <performer>, else the asset's first)");
  cmd->add_option("--blue-performer", args->performers[1], "the performer blue plays (default: the profile's <performer>, else the asset's first)");
  cmd->add_option("--tree", args->tree, "intention tree XML (linted first; default: the shipped annotations/intention_tree.xml)");
  cmd->add_option("--tuning", args->tuning, "the behaviour's and the bout rules' numbers, XML (linted first; default: the shipped annotations/tuning.xml)");
  cmd->add_option("--bouts", args->bouts, "number of bouts (bout i uses seed S + i), at most 1,000,000 and 3,000,000 rounds in all")->capture_default_str();
  cmd->add_option("--rounds", args->rounds, "rounds per bout (3 minutes each, 1 minute rest), at most 15")->capture_default_str();
  cmd->add_option("--seed", args->seed, "first bout's seed")
      ->capture_default_str()
      // CLI11 reads "-5" into an unsigned seed as 2^64 - 5: a negative seed is refused as written.
      ->check(CLI::Validator([](std::string& v) { return v.find('-') == std::string::npos ? std::string() : "a seed is a whole number from 0, not " + v; },
                             "SEED"));
  cmd->add_option("--ring-m", args->ring_m, "side of the square ring inside the ropes, metres")->capture_default_str();
  cmd->add_flag("--learn", args->learn, "learn adjustments; each bout starts from the previous bout's (sequential)");
  cmd->add_flag("--no-recover-punishment", args->no_recover_punishment, "do not punish recovering while not tired (paper 3)");
  auto* save_opt = cmd->add_option("--save-adjustments", args->save_dir, "folder for red.xml and blue.xml: the profiles with the learned adjustments");
  auto* json_opt = cmd->add_option("--json", args->json_out, "write per-bout and overall results as JSON");
  auto* log_opt = cmd->add_option("--log", args->log_out, "write every event (time, boxer, intention, action, punch outcome) as JSON lines");
  cmd->add_flag("--motion", args->motion, "measure foot sliding, jitter and transition pops (docs/clean.md)");
  cmd->add_flag("--no-foot-lock", args->no_foot_lock, "turn the runtime foot locking off");
  cmd->add_flag("--realism", args->realism, "measure how the bout reads as boxing: spacing, interpenetration, landed gloves, ropes, feet, pops, facing, CompuBox (docs/realism.md)");
  auto* shard_opt = cmd->add_option("--shard", args->shard, "run the K-th of N deterministic slices of the batch (bouts i with i mod N = K-1)");
  cmd->add_option("--realism-frames", args->realism_frames, "with --realism: end each bout after this many frames (30 per second), "
                  "the span `ringside bout --frames N --export` records, to compare with its replay");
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
  merge->callback([args, &exit] {
    if (args->merge_output.empty()) exit = report(Error::usage("-o names no file: give the merged JSON's path"));
    else exit = run_merge(*args);
  });
  cmd->callback([args, merge, json_opt, log_opt, save_opt, shard_opt, &exit] {
    if (merge->parsed()) return;
    args->json_given = json_opt->count() > 0, args->log_given = log_opt->count() > 0;
    args->save_given = save_opt->count() > 0, args->shard_given = shard_opt->count() > 0;
    exit = run_sim(*args);
  });
}

}  // namespace ringside::cli
