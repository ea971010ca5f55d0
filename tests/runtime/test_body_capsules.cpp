// Body capsules (runtime/sim/body_capsules): segment distances against a brute-force search, the
// limbs found on the mini boxer's skeleton, and overlaps between two placed bodies.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/core/rng.hpp"
#include "ringside/sim/body_capsules.hpp"

namespace {

using namespace ringside;
using anim::Float3;
using sim::CapsuleGroup;

float brute_distance(Float3 p0, Float3 p1, Float3 q0, Float3 q1) {
  float best = 1e9f;
  for (int i = 0; i <= 400; ++i)
    for (int j = 0; j <= 400; ++j) best = std::min(best, length(lerp(p0, p1, i / 400.0f) - lerp(q0, q1, j / 400.0f)));
  return best;
}

TEST(BodyCapsules, SegmentDistanceMatchesABruteForceSearch) {
  Rng rng{7};
  const auto r = [&] { return rng.uniform() * 2 - 1; };
  for (int k = 0; k < 40; ++k) {
    const Float3 p0{r(), r(), r()}, p1{r(), r(), r()}, q0{r(), r(), r()};
    const Float3 q1 = k % 5 == 0 ? q0 : Float3{r(), r(), r()};  // some points (spheres)
    Float3 cp, cq;
    const float d = sim::segment_distance(p0, p1, q0, q1, &cp, &cq);
    EXPECT_NEAR(d, brute_distance(p0, p1, q0, q1), 6e-3f) << k;
    EXPECT_NEAR(length(cp - cq), d, 1e-5f);
  }
  // Parallel and crossing segments.
  EXPECT_NEAR(sim::segment_distance({0, 0, 0}, {1, 0, 0}, {0.5f, 0.3f, 0}, {2, 0.3f, 0}), 0.3f, 1e-6f);
  EXPECT_NEAR(sim::segment_distance({-1, 0, 0}, {1, 0, 0}, {0, -1, 0.2f}, {0, 1, 0.2f}), 0.2f, 1e-6f);
}

const assets::BoutAsset& mini() {
  static const assets::BoutAsset a = std::move(assets::load_bout(RINGSIDE_MINI_BOUT)).value();
  return a;
}

std::vector<anim::Transform> rest_world(const anim::Skeleton& s, anim::Transform placement) {
  std::vector<anim::Transform> w(s.size());
  for (size_t i = 0; i < s.size(); ++i) w[i] = s.parents[i] < 0 ? placement * s.rest[i] : w[s.parents[i]] * s.rest[i];
  return w;
}

TEST(BodyCapsules, FindsBothArmsAndLegsOnTheSkeleton) {
  const auto& set = *mini().performers[0].animation;
  const auto body = sim::BodyCapsules::build(set);
  int groups[5] = {};
  for (const auto& c : body.capsules) ++groups[static_cast<int>(c.group)];
  EXPECT_EQ(groups[static_cast<int>(CapsuleGroup::Head)], 1);
  EXPECT_EQ(groups[static_cast<int>(CapsuleGroup::Torso)], 2);
  EXPECT_EQ(groups[static_cast<int>(CapsuleGroup::Glove)], 2);
  EXPECT_EQ(groups[static_cast<int>(CapsuleGroup::Arm)], 4);   // upper and lower arm, both sides
  EXPECT_EQ(groups[static_cast<int>(CapsuleGroup::Leg)], 2 + 4);  // the feet, thighs and shins
  // A limb bone is a real bone: between 15 and 60 cm in the rest pose.
  const auto w = rest_world(set.skeleton, {});
  for (const auto& c : body.capsules)
    if (c.node_b >= 0) {
      const float l = length(w[c.node].translation - w[c.node_b].translation);
      EXPECT_GT(l, 0.15f) << set.skeleton.names[c.node];
      EXPECT_LT(l, 0.6f) << set.skeleton.names[c.node];
    }
}

TEST(BodyCapsules, TwoBodiesOverlapOnlyWhenClose) {
  const auto& set = *mini().performers[0].animation;
  const auto body = sim::BodyCapsules::build(set);
  std::vector<sim::WorldCapsule> a, b;
  const auto wa = rest_world(set.skeleton, {});
  body.place([&](int n) { return wa[n]; }, a);
  for (float gap : {2.0f, 0.1f}) {
    const auto wb = rest_world(set.skeleton, {{0, 0, gap}, anim::yaw_rotation(3.14159265f)});
    body.place([&](int n) { return wb[n]; }, b);
    const auto o = sim::deepest_overlap(a, b);
    if (gap > 1) EXPECT_LT(o.depth, 0) << "two metres apart";
    else {
      EXPECT_GT(o.depth, 0.05f) << "10 cm apart, face to face";
      EXPECT_GT(o.normal.z, 0.5f) << "from A towards B";
    }
  }
  // Only the legs: the filter sees them.
  const auto wb = rest_world(set.skeleton, {{0, 0, 0.1f}, anim::yaw_rotation(3.14159265f)});
  body.place([&](int n) { return wb[n]; }, b);
  const auto legs = sim::deepest_overlap(a, b, [](CapsuleGroup x, CapsuleGroup y) { return x == CapsuleGroup::Leg && y == CapsuleGroup::Leg; });
  EXPECT_EQ(legs.a, CapsuleGroup::Leg);
  EXPECT_EQ(legs.b, CapsuleGroup::Leg);
}

}  // namespace
