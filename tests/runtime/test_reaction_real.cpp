// Reactions and guards on the packed bout (the bout.glb that cli.pack_draco packs, fixture
// bout_glb): for both performers' skeletons (a two-node spine and neck, and CMU's three and three
// with fists on the wrists) in both stances, over their guard clip: a straight head snap turns the
// head by 25 degrees at its peak, back, and a body blow folds the chest by 20, with the feet still
// and the unlayered pose exactly once decayed; a slip moves the head centre by the asked distance
// within 3 mm; a guard brings both gloves within 3 cm of their places.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/anim/actor.hpp"
#include "ringside/assets/bout_asset.hpp"
#include "runtime_checks.hpp"

using namespace ringside;
using namespace ringside::anim;

namespace {
float dist(Float3 a, Float3 b) { return length(a - b); }
Float3 at(const Float4x4& m) { return {m.m[12], m.m[13], m.m[14]}; }
float angle_between(Quat a, Quat b) { return 2 * std::acos(std::min(std::abs(normalize(a * conjugate(b)).w), 1.0f)); }
double apart(Actor& a, Actor& b) {
  const auto ma = a.model(), mb = b.model();
  double w = 0;
  for (size_t n = 0; n < ma.size(); ++n) w = std::max(w, double(dist(at(ma[n]), at(mb[n]))));
  return w;
}
Float3 fist_centre(Actor& a, int fist_node, BodyPart part) {
  for (const auto& v : a.set().body.volumes)
    if (v.part == part && v.node == fist_node) {
      const Transform w = a.world(v.node);
      return w.translation + rotate(w.rotation, (v.a + v.b) * 0.5f);
    }
  return a.world(fist_node).translation;
}
constexpr float kDeg = 3.14159265f / 180;
}  // namespace

TEST(ReactionReal, BothPerformersFlinchSlipAndGuardAsAsked) {
  auto bout = assets::load_bout(RINGSIDE_TEST_OUT "/cli/bout.glb");
  ASSERT_OK(bout);
  const Placement place{0.5f, -0.2f, 0.4f};
  const Float3 ahead = rotate(yaw_rotation(place.yaw), {0, 0, 1}), left = rotate(yaw_rotation(place.yaw), {1, 0, 0});
  for (const auto& performer : bout.value().performers)
    for (bool mirror : {false, true}) {
      const auto& set = performer.animation;
      ActorOptions o;
      o.mirror = mirror;
      const auto pair = [&] {
        std::array<Actor, 2> p{Actor::create(set, o).value(), Actor::create(set, o).value()};
        for (Actor& a : p) a.set_placement(place);
        return p;
      };
      const std::string who = performer.id + (mirror ? " mirrored" : "");
      // Flinches, head and body.
      for (auto part : {FlinchPart::Head, FlinchPart::Body}) {
        auto p = pair();
        ASSERT_OK(p[0].flinch(ahead * -1.0f, 1, part));
        for (int i = 0; i < 6; ++i) p[0].step(0.01f), p[1].step(0.01f);
        const BodyPart turned = part == FlinchPart::Head ? BodyPart::Head : BodyPart::Chest;
        EXPECT_NEAR(angle_between(p[0].world(turned).rotation, p[1].world(turned).rotation), (part == FlinchPart::Head ? 25 : 20) * kDeg,
                    0.3f * kDeg)
            << who;
        const Float3 moved = p[0].head_centre() - p[1].head_centre();
        if (part == FlinchPart::Head) {
          EXPECT_GT(dot(moved, ahead * -1.0f), 0.03f) << who << ": back";
        } else {
          EXPECT_GT(dot(moved, ahead), 0.08f) << who << ": folded forward";
        }
        for (int i = 0; i < 40; ++i) {
          p[0].step(0.01f), p[1].step(0.01f);
          for (BodyPart f : {BodyPart::LeftFoot, BodyPart::RightFoot, BodyPart::Pelvis})
            ASSERT_LT(dist(p[0].world(f).translation, p[1].world(f).translation), 1e-6f) << who;
        }
        EXPECT_EQ(apart(p[0], p[1]), 0.0) << who;
      }
      // A slip.
      {
        auto p = pair();
        for (int i = 0; i < 30; ++i) {
          ASSERT_OK(p[0].slip(left * -1.0f, 0.12f));
          p[0].step(0.01f), p[1].step(0.01f);
        }
        const Float3 moved = p[0].head_centre() - p[1].head_centre();
        EXPECT_NEAR(dot(moved, left * -1.0f), 0.12f, 0.003f) << who;
        EXPECT_LT(std::abs(dot(moved, ahead)), 0.03f) << who;
      }
      // A guard in front of the head.
      {
        auto p = pair();
        p[1].step(0.01f), p[0].step(0.01f);
        const Float3 point = p[1].head_centre() + ahead * 0.3f + Float3{0, -0.05f, 0};
        for (int i = 0; i < 25; ++i) {
          ASSERT_OK(p[0].guard_to(point));
          p[0].step(0.01f), p[1].step(0.01f);
        }
        const GuardReport& r = p[0].guard_report();
        for (int g = 0; g < 2; ++g) {
          const Float3 fist = fist_centre(p[0], r.fist_node[g], g == 0 ? BodyPart::LeftFist : BodyPart::RightFist);
          EXPECT_TRUE(r.reached[g]) << who << " glove " << g;
          EXPECT_LT(dist(fist, r.goal[g]), 0.03f) << who << " glove " << g;
        }
      }
    }
}
