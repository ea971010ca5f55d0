// simplify --cubic's pieces (cubic.hpp): the pipeline sampler's Hermite evaluation against curves
// known in closed form, the fit on a smooth track (few cubic keys where LINEAR needs many, every
// source sample within the tolerance), the glTF round trip of CUBICSPLINE keys, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/motion/cubic.hpp"
#include "ringside/motion/simplify.hpp"

using namespace ringside::pipeline;

namespace {

// p(t) = t^3 on [0, 2] from two keys: values 0 and 8, slopes 0 and 12 per second. A cubic Hermite
// segment reproduces a cubic exactly, so any sample is t^3; the slope is per second, scaled by the
// 2 s interval when sampled (a sampler that forgot the scale would give 0.5 at t = 1).
Track cube_track() {
  Track t;
  t.path = TrackPath::Translation;
  t.interpolation = Interpolation::CubicSpline;
  t.times = {0, 2};
  t.values = {0, 0, 0, 8, -8, 1};
  t.in_tangents = {99, 99, 99, 12, -12, 0};  // key 0's in-tangent is never used
  t.out_tangents = {0, 0, 0, 99, 99, 99};    // nor the last key's out-tangent
  return t;
}

TEST(CubicSampler, HermiteReproducesACubicWithTheIntervalScale) {
  const Track t = cube_track();
  for (double x : {0.0, 0.25, 1.0, 1.5, 1.9, 2.0}) {
    const glm::dvec3 p = sample_translation(t, x);
    EXPECT_NEAR(p.x, x * x * x, 1e-9) << x;
    EXPECT_NEAR(p.y, -x * x * x, 1e-9) << x;
    EXPECT_NEAR(p.z, 1 - std::pow(1 - x / 2, 2) * (1 + x), 1e-9) << x;  // h01 on [0, 2]
  }
  // Clamped outside the keys, to the values (not the unused tangents).
  EXPECT_NEAR(sample_translation(t, -1).x, 0, 1e-12);
  EXPECT_NEAR(sample_translation(t, 5).x, 8, 1e-12);
}

TEST(CubicSampler, RotationsAreNormalizedAfterTheHermite) {
  // From identity to a half-way quaternion with tangents that bulge the raw curve off the sphere.
  Track t;
  t.path = TrackPath::Rotation;
  t.interpolation = Interpolation::CubicSpline;
  const double s = std::sqrt(0.5);
  t.times = {0, 1};
  t.values = {0, 0, 0, 1, 0, static_cast<float>(s), 0, static_cast<float>(s)};
  t.in_tangents = {0, 0, 0, 0, 0, 1, 0, 0};
  t.out_tangents = {0, 1, 0, 0, 0, 0, 0, 0};
  const glm::dquat q = sample_rotation(t, 0.5);
  // Raw Hermite at u = 0.5: 0.5 v0 + 0.125 m0 + 0.5 v1 - 0.125 m1, then normalized.
  const glm::dquat raw(0.5 + 0.5 * s, 0, 0.125 + 0.5 * s - 0.125, 0);
  const glm::dquat expect = glm::normalize(raw);
  EXPECT_NEAR(glm::length(q), 1.0, 1e-12);
  EXPECT_NEAR(q.w, expect.w, 1e-7);
  EXPECT_NEAR(q.y, expect.y, 1e-7);
}

// 2 s at 120 Hz of smooth motion: a translation along a sine and a rotation whose angle is one.
Track smooth(TrackPath path) {
  Track t;
  t.path = path;
  for (int k = 0; k <= 240; ++k) {
    const double x = k / 120.0;
    t.times.push_back(static_cast<float>(x));
    const double a = 0.6 * std::sin(2.1 * x) + 0.2 * std::sin(5.3 * x + 0.4);
    if (path == TrackPath::Translation) {
      for (double v : {0.3 * a, 0.05 * std::cos(1.7 * x), 0.9 + 0.02 * x}) t.values.push_back(static_cast<float>(v));
    } else {
      const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 1, 0.2 * std::sin(x)));
      const glm::dquat q = glm::angleAxis(a, axis);
      for (double v : {q.x, q.y, q.z, q.w}) t.values.push_back(static_cast<float>(v));
    }
  }
  return t;
}

double worst_error(const Track& source, const Track& fitted) {
  double worst = 0;
  for (size_t k = 0; k < source.key_count(); ++k) {
    const double x = source.times[k];
    if (source.path == TrackPath::Translation) {
      worst = std::max(worst, glm::length(sample_translation(source, x) - sample_translation(fitted, x)));
    } else {
      glm::dquat a = sample_rotation(source, x), b = sample_rotation(fitted, x);
      worst = std::max(worst, 2 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))));
    }
  }
  return worst;
}

TEST(CubicFit, SmoothTracksNeedFewCubicKeysWhereLinearNeedsMany) {
  for (TrackPath path : {TrackPath::Translation, TrackPath::Rotation}) {
    const Track source = smooth(path);
    const double tol = path == TrackPath::Translation ? 1e-4 : 1e-4;  // 0.1 mm, 0.1 mrad
    const Track linear = simplify_track(source, tol, false);
    auto cubic = fit_cubic_track(source, tol);
    ASSERT_TRUE(cubic.ok()) << cubic.error().where.message;
    EXPECT_TRUE(cubic->cubic());
    EXPECT_EQ(cubic->in_tangents.size(), cubic->values.size());
    EXPECT_EQ(cubic->out_tangents.size(), cubic->values.size());
    EXPECT_LE(worst_error(source, *cubic), tol) << to_string(path);
    EXPECT_LE(worst_error(source, linear), tol) << to_string(path);
    // Keys are source keys; far fewer than LINEAR's, and fewer bytes despite three vectors a key.
    EXPECT_LT(cubic->key_count() * 4, linear.key_count()) << to_string(path) << ": cubic " << cubic->key_count() << ", linear " << linear.key_count();
    EXPECT_EQ(cubic->times.front(), source.times.front());
    EXPECT_EQ(cubic->times.back(), source.times.back());
  }
}

TEST(CubicFit, Int16RotationsHoldTheToleranceWithRoundedValuesAndTangents) {
  const Track source = smooth(TrackPath::Rotation);
  auto c = fit_cubic_track(source, 1e-3, Storage::Norm16);
  ASSERT_TRUE(c.ok()) << c.error().where.message;
  EXPECT_EQ(c->storage, Storage::Norm16);
  EXPECT_LE(worst_error(source, *c), 1e-3);
  for (const auto* part : {&c->values, &c->in_tangents, &c->out_tangents})
    for (float v : *part) {
      EXPECT_LE(std::abs(v), 1.0f);
      EXPECT_NEAR(v * 32767.0, std::round(v * 32767.0), 1e-3);
    }
  // Round trip through glTF: a normalized int16 accessor of three elements per key.
  Take take;
  take.nodes = {Node{"root", -1, {0, 0, 0}, {0, 0, 0, 1}, false}};
  take.animations = {Animation{"q16", {*c}, {}}};
  const auto bytes = write_take_glb(take);
  auto back = read_take_gltf_memory({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, "q16.glb");
  ASSERT_TRUE(back.ok()) << back.error().where.message;
  const Track& b = back->animations[0].tracks[0];
  EXPECT_EQ(b.storage, Storage::Norm16);
  EXPECT_EQ(b.values, c->values);
  EXPECT_EQ(b.in_tangents, c->in_tangents);
  EXPECT_EQ(b.out_tangents, c->out_tangents);
}

TEST(CubicFit, Int16RoundingOverATinyToleranceIsRefusedAndTranslationsAreNotInt16) {
  // int16 rounding moves a key by up to about 3e-5 rad: a 1e-6 rad tolerance cannot hold it.
  const Track source = smooth(TrackPath::Rotation);
  auto c = fit_cubic_track(source, 1e-6, Storage::Norm16);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().where.message.find("range or rounding"), std::string::npos);
  EXPECT_TRUE(fit_cubic_track(source, 1e-6).ok());  // float32 holds it
  EXPECT_EQ(fit_cubic_track(smooth(TrackPath::Translation), 1e-4, Storage::Norm16).error().kind, ringside::ErrorKind::Usage);
  EXPECT_EQ(fit_cubic_track(source, 1e-4, Storage::Norm8).error().kind, ringside::ErrorKind::Usage);
}

TEST(CubicFit, AConstantTrackIsOneLinearKey) {
  Track t = smooth(TrackPath::Translation);
  for (size_t k = 0; k < t.values.size(); ++k) t.values[k] = t.values[k % 3];
  auto c = fit_cubic_track(t, 1e-5);
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE(c->cubic());
  EXPECT_EQ(c->key_count(), 1u);
}

TEST(CubicFit, RefusesBadInput) {
  const Track good = smooth(TrackPath::Rotation);
  EXPECT_EQ(fit_cubic_track(good, 0).error().kind, ringside::ErrorKind::Usage);
  EXPECT_EQ(fit_cubic_track(good, std::nan("")).error().kind, ringside::ErrorKind::Usage);
  Track empty;
  EXPECT_NE(fit_cubic_track(empty, 1e-3).error().where.message.find("no keys"), std::string::npos);
  Track short_values = good;
  short_values.values.pop_back();
  EXPECT_NE(fit_cubic_track(short_values, 1e-3).error().where.message.find("value count"), std::string::npos);
  Track backwards = good;
  backwards.times[5] = backwards.times[4];
  EXPECT_NE(fit_cubic_track(backwards, 1e-3).error().where.message.find("not increasing"), std::string::npos);
  Track nan = good;
  nan.values[7] = std::nanf("");
  EXPECT_NE(fit_cubic_track(nan, 1e-3).error().where.message.find("non-finite"), std::string::npos);
  EXPECT_NE(fit_cubic_track(cube_track(), 1e-3).error().where.message.find("already CUBICSPLINE"), std::string::npos);
}

Take cubic_take() {
  Take take;
  take.nodes = {Node{"root", -1, {0, 0, 0}, {0, 0, 0, 1}, false}};
  take.frame_rate = 120;
  Animation a;
  a.name = "cube";
  a.tracks = {cube_track()};
  auto r = fit_cubic_track(smooth(TrackPath::Rotation), 1e-4);
  a.tracks.push_back(std::move(r).value());
  take.animations = {a};
  return take;
}

TEST(CubicGltf, CubicsplineKeysRoundTrip) {
  const Take take = cubic_take();
  const auto bytes = write_take_glb(take);
  const std::string glb(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  EXPECT_NE(glb.find("\"CUBICSPLINE\""), std::string::npos);
  auto back = read_take_gltf_memory(glb, "cube.glb");
  ASSERT_TRUE(back.ok()) << back.error().where.message;
  ASSERT_EQ(back->animations.size(), 1u);
  for (size_t i = 0; i < 2; ++i) {
    const Track& a = take.animations[0].tracks[i];
    const Track& b = back->animations[0].tracks[i];
    EXPECT_TRUE(b.cubic());
    EXPECT_EQ(a.times, b.times);
    EXPECT_EQ(a.values, b.values);
    EXPECT_EQ(a.in_tangents, b.in_tangents);
    EXPECT_EQ(a.out_tangents, b.out_tangents);
  }
  // Same take, same bytes.
  EXPECT_EQ(write_take_glb(take), bytes);
}

TEST(CubicGltf, ACubicsplineOutputWithoutThreeElementsPerKeyIsBadInput) {
  Take take;
  take.nodes = {Node{"root", -1, {0, 0, 0}, {0, 0, 0, 1}, false}};
  Animation a;
  a.name = "cube";
  a.tracks = {cube_track()};
  take.animations = {a};
  const auto bytes = write_take_glb(take);
  std::string glb(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  // The time accessor (2 keys) told it holds one: the output's 6 elements are not 3 per key.
  const size_t at = glb.find("\"count\":2");
  ASSERT_NE(at, std::string::npos);
  glb[at + 8] = '1';
  auto back = read_take_gltf_memory(glb, "cube.glb");
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().where.message.find("three elements"), std::string::npos) << back.error().where.message;
}

TEST(CubicGltf, NonFiniteTangentsAreRefusedBeforeWriting) {
  Take take = cubic_take();
  take.animations[0].tracks[0].out_tangents[1] = std::nanf("");
  auto st = check_finite(take, "out.glb");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().where.message.find("tangent"), std::string::npos);
  // Tangents that do not match the keys (a tool that edited the values and not them) neither.
  take = cubic_take();
  take.animations[0].tracks[1].in_tangents.pop_back();
  st = check_finite(take, "out.glb");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().where.message.find("do not match its keys"), std::string::npos);
}

}  // namespace
