// ringside retarget SOURCE.glb TARGET_SKELETON.glb -o out.glb [--clip NAME ...] [--json]: the clips of
// one performer played on another's skeleton (docs/retarget.md).
#include <algorithm>
#include <cstdio>

#include "cli.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/retarget/retarget.hpp"

namespace ringside::cli {

namespace {

struct RetargetArgs {
  std::string source, target, output;
  std::vector<std::string> clips;
  bool json = false, no_lock_feet = false, no_impact = false;
};

Error at(Error e, const std::string& path) {
  if (e.where.path.empty()) e.where.path = path;
  return e;
}

nlohmann::json metrics_json(const pipeline::RetargetClipMetrics& m) {
  return {{"clip", m.clip},
          {"legScale", m.leg_scale},
          {"contacts", m.contacts},
          {"maxFootSlideM", m.max_foot_slide_m},
          {"sourceFootSlideM", m.source_foot_slide_m},
          {"impacts", m.impacts},
          {"glovePathError", m.glove_path_error},
          {"kneeFlips", m.knee_flips},
          {"elbowFlips", m.elbow_flips}};
}

void print_text(const pipeline::RetargetReport& r, const RetargetArgs& a) {
  std::printf("mapping %zu joints (%zu source joints dropped, %zu target joints at rest)\n", r.mapped.size(), r.dropped.size(),
              r.unmapped.size());
  for (const auto& m : r.mapped) std::printf("  %-18s -> %-18s %s\n", m.source.c_str(), m.target.c_str(), m.role.c_str());
  auto list = [](const char* what, const std::vector<std::string>& v) {
    if (v.empty()) return;
    std::printf("%s", what);
    for (const auto& s : v) std::printf(" %s", s.c_str());
    std::printf("\n");
  };
  list("dropped", r.dropped);
  list("at rest", r.unmapped);
  std::printf("%-20s %7s %8s %10s %10s %7s %7s %5s %6s\n", "clip", "legs", "contacts", "slide mm", "source mm", "impacts",
              "glove %", "knee", "elbow");
  for (const auto& m : r.clips)
    std::printf("%-20s %6.3fx %8d %10.2f %10.2f %7d %7.2f %5d %6d\n", m.clip.c_str(), m.leg_scale, m.contacts, m.max_foot_slide_m * 1000,
                m.source_foot_slide_m * 1000, m.impacts, m.glove_path_error * 100, m.knee_flips, m.elbow_flips);
  std::printf("wrote %s: %zu clips over the skeleton of %s\n", a.output.c_str(), r.clips.size(), a.target.c_str());
}

int run_retarget(const RetargetArgs& a) {
  using namespace ringside::pipeline;
  if (auto st = check_output(a.output, {a.source, a.target}); !st) return report(st.error());
  auto src = read_take_gltf(a.source);
  if (!src) return report(src.error());
  auto tgt = read_take_gltf(a.target);
  if (!tgt) return report(tgt.error());
  if (src->animations.empty()) return report(Error::input(a.source, 0, 0, "has no animation to retarget"));
  for (const auto& name : a.clips) {
    bool found = false;
    for (const auto& c : src->animations) found = found || c.name == name;
    if (!found) return report(Error::input(a.source, 0, 0, "has no clip named '" + name + "'"));
  }
  if (auto mapping = retarget_mapping(src.value(), tgt.value()); !mapping)
    return report(at(mapping.error(), mapping.error().where.message.rfind("the source", 0) == 0 ? a.source : a.target));
  RetargetOptions options;
  options.lock_feet = !a.no_lock_feet;
  options.keep_impact = !a.no_impact;
  Take out{tgt->nodes, {}, src->frame_rate, src->extras.is_object() ? src->extras : nlohmann::json::object(), tgt->motion_root};
  RetargetReport rep;
  for (const auto& clip : src->animations) {
    if (!a.clips.empty() && std::find(a.clips.begin(), a.clips.end(), clip.name) == a.clips.end()) continue;
    auto r = retarget_clip(src.value(), clip, tgt.value(), options, &rep);
    if (!r) return report(at(r.error(), a.source));
    out.animations.push_back(std::move(r).value());
  }
  if (!out.extras.contains("ringside") || !out.extras["ringside"].is_object()) out.extras["ringside"] = nlohmann::json::object();
  out.extras["ringside"]["retargeted"] = {{"source", a.source}, {"skeleton", a.target}, {"lockFeet", options.lock_feet},
                                          {"keepImpact", options.keep_impact}};
  if (auto st = write_take_glb(out, a.output); !st) return report(st.error());
  if (a.json) {
    nlohmann::json j = {{"source", a.source}, {"target", a.target}, {"output", a.output},
                        {"mapped", nlohmann::json::array()}, {"dropped", rep.dropped}, {"unmapped", rep.unmapped},
                        {"clips", nlohmann::json::array()}};
    for (const auto& m : rep.mapped) j["mapped"].push_back({{"source", m.source}, {"target", m.target}, {"role", m.role}});
    for (const auto& m : rep.clips) j["clips"].push_back(metrics_json(m));
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    print_text(rep, a);
  }
  return kOk;
}

}  // namespace

void add_retarget(CLI::App& app, int& exit) {
  auto args = std::make_shared<RetargetArgs>();
  auto* cmd = app.add_subcommand("retarget", "Play the clips of one performer on another performer's skeleton");
  cmd->add_option("source", args->source, "take or clips glTF whose animations to retarget (ingest, segment)")->required();
  cmd->add_option("target", args->target, "any glTF whose skeleton to play them on (a take)")->required();
  cmd->add_option("-o,--output", args->output, "glTF binary to write: the retargeted clips over the target's skeleton (atomically)")->required();
  cmd->add_option("--clip", args->clips, "retarget only this clip (repeatable; default: every animation)");
  cmd->add_flag("--no-lock-feet", args->no_lock_feet, "do not pin planted feet by leg IK");
  cmd->add_flag("--no-impact", args->no_impact, "do not bring the glove to the source's impact point by arm IK");
  cmd->add_flag("--json", args->json, "print the mapping and the per-clip metrics as JSON");
  cmd->footer("Method and metrics: docs/retarget.md. Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 I/O failure.\n"
              "Example: ringside retarget build/assets/clips.glb build/cmu_take.glb -o build/clips_on_cmu.glb --clip jab_01");
  cmd->callback([args, &exit] { exit = run_retarget(*args); });
}

}  // namespace ringside::cli
