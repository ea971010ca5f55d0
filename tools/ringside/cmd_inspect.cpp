// ringside inspect FILE [--json]
#include <cstdio>

#include "cli.hpp"
#include "ringside/pack/inspect.hpp"

namespace ringside::cli {

namespace {

struct InspectArgs {
  std::vector<std::string> inputs;
  std::string up = "auto", units = "auto";
  double rate = pipeline::kDefaultAmcRate;
  bool json = false, no_motion = false;
};

int run_inspect(const InspectArgs& a) {
  using namespace ringside::pipeline;
  InspectOptions opt;
  opt.motion = !a.no_motion;
  auto up = parse_up(a.up);
  if (!up) return report(up.error());
  auto units = parse_units(a.units);
  if (!units) return report(units.error());
  opt.bvh.up = up.value();
  opt.bvh.units = units.value();
  opt.amc_rate = a.rate;
  auto s = inspect_files(a.inputs, opt);
  if (!s) return report(s.error());
  for (const auto& w : s->ingest.warnings) report(w);
  if (a.json) std::printf("%s\n", to_json(s.value()).dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  else std::fputs(to_text(s.value()).c_str(), stdout);
  return kOk;
}

}  // namespace

void add_inspect(CLI::App& app, int& exit) {
  auto args = std::make_shared<InspectArgs>();
  auto* cmd = app.add_subcommand("inspect", "Summarise a .bvh take, an ASF/AMC pair or a .glb/.gltf asset");
  cmd->add_option("file", args->inputs, "file to summarise, or an ASF skeleton and its AMC motion")->required()->expected(1, 2);
  cmd->add_option("--rate", args->rate, "AMC only: frame rate in Hz (AMC files do not store one)")
      ->check(CLI::Range(0.1, 100000.0))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print the summary as JSON");
  cmd->add_flag("--no-motion", args->no_motion, "skip the jitter and foot-sliding measurements (docs/clean.md)");
  cmd->add_option("--up", args->up, "BVH, ASF/AMC only: the file's up axis (auto|x|y|z|-x|-y|-z)")->capture_default_str();
  cmd->add_option("--units", args->units, "BVH, ASF/AMC only: file units (auto|m|cm|mm|in|ft|cmu|<metres per unit>)")
      ->capture_default_str();
  cmd->footer("Example: ringside inspect build/take.glb --json\n"
              "Example: ringside inspect assets_raw/cmu/13.asf assets_raw/cmu/13_17.amc");
  cmd->callback([args, &exit] { exit = run_inspect(*args); });
}

}  // namespace ringside::cli
