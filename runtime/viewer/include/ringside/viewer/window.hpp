// The windowed bout viewer: a GLFW window (OpenGL 3.3 core), the renderer, a Dear ImGui HUD (per
// boxer energy, intention, action, queued command, the six conditions' confidences and adjustments,
// punches; round, clock and score; pause, single step, slow motion; each corner's control: the
// intention generator, intention keys or action keys; the keys' help; the perception cones on
// demand), keyboard control through the behaviour's control interface, and a camera that follows
// the bout, orbits with the mouse, zooms with the wheel and switches to either boxer's view (V).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/sim/bout.hpp"

namespace ringside::viewer {

struct WindowReport {
  int hud_panels = 0;     // HUD panels drawn in the last frame
  int hud_vertices = 0;
};

struct WindowOptions {
  int width = 1280, height = 720;
  int frames = 0;             // stop after this many frames (0: until the window is closed)
  bool keyboard_red = false;  // the red corner starts on the keyboard's action keys
  bool perception = false;    // draw the 60 and 45 degree cones from the start
  WindowReport* report = nullptr;  // filled from the last counted frame
};

// True when a display is there to open a window on ($DISPLAY or $WAYLAND_DISPLAY).
bool display_available();

// Runs the viewer over `bout` until closed (or `frames` frames), each corner drawn with his
// performer's mesh; the last frame's pixels (RGBA, top row first) go to `last_frame` when given. An
// error when no window can be opened.
Status run_window(sim::Bout& bout, std::array<const assets::Performer*, 2> corners, const std::array<assets::ActorLook, 2>& looks,
                  const WindowOptions& options, std::vector<std::uint8_t>* last_frame = nullptr);

}  // namespace ringside::viewer
