// ringside bout [--assets bout.glb] [--red P.xml] [--blue P.xml] [--tree T.xml] [--tuning T.xml] [--headless --frames N --out DIR] [--size WxH] [--seed S]
// The bout viewer: a window with the HUD and keyboard control, or headless frames (EGL on Mesa)
// when asked or when there is no display (docs/viewer.md).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli.hpp"
#include "corners.hpp"
#include "defaults.hpp"
#include "exr_frame.hpp"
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
};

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

// Headless frames into `out`, 30 per second of bout time at the fixed 10 ms step (recorded for
// --export); the time spent drawing and reading back goes to `render_s`.
Status render_frames(const BoutArgs& a, sim::Bout& bout, const Corners& corners, const Looks& looks, int w, int h, float ring_half,
                     const std::string& out, pipeline::ReplayRecording& replay, simreport::ReplayRealism& realism, double& render_s) {
  auto ctx = viewer::HeadlessContext::create(w, h);
  if (!ctx) return ctx.error();
  auto renderer = viewer::Renderer::create(corners, ring_half);
  if (!renderer) return renderer.error();
  (*renderer)->set_cpu_skinning(a.cpu_skinning);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return Error::io(out, "cannot create the folder: " + ec.message());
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
    char name[32];
    std::snprintf(name, sizeof name, a.exr ? "frame_%05d.exr" : "frame_%05d.png", f);
    const std::string path = (std::filesystem::path(out) / name).string();
    if (a.exr) {
      if (auto st = write_exr_frame(path, w, h, rgba, (*ctx)->read_depth(cam.near_m, cam.far_m)); !st) return st;
    } else if (auto st = image_of(rgba, w, h).write_png(path); !st) {
      return st;
    }
    if (tty) std::fprintf(stderr, "\rbout: frame %d/%d", f + 1, a.frames);
  }
  if (tty) std::fprintf(stderr, "\n");
  return {};
}

// --video: ffmpeg (Debian's `ffmpeg`, libx264) encodes the PNG frames when it is installed.
int encode_video(const BoutArgs& a, const std::string& out) {
  if (a.exr) return report(Error::usage("--video encodes PNG frames: leave out --exr"));
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "ringside bout: no video: ffmpeg is not installed (apt-get install ffmpeg); the PNG frames are in %s\n", out.c_str());
    return kIo;
  }
  const std::string tmp = a.video + ".tmp.mp4";
  const std::string cmdline = "ffmpeg -y -loglevel error -framerate 30 -i '" + (std::filesystem::path(out) / "frame_%05d.png").string() +
                              "' -c:v libx264 -pix_fmt yuv420p '" + tmp + "'";
  if (std::system(cmdline.c_str()) != 0) {
    std::remove(tmp.c_str());
    return report(Error::io(a.video, "ffmpeg could not encode the frames"));
  }
  std::error_code rc;
  std::filesystem::rename(tmp, a.video, rc);
  if (rc) return report(Error::io(a.video, "cannot write: " + rc.message()));
  if (!a.quiet) std::printf("wrote %s (H.264, 30 fps)\n", a.video.c_str());
  return kOk;
}

int run_bout(const BoutArgs& a) {
  int w = 0, h = 0;
  if (std::sscanf(a.size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
    return report(Error::usage("--size takes WIDTHxHEIGHT, 16..8192 pixels each, e.g. 640x360"));
  if (a.frames < 1) return report(Error::usage("--frames must be at least 1"));
  bool headless = a.headless;
  std::string out = a.out;
  if (!headless && !viewer::display_available()) {
    // No display: say so in one line, and render a short bout headless instead of failing.
    if (out.empty()) out = "build/frames";
    std::fprintf(stderr, "ringside bout: no display ($DISPLAY is not set): rendering %d frames headless into %s instead\n", a.frames, out.c_str());
    headless = true;
  }
  if (headless && out.empty()) return report(Error::usage("--headless needs --out DIR for the frames"));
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
  double render_s = 0;
  pipeline::ReplayRecording replay;
  simreport::ReplayRealism realism;
  if (auto st = render_frames(a, bout.value(), corners.value(), looks, w, h, cfg.ring.half_size, out, replay, realism, render_s); !st)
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
    if (auto st = pipeline::write_file_atomic(a.export_path, glb.value()); !st) return report(st.error());
    if (!a.quiet) std::printf("wrote %s: the ring, both boxers and %d frames of their motion (glTF)\n", a.export_path.c_str(), a.frames);
  }
  if (!a.video.empty())
    if (const int code = encode_video(a, out); code != kOk) return code;
  if (!a.quiet)
    std::printf("wrote %d frames (%dx%d) to %s: %.2f s of the bout (seed %llu); rendering %.1f ms per frame (%s skinning, draw + read back)\n",
                a.frames, w, h, out.c_str(), bout->clock(), static_cast<unsigned long long>(a.seed), 1000 * render_s / a.frames,
                a.cpu_skinning ? "CPU" : "GPU");
  return kOk;
}

}  // namespace

void add_bout(CLI::App& app, int& exit) {
  auto args = std::make_shared<BoutArgs>();
  auto* cmd = app.add_subcommand("bout", "The bout viewer: two reactive boxers in the ring (a window, or headless frames)");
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
  cmd->add_option("--screenshot", args->screenshot, "the window: close after --frames frames and save the last as PNG");
  cmd->add_option("--frames", args->frames, "frames to render, 30 per second of the bout")->capture_default_str();
  cmd->add_option("--out", args->out, "folder for frame_NNNNN.png");
  cmd->add_option("--size", args->size, "frame size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--seed", args->seed, "the bout's seed")->capture_default_str();
  cmd->add_option("--export", args->export_path, "also write the rendered span as a glTF replay (ring, both skinned boxers, baked motion)");
  cmd->add_option("--video", args->video, "also encode the frames as an MP4 with ffmpeg (when installed)");
  cmd->add_flag("--exr", args->exr, "write OpenEXR frames: linear half-float RGBA and a depth channel Z in metres");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing but errors");
  cmd->footer("Exit codes: 0 ok, 1 bad input, 2 bad usage, 3 I/O failure (no EGL display).\n"
              "Example: ringside bout --red annotations/profiles/boxer.xml --blue annotations/profiles/puncher.xml \\\n"
              "           --headless --frames 90 --out build/frames");
  cmd->callback([args, &exit] { exit = run_bout(*args); });
}

}  // namespace ringside::cli
