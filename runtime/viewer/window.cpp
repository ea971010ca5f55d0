#include "ringside/viewer/window.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "ringside/viewer/broadcast_camera.hpp"
#include "ringside/viewer/keyboard.hpp"
#include "ringside/viewer/renderer.hpp"

namespace ringside::viewer {

using anim::Float3;
using behaviour::Control;

bool display_available() {
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d && *d) || (w && *w);
}

namespace {

struct State {
  sim::Bout* bout = nullptr;
  bool paused = false, step_once = false, perception = false;
  float speed = 1.0f;
  int view = 0;                           // 0 follow, 1 red's eyes, 2 blue's eyes
  std::array<int, 2> control{0, 0};       // 0 generator, 1 intention keys, 2 action keys
  int keyboard_corner = 0;                // the corner the keys drive
  float orbit = 0, pitch = 0, zoom = 1;   // mouse camera offsets from the broadcast camera
  double last_x = 0, last_y = 0;
  bool dragging = false;
  BroadcastCamera broadcast;
  float camera_dt = 0;                    // seconds since the last frame
};

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS) return;
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
  if (key == GLFW_KEY_P) s->paused = !s->paused;
  else if (key == GLFW_KEY_N) s->step_once = true;
  else if (key == GLFW_KEY_V) s->view = (s->view + 1) % 3;
  else if (key == GLFW_KEY_C) s->perception = !s->perception;
  else if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, 1);
  else if (key == GLFW_KEY_MINUS) s->speed = std::max(0.1f, s->speed * 0.5f);
  else if (key == GLFW_KEY_EQUAL) s->speed = std::min(4.0f, s->speed * 2.0f);
  else if (s->control[s->keyboard_corner] != 0) {
    const auto r = press_key(s->bout->boxer(s->keyboard_corner), key, (mods & GLFW_MOD_SHIFT) != 0);
    if (r.handled) s->control[s->keyboard_corner] = r.intention ? 1 : 2;
  }
}

void on_scroll(GLFWwindow* w, double, double dy) {
  auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
  s->zoom = std::clamp(s->zoom * static_cast<float>(std::pow(0.9, dy)), 0.3f, 3.0f);
}

Camera camera_for(State& s, float aspect) {
  const auto& b = *s.bout;
  if (s.view > 0) {
    // Behind the boxer's head, looking where he looks.
    const auto head = b.boxer(s.view - 1).actor().evaluated_world(anim::BodyPart::Head);
    Float3 g = rotate(head.rotation, {0, 0, 1});
    g.y = 0;
    g = g * (1 / std::max(length(g), 1e-4f));
    Camera c;
    c.eye = head.translation - g * 0.35f + Float3{0, 0.12f, 0};
    c.target = head.translation + g * 2.0f;
    c.fov_y_deg = 60;
    return c;
  }
  Camera c = s.broadcast.update(b, s.camera_dt, aspect);
  if (s.orbit == 0 && s.pitch == 0 && s.zoom == 1) return c;
  const Float3 off = c.eye - c.target;
  const float r = length(off) * s.zoom;
  const float yaw = std::atan2(off.x, off.z) + s.orbit;
  const float el = std::clamp(std::asin(off.y / length(off)) + s.pitch, 0.05f, 1.4f);
  c.eye = c.target + Float3{std::sin(yaw) * std::cos(el), std::sin(el), std::cos(yaw) * std::cos(el)} * r;
  return c;
}

// World point to window pixels (top-left origin); false when behind the camera.
bool project(const std::array<float, 16>& m, Float3 p, float w, float h, ImVec2& out) {
  const float x = m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], y = m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
              q = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
  if (q <= 1e-4f) return false;
  out = ImVec2((x / q * 0.5f + 0.5f) * w, (0.5f - y / q * 0.5f) * h);
  return true;
}

void draw_cones(const State& s, const std::array<float, 16>& vp, float w, float h) {
  auto* dl = ImGui::GetBackgroundDrawList();
  for (int i = 0; i < 2; ++i) {
    const auto head = s.bout->boxer(i).actor().evaluated_world(anim::BodyPart::Head);
    Float3 g = rotate(head.rotation, {0, 0, 1});
    g.y = 0;
    g = g * (1 / std::max(length(g), 1e-4f));
    const Float3 base{head.translation.x, 0.01f, head.translation.z};
    const ImU32 col[2] = {IM_COL32(255, 220, 60, 200), IM_COL32(255, 90, 60, 220)};
    const float deg[2] = {60, 45};
    for (int k = 0; k < 2; ++k)
      for (float sign : {-1.0f, 1.0f}) {
        const Float3 d = rotate(anim::yaw_rotation(sign * deg[k] * 3.14159265f / 180), g) * 2.5f;
        ImVec2 a, b;
        if (project(vp, base, w, h, a) && project(vp, base + d, w, h, b)) dl->AddLine(a, b, col[k], 2.0f);
      }
  }
}

constexpr float kEdge = 8, kGap = 6;  // panels from the window's edges, and between panels
constexpr const char* kPanelNames[] = {"Bout", "Red", "Punches", "Blue", "Keys"};

float column_width(float screen_width) { return std::clamp(screen_width * 0.2f, 230.0f, 270.0f); }

// A panel at `pos` (its `pivot` there), `width` wide (0: fitted), its height fitted to its content.
void begin_panel(const char* name, ImVec2 pos, float width, ImVec2 pivot = ImVec2(0, 0)) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always, pivot);
  ImGui::SetNextWindowSize(ImVec2(width, 0), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin(name, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings);
}

// Ends the panel; where the next one in its column starts.
float end_panel() {
  const float below = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y + kGap;
  ImGui::End();
  return below;
}

// CompuBox style: per corner thrown, landed and the share landed, head and body, and by punch type.
void punch_table(const sim::Bout& b) {
  ImGui::Text("Round %d of %d", std::max(1, b.round()), b.config().rounds);
  if (!ImGui::BeginTable("punches", 3, ImGuiTableFlags_SizingStretchSame | ImGuiTableFlags_RowBg)) return;
  ImGui::TableSetupColumn("");
  ImGui::TableSetupColumn("Red");
  ImGui::TableSetupColumn("Blue");
  ImGui::TableHeadersRow();
  std::array<int, 2> thrown{}, head{}, body{};
  for (int i = 0; i < 2; ++i)
    for (int p = 0; p < 4; ++p) {
      const auto& st = b.boxer(i).stats();
      thrown[i] += st.thrown[p], head[i] += st.landed_head[p], body[i] += st.landed_body[p];
    }
  const auto row = [](const char* label, auto&& cell) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(label);
    for (int i = 0; i < 2; ++i) ImGui::TableNextColumn(), cell(i);
  };
  const auto share = [](int landed, int of) { return of > 0 ? 100 * landed / of : 0; };
  row("landed", [&](int i) { ImGui::Text("%d/%d %d%%", head[i] + body[i], thrown[i], share(head[i] + body[i], thrown[i])); });
  row("head/body", [&](int i) { ImGui::Text("%d / %d", head[i], body[i]); });
  const char* types[4] = {"jab", "cross", "hook", "uppercut"};
  for (int p = 0; p < 4; ++p)
    row(types[p], [&](int i) {
      const auto& st = b.boxer(i).stats();
      ImGui::Text("%d/%d", st.landed_head[p] + st.landed_body[p], st.thrown[p]);
    });
  ImGui::EndTable();
}

// The panels against the window's edges: the bout and red's corner down the left, the punch table
// and blue's corner down the right, the keys along the bottom.
void hud(State& s) {
  auto& b = *s.bout;
  const char* names[2] = {"Red", "Blue"};
  const ImVec2 screen = ImGui::GetIO().DisplaySize;
  const float col = column_width(screen.x);
  std::array<float, 2> column_y{kEdge, kEdge};  // where the next panel of each column starts
  begin_panel("Bout", ImVec2(kEdge, column_y[0]), col);
  const auto r = b.result();
  ImGui::Text("Round %d  %02d:%02d  points %.0f : %.0f", b.round(), int(b.round_time()) / 60, int(b.round_time()) % 60, r.points[0], r.points[1]);
  if (b.finished()) ImGui::TextColored(ImVec4(1, 0.8f, 0.2f, 1), "%s", r.winner < 0 ? "Draw" : r.winner == 0 ? "Red wins" : "Blue wins");
  ImGui::Checkbox("Pause (P)", &s.paused);
  ImGui::SameLine();
  if (ImGui::Button("Step (N)")) s.step_once = true;
  ImGui::SetNextItemWidth(col * 0.45f);
  ImGui::SliderFloat("Speed (-/=)", &s.speed, 0.1f, 4.0f, "%.1fx", ImGuiSliderFlags_Logarithmic);
  ImGui::Checkbox("Perception cones (C)", &s.perception);
  const char* views[3] = {"Broadcast", "Red's eyes", "Blue's eyes"};
  ImGui::SetNextItemWidth(col * 0.45f);
  ImGui::Combo("View (V)", &s.view, views, 3);
  column_y[0] = end_panel();
  begin_panel("Punches", ImVec2(screen.x - kEdge - col, column_y[1]), col);
  punch_table(b);
  column_y[1] = end_panel();
  for (int i = 0; i < 2; ++i) {
    auto& boxer = b.boxer(i);
    begin_panel(names[i], ImVec2(i == 0 ? kEdge : screen.x - kEdge - col, column_y[i]), col);
    ImGui::Text("%s", boxer.profile().name.c_str());
    ImGui::ProgressBar(boxer.energy() / boxer.profile().energy.max, ImVec2(-1, 0), boxer.tired() ? "energy (tired)" : "energy");
    ImGui::Text("intention %s", std::string(vocabulary::kIntentions[int(boxer.intention())].name).c_str());
    ImGui::Text("action    %s%s", std::string(boxer.actor().action()).c_str(), b.down(i) ? "  (down)" : "");
    const auto q = boxer.actor().queued_action();
    ImGui::Text("queued    %s", q.empty() ? "-" : std::string(q).c_str());
    // A corner on the keys decides nothing, so refresh what it perceives for the panel.
    const auto c = boxer.conditions(s.control[i] == 0 ? boxer.perception() : boxer.perceive(b.boxer(1 - i), b.config().ring));
    const auto& a = boxer.generator().adjustments();
    for (int k = 0; k < behaviour::kConditionCount; ++k)
      ImGui::Text("%-11s c %.2f  alpha %.2f", std::string(vocabulary::kConditions[k].name).c_str(), c[k], a[k]);
    const char* modes[3] = {"intention generator", "intention keys", "action keys"};
    int m = s.control[i];
    ImGui::SetNextItemWidth(col * 0.7f);
    if (ImGui::Combo("control", &m, modes, 3)) {
      s.control[i] = m;
      if (m > 0) s.keyboard_corner = i;
      boxer.set_control(m == 0 ? Control::Generator : m == 1 ? Control::Intentions : Control::Actions);
    }
    column_y[i] = end_panel();
  }
  begin_panel("Keys", ImVec2(screen.x / 2, screen.y - kEdge), 0, ImVec2(0.5f, 1));
  ImGui::TextUnformatted("W/S step fwd/back  A/D step left/right  Q/E turn (Shift: large)");
  ImGui::TextUnformatted("J jab  K cross  L hook  U uppercut  Space block   1-7 intentions");
  ImGui::TextUnformatted("P pause  N step  -/= speed  V view  C cones  drag orbit  wheel zoom  Esc quit");
  ImGui::End();
}

// The panels ImGui drew this frame, where it drew them.
std::vector<HudPanel> current_panels() {
  std::vector<HudPanel> out;
  for (const char* n : kPanelNames)
    if (ImGuiWindow* w = ImGui::FindWindowByName(n); w && w->Active)
      out.push_back({n, {w->Pos.x, w->Pos.y, w->Pos.x + w->Size.x, w->Pos.y + w->Size.y}});
  return out;
}

// The broadcast camera keeps the boxers inside what the panels leave free.
void frame_clear_of(BroadcastCamera& camera, const std::vector<HudPanel>& panels, int width, int height) {
  const ScreenRect r = hud_free_region(panels, width, height);
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  camera.set_frame_region(2 * r.x0 / w - 1, 2 * r.x1 / w - 1, 1 - 2 * r.y1 / h, 1 - 2 * r.y0 / h);
}

// A GL 3.3 core window with ImGui on it (on failure GLFW is terminated again).
Result<GLFWwindow*> open_window(const WindowOptions& o, State& s) {
  if (!glfwInit()) return Error::io("viewer", "GLFW could not start (no display?)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  GLFWwindow* win = glfwCreateWindow(o.width, o.height, "Ringside bout", nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    return Error::io("viewer", "cannot open an OpenGL 3.3 core window on this display");
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(o.frames > 0 ? 0 : 1);
  glfwSetWindowUserPointer(win, &s);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left behind
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  glfwSetKeyCallback(win, [](GLFWwindow* w, int k, int sc, int a, int m) {
    ImGui_ImplGlfw_KeyCallback(w, k, sc, a, m);
    on_key(w, k, sc, a, m);
  });
  glfwSetScrollCallback(win, [](GLFWwindow* w, double dx, double dy) {
    ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
    if (!ImGui::GetIO().WantCaptureMouse) on_scroll(w, dx, dy);
  });
  return win;
}

void close_window(GLFWwindow* win) {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
}

// Steps the bout by the frame's share of simulation time: real time x speed (a fixed 1/30 s per
// frame when counting frames, so a captured run is the same every time), unless paused; N steps once.
void advance(State& s, sim::Bout& bout, const WindowOptions& o, double& sim_debt, double& last) {
  const double now = glfwGetTime();
  const double frame_s = o.frames > 0 ? 1.0 / 30 : now - last;
  s.camera_dt = static_cast<float>(std::min(frame_s, 0.25));  // the camera moves in real time (a stall is no swing)
  sim_debt += frame_s * (s.paused ? 0.0 : s.speed);
  last = now;
  const double dt = bout.config().dt;
  for (int guard = 0; sim_debt >= dt && guard < 200 && !bout.finished(); ++guard, sim_debt -= dt) bout.step();
  if (s.step_once && !bout.finished()) bout.step(), s.step_once = false;
  bout.evaluate_for_drawing();  // the camera, the frame and the panels read the poses through const
}

// The mouse orbits the following camera.
void orbit_with_mouse(GLFWwindow* win, State& s) {
  double mx = 0, my = 0;
  glfwGetCursorPos(win, &mx, &my);
  const bool down = glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse;
  if (down && s.dragging) s.orbit -= float(mx - s.last_x) * 0.005f, s.pitch += float(my - s.last_y) * 0.005f;
  s.dragging = down, s.last_x = mx, s.last_y = my;
}

// What the last counted frame showed: the HUD's panels, the boxers' boxes, and its pixels top row first.
void capture_last(const WindowOptions& o, const State& s, const Camera& cam, int w, int h, std::vector<std::uint8_t>* last_frame) {
  if (o.report) {
    o.report->panels = current_panels();
    o.report->hud_panels = static_cast<int>(o.report->panels.size());
    o.report->hud_vertices = ImGui::GetDrawData()->TotalVtxCount;
    const auto vp = cam.view_projection(h > 0 ? float(w) / float(h) : 1.0f);
    for (int i = 0; i < 2; ++i) o.report->boxers[i] = projected_box(s.bout->boxer(i), vp, w, h);
  }
  if (last_frame) {
    std::vector<std::uint8_t> px(static_cast<size_t>(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    last_frame->resize(px.size());
    const size_t row = static_cast<size_t>(w) * 4;
    for (int y = 0; y < h; ++y) std::copy_n(px.data() + (h - 1 - y) * row, row, last_frame->data() + y * row);
  }
}

}  // namespace

std::vector<HudPanel> hud_layout(sim::Bout& bout, int width, int height) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGuiContext* context = ImGui::CreateContext();
  ImGui::SetCurrentContext(context);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  io.DeltaTime = 1.0f / 30;
  unsigned char* pixels = nullptr;
  int tex_w = 0, tex_h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &tex_w, &tex_h);  // the font atlas the window's backend would upload
  State s;
  s.bout = &bout;
  for (int frame = 0; frame < 4; ++frame) {  // auto-fitted panels take their size from the frame before
    ImGui::NewFrame();
    hud(s);
    ImGui::Render();
  }
  auto panels = current_panels();
  ImGui::DestroyContext(context);
  ImGui::SetCurrentContext(previous);
  return panels;
}

ScreenRect hud_free_region(const std::vector<HudPanel>& panels, int width, int height) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  ScreenRect r{kEdge, kEdge, w - kEdge, h - kEdge};
  for (const auto& p : panels) {
    if (p.rect.y0 > h / 2) r.y1 = std::min(r.y1, p.rect.y0 - kGap);                       // the bottom strip
    else if (p.rect.x0 + p.rect.x1 < w) r.x0 = std::max(r.x0, p.rect.x1 + kGap);           // the left column
    else r.x1 = std::min(r.x1, p.rect.x0 - kGap);                                          // the right column
  }
  if (r.x1 - r.x0 < w * 0.25f) r.x0 = w * 0.375f, r.x1 = w * 0.625f;  // too narrow a window: the panels cover
  if (r.y1 - r.y0 < h * 0.25f) r.y0 = h * 0.375f, r.y1 = h * 0.625f;  // part of the picture whatever we do
  return r;
}

ScreenRect projected_box(const sim::Boxer& boxer, const std::array<float, 16>& m, int width, int height) {
  // How far each body part reaches beyond its node (anim::BodyPart order): the head's top, the
  // shoulders about the chest, the hips, a glove, a shoe.
  constexpr float kReach[anim::kBodyPartCount] = {0.15f, 0.25f, 0.2f, 0.1f, 0.1f, 0.15f, 0.15f};
  ScreenRect r{1e9f, 1e9f, -1e9f, -1e9f};
  for (int k = 0; k < anim::kBodyPartCount; ++k) {
    const Float3 c = boxer.actor().evaluated_world(static_cast<anim::BodyPart>(k)).translation;
    for (int corner = 0; corner < 8; ++corner) {
      const Float3 p = c + Float3{corner & 1 ? kReach[k] : -kReach[k], corner & 2 ? kReach[k] : -kReach[k], corner & 4 ? kReach[k] : -kReach[k]};
      ImVec2 px;
      if (!project(m, p, static_cast<float>(width), static_cast<float>(height), px)) continue;
      r.x0 = std::min(r.x0, px.x), r.y0 = std::min(r.y0, px.y), r.x1 = std::max(r.x1, px.x), r.y1 = std::max(r.y1, px.y);
    }
  }
  return r;
}

Status run_window(sim::Bout& bout, std::array<const assets::Performer*, 2> corners, const std::array<assets::ActorLook, 2>& looks,
                  const WindowOptions& o, std::vector<std::uint8_t>* last_frame) {
  State s;
  s.bout = &bout;
  s.perception = o.perception;
  if (o.keyboard_red) {
    s.control[0] = 2;
    bout.boxer(0).set_control(Control::Actions);
  }
  auto opened = open_window(o, s);
  if (!opened) return opened.error();
  GLFWwindow* win = opened.value();
  auto renderer = Renderer::create(corners, bout.config().ring.half_size);
  Status result;
  if (!renderer) {
    result = renderer.error();
  } else {
    double sim_debt = 0, last = glfwGetTime();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);
    std::vector<HudPanel> panels = hud_layout(bout, fw, fh);  // the first frame's, before ImGui has drawn one
    for (int frame = 0; !glfwWindowShouldClose(win) && (o.frames == 0 || frame < o.frames); ++frame) {
      glfwPollEvents();
      advance(s, bout, o, sim_debt, last);
      orbit_with_mouse(win, s);
      int w = 0, h = 0;
      glfwGetFramebufferSize(win, &w, &h);
      const float aspect = h > 0 ? float(w) / float(h) : 1.0f;
      frame_clear_of(s.broadcast, panels, w, h);
      const Camera cam = camera_for(s, aspect);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      (*renderer)->draw(bout, looks, cam, w, h);
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      if (s.perception) draw_cones(s, cam.view_projection(aspect), float(w), float(h));
      hud(s);
      ImGui::Render();
      panels = current_panels();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      if (o.frames > 0 && frame == o.frames - 1) capture_last(o, s, cam, w, h, last_frame);
      glfwSwapBuffers(win);
    }
  }
  if (renderer) renderer.value().reset();  // release GL objects while the context lives
  close_window(win);
  return result;
}

}  // namespace ringside::viewer
