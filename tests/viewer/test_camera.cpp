// The broadcast camera (docs/viewer.md, "The broadcast camera") over simulated bouts, without GL:
// it turns no faster than 60 deg/s except at a round start's cut, keeps both boxers' heads and feet
// in frame, stays outside the ropes and high enough to see both heads and chests over the top rope,
// is never inside a boxer, and the same bout gives the same cameras.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/viewer/broadcast_camera.hpp"
#include "shipped_tree.hpp"

using namespace ringside;
using anim::Float3;

namespace {

constexpr float kPi = 3.14159265f;
constexpr float kAspect = 16.0f / 9;

struct Ndc {
  float x, y, w;
};

Ndc project(const std::array<float, 16>& m, Float3 p) {
  const float x = m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], y = m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
              w = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
  return {x / w, y / w, w};
}

float heading_of(const viewer::Camera& c) { return std::atan2(c.target.x - c.eye.x, c.target.z - c.eye.z); }

// Height at which the straight line from `eye` to `p` crosses the ropes' square (half size h).
float height_over_ropes(Float3 eye, Float3 p, float h) {
  float t = 0;
  for (int axis = 0; axis < 2; ++axis) {
    const float e = axis == 0 ? eye.x : eye.z, q = axis == 0 ? p.x : p.z;
    if (std::abs(e) > h) t = std::max(t, (std::copysign(h, e) - e) / (q - e));
  }
  return eye.y + t * (p.y - eye.y);
}

// Distance from `p` to the segment a..b.
float to_segment(Float3 p, Float3 a, Float3 b) {
  const Float3 ab = b - a;
  const float len2 = dot(ab, ab);
  const float t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return length(p - (a + ab * t));
}

Float3 transform_point(const anim::Transform& t, Float3 p) { return t.translation + rotate(t.rotation, p); }

struct Figures {
  int frames = 0, cuts = 0, round_starts = 0;
  float worst_turn_deg_s = 0;        // outside cuts
  float worst_frame_margin = 2;      // the least distance of a head or foot from the frame's edge (NDC)
  float lowest_sight_over_rope = 9;  // metres above the top rope, sight lines to heads and chests
  float nearest_outside_ropes = 9;   // the eye's distance outside the ropes' square
  float nearest_body = 9;            // the eye's distance from the nearest hit volume's surface
  int rope_across_feet = 0;          // frames where a sight line to a foot passes under the top rope
  std::vector<float> azimuths;
};

// Steps a bout at its 10 ms for `seconds`, updating the camera at 30 Hz, and measures every frame.
Figures run_bout(float seconds, std::uint64_t seed, sim::BoutConfig cfg = {}) {
  static const auto asset = std::move(assets::load_bout(RINGSIDE_MINI_BOUT)).value();
  cfg.seed = seed;
  auto bout = std::move(sim::Bout::create(asset.performers[0].animation, {}, {}, ringside_test::shipped_tree(), cfg)).value();
  viewer::BroadcastCameraOptions o;
  o.ring_half_size = cfg.ring.half_size;
  viewer::BroadcastCamera camera(o);
  Figures f;
  const float h = cfg.ring.half_size, dt = 1.0f / 30;
  int round = 0;
  float last_heading = 0;
  for (double frame_time = 0; frame_time < seconds && !bout.finished(); frame_time += dt) {
    while (bout.clock() < frame_time && !bout.finished()) bout.step();
    bout.evaluate_for_drawing();
    const auto cam = camera.update(bout, dt, kAspect);
    const auto m = cam.view_projection(kAspect);
    if (bout.round() != round) ++f.round_starts, round = bout.round();
    f.cuts += camera.cut();
    const float heading = heading_of(cam);
    if (f.frames > 0 && !camera.cut())
      f.worst_turn_deg_s = std::max(f.worst_turn_deg_s, std::abs(std::remainder(heading - last_heading, 2 * kPi)) / dt * 180 / kPi);
    last_heading = heading;
    f.azimuths.push_back(heading);
    f.nearest_outside_ropes = std::min(f.nearest_outside_ropes, std::max(std::abs(cam.eye.x), std::abs(cam.eye.z)) - h);
    for (int i = 0; i < 2; ++i) {
      const auto& actor = bout.boxer(i).actor();
      for (auto part : {anim::BodyPart::Head, anim::BodyPart::LeftFoot, anim::BodyPart::RightFoot}) {
        const auto p = project(m, actor.evaluated_world(part).translation);
        EXPECT_GT(p.w, 0) << "frame " << f.frames << ": boxer " << i << " behind the camera";
        f.worst_frame_margin = std::min({f.worst_frame_margin, 1 - std::abs(p.x), 1 - std::abs(p.y)});
      }
      for (auto part : {anim::BodyPart::Head, anim::BodyPart::Chest}) {
        const Float3 p = actor.evaluated_world(part).translation;
        if (std::abs(p.x) < h && std::abs(p.z) < h) f.lowest_sight_over_rope = std::min(f.lowest_sight_over_rope, height_over_ropes(cam.eye, p, h) - 1.27f);
      }
      bool feet_behind_rope = false;
      for (auto part : {anim::BodyPart::LeftFoot, anim::BodyPart::RightFoot}) {
        const Float3 p = actor.evaluated_world(part).translation;
        if (std::abs(p.x) < h && std::abs(p.z) < h) feet_behind_rope |= height_over_ropes(cam.eye, p, h) < 1.27f;
      }
      f.rope_across_feet += feet_behind_rope;
      for (const auto& v : actor.set().body.volumes) {
        const auto t = actor.evaluated_world(v.node);
        f.nearest_body = std::min(f.nearest_body, to_segment(cam.eye, transform_point(t, v.a), transform_point(t, v.b)) - v.radius);
      }
    }
    ++f.frames;
  }
  return f;
}

}  // namespace

// Over 70 s of bout with 25 s rounds (two round starts after the first), at 30 camera updates a second.
TEST(BroadcastCamera, TurnsSmoothlyFramesBothBoxersAndSeesThemOverTheRopes) {
  sim::BoutConfig cfg;
  cfg.round_s = 25, cfg.rest_s = 5;
  const Figures f = run_bout(70, 3, cfg);
  ASSERT_GE(f.frames, 60 * 30) << "at least 60 s of bout";
  EXPECT_GE(f.round_starts, 3);
  EXPECT_LE(f.cuts, f.round_starts) << "a cut at most at each round start (the first frame is one)";
  EXPECT_GE(f.cuts, 1);
  EXPECT_LE(f.worst_turn_deg_s, 60) << "the azimuth's fastest turn between cuts";
  EXPECT_GT(f.worst_frame_margin, 0.02f) << "heads and feet inside the frame";
  EXPECT_GT(f.lowest_sight_over_rope, 0.02f) << "sight lines to heads and chests above the top rope";
  EXPECT_GT(f.nearest_outside_ropes, 0.9f) << "the eye outside the ropes";
  EXPECT_GT(f.nearest_body, 0.5f) << "the eye outside both boxers";
  EXPECT_LT(f.rope_across_feet, f.frames / 20) << "frames with the top rope in front of a boxer's feet";
  std::printf("camera over %d frames: %d cuts at %d round starts, fastest turn %.1f deg/s, frame margin %.3f, "
              "sight over the rope %.2f m, eye %.2f m outside the ropes, %.2f m from a boxer, rope across a boxer's feet in %d\n",
              f.frames, f.cuts, f.round_starts, f.worst_turn_deg_s, f.worst_frame_margin, f.lowest_sight_over_rope,
              f.nearest_outside_ropes, f.nearest_body, f.rope_across_feet);
}

TEST(BroadcastCamera, TheSameBoutGivesTheSameCameras) {
  const Figures a = run_bout(8, 5), b = run_bout(8, 5);
  ASSERT_EQ(a.azimuths.size(), b.azimuths.size());
  EXPECT_TRUE(a.azimuths == b.azimuths);
}

// The boxers' line swung through 90 degrees at once: the camera follows at no more than its rate,
// and gets there.
TEST(BroadcastCamera, ASwingOfTheBoxersLineIsFollowedAtTheRateLimit) {
  viewer::BroadcastCamera camera;
  camera.update(Float3{-0.6f, 1, 0}, Float3{0.6f, 1, 0}, 1.0f / 30, kAspect);
  const float start = camera.azimuth();
  camera.update(Float3{0, 1, -0.6f}, Float3{0, 1, 0.6f}, 1.0f / 30, kAspect);  // each moved 0.85 m: not a jump
  ASSERT_FALSE(camera.cut());
  float last = camera.azimuth(), fastest = 0;
  for (int i = 0; i < 150; ++i) {
    camera.update(Float3{0, 1, -0.6f}, Float3{0, 1, 0.6f}, 1.0f / 30, kAspect);
    fastest = std::max(fastest, std::abs(std::remainder(camera.azimuth() - last, 2 * kPi)) * 30 * 180 / kPi);
    last = camera.azimuth();
  }
  EXPECT_LE(fastest, 55.01f);
  EXPECT_GT(fastest, 40) << "it turned at speed";
  EXPECT_NEAR(std::abs(std::remainder(last - start, 2 * kPi)), kPi / 2, 0.02f) << "side-on to the new line";
}

// The line turned by 95 degrees and wavering +-12 degrees about that: the two sides are about equally
// near, and without hysteresis the camera would flip between them as it wavers; it keeps its side
// (turning the 95 degrees, not the 85 the other way). A boxer moved across the ring in one update cuts.
TEST(BroadcastCamera, HysteresisKeepsTheSideAndAJumpCuts) {
  viewer::BroadcastCamera camera;
  const auto place = [&](float a) {  // the line at `a` radians from the x axis
    return camera.update(Float3{-0.6f * std::cos(a), 1, -0.6f * std::sin(a)}, Float3{0.6f * std::cos(a), 1, 0.6f * std::sin(a)},
                         1.0f / 30, kAspect);
  };
  place(0);
  const float start = camera.azimuth();
  for (int i = 0; i < 150; ++i) {
    place((95 + 12 * std::sin(i * 0.6f)) * kPi / 180);
    ASSERT_FALSE(camera.cut()) << "update " << i;
  }
  // A turn of the line by a turns the heading of the same side by -a (headings are atan2(x, z)).
  EXPECT_LT(std::abs(std::remainder(camera.azimuth() - (start - 95 * kPi / 180), 2 * kPi)), 15 * kPi / 180) << "kept its side";
  EXPECT_EQ(camera.cuts(), 1);
  camera.update(Float3{-2.3f, 1, -2.3f}, Float3{2.3f, 1, 2.3f}, 1.0f / 30, kAspect);  // the corners
  EXPECT_TRUE(camera.cut());
  EXPECT_EQ(camera.cuts(), 2);
}

#include "ringside/viewer/window.hpp"

// The window's HUD at its default size (1280x720), laid out by ImGui without a window: five panels
// inside the window, none over another; over a minute of bout with the broadcast camera kept to what
// they leave free, neither boxer's projected box under a panel in any frame.
TEST(Hud, AtTheDefaultSizeThePanelsCoverNeitherEachOtherNorTheBoxers) {
  const viewer::WindowOptions defaults;
  const int w = defaults.width, h = defaults.height;
  ASSERT_GE(w, 1280);
  ASSERT_GE(h, 720);
  static const auto asset = std::move(assets::load_bout(RINGSIDE_MINI_BOUT)).value();
  sim::BoutConfig cfg;
  cfg.round_s = 25, cfg.rest_s = 5;
  cfg.seed = 7;
  auto bout = std::move(sim::Bout::create(asset.performers[0].animation, {}, {}, ringside_test::shipped_tree(), cfg)).value();
  viewer::BroadcastCamera camera;
  const float dt = 1.0f / 30, aspect = float(w) / float(h);
  std::vector<viewer::HudPanel> panels;
  int frames = 0, overlaps = 0;
  float nearest_px = 1e9f;  // the least gap between a boxer's box and a panel
  for (double frame_time = 0; frame_time < 62 && !bout.finished(); frame_time += dt, ++frames) {
    while (bout.clock() < frame_time && !bout.finished()) bout.step();
    bout.evaluate_for_drawing();
    if (frames % 15 == 0) {  // the panels' heights follow their text (a winner, a boxer down)
      panels = viewer::hud_layout(bout, w, h);
      ASSERT_EQ(panels.size(), 5u) << "Bout, Red, Punches, Blue, Keys";
      for (size_t i = 0; i < panels.size(); ++i) {
        const auto& r = panels[i].rect;
        ASSERT_TRUE(r.x0 >= 0 && r.y0 >= 0 && r.x1 <= w && r.y1 <= h && r.x1 - r.x0 > 100 && r.y1 - r.y0 > 40) << panels[i].name;
        for (size_t j = i + 1; j < panels.size(); ++j)
          ASSERT_FALSE(r.intersects(panels[j].rect)) << panels[i].name << " over " << panels[j].name;
      }
      const auto free = viewer::hud_free_region(panels, w, h);
      camera.set_frame_region(2 * free.x0 / w - 1, 2 * free.x1 / w - 1, 1 - 2 * free.y1 / h, 1 - 2 * free.y0 / h);
    }
    const auto vp = camera.update(bout, dt, aspect).view_projection(aspect);
    for (int i = 0; i < 2; ++i) {
      const auto box = viewer::projected_box(bout.boxer(i), vp, w, h);
      EXPECT_TRUE(box.x0 >= 0 && box.y0 >= 0 && box.x1 <= w && box.y1 <= h) << "frame " << frames << ": boxer " << i << " in the window";
      for (const auto& p : panels) {
        overlaps += box.intersects(p.rect);
        const float gap = std::max({p.rect.x0 - box.x1, box.x0 - p.rect.x1, p.rect.y0 - box.y1, box.y0 - p.rect.y1});
        nearest_px = std::min(nearest_px, gap);
      }
    }
  }
  EXPECT_GE(frames, 60 * 30);
  EXPECT_EQ(overlaps, 0) << "frames where a panel covered a boxer's box";
  std::printf("HUD at %dx%d over %d frames: %d overlaps, nearest boxer %.0f px from a panel\n", w, h, frames, overlaps, nearest_px);
}
