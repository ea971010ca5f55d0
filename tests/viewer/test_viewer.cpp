// The viewer headless on Mesa (EGL surfaceless): a frame shows both boxers where they are and the
// ring, frames change as the bout runs, and the GPU's skinning matches the CPU's SkinningJob.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/skin/skinning.hpp"
#include "ringside/viewer/broadcast_camera.hpp"
#include "ringside/viewer/headless.hpp"
#include "ringside/viewer/renderer.hpp"
#include "../runtime/runtime_checks.hpp"
#include "shipped_tree.hpp"

using namespace ringside;
using anim::Float3;
using vocabulary::ActionId;

namespace {

constexpr int W = 320, H = 200;

struct Scene {
  assets::BoutAsset asset = std::move(assets::load_bout(RINGSIDE_MINI_BOUT)).value();
  std::unique_ptr<viewer::HeadlessContext> ctx;
  std::unique_ptr<viewer::Renderer> renderer;
  std::unique_ptr<sim::Bout> bout;
  std::array<assets::ActorLook, 2> looks;
  int width = W, height = H;
  explicit Scene(int frame_width = W, int frame_height = H) : width(frame_width), height(frame_height) {
    auto c = viewer::HeadlessContext::create(width, height);
    if (!c) return;
    ctx = std::move(c).value();
    sim::BoutConfig cfg;
    bout = std::make_unique<sim::Bout>(std::move(sim::Bout::create(asset.performers[0].animation, {}, {}, ringside_test::shipped_tree(), cfg)).value());
    renderer = std::move(viewer::Renderer::create(asset, cfg.ring.half_size)).value();
    // Each corner in one pure colour, so a pixel tells whose it is.
    looks = {assets::default_look(asset.performers[0]), assets::default_look(asset.performers[0])};
    for (auto& c : looks[0].colours) c = {0, 1, 0, 1};
    for (auto& c : looks[1].colours) c = {0, 0, 1, 1};
  }
  viewer::BroadcastCamera broadcast;
  viewer::Camera view;  // the camera of the last frame
  viewer::Camera camera() const { return view; }
  // The camera moves on by `camera_dt` (0: the same state draws again from the same camera).
  std::vector<std::uint8_t> frame(float camera_dt = 1.0f / 30) {
    bout->evaluate_for_drawing();
    view = broadcast.update(*bout, camera_dt, float(width) / height);
    ctx->bind();
    renderer->draw(*bout, looks, view, width, height);
    return ctx->read_rgba();
  }
  // Pixel of a world point (x right, y down), by the camera's matrix.
  std::pair<int, int> project(Float3 p) const {
    const auto m = camera().view_projection(float(width) / height);
    const float x = m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], y = m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
                w = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
    return {static_cast<int>((x / w * 0.5f + 0.5f) * width), static_cast<int>((0.5f - y / w * 0.5f) * height)};
  }
};

// Pixels within `r` of (x, y) whose colour is mostly channel `c` (0 r, 1 g, 2 b).
int count_hue(const std::vector<std::uint8_t>& px, int x, int y, int r, int c) {
  int n = 0;
  for (int j = std::max(0, y - r); j < std::min(H, y + r); ++j)
    for (int i = std::max(0, x - r); i < std::min(W, x + r); ++i) {
      const auto* p = &px[(static_cast<size_t>(j) * W + i) * 4];
      if (p[c] > 60 && p[c] > 2 * p[(c + 1) % 3] && p[c] > 2 * p[(c + 2) % 3]) ++n;
    }
  return n;
}

}  // namespace

TEST(Viewer, AFrameShowsBothBoxersWhereTheyAreAndTheRing) {
  Scene s;
  if (!s.ctx) GTEST_FAIL() << "no headless EGL context (Mesa's libegl-mesa0 and libgl1-mesa-dri are installed by scripts/setup)";
  for (int i = 0; i < 50; ++i) s.bout->step();
  const auto px = s.frame();
  for (int corner = 0; corner < 2; ++corner) {
    const auto [x, y] = s.project(s.bout->boxer(corner).actor().world(anim::BodyPart::Chest).translation);
    ASSERT_TRUE(x > 0 && x < W && y > 0 && y < H) << "boxer " << corner << " in view";
    EXPECT_GT(count_hue(px, x, y, 6, corner == 0 ? 1 : 2), 20) << "boxer " << corner << "'s colour at his chest (" << x << ", " << y << ")";
    EXPECT_EQ(count_hue(px, x, y, 6, corner == 0 ? 2 : 1), 0) << "and not the other's";
  }
  // The canvas: bright grey at a point of it between the boxers and the near ropes.
  const Float3 a = s.bout->boxer(0).position(), b = s.bout->boxer(1).position();
  const auto cam = s.camera();
  const Float3 mid{(a.x + b.x) / 2, 0, (a.z + b.z) / 2};
  const Float3 toward{cam.eye.x - mid.x, 0, cam.eye.z - mid.z};
  const Float3 spot = mid + toward * (0.6f / length(toward));
  const auto [cx, cy] = s.project(spot);
  const auto* p = &px[(static_cast<size_t>(cy) * W + cx) * 4];
  EXPECT_GT(p[0], 120) << "canvas";
  EXPECT_LT(std::abs(int(p[0]) - int(p[2])), 40) << "grey";
  // The ropes: red pixels somewhere (the corners' colours are green and blue).
  EXPECT_GT(count_hue(px, W / 2, H / 2, W, 0), 100);
}

TEST(Viewer, FramesChangeWhileTheBoutRuns) {
  Scene s;
  if (!s.ctx) GTEST_FAIL() << "no headless EGL context";
  const auto first = s.frame();
  for (int i = 0; i < 60; ++i) s.bout->step();
  const auto later = s.frame();
  size_t changed = 0;
  for (size_t i = 0; i < first.size(); i += 4)
    changed += std::abs(int(first[i]) - int(later[i])) + std::abs(int(first[i + 1]) - int(later[i + 1])) > 30;
  EXPECT_GT(changed, 500u);
}

// Two viewers of two bouts made alike render the same frames at the main job's size, frame for
// frame across the bout (and those frames change, so a blank or frozen picture cannot pass).
TEST(Viewer, TheSameBoutRendersTheSameFramesAtFullSize) {
  constexpr int kWidth = 1280, kHeight = 720, kFrames = 6, kStepsBetween = 100;
  Scene a(kWidth, kHeight), b(kWidth, kHeight);
  if (!a.ctx || !b.ctx) GTEST_FAIL() << "no headless EGL context";
  std::vector<std::uint8_t> previous;
  for (int f = 0; f < kFrames; ++f) {
    for (int i = 0; i < kStepsBetween; ++i) {
      a.bout->step();
      b.bout->step();
    }
    const auto frame = a.frame();
    ASSERT_EQ(frame.size(), static_cast<size_t>(kWidth) * kHeight * 4);
    EXPECT_TRUE(frame == b.frame()) << "frame " << f << " (after " << (f + 1) * kStepsBetween << " steps) differs between the two viewers";
    EXPECT_TRUE(frame == a.frame(0)) << "frame " << f << " differs when drawn again";
    EXPECT_FALSE(frame == previous) << "frame " << f << " is the same picture as the one before";
    previous = frame;
  }
}

TEST(Viewer, TheCpuSkinnedFrameLooksLikeTheGpuSkinnedOne) {
  Scene s;
  if (!s.ctx) GTEST_FAIL() << "no headless EGL context";
  for (int i = 0; i < 40; ++i) s.bout->step();
  const auto gpu = s.frame();
  s.renderer->set_cpu_skinning(true);
  const auto cpu = s.frame(0);
  s.renderer->set_cpu_skinning(false);
  size_t differ = 0, boxer = 0;
  for (size_t i = 0; i < gpu.size(); i += 4) {
    differ += std::abs(int(gpu[i]) - int(cpu[i])) + std::abs(int(gpu[i + 1]) - int(cpu[i + 1])) + std::abs(int(gpu[i + 2]) - int(cpu[i + 2])) > 12;
    boxer += gpu[i + 1] > 2 * gpu[i] && gpu[i + 1] > 60;  // green: the red corner's look
  }
  EXPECT_GT(boxer, 100u);
  EXPECT_LT(differ, boxer / 20 + 10) << "pixels that differ between the two skinning paths";
}

TEST(Viewer, GpuSkinningMatchesTheCpuSkinningJob) {
  Scene s;
  if (!s.ctx) GTEST_FAIL() << "no headless EGL context";
  auto& actor = s.bout->boxer(0).actor();
  EXPECT_OK(actor.perform(ActionId::Cross));
  for (int i = 0; i < 25; ++i) s.bout->step();
  (void)actor.model();  // what skin_on_gpu reads
  const auto& mesh = *s.asset.performers[0].mesh;
  for (int lod = 0; lod < static_cast<int>(mesh.lods.size()); ++lod) {
    const auto gpu = s.renderer->skin_on_gpu(actor, lod);
    const auto& l = mesh.lods[lod];
    std::vector<anim::Float4x4> palette(mesh.skin_joints.size());
    ASSERT_TRUE((skin::PaletteJob{actor.model(), mesh.skin_joints, mesh.inverse_bind, palette}).run());
    std::vector<float> cpu(l.positions.size()), normals(l.normals.size());
    ASSERT_TRUE((skin::SkinningJob{palette, l.positions, l.normals, l.joints, l.weights, cpu, normals}).run());
    ASSERT_EQ(gpu.size(), cpu.size());
    double worst = 0;
    for (size_t i = 0; i < cpu.size(); ++i) worst = std::max(worst, double(std::abs(gpu[i] - cpu[i])));
    EXPECT_LT(worst, 1e-4) << "LOD " << lod << ": " << worst << " m";
  }
}

#include "ringside/viewer/keyboard.hpp"

TEST(Keyboard, KeysJabThenTurnAndASecondJabIsQueuedNotDroppedOrCutting) {
  auto asset = std::move(assets::load_bout(RINGSIDE_MINI_BOUT)).value();
  sim::BoutConfig cfg;
  cfg.ring.half_size = 20;
  auto bout = std::move(sim::Bout::create(asset.performers[0].animation, {}, {}, ringside_test::shipped_tree(), cfg)).value();
  auto& red = bout.boxer(0);
  bout.boxer(1).set_control(behaviour::Control::Actions);  // blue stands still
  // J: the jab starts.
  auto k = viewer::press_key(red, 'J', false);
  ASSERT_TRUE(k.handled);
  EXPECT_EQ(k.perform, anim::PerformResult::Started);
  EXPECT_EQ(red.control(), behaviour::Control::Actions);
  const int first = red.actor().clip();
  for (int i = 0; i < 10; ++i) bout.step();
  // J again during the jab: queued, and the first jab plays on.
  k = viewer::press_key(red, 'J', false);
  EXPECT_EQ(k.perform, anim::PerformResult::Queued);
  EXPECT_EQ(red.actor().queued_action(), "jab");  // what the HUD shows
  EXPECT_EQ(red.actor().clip(), first);
  EXPECT_EQ(viewer::press_key(red, 'K', false).perform, anim::PerformResult::AlreadyQueued);
  // The first jab plays to its end, with the second waiting; then the second starts at once.
  bool finished = false;
  for (int i = 0; i < 200 && !finished; ++i) {
    bout.step();
    for (const auto& e : red.actor().player().events()) finished |= e.type == anim::ActorEventType::ActionFinished;
    if (!finished) {
      ASSERT_EQ(red.actor().queued_action(), "jab") << "step " << i;
    }
  }
  ASSERT_TRUE(finished);
  EXPECT_EQ(red.actor().action(), "jab") << "the queued jab followed the first";
  EXPECT_LT(red.actor().time(), 0.02f);
  EXPECT_EQ(red.actor().player().queued(), -1);
  // E (after the jab): a small turn to the boxer's right.
  for (int i = 0; i < 200 && !red.actor().idle(); ++i) bout.step();
  const float yaw0 = red.actor().placement().yaw;
  k = viewer::press_key(red, 'E', false);
  EXPECT_EQ(k.perform, anim::PerformResult::Started);
  for (int i = 0; i < 200 && !red.actor().idle(); ++i) bout.step();
  EXPECT_LT(std::remainder(red.actor().placement().yaw - yaw0, 6.2831853f), -0.1f) << ringside_test::name_of(k.action) << " turned right";
  // 5: the corner now acts on the attack intention by itself.
  k = viewer::press_key(red, '5', false);
  EXPECT_TRUE(k.intention);
  EXPECT_EQ(red.control(), behaviour::Control::Intentions);
  EXPECT_FALSE(viewer::press_key(red, 'Z', false).handled);
}
