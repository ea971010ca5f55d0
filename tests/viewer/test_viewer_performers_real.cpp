// The viewer with two performers (docs/viewer.md): a headless frame of a bout whose corners are
// different skeletons (the mini boxer, 21 joints, and CMU subject 1, 31) shows each drawn with his
// own performer's mesh and palette, and the GPU skins each corner's mesh as the CPU's SkinningJob
// does. Reads the asset cli.duo_bout_pack packs (fixture duo_bout; the raw take 01_01.bvh).
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/skin/skinning.hpp"
#include "ringside/viewer/broadcast_camera.hpp"
#include "ringside/viewer/headless.hpp"
#include "ringside/viewer/renderer.hpp"
#include "shipped_tree.hpp"

using namespace ringside;

namespace {

constexpr int W = 320, H = 200;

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

TEST(ViewerPerformers, EachCornerIsDrawnWithHisPerformersMesh) {
  auto loaded = assets::load_bout(RINGSIDE_DUO_BOUT);
  ASSERT_TRUE(loaded.ok()) << loaded.error().format();
  const auto& asset = loaded.value();
  const assets::Performer *mini = asset.find("mini"), *cmu = asset.find("cmu01");
  ASSERT_TRUE(mini && cmu);
  auto ctx = viewer::HeadlessContext::create(W, H);
  if (!ctx) GTEST_FAIL() << "no headless EGL context";
  sim::BoutConfig cfg;
  auto bout = sim::Bout::create({mini->animation, cmu->animation}, {}, {}, ringside_test::shipped_tree(), cfg);
  ASSERT_TRUE(bout.ok()) << bout.error().format();
  auto renderer = viewer::Renderer::create({mini, cmu}, cfg.ring.half_size);
  ASSERT_TRUE(renderer.ok()) << renderer.error().format();
  // A mesh with the other's skin would be refused by the palette (21 against 31 joints) and not drawn.
  std::array<assets::ActorLook, 2> looks = {assets::default_look(*mini), assets::default_look(*cmu)};
  for (auto& c : looks[0].colours) c = {0, 1, 0, 1};
  for (auto& c : looks[1].colours) c = {0, 0, 1, 1};
  for (int i = 0; i < 50; ++i) bout->step();
  bout->evaluate_for_drawing();
  const auto cam = viewer::BroadcastCamera().update(bout.value(), 1.0f / 30, float(W) / H);
  (*ctx)->bind();
  (*renderer)->draw(bout.value(), looks, cam, W, H);
  const auto px = (*ctx)->read_rgba();
  const auto m = cam.view_projection(float(W) / H);
  for (int corner = 0; corner < 2; ++corner) {
    const auto p = bout->boxer(corner).actor().world(anim::BodyPart::Chest).translation;
    const float x = m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], y = m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
                w = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
    const int sx = static_cast<int>((x / w * 0.5f + 0.5f) * W), sy = static_cast<int>((0.5f - y / w * 0.5f) * H);
    ASSERT_TRUE(sx > 0 && sx < W && sy > 0 && sy < H) << "boxer " << corner << " in view";
    EXPECT_GT(count_hue(px, sx, sy, 6, corner == 0 ? 1 : 2), 20) << "boxer " << corner << "'s colour at his chest (" << sx << ", " << sy << ")";
  }
  // The GPU skins each corner's own mesh as the CPU does, and the frame shows that mesh: its
  // CPU-skinned vertices fall on pixels of his colour (not on another mesh posed by his bones).
  for (int corner = 0; corner < 2; ++corner) {
    const auto& actor = bout->boxer(corner).actor();
    const auto& mesh = *(corner == 0 ? mini : cmu)->mesh;
    const auto gpu = (*renderer)->skin_on_gpu(actor, 0, corner);
    std::vector<anim::Float4x4> palette(mesh.skin_joints.size());
    ASSERT_TRUE((skin::PaletteJob{actor.evaluated_model(), mesh.skin_joints, mesh.inverse_bind, palette}).run());
    const auto& l = mesh.lods[0];
    std::vector<float> cpu(l.positions.size()), normals(l.normals.size());
    ASSERT_TRUE((skin::SkinningJob{palette, l.positions, l.normals, l.joints, l.weights, cpu, normals}).run());
    ASSERT_EQ(gpu.size(), cpu.size()) << "corner " << corner << "'s mesh";
    double worst = 0;
    for (size_t i = 0; i < cpu.size(); ++i) worst = std::max(worst, double(std::abs(gpu[i] - cpu[i])));
    EXPECT_LT(worst, 1e-4) << "corner " << corner << ": " << worst << " m";
    int on = 0, seen = 0;
    for (size_t v = 0; v + 2 < cpu.size(); v += 3 * 37) {
      const float x = m[0] * cpu[v] + m[4] * cpu[v + 1] + m[8] * cpu[v + 2] + m[12],
                  y = m[1] * cpu[v] + m[5] * cpu[v + 1] + m[9] * cpu[v + 2] + m[13],
                  w = m[3] * cpu[v] + m[7] * cpu[v + 1] + m[11] * cpu[v + 2] + m[15];
      const int sx = static_cast<int>((x / w * 0.5f + 0.5f) * W), sy = static_cast<int>((0.5f - y / w * 0.5f) * H);
      if (sx < 2 || sx >= W - 2 || sy < 2 || sy >= H - 2) continue;
      ++seen;
      on += count_hue(px, sx, sy, 2, corner == 0 ? 1 : 2) > 0;
    }
    ASSERT_GT(seen, 50);
    EXPECT_GT(on, seen * 9 / 10) << "corner " << corner << ": " << on << " of " << seen << " of his mesh's vertices on his pixels";
  }
}
