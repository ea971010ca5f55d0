// ringside segment TAKE.glb --repertoire R.xml -o clips.glb
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "cli.hpp"
#include "ringside/motion/clean.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/motion/features.hpp"
#include "ringside/motion/suggest.hpp"
#include "ringside/mocap/take_gltf.hpp"

namespace ringside::cli {

namespace {

struct SegmentArgs {
  std::string input, repertoire, output, manifest = "assets_raw/takes.xml", weigh;
  bool json = false, suggest = false;
};

// --suggest: a draft repertoire from the take's motion features.
int run_suggest(const SegmentArgs& a) {
  using namespace ringside::pipeline;
  auto take = read_take_gltf(a.input);
  if (!take) return report(take.error());
  auto manifest = load_manifest(a.manifest);
  if (!manifest) return report(manifest.error());
  const ManifestTake* mt = manifest_take_of(take.value(), manifest.value());
  if (!mt) return report(Error::input(a.input, 0, 0, "its source is not in the manifest " + a.manifest));
  const std::string take_id = mt->id;
  auto body = find_body(take.value());
  if (!body) {
    Error e = body.error();
    e.where.path = a.input;
    return report(e);
  }
  Features f = compute_features(take.value(), body.value());
  SuggestReport sr;
  auto clips = suggest_clips(take.value(), body.value(), f, take_id, &sr);
  // Repertoire times are the source take's: a cleaned take starts where clean trimmed it.
  if (const double offset = trim_offset(take.value()); offset > 0) {
    auto shift = [offset](ClipTime& t) { t.value = std::round((t.value + offset) * 100) / 100; };
    for (auto& c : clips) {
      shift(c.start);
      shift(c.end);
      for (auto& e : c.events) shift(e.time);
    }
  }
  // The draft's manifest path is written relative to the draft's folder.
  namespace fs = std::filesystem;
  std::string rel = fs::relative(fs::absolute(a.manifest), fs::absolute(fs::path(a.output)).parent_path()).string();
  std::string xml = repertoire_xml(clips, rel, true,
                                   "Draft from ringside segment --suggest on " + a.input + " (take " + take_id + "); lead hand " +
                                       (sr.lead_hand == 0 ? "left" : "right") + "; punches go out " +
                                       std::to_string(static_cast<int>(std::lround(sr.stance_offset))) +
                                       " deg from the hips' forward (steps are named in that frame). Review every clip before use.");
  if (auto st = write_file_atomic(a.output, xml); !st) return report(st.error());
  std::map<std::string, int> kinds;
  for (const auto& c : clips) kinds[c.action]++;
  std::printf("wrote %s: %zu suggested clips of take '%s' (lead hand %s, punches %+.0f deg from the hips' forward, "
              "T-pose skipped until %.2f s)\n", a.output.c_str(), clips.size(), take_id.c_str(),
              sr.lead_hand == 0 ? "left" : "right", sr.stance_offset, sr.calibration_end);
  for (const auto& [k, n] : kinds) std::printf("  %-18s %d\n", k.c_str(), n);
  return kOk;
}

// --weigh R.xml: recompute every measured attribute weight of R's clips of this take.
int run_weigh(const SegmentArgs& a) {
  using namespace ringside::pipeline;
  auto take = read_take_gltf(a.input);
  if (!take) return report(take.error());
  auto text = read_file(a.weigh);
  if (!text) return report(text.error());
  auto doc = XmlDocument::parse(std::move(text).value(), a.weigh);
  std::vector<Diagnostic> findings = doc.parse_findings();
  if (findings.empty()) doc.validate(schema_for("repertoire"), "repertoire.xsd", findings);
  if (!findings.empty()) {
    for (const auto& d : findings) report(d);
    return kBadInput;
  }
  Repertoire rep = read_repertoire(doc);
  // Only the clips of this take are weighed (a repertoire may hold several takes: weigh it once per
  // take); the others are written back as they are.
  auto manifest = load_manifest(rep.manifest_path());
  if (!manifest) return report(manifest.error());
  const ManifestTake* mt = manifest_take_of(take.value(), manifest.value());
  if (!mt) return report(Error::input(a.input, 0, 0, "its source is not in the manifest " + rep.manifest_path()));
  auto body = find_body(take.value());
  if (!body) return report(body.error());
  Features f = compute_features(take.value(), body.value());
  int weighed = 0;
  for (auto& c : rep.clips) {
    if (c.derived || c.take != mt->id) continue;
    MoveContext ctx;
    const double offset = trim_offset(take.value());  // a cleaned take starts where it was trimmed
    const double start = c.start.seconds(take->frame_rate) - offset, end = c.end.seconds(take->frame_rate) - offset;
    if (c.action == "jab" || c.action == "cross" || c.action == "hook" || c.action == "uppercut")
      ctx.striking_hand = striking_hand(f, start, end);
    std::vector<ClipAttribute> kept;
    for (const auto& x : c.attributes)
      if (x.source.rfind("judgement", 0) == 0) kept.push_back(x);
    for (auto& m : measure_attributes(f, body.value(), start, end, c.action, ctx)) {
      bool judged = false;
      for (const auto& k : kept) judged = judged || k.name == m.name;
      if (!judged) kept.push_back(m);
    }
    c.attributes = kept;
    ++weighed;
  }
  std::string description;
  for (auto* d : xml_children(doc.root(), "description")) description = xml_text(d);
  const bool draft = xml_attr(doc.root(), "draft") == "true";
  if (auto st = write_file_atomic(a.output, repertoire_xml(rep.clips, rep.manifest, draft, description)); !st)
    return report(st.error());
  std::printf("wrote %s: measured the attributes of %d clips of take '%s'\n", a.output.c_str(), weighed, mt->id.c_str());
  return kOk;
}

int run_segment(const SegmentArgs& a) {
  // (--weigh R.xml -o R.xml rewrites the repertoire in place on purpose; the take is never the output.)
  // Every input but --weigh's (rewritten in place on purpose) against -o, before any work.
  const std::vector<std::string> outputs = {a.output}, inputs = {a.input, a.repertoire, a.suggest ? a.manifest : std::string()};
  // -o is required: "" is a usage error (check_outputs skips an empty, optional one).
  if (a.output.empty()) return report(Error::usage("the output path is empty (-o \"\"); name a file to write"));
  if (auto st = pipeline::check_outputs(outputs, inputs); !st) return report(st.error());
  using namespace ringside::pipeline;
  if (a.suggest) return run_suggest(a);
  if (!a.weigh.empty()) return run_weigh(a);
  if (a.repertoire.empty()) return report(Error::usage("segment needs --repertoire R.xml, --suggest or --weigh R.xml"));
  // Lint first: a repertoire with errors is not cut. (Coverage is pack's concern.)
  LintOptions lo;
  lo.check_coverage = false;
  auto lint = lint_file(a.repertoire, lo);
  if (!lint) return report(lint.error());
  for (const auto& f : lint->findings) report(f.where);
  if (lint->kind != "repertoire")
    return report(Error::input(a.repertoire, 0, 0, "is not a repertoire (root element <" + lint->kind + ">)"));
  if (lint->errors() > 0) {
    std::fprintf(stderr, "segment: %s has %d lint errors; nothing written\n", a.repertoire.c_str(), lint->errors());
    return kBadInput;
  }
  auto text = read_file(a.repertoire);
  if (!text) return report(text.error());
  auto doc = XmlDocument::parse(std::move(text).value(), a.repertoire);
  Repertoire rep = read_repertoire(doc);
  auto manifest = load_manifest(rep.manifest_path());
  if (!manifest) return report(manifest.error());
  auto take = read_take_gltf(a.input);
  if (!take) return report(take.error());
  SegmentReport sr;
  auto clips = segment_take(take.value(), rep, manifest.value(), &sr);
  if (!clips) {
    Error e = clips.error();
    if (e.where.path.empty()) e.where.path = a.input;
    return report(e);
  }
  for (const auto& w : sr.warnings) report(w);
  if (clips->animations.empty())
    return report(Error::input(a.repertoire, 0, 0, "has no clips of take '" + sr.take_id + "'"));
  if (auto st = write_take_glb(clips.value(), a.output); !st) return report(st.error());
  if (a.json) {
    nlohmann::json j = {{"output", a.output}, {"take", sr.take_id}, {"captured", sr.captured}, {"derived", sr.derived}};
    nlohmann::json list = nlohmann::json::array();
    for (const auto& an : clips->animations) list.push_back(an.extras["ringside"]);
    j["clips"] = list;
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    std::printf("wrote %s: %d clips of take '%s' (%d captured, %d derived)\n", a.output.c_str(),
                sr.captured + sr.derived, sr.take_id.c_str(), sr.captured, sr.derived);
    for (const auto& an : clips->animations) {
      const auto& m = an.extras["ringside"]["rootMotion"];
      std::printf("  %-24s %-16s %6.2f s  travel %+.2f %+.2f m  turn %+6.1f deg\n", an.name.c_str(),
                  an.extras["ringside"]["action"].get<std::string>().c_str(), m["duration"].get<double>(),
                  m["dx"].get<double>(), m["dz"].get<double>(), m["turnDegrees"].get<double>());
    }
  }
  return kOk;
}

}  // namespace

void add_segment(CLI::App& app, int& exit) {
  auto args = std::make_shared<SegmentArgs>();
  auto* cmd = app.add_subcommand("segment", "Cut a take into the clips of a repertoire (root motion relative to each clip's start)");
  cmd->add_option("input", args->input, "take.glb (from ringside ingest)")->required();
  auto* rep = cmd->add_option("--repertoire", args->repertoire, "repertoire XML (linted first)");
  cmd->add_flag("--suggest", args->suggest, "instead, propose cuts, moves, events and weights as a draft repertoire XML")
      ->excludes(rep);
  cmd->add_option("--weigh", args->weigh, "instead, rewrite R.xml's measured attribute weights (docs/annotations.md) to -o")
      ->excludes(rep);
  cmd->add_option("--manifest", args->manifest, "with --suggest: the take manifest")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "clips.glb (or, with --suggest, draft.xml) to write")->required();
  cmd->add_flag("--json", args->json, "print the clips' action, attributes, events and root motion as JSON");
  cmd->footer("Exit codes: 0 ok, 1 bad input (including lint errors), 2 bad usage, 3 I/O failure.\n"
              "Example: ringside segment build/assets/take.glb --repertoire annotations/repertoire.xml -o build/assets/clips.glb");
  cmd->callback([args, &exit] { exit = run_segment(*args); });
}

}  // namespace ringside::cli
