// The windowed bout viewer: a GLFW window (OpenGL 3.3 core), the renderer, a Dear ImGui HUD (per
// boxer energy, intention, action, queued command, the six conditions' confidences and adjustments,
// punches; round, clock and score; pause, single step, slow motion; each corner's control: the
// intention generator, intention keys or action keys; the running punch table; the keys' help; the
// perception cones on demand), keyboard control through the behaviour's control interface, and the
// broadcast camera (broadcast_camera.hpp), which the mouse orbits and the wheel zooms, and V switches
// to either boxer's view. The panels are laid out against the window's edges (two columns and a
// bottom strip), and the camera keeps the boxers in the part of the picture they leave free.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::viewer {

// A rectangle on the window in pixels, top-left origin (x0 < x1, y0 < y1).
struct ScreenRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool intersects(const ScreenRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

struct HudPanel {
  std::string name;
  ScreenRect rect;
};

struct WindowReport {
  int hud_panels = 0;     // HUD panels drawn in the last frame
  int hud_vertices = 0;
  std::vector<HudPanel> panels;          // where they were
  std::array<ScreenRect, 2> boxers{};    // each boxer's projected box (body parts and their reach)
};

struct WindowOptions {
  int width = 1280, height = 720;
  int frames = 0;             // stop after this many frames (0: until the window is closed)
  bool keyboard_red = false;  // the red corner starts on the keyboard's action keys
  bool perception = false;    // draw the 60 and 45 degree cones from the start
  WindowReport* report = nullptr;  // filled from the last counted frame
};

// The HUD's panels as the window lays them out at width x height over `bout`, without a window or GL
// (ImGui alone, a few frames for the panels' sizes to settle): what the window draws at that size.
std::vector<HudPanel> hud_layout(sim::Bout& bout, int width, int height);
// The part of the picture the panels leave free for the boxers (pixels): between the two columns,
// above the bottom strip.
ScreenRect hud_free_region(const std::vector<HudPanel>& panels, int width, int height);
// A boxer's box on the screen: his body parts grown by their reach (evaluated poses), projected.
ScreenRect projected_box(const sim::Boxer& boxer, const std::array<float, 16>& view_projection, int width, int height);

// True when a display is there to open a window on ($DISPLAY or $WAYLAND_DISPLAY).
bool display_available();

// Runs the viewer over `bout` until closed (or `frames` frames), each corner drawn with his
// performer's mesh; the last frame's pixels (RGBA, top row first) go to `last_frame` when given. An
// error when no window can be opened.
Status run_window(sim::Bout& bout, std::array<const assets::Performer*, 2> corners, const std::array<assets::ActorLook, 2>& looks,
                  const WindowOptions& options, std::vector<std::uint8_t>* last_frame = nullptr);

}  // namespace ringside::viewer
