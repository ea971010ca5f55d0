// ringside bout [--assets bout.glb] [--red P.xml] [--blue P.xml] [--tree T.xml] [--tuning T.xml] [--headless --frames N --out DIR] [--size WxH] [--seed S]
// The bout viewer: a window with the HUD and keyboard control, or headless frames (EGL on Mesa)
// when asked or when there is no display (docs/viewer.md).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <tuple>

#include "cli.hpp"
#include "cli_main.hpp"
#include "corners.hpp"
#include "defaults.hpp"
#include "exr_frame.hpp"
#include "ffmpeg.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "ringside/annotations/annotations.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/pictures/raster.hpp"
#include "ringside/pack/replay.hpp"
#include "ringside/annotations/xml.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/sim/realism.hpp"
#include "ringside/simreport/profiles.hpp"
#include "ringside/simreport/realism.hpp"
#include "ringside/viewer/broadcast_camera.hpp"
#include "ringside/viewer/headless.hpp"
#include "ringside/viewer/renderer.hpp"
#include "ringside/viewer/window.hpp"

namespace ringside::cli {

namespace {

struct BoutArgs {
  std::string assets = kDefaultAssets, red = shipped_profile("boxer"), blue = shipped_profile("puncher"), out, size = "1280x720", video, export_path;
  std::string tree = shipped_tree(), tuning = shipped_tuning();
  std::array<std::string, 2> performers;  // --red-performer, --blue-performer
  int frames = 60;
  std::uint64_t seed = 1;
  bool headless = false, quiet = false, exr = false, keys = false, cones = false, cpu_skinning = false;
  std::string screenshot;
  bool out_given = false, export_given = false, video_given = false, screenshot_given = false;  // given, even as ""
};

// Limits on frames (docs/viewer.md): an hour of the bout at 30 fps, and frames x width x height x 4
// bytes of raw pixels within a budget (PNG compresses them, but drawing and reading back is per pixel).
constexpr int kMaxFrames = 30 * 60 * 60;
constexpr int kMaxRawGiB = 64;

std::string frame_name(int f, bool exr) {
  char name[32];
  std::snprintf(name, sizeof name, exr ? "frame_%05d.exr" : "frame_%05d.png", f);
  return name;
}

float srgb_to_linear(unsigned v) {
  const float c = static_cast<float>(v) / 255;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// A corner's look: his performer's materials, recoloured by the profile where it names the material.
assets::ActorLook look_of(const assets::Performer& performer, const pipeline::Profile& p) {
  auto look = assets::default_look(performer);
  for (size_t m = 0; m < performer.mesh->materials.size(); ++m) {
    auto it = p.colours.find(performer.mesh->materials[m].name);
    unsigned rgb = 0;
    if (it != p.colours.end() && std::sscanf(it->second.c_str(), "#%6x", &rgb) == 1)
      look.colours[m] = {srgb_to_linear(rgb >> 16), srgb_to_linear((rgb >> 8) & 255), srgb_to_linear(rgb & 255), 1};
  }
  return look;
}

pipeline::Image image_of(const std::vector<std::uint8_t>& rgba, int w, int h) {
  pipeline::Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto* p = &rgba[(static_cast<size_t>(y) * w + x) * 4];
      img.set(x, y, {p[0], p[1], p[2]});
    }
  return img;
}

using Looks = std::array<assets::ActorLook, 2>;

// The window (GLFW): until closed, or --frames frames with --screenshot.
int show_window(const BoutArgs& a, sim::Bout& bout, const Corners& corners, const Looks& looks, int w, int h) {
  viewer::WindowOptions wo;
  wo.width = w, wo.height = h;
  wo.frames = a.screenshot.empty() ? 0 : a.frames;
  wo.keyboard_red = a.keys;
  wo.perception = a.cones;
  std::vector<std::uint8_t> last;
  viewer::WindowReport hud;
  wo.report = &hud;
  if (auto st = viewer::run_window(bout, corners, looks, wo, a.screenshot.empty() ? nullptr : &last); !st) return report(st.error());
  if (!a.screenshot.empty() && !last.empty()) {
    if (auto st = image_of(last, w, h).write_png(a.screenshot); !st) return report(st.error());
    if (!a.quiet)
      std::printf("window: %d frames, HUD %d panels (%d vertices), screenshot %s\n", a.frames, hud.hud_panels, hud.hud_vertices,
                  a.screenshot.c_str());
  }
  return kOk;
}

// Headless frames into `staging` (a folder of `outputs`), 30 per second of bout time at the fixed
// 10 ms step (recorded for --export); the time spent drawing and reading back goes to `render_s`.
Status render_frames(const BoutArgs& a, sim::Bout& bout, const Corners& corners, const Looks& looks, int w, int h, float ring_half,
                     const std::string& out, pipeline::OutputSet& outputs, const std::string& staging,
                     pipeline::ReplayRecording& replay, simreport::ReplayRealism& realism, double& render_s) {
  auto ctx = viewer::HeadlessContext::create(w, h);
  if (!ctx) return ctx.error();
  auto renderer = viewer::Renderer::create(corners, ring_half);
  if (!renderer) return renderer.error();
  (*renderer)->set_cpu_skinning(a.cpu_skinning);
  double frame_time = 0;
  replay.looks = looks;
  viewer::BroadcastCameraOptions camera_options;
  camera_options.ring_half_size = ring_half;
  viewer::BroadcastCamera camera(camera_options);
  const bool tty = !a.quiet && isatty(STDERR_FILENO);
  // --export: the bout's events too, each with the frame it falls on (the realism meter's).
  const auto record_events = [&] {
    if (a.export_path.empty()) return;
    const auto events = sim::realism_events(bout, static_cast<int>(replay.poses[0].size()));
    realism.events.insert(realism.events.end(), events.begin(), events.end());
  };
  record_events();  // the first round's start
  for (int f = 0; f < a.frames; ++f) {
    while (bout.clock() < frame_time && !bout.finished()) {
      bout.step();
      record_events();
    }
    bout.evaluate_for_drawing();
    frame_time += 1.0 / 30;
    if (!a.export_path.empty())
      for (int c = 0; c < 2; ++c) {
        const auto pose = bout.boxer(c).actor().pose();
        replay.poses[c].emplace_back(pose.begin(), pose.end());
      }
    const auto cam = camera.update(bout, 1.0f / 30, float(w) / float(h));
    const auto t0 = std::chrono::steady_clock::now();
    (*ctx)->bind();
    (*renderer)->draw(bout, looks, cam, w, h);
    const auto rgba = (*ctx)->read_rgba();  // waits for the frame
    render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string name = frame_name(f, a.exr);
    if (a.exr) {
      // OpenEXR writes by name: a new file in the private staging folder.
      if (auto st = write_exr_frame(staging + "/" + name, w, h, rgba, (*ctx)->read_depth(cam.near_m, cam.far_m)); !st) {
        Error e = st.error();
        e.where.path = (std::filesystem::path(out) / name).string();
        return e;
      }
    } else {
      const auto png = image_of(rgba, w, h).png();
      if (auto st = outputs.add_file(staging, name, {reinterpret_cast<const char*>(png.data()), png.size()}); !st) return st;
    }
    if (tty) std::fprintf(stderr, "\rbout: frame %d/%d", f + 1, a.frames);
  }
  if (tty) std::fprintf(stderr, "\n");
  return {};
}

// "WIDTHxHEIGHT", decimal digits only (sscanf's %d took "640x360junk", "+640x-0360" and overflow).
bool parse_size(const std::string& text, int& w, int& h) {
  const size_t x = text.find('x');
  const auto number = [](const std::string& digits, int& v) {
    if (digits.empty() || digits.size() > 4 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    v = std::stoi(digits);
    return v >= 16 && v <= 8192;
  };
  return x != std::string::npos && number(text.substr(0, x), w) && number(text.substr(x + 1), h);
}

// Inputs and outputs that would be one of the frames in `out` (same folder, a frame's name).
Status refuse_frame_names(const std::string& out, int frames, bool exr, const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::weakly_canonical(fs::absolute(out, ec), ec);
  for (const auto& [option, path] : files) {
    if (path.empty()) continue;
    const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (p == dir) return Error::usage(path, "is both " + option + " and the --out folder; name another folder for the frames");
    if (p.parent_path() != dir) continue;
    const std::string name = p.filename().string(), digits = name.substr(std::min<size_t>(6, name.size()), 5);
    if (name.size() == 15 && name.rfind("frame_", 0) == 0 && name.compare(11, 4, exr ? ".exr" : ".png") == 0 &&
        digits.find_first_not_of("0123456789") == std::string::npos && std::stoi(digits) < frames)
      return Error::usage(path, "(" + option + ") is one of the frames that --out " + out + " receives; name another file");
  }
  return {};
}

int run_bout(const BoutArgs& a) {
  int w = 0, h = 0;
  if (!parse_size(a.size, w, h)) return report(Error::usage("--size takes WIDTHxHEIGHT, 16..8192 pixels each, e.g. 640x360"));
  if (a.frames < 1) return report(Error::usage("--frames must be at least 1"));
  if (a.frames > kMaxFrames)
    return report(Error::usage("--frames " + std::to_string(a.frames) + " is more than an hour of the bout at 30 fps (" +
                               std::to_string(kMaxFrames) + " frames at most)"));
  const double raw_gib = double(a.frames) * w * h * 4 / double(1ull << 30);
  if (raw_gib > kMaxRawGiB) {
    char why[200];
    std::snprintf(why, sizeof why, "--frames %d at %dx%d is %.0f GiB of raw pixels (frames x width x height x 4); the budget is %d GiB: "
                  "fewer frames or a smaller --size", a.frames, w, h, raw_gib, kMaxRawGiB);
    return report(Error::usage(why));
  }
  if (!a.video.empty() && a.exr) return report(Error::usage("--video encodes PNG frames: leave out --exr"));
  bool headless = a.headless;
  std::string out = a.out;
  if (!headless && !viewer::display_available()) {
    // No display: say so in one line, and render a short bout headless instead of failing.
    if (out.empty()) out = "build/frames";
    std::fprintf(stderr, "ringside bout: no display ($DISPLAY is not set): rendering %d frames headless into %s instead\n", a.frames, out.c_str());
    headless = true;
  }
  if (headless && out.empty() && !a.out_given) return report(Error::usage("--headless needs --out DIR for the frames"));
  // The window writes only --screenshot: the headless outputs would be silently dropped there.
  if (!headless && (a.export_given || a.video_given || a.exr || a.out_given))
    return report(Error::usage("--export, --video, --exr and --out are outputs of headless frames: add --headless (the window writes only --screenshot)"));
  if (headless && a.screenshot_given) return report(Error::usage("--screenshot is the window's: headless frames go to --out"));
  // Every output against every input and each other, before any work (docs/reliability.md).
  const std::vector<std::string> inputs = {a.assets, a.red, a.blue, a.tree, a.tuning};
  const std::vector<std::string> outputs = {a.export_path, a.video, a.screenshot};
  for (const auto& [given, path, option] : std::initializer_list<std::tuple<bool, const std::string*, const char*>>{
           {a.export_given, &a.export_path, "--export"}, {a.video_given, &a.video, "--video"}, {a.screenshot_given, &a.screenshot, "--screenshot"}})
    if (given && path->empty()) return report(Error::usage(std::string(option) + " \"\" names no file; name a file to write"));
  if (auto st = pipeline::check_outputs(outputs, inputs); !st) return report(st.error());
  std::vector<std::string> frame_names;
  if (headless) {
    frame_names.reserve(static_cast<size_t>(a.frames));
    for (int f = 0; f < a.frames; ++f) frame_names.push_back(frame_name(f, a.exr));
    if (auto st = pipeline::check_output_folder(out, frame_names); !st) return report(st.error());
    if (auto st = refuse_frame_names(out, a.frames, a.exr,
                                     {{"--assets", a.assets}, {"--red", a.red}, {"--blue", a.blue}, {"--tree", a.tree},
                                      {"--tuning", a.tuning}, {"--export", a.export_path}, {"--video", a.video}});
        !st)
      return report(st.error());
  }
  // ffmpeg is looked for before any work; without it the frames are still written (docs/viewer.md).
  std::optional<std::string> ffmpeg;
  if (headless && !a.video.empty()) ffmpeg = find_on_path("ffmpeg");
  if (auto st = check_default_assets(a.assets); !st) return report(st.error());
  pipeline::Profile sources[2];
  auto red = simreport::load_profile(a.red, &sources[0]);
  if (!red) return report(red.error());
  auto blue = simreport::load_profile(a.blue, &sources[1]);
  if (!blue) return report(blue.error());
  auto tree = simreport::load_tree(a.tree);
  if (!tree) return report(tree.error());
  auto tuning = simreport::load_tuning(a.tuning);
  if (!tuning) return report(tuning.error());
  auto asset = assets::load_bout(a.assets);
  if (!asset) return report(asset.error());
  sim::BoutConfig cfg;
  cfg.seed = a.seed;
  cfg.rules = tuning->rules;
  cfg.tuning = tuning->behaviour;
  auto corners = corner_performers(asset.value(), a.assets, a.performers, {&red.value(), &blue.value()});
  if (!corners) return report(corners.error());
  auto bout = sim::Bout::create(corner_sets(corners.value()), red.value(), blue.value(), tree.value(), cfg);
  if (!bout) return report(Error::input(a.assets, 0, 0, bout.error().where.message));
  const Looks looks = {look_of(*corners.value()[0], sources[0]), look_of(*corners.value()[1], sources[1])};
  if (!headless) return show_window(a, bout.value(), corners.value(), looks, w, h);
  // Frames, replay and video are one all-or-none set: a failure anywhere leaves none of them.
  pipeline::OutputSet set;
  auto staging = set.add_folder(out);
  if (!staging) return report(staging.error());
  double render_s = 0;
  pipeline::ReplayRecording replay;
  simreport::ReplayRealism realism;
  if (auto st = render_frames(a, bout.value(), corners.value(), looks, w, h, cfg.ring.half_size, out, set, staging.value(), replay,
                              realism, render_s);
      !st)
    return report(st.error());
  if (!a.export_path.empty()) {
    // What the realism meter needs beside the poses: each corner's body and the span's intentions.
    realism.ring_half_size = cfg.ring.half_size;
    realism.clock = bout->clock();
    for (int c = 0; c < 2; ++c) {
      const auto& boxer = bout->boxer(c);
      realism.bodies[c] = sim::RealismBody::of(boxer.actor().set(), boxer.aim_offset(), realism.frame_dt, corners.value()[c]->id);
      realism.nodes[c] = boxer.actor().set().skeleton.names;
      realism.recover_s[c] = boxer.stats().intention_time[static_cast<int>(behaviour::Intention::Recover)];
      realism.intention_s[c] = boxer.stats().time;
    }
    replay.extras = {{"realism", simreport::realism_extras(realism)}};
    auto glb = pipeline::write_replay(corners.value(), replay, cfg.ring.half_size);
    if (!glb) return report(glb.error());
    if (auto st = set.add(a.export_path, {reinterpret_cast<const char*>(glb->data()), glb->size()}); !st) return report(st.error());
  }
  if (!a.video.empty() && ffmpeg) {
    auto mp4 = set.add_by_name(a.video);
    if (!mp4) return report(mp4.error());
    if (auto st = encode_mp4(*ffmpeg, staging.value(), mp4.value(), a.video); !st) return report(st.error());
  }
  if (auto st = set.commit(); !st) return report(st.error());
  if (!a.quiet && !a.export_path.empty())
    std::printf("wrote %s: the ring, both boxers and %d frames of their motion (glTF)\n", a.export_path.c_str(), a.frames);
  if (!a.quiet && !a.video.empty() && ffmpeg) std::printf("wrote %s (H.264, 30 fps)\n", a.video.c_str());
  if (!a.quiet)
    std::printf("wrote %d frames (%dx%d) to %s: %.2f s of the bout (seed %llu); rendering %.1f ms per frame (%s skinning, draw + read back)\n",
                a.frames, w, h, out.c_str(), bout->clock(), static_cast<unsigned long long>(a.seed), 1000 * render_s / a.frames,
                a.cpu_skinning ? "CPU" : "GPU");
  if (!a.video.empty() && !ffmpeg) {
    std::fprintf(stderr, "ringside bout: error: no video: ffmpeg is not installed (apt-get install ffmpeg); the PNG frames are in %s\n",
                 out.c_str());
    return kIo;
  }
  return kOk;
}

}  // namespace

void add_bout(CLI::App& app, int& exit) {
  auto args = std::make_shared<BoutArgs>();
  auto* cmd = app.add_subcommand("bout", kBoutSummary);
  cmd->add_option("--assets", args->assets, "bout asset from `ringside pack`")->capture_default_str();
  cmd->add_option("--red", args->red, "red corner's profile XML (default: the shipped boxer.xml)");
  cmd->add_option("--blue", args->blue, "blue corner's profile XML (default: the shipped puncher.xml)");
  cmd->add_option("--red-performer", args->performers[0], "the performer red plays (an id `ringside inspect BOUT.glb` lists; default: the profile's, else the asset's first)");
  cmd->add_option("--blue-performer", args->performers[1], "the performer blue plays (default: the profile's <performer>, else the asset's first)");
  cmd->add_option("--tree", args->tree, "intention tree XML (linted first; default: the shipped annotations/intention_tree.xml)");
  cmd->add_option("--tuning", args->tuning, "the behaviour's and the bout rules' numbers, XML (linted first; default: the shipped annotations/tuning.xml)");
  cmd->add_flag("--headless", args->headless, "render without a display (EGL on Mesa) into PNG frames");
  cmd->add_flag("--cpu-skinning", args->cpu_skinning, "headless: skin on the CPU and upload each frame (the comparison of docs/viewer.md)");
  cmd->add_flag("--keys", args->keys, "the window: the red corner starts on the keyboard's action keys");
  cmd->add_flag("--cones", args->cones, "the window: draw the perception cones (60 and 45 degrees) from the start");
  auto* screenshot = cmd->add_option("--screenshot", args->screenshot, "the window: close after --frames frames and save the last as PNG");
  cmd->add_option("--frames", args->frames, "frames to render, 30 per second of the bout: at most 108000 (an hour), and frames x width x "
                                            "height x 4 bytes at most 64 GiB")->capture_default_str();
  auto* out = cmd->add_option("--out", args->out, "folder for frame_NNNNN.png (or .exr): this run's frames replace those of the same name, "
                                                 "all or none with --export and --video; other files in it are kept");
  cmd->add_option("--size", args->size, "frame size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--seed", args->seed, "the bout's seed")->capture_default_str();
  auto* export_path = cmd->add_option("--export", args->export_path, "also write the rendered span as a glTF replay (ring, both skinned boxers, baked motion)");
  auto* video = cmd->add_option("--video", args->video, "also encode the frames as an MP4 with ffmpeg (found on PATH; without it the frames are "
                                                       "still written and the exit code is 3)");
  cmd->add_flag("--exr", args->exr, "write OpenEXR frames: linear half-float RGBA and a depth channel Z in metres");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  cmd->footer("Exit codes: 0 ok, 1 bad input, 2 bad usage, 3 I/O failure (no EGL display).\n"
              "Example: ringside bout --red annotations/profiles/boxer.xml --blue annotations/profiles/puncher.xml \\\n"
              "           --headless --frames 90 --out build/frames");
  cmd->callback([args, &exit, out, export_path, video, screenshot] {
    args->out_given = out->count() > 0;
    args->export_given = export_path->count() > 0;
    args->video_given = video->count() > 0;
    args->screenshot_given = screenshot->count() > 0;
    exit = run_bout(*args);
  });
}

}  // namespace ringside::cli
