// ringside sheet TAKE.glb -o sheet.png [--from S] [--to S] [--step S] [--columns N]
#include <algorithm>
#include <cstdio>

#include "cli.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/pictures/contact_sheet.hpp"
#include "ringside/mocap/take_gltf.hpp"

namespace ringside::cli {

namespace {

struct SheetArgs {
  std::string input, output;
  std::vector<std::string> animations;
  double from = 0, to = -1, step = 0.25;
  int columns = 8, height = 120;
};

int run_sheet(const SheetArgs& a) {
  if (auto st = pipeline::check_output(a.output, {a.input}); !st) return report(st.error());
  using namespace ringside::pipeline;
  auto take = read_take_gltf(a.input);
  if (!take) return report(take.error());
  if (take->animations.empty()) return report(Error::input(a.input, 0, 0, "has no animation to draw"));
  if (!(a.step > 0)) return report(Error::usage("--step must be positive"));
  std::vector<SheetRow> rows;
  for (size_t i = 0; i < take->animations.size(); ++i) {
    const auto& anim = take->animations[i];
    if (!a.animations.empty() && std::find(a.animations.begin(), a.animations.end(), anim.name) == a.animations.end())
      continue;
    const double to = a.to >= 0 ? std::min(a.to, anim.duration()) : anim.duration();
    auto r = rows_over_time(a.from, to, a.step, a.columns, static_cast<int>(i));
    if (take->animations.size() > 1)
      for (auto& row : r) row.title = anim.name + "  " + row.title;
    rows.insert(rows.end(), r.begin(), r.end());
  }
  if (rows.empty()) return report(Error::usage("none of the animations asked for is in " + a.input));
  SheetOptions opt;
  opt.cell_height = a.height;
  Image img = render_contact_sheet(take.value(), rows, opt);
  if (auto st = img.write_png(a.output); !st) return report(st.error());
  std::printf("wrote %s: %zu rows, %dx%d px\n", a.output.c_str(), rows.size(), img.width(), img.height());
  return kOk;
}

}  // namespace

void add_sheet(CLI::App& app, int& exit) {
  auto args = std::make_shared<SheetArgs>();
  auto* cmd = app.add_subcommand("sheet", "Draw a stick-figure contact sheet (front, side, top views) of a take or clips");
  cmd->add_option("input", args->input, "take.glb or clips.glb")->required();
  cmd->add_option("-o,--output", args->output, "PNG to write")->required();
  cmd->add_option("--animation", args->animations, "only these animations, by name (repeatable; default: all)")
      ->delimiter(',');
  cmd->add_option("--from", args->from, "first time drawn, seconds")->capture_default_str();
  cmd->add_option("--to", args->to, "last time drawn, seconds (default: the end)");
  cmd->add_option("--step", args->step, "seconds between drawings")->capture_default_str();
  cmd->add_option("--columns", args->columns, "drawings per row")->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--height", args->height, "pixels per drawing")->check(CLI::Range(40, 1000))->capture_default_str();
  cmd->footer("Left limbs blue, right limbs red; the grid is the world floor every 0.5 m.\n"
              "Example: ringside sheet build/assets/take.glb --from 10 --to 14 --step 0.1 -o build/sheet.png");
  cmd->callback([args, &exit] { exit = run_sheet(*args); });
}

}  // namespace ringside::cli
