// ringside segment TAKE.glb --repertoire R.xml -o clips.glb
#include <cstdio>

#include "cli.hpp"
#include "ringside/pipeline/annotations.hpp"
#include "ringside/pipeline/file_io.hpp"
#include "ringside/pipeline/lint.hpp"
#include "ringside/pipeline/segment.hpp"
#include "ringside/pipeline/take_gltf.hpp"

namespace ringside::cli {

namespace {

struct SegmentArgs {
  std::string input, repertoire, output;
  bool json = false;
};

int run_segment(const SegmentArgs& a) {
  using namespace ringside::pipeline;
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
  if (clips->animations.empty())
    return report(Error::input(a.repertoire, 0, 0, "has no clips of take '" + sr.take_id + "'"));
  if (auto st = write_take_glb(clips.value(), a.output); !st) return report(st.error());
  if (a.json) {
    nlohmann::json j = {{"output", a.output}, {"take", sr.take_id}, {"captured", sr.captured}, {"derived", sr.derived}};
    nlohmann::json list = nlohmann::json::array();
    for (const auto& an : clips->animations) list.push_back(an.extras["ringside"]);
    j["clips"] = list;
    std::printf("%s\n", j.dump(2).c_str());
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
  cmd->add_option("--repertoire", args->repertoire, "repertoire XML (linted first)")->required();
  cmd->add_option("-o,--output", args->output, "clips.glb to write: one animation per clip")->required();
  cmd->add_flag("--json", args->json, "print the clips' action, attributes, events and root motion as JSON");
  cmd->footer("Exit codes: 0 ok, 1 bad input (including lint errors), 2 bad usage, 3 I/O failure.\n"
              "Example: ringside segment build/assets/take.glb --repertoire annotations/repertoire.xml -o build/assets/clips.glb");
  cmd->callback([args, &exit] { exit = run_segment(*args); });
}

}  // namespace ringside::cli
