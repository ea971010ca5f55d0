// The runtime's math and Actionset choice on hand-made inputs: slerp against the textbook formula
// in double precision, and the Actionset's matrix product (paper 2.1.3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ringside/anim/math.hpp"
#include "ringside/anim/repertoire.hpp"
#include "ringside/core/rng.hpp"
#include "ringside/core/vocabulary.hpp"

using namespace ringside;
using namespace ringside::anim;
using namespace ringside::vocabulary;

namespace {

// A double-precision quaternion (x, y, z, w): the reference, apart from the code under test.
struct DQuat {
  double x = 0, y = 0, z = 0, w = 1;
};
double dot(const DQuat& a, const DQuat& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
DQuat scaled(const DQuat& q, double s) { return {q.x * s, q.y * s, q.z * s, q.w * s}; }
DQuat sum(const DQuat& a, const DQuat& b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
DQuat normalized(const DQuat& q) { return scaled(q, 1 / std::sqrt(dot(q, q))); }

// Slerp the textbook way, the short way round.
DQuat ref_slerp(DQuat a, DQuat b, double t) {
  double d = dot(a, b);
  if (d < 0) b = scaled(b, -1), d = -d;
  const double th = std::acos(std::min(1.0, d));
  if (th < 1e-12) return a;
  return scaled(sum(scaled(a, std::sin((1 - t) * th)), scaled(b, std::sin(t * th))), 1 / std::sin(th));
}

// Largest component difference, either sign of the quaternion.
double qdist(Quat a, const DQuat& b) {
  const DQuat q{a.x, a.y, a.z, a.w};
  const double s = dot(q, b) < 0 ? -1 : 1;
  return std::max({std::abs(q.x - s * b.x), std::abs(q.y - s * b.y), std::abs(q.z - s * b.z), std::abs(q.w - s * b.w)});
}

}  // namespace

TEST(RuntimeMath, SlerpMatchesTheTextbookFormula) {
  std::mt19937 g(7);
  std::normal_distribution<double> n;
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const DQuat a = normalized({n(g), n(g), n(g), n(g)});
    const double spread = (i % 4 + 1) * 0.3;  // up to beyond 120 degrees apart
    DQuat b = normalized({a.x + spread * n(g), a.y + spread * n(g), a.z + spread * n(g), a.w + spread * n(g)});
    if (i % 3 == 0) b = scaled(b, -1);  // the short way round regardless of sign
    const double t = (i % 11) / 10.0;
    const Quat r = slerp({float(a.x), float(a.y), float(a.z), float(a.w)}, {float(b.x), float(b.y), float(b.z), float(b.w)}, float(t));
    worst = std::max(worst, qdist(r, ref_slerp(a, b, t)));
  }
  EXPECT_LT(worst, 2e-6);
}

TEST(RuntimeRepertoire, HandBuiltActionsetPicksTheMatrixProduct) {
  const int na = attribute_count();
  ASSERT_EQ(na, 7);
  Actionset s{"jab", {10, 11, 12}, std::vector<float>(3 * na, 0.0f)};
  const int energetic = attribute_index("energetic"), tired = attribute_index("tired"), skilled = attribute_index("skilled");
  s.weights[0 * na + energetic] = 0.9f, s.weights[0 * na + tired] = 0.1f;
  s.weights[1 * na + energetic] = 0.2f, s.weights[1 * na + tired] = 0.8f;
  s.weights[2 * na + skilled] = 0.6f, s.weights[2 * na + tired] = 0.3f;
  Rng rng;
  std::vector<float> attr(na, 0.0f);
  attr[energetic] = 1;  // scores 0.9, 0.2, 0
  EXPECT_EQ(choose_clip(s, attr, rng, 0), 10);
  attr[energetic] = 0, attr[tired] = 1;  // 0.1, 0.8, 0.3
  EXPECT_EQ(choose_clip(s, attr, rng, 0), 11);
  attr[tired] = 0.5f, attr[skilled] = 1;  // 0.05, 0.4, 0.75
  EXPECT_EQ(choose_clip(s, attr, rng, 0), 12);
  std::fill(attr.begin(), attr.end(), 0.0f);  // all zero: the earlier clip wins the tie
  EXPECT_EQ(choose_clip(s, attr, rng, 0), 10);
  EXPECT_EQ(choose_clip(s, std::vector<float>(3, 0.0f), rng, 0), -1);  // wrong attribute count
  EXPECT_EQ(choose_clip(Actionset{"x", {}, {}}, attr, rng, 0), -1);
}

