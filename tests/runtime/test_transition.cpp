// The transition jobs alone (no Actor): the crossfade's end points and smoothstep weight, Bollo's
// quintic, inertialization carrying the old pose's offset and velocity into the new clip, and every
// invalid input the jobs refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ringside/anim/transition.hpp"
#include "runtime_checks.hpp"

using namespace ringside;
using namespace ringside::anim;

namespace {

Transform at(Float3 p, float yaw) { return {p, yaw_rotation(yaw)}; }
float yaw_between(Quat a, Quat b) { return std::abs(std::remainder(yaw_of(a) - yaw_of(b), 6.2831853f)); }

}  // namespace

TEST(Transition, ACrossfadeGoesFromTheOldPoseToTheNewBySmoothstep) {
  const Transform from = at({0, 1, 0}, 0.0f), to = at({2, 1, 0}, 1.0f);
  EXPECT_NEAR(crossfade(from, to, 0, 0.2f).translation.x, 0, 1e-6);
  EXPECT_NEAR(crossfade(from, to, 0.2f, 0.2f).translation.x, 2, 1e-6);
  EXPECT_NEAR(crossfade(from, to, 0.5f, 0.2f).translation.x, 2, 1e-6) << "clamped past the blend";
  EXPECT_NEAR(crossfade(from, to, 0.1f, 0.2f).translation.x, 1, 1e-6) << "halfway: weight 0.5";
  EXPECT_NEAR(crossfade(from, to, 0.05f, 0.2f).translation.x, 2 * 0.15625f, 1e-6) << "u 0.25: 3u^2 - 2u^3";
  EXPECT_NEAR(yaw_between(crossfade(from, to, 0.1f, 0.2f).rotation, yaw_rotation(0.5f)), 0, 1e-5);
  std::vector<Transform> a{from, from}, b{to, to}, out(2);
  ASSERT_OK((CrossfadeJob{a, b, 0.1f, 0.2f, out}.run()));
  EXPECT_NEAR(out[1].translation.x, 1, 1e-6);
}

TEST(Transition, TheCrossfadeJobRefusesWhatItCannotBlend) {
  std::vector<Transform> a(3), b(3), out(3), shorter(2);
  EXPECT_FALSE((CrossfadeJob{a, shorter, 0, 0.2f, out}.run()).ok());
  EXPECT_FALSE((CrossfadeJob{a, b, 0, 0.2f, shorter}.run()).ok());
  for (float bad : {0.0f, -0.1f, std::nanf(""), INFINITY}) EXPECT_FALSE((CrossfadeJob{a, b, 0, bad, out}.run()).ok()) << bad;
  EXPECT_FALSE((CrossfadeJob{a, b, std::nanf(""), 0.2f, out}.run()).ok());
}

TEST(Transition, TheQuinticStartsWithTheOffsetAndItsVelocityAndEndsAtRest) {
  for (float x0 : {0.5f, -0.2f, 0.0f})
    for (float v0 : {3.0f, -1.0f, 0.0f}) {
      QuinticDecay d;
      d.init(x0, v0, 0.2f);
      EXPECT_NEAR(d.at(0), x0, 1e-6);
      EXPECT_NEAR((d.at(1e-4f) - d.at(0)) / 1e-4f, v0, 0.02f + 0.01f * std::abs(v0));
      EXPECT_EQ(d.at(0.2f), 0.0f);
      EXPECT_NEAR(d.at(0.2f - 1e-3f), 0, 1e-6);
    }
  QuinticDecay none;
  none.init(0.5f, 1.0f, 0);  // no interval: no offset at all
  EXPECT_EQ(none.at(0), 0.0f);
}

TEST(Transition, InertializationCarriesTheOldPoseAndItsVelocityIntoTheNewClip) {
  // The old pose moving +X at 1 m/s and turning at 2 rad/s; the new clip still, elsewhere.
  const float dt = 0.01f, h = 0.01f, blend = 0.2f;
  const std::vector<Transform> before{at({0, 1, 0}, 0.0f), at({0, 0, 0}, 0.0f)};
  const std::vector<Transform> from{at({0.01f, 1, 0}, 0.02f), at({0, 0, 0}, 0.0f)};
  const std::vector<Transform> to{at({0.5f, 1, 0}, 0.3f), at({0, 0, 0}, 0.0f)};
  std::vector<QuinticDecay3> rotation(2);
  QuinticDecay3 translation;
  ASSERT_OK((InertializeJob{from, before, to, to, dt, h, blend, 0, rotation, &translation}.run()));
  const Transform start = inertialize(to[0], rotation[0], &translation, 0);
  EXPECT_NEAR(start.translation.x, from[0].translation.x, 1e-5) << "starts where the old pose was";
  EXPECT_NEAR(yaw_between(start.rotation, from[0].rotation), 0, 1e-5);
  const Transform next = inertialize(to[0], rotation[0], &translation, 1e-4f);  // short: the offset accelerates hard
  EXPECT_NEAR((next.translation.x - start.translation.x) / 1e-4f, 1.0f, 0.05f) << "with the old velocity";
  EXPECT_NEAR(yaw_between(next.rotation, start.rotation) / 1e-4f, 2.0f, 0.1f);
  const Transform end = inertialize(to[0], rotation[0], &translation, blend);
  EXPECT_EQ(end.translation.x, to[0].translation.x) << "and ends on the new clip";
  EXPECT_NEAR(yaw_between(end.rotation, to[0].rotation), 0, 1e-6);
  EXPECT_EQ(inertialize(to[1], rotation[1], nullptr, 0).translation.y, 0.0f) << "no offset where the poses agree";
}

TEST(Transition, TheInertializeJobRefusesWhatItCannotOffset) {
  std::vector<Transform> p(3), shorter(2);
  std::vector<QuinticDecay3> r(3), r_short(2);
  QuinticDecay3 t;
  EXPECT_OK((InertializeJob{p, p, p, p, 0.01f, 0.01f, 0.2f, 0, r, &t}.run()));
  EXPECT_FALSE((InertializeJob{p, shorter, p, p, 0.01f, 0.01f, 0.2f, 0, r, &t}.run()).ok());
  EXPECT_FALSE((InertializeJob{p, p, shorter, p, 0.01f, 0.01f, 0.2f, 0, r, &t}.run()).ok());
  EXPECT_FALSE((InertializeJob{p, p, p, shorter, 0.01f, 0.01f, 0.2f, 0, r, &t}.run()).ok());
  EXPECT_FALSE((InertializeJob{p, p, p, p, 0.01f, 0.01f, 0.2f, 0, r_short, &t}.run()).ok());
  for (int root : {-1, 3}) EXPECT_FALSE((InertializeJob{p, p, p, p, 0.01f, 0.01f, 0.2f, root, r, &t}.run()).ok()) << root;
  EXPECT_FALSE((InertializeJob{p, p, p, p, 0.01f, 0.01f, 0.2f, 0, r, nullptr}.run()).ok());
  for (float bad : {0.0f, -0.01f, std::nanf(""), INFINITY}) {
    EXPECT_FALSE((InertializeJob{p, p, p, p, bad, 0.01f, 0.2f, 0, r, &t}.run()).ok()) << bad;
    EXPECT_FALSE((InertializeJob{p, p, p, p, 0.01f, bad, 0.2f, 0, r, &t}.run()).ok()) << bad;
  }
  for (float bad : {-0.1f, std::nanf(""), INFINITY}) EXPECT_FALSE((InertializeJob{p, p, p, p, 0.01f, 0.01f, bad, 0, r, &t}.run()).ok()) << bad;
}
