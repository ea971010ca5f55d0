// ringside plot TAKE.glb -o features.png [--from S] [--to S] [--pps N]
#include <cstdio>

#include "cli.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/motion/features.hpp"
#include "ringside/infra/format.hpp"
#include "ringside/mocap/take_gltf.hpp"

namespace ringside::cli {

namespace {

struct PlotArgs {
  std::string input, output;
  double from = 0, to = -1;
  int pps = 100, animation = 0;
};

int run_plot(const PlotArgs& a) {
  if (auto st = pipeline::check_output(a.output, {a.input}); !st) return report(st.error());
  using namespace ringside::pipeline;
  auto take = read_take_gltf(a.input);
  if (!take) return report(take.error());
  if (a.animation < 0 || a.animation >= static_cast<int>(take->animations.size()))
    return report(Error::usage("--animation: " + a.input + " has " + std::to_string(take->animations.size()) + " animations"));
  auto body = find_body(take.value());
  if (!body) {
    Error e = body.error();
    e.where.path = a.input;
    return report(e);
  }
  Features f = compute_features(take.value(), body.value(), a.animation);
  const double end = f.time.empty() ? 0 : f.time.back();
  const double to = a.to >= 0 ? a.to : end;
  if (a.to > end + 1e-6)
    return report(Error::usage("--to " + format_number(a.to, "%g") + " is past the end of the take (" + format_number(end, "%.3f") + " s)"));
  if (!(a.from >= 0 && a.from < to))
    return report(Error::usage("--from " + format_number(a.from, "%g") + " must be at least 0 and before --to (" + format_number(to, "%.3f") + " s)"));
  if ((to - a.from) * a.pps > 65535)
    return report(Error::usage("the plot would be " + format_number((to - a.from) * a.pps, "%.0f") +
                               " px wide (the limit is 65535): lower --pps or narrow --from/--to"));
  Image img = plot_features(f, a.from, to, a.pps);
  if (auto st = img.write_png(a.output); !st) return report(st.error());
  std::printf("wrote %s: %.2f-%.2f s, %dx%d px\n", a.output.c_str(), a.from, to, img.width(), img.height());
  return kOk;
}

}  // namespace

void add_plot(CLI::App& app, int& exit) {
  auto args = std::make_shared<PlotArgs>();
  auto* cmd = app.add_subcommand("plot", "Plot a take's motion features (fist speed, arm extension, feet, root) over time");
  cmd->add_option("input", args->input, "take.glb")->required();
  cmd->add_option("-o,--output", args->output, "PNG to write")->required();
  cmd->add_option("--from", args->from, "start, seconds")->capture_default_str();
  cmd->add_option("--to", args->to, "end, seconds (default: the end)");
  cmd->add_option("--pps", args->pps, "pixels per second")->check(CLI::Range(10, 2000))->capture_default_str();
  cmd->add_option("--animation", args->animation, "animation index")->capture_default_str();
  cmd->footer("Example: ringside plot build/assets/take.glb --from 0 --to 15 -o build/features.png");
  cmd->callback([args, &exit] { exit = run_plot(*args); });
}

}  // namespace ringside::cli
