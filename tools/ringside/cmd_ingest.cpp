// ringside ingest IN.bvh -o take.glb [--up ...] [--units ...] [--name ...]
// ringside ingest SKELETON.asf MOTION.amc -o take.glb [--rate 120] [...]
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/infra/glb_builder.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/pack/inspect.hpp"
#include "ringside/mocap/take_files.hpp"
#include "ringside/mocap/take_gltf.hpp"

namespace ringside::cli {

namespace {

struct IngestArgs {
  std::vector<std::string> inputs;
  std::string input, output, up = "auto", units = "auto", facing = "auto", name;
  double rate = pipeline::kDefaultAmcRate;
  bool json = false, quiet = false, strict = false, timing = false;
};

int run_ingest(IngestArgs a) {
  if (a.inputs.size() > 2) return report(Error::usage("expected a BVH file, or an ASF skeleton and its AMC motion"));
  const std::string_view second = a.inputs.size() > 1 ? std::string_view(a.inputs[1]) : std::string_view();
  if (auto st = pipeline::check_output(a.output, {a.inputs[0], second}); !st) return report(st.error());
  a.input = a.inputs[0];
  using namespace ringside::pipeline;
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  std::string timings;
  const auto ms = [](double v) { return std::to_string(v).substr(0, 5) + " ms"; };
  auto lap = [&](const char* stage) {
    auto t = Clock::now();
    if (a.timing && stage) timings += std::string(timings.empty() ? "" : ", ") + stage + " " +
                                      ms(std::chrono::duration<double, std::milli>(t - t0).count());
    t0 = t;
  };
  auto up = parse_up(a.up);
  if (!up) return report(up.error());
  auto units = parse_units(a.units);
  if (!units) return report(units.error());
  IngestOptions opt;
  opt.up = up.value();
  opt.units = units.value();
  opt.auto_facing = a.facing == "auto";
  opt.name = a.name;
  IngestReport rep;
  // The whole conversion (one file that is not ASF or AMC goes to the BVH reader, whose errors say
  // what is wrong in it): the entry point ringside_bench_ingest measures.
  TakeFileOptions to;
  to.ingest = opt;
  to.amc_rate = a.rate;
  to.strict = a.strict;
  to.unknown_as_bvh = true;
  IngestStageTimes stages;
  to.times = &stages;
  auto take = ingest_take_files(a.inputs, to, &rep);
  if (!take) return report(take.error());
  const int frame_count = take->extras["ringside"]["source"].value("frames", 0);
  lap(nullptr);
  if (a.timing)
    timings = "parse " + ms(stages.parse) + ", hash " + ms(stages.hash) + ", convert " + ms(stages.convert);
  for (const auto& w : rep.warnings) report(w);

  // Non-finite after unit conversion (or anywhere): refused, naming the input and the channel.
  if (auto st = check_finite(take.value(), a.inputs[0]); !st) return report(st.error());
  // Checked: write_take_glb would check every value again.
  GlbBuilder glb;
  add_take(glb, take.value());
  if (auto st = glb.write(a.output); !st) return report(st.error());
  lap("write");
  const auto glb_bytes = std::filesystem::file_size(a.output);
  if (a.timing) std::fprintf(stderr, "timing: %s\n", timings.c_str());

  const auto& anim = take->animations[0];
  if (a.json) {
    nlohmann::json j = take->extras["ringside"];
    j["output"] = {{"path", a.output}, {"bytes", glb_bytes}};
    j["joints"] = take->joint_count();
    j["tracks"] = anim.tracks.size();
    j["warnings"] = nlohmann::json::array();
    for (const auto& w : rep.warnings) j["warnings"].push_back(w.format());
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else if (!a.quiet) {
    std::printf("%s: up %s (%s: %s)\n", a.input.c_str(), to_string(rep.up), rep.up_detected ? "detected" : "given",
                rep.up_evidence.c_str());
    std::printf("%s: units %s = %g m (%s: %s)\n", a.input.c_str(), rep.unit_name.c_str(), rep.metres_per_unit,
                rep.units_detected ? "detected" : "given", rep.units_evidence.c_str());
    std::printf("%s: facing: %s\n", a.input.c_str(), rep.facing_evidence.c_str());
    std::printf("%s: motion root '%s': %s\n", a.input.c_str(), take->nodes[take->root()].name.c_str(),
                rep.motion_root_evidence.c_str());
    for (const auto& k : rep.kept_translations)
      std::printf("%s: joint '%s' keeps a translation track (%.1f mm from its OFFSET at most)\n", a.input.c_str(),
                  k.joint.c_str(), k.max_from_offset_m * 1000);
    std::printf("wrote %s: %d joints, %d frames at %g Hz (%.3f s), %zu tracks, height %.3f m, %zu bytes\n",
                a.output.c_str(), take->joint_count(), frame_count, take->frame_rate, anim.duration(),
                anim.tracks.size(), rep.standing_height_m, glb_bytes);
  }
  return kOk;
}

}  // namespace

void add_ingest(CLI::App& app, int& exit) {
  auto args = std::make_shared<IngestArgs>();
  auto* cmd = app.add_subcommand("ingest", "Convert a BVH take, or an ASF skeleton and its AMC motion, to a Y-up, metre-scaled glTF take (take.glb)");
  cmd->add_option("input", args->inputs, "BVH file, or ASF skeleton and AMC motion (either order; told apart by content)")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--rate", args->rate, "AMC frame rate in Hz (AMC files do not store one)")
      ->check(CLI::Range(0.1, 100000.0))
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "glTF binary to write (written atomically)")->required();
  cmd->add_option("--up", args->up, "the file's up axis: auto|x|y|z|-x|-y|-z")->capture_default_str();
  cmd->add_option("--units", args->units, "file units: auto|m|cm|mm|in|ft|cmu|<metres per unit>")->capture_default_str();
  cmd->add_option("--facing", args->facing, "auto: turn the rest pose to face +Z by quarter turns; keep: leave it")
      ->check(CLI::IsMember({"auto", "keep"}))
      ->capture_default_str();
  cmd->add_option("--name", args->name, "animation name (default: the input's file stem)");
  cmd->add_flag("--strict", args->strict, "reject motion lines beyond the declared frame count");
  cmd->add_flag("--json", args->json, "print the conversion report as JSON");
  cmd->add_flag("--timing", args->timing, "print the time each stage took to stderr");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but warnings and errors");
  cmd->footer("Exit codes: 0 ok, 1 bad input data, 2 bad usage, 3 I/O failure.\n"
              "Example: ringside ingest /usr/share/assimp/models/BVH/Boxing_Toes.bvh -o build/take.glb\n"
              "Example: ringside ingest assets_raw/cmu/13.asf assets_raw/cmu/13_17.amc -o build/13_17.glb");
  cmd->callback([args, &exit] { exit = run_ingest(*args); });
}

}  // namespace ringside::cli
