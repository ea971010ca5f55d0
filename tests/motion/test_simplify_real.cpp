// ringside simplify: the world-space bound on real takes, checked by an independent reader and
// sampler (tests/support/gltf_reference), and the track-level cases (constant, sign flips, half turns).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "gltf_reference.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mesh/meshopt.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/motion/simplify.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "test_support.hpp"

using namespace ringside::pipeline;

namespace {

constexpr double kPi = 3.14159265358979323846;

Take take_of(const char* file) {
  auto bvh = read_bvh(take_path(file));
  return std::move(ingest_bvh(bvh.value(), {})).value();
}

struct RefError {
  double max_mm = 0, p99_mm = 0;
};

// The metric of docs/error_metrics.md recomputed from the two files by the reference poser: every
// node, its three virtual points at d, at every source sample.
RefError reference_error(const std::string& source, const std::string& lossy, double rate, double d = 0.03) {
  ref::GltfPoser a(source), b(lossy);
  const double duration = a.duration();
  const size_t n = static_cast<size_t>(std::floor(duration * rate + 1e-6)) + 1;
  std::vector<double> all;
  for (size_t k = 0; k < n; ++k) {
    const double t = std::min(duration, k / rate);
    auto fa = a.world_at_time(t), fb = b.world_at_time(t);
    for (size_t j = 0; j < fa.size(); ++j) {
      double worst = 0;
      for (int axis = -1; axis < 3; ++axis) {
        ref::V3 p{0, 0, 0};
        if (axis >= 0) p[axis] = d;
        const ref::V3 pa = ref::mul(fa[j].rotation, p), pb = ref::mul(fb[j].rotation, p);
        double s = 0;
        for (int c = 0; c < 3; ++c) {
          const double e = (fa[j].position[c] + pa[c]) - (fb[j].position[c] + pb[c]);
          s += e * e;
        }
        worst = std::max(worst, std::sqrt(s));
      }
      all.push_back(worst * 1000);
    }
  }
  RefError r;
  r.max_mm = *std::max_element(all.begin(), all.end());
  const size_t k = static_cast<size_t>(std::floor(0.99 * (all.size() - 1)));
  std::nth_element(all.begin(), all.begin() + k, all.end());
  r.p99_mm = all[k];
  return r;
}

Track rotation_track(const std::vector<glm::dquat>& qs, double rate = 100) {
  Track t;
  t.node = 0;
  t.path = TrackPath::Rotation;
  for (size_t k = 0; k < qs.size(); ++k) {
    t.times.push_back(static_cast<float>(k / rate));
    const Quat q = to_quat(qs[k]);
    t.values.insert(t.values.end(), q.begin(), q.end());
  }
  return t;
}

glm::dquat about_y(double degrees) {
  const double h = degrees * kPi / 360;
  return glm::dquat(std::cos(h), 0, std::sin(h), 0);
}

double angle(const glm::dquat& a, const glm::dquat& b) {
  return 2 * std::acos(std::min(1.0, std::abs(glm::dot(glm::normalize(a), glm::normalize(b)))));
}

// Largest angle between the source samples and the simplified track sampled at their times.
double worst_angle(const Track& source, const Track& simplified) {
  double worst = 0;
  for (size_t k = 0; k < source.key_count(); ++k) {
    const float* v = &source.values[4 * k];
    worst = std::max(worst, angle(glm::dquat(v[3], v[0], v[1], v[2]), sample_rotation(simplified, source.times[k])));
  }
  return worst;
}

struct Case {
  const char* file;
  double tolerance_mm;
  bool quantize;
};

class SimplifyRealTake : public ::testing::TestWithParam<Case> {};

}  // namespace

// The bound holds at every sample, by an independent recomputation (tests/support).
TEST_P(SimplifyRealTake, BoundHoldsAtEverySample) {
  const Case c = GetParam();
  Take take = take_of(c.file);
  SimplifyOptions opt;
  opt.tolerance_m = c.tolerance_mm / 1000;
  opt.quantize = c.quantize;
  auto r = simplify_animation(take, take.animations[0], opt);
  ASSERT_TRUE(r) << r.error().format();
  EXPECT_LE(r->error.overall.max_mm, c.tolerance_mm);
  // Never larger than the input (at 0.1 mm Boxing_Toes' frame-to-frame jitter keeps every key).
  EXPECT_LE(r->stats.keys_after, r->stats.keys_before);
  EXPECT_LE(r->stats.curve_bytes_after, r->stats.curve_bytes_before);
  if (c.tolerance_mm >= 10) {
    EXPECT_LT(r->stats.keys_after, r->stats.keys_before * 6 / 10);
  }
  EXPECT_EQ(r->animation.duration(), take.animations[0].duration());

  const std::string stem = std::string(c.file).substr(0, std::string(c.file).find('.')) + "_" +
                           std::to_string(static_cast<int>(c.tolerance_mm * 10)) + (c.quantize ? "q" : "f");
  const std::string src_path = test_out("simplify_src_" + stem + ".glb"), out_path = test_out("simplify_" + stem + ".glb");
  ASSERT_TRUE(write_take_glb(take, src_path));
  Take simplified = take;
  simplified.animations[0] = r->animation;
  ASSERT_TRUE(write_take_glb(simplified, out_path));
  const RefError ref = reference_error(src_path, out_path, take.frame_rate);
  EXPECT_LE(ref.max_mm, c.tolerance_mm + 1e-6);
  EXPECT_NEAR(ref.max_mm, r->error.overall.max_mm, 1e-3);
  EXPECT_NEAR(ref.p99_mm, r->error.overall.p99_mm, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Takes, SimplifyRealTake,  // three takes, three tolerances
                         ::testing::Values(Case{"Boxing_Toes.bvh", 0.1, true}, Case{"Boxing_Toes.bvh", 1, true},
                                           Case{"Boxing_Toes.bvh", 10, true}, Case{"Boxing_Toes.bvh", 1, false},
                                           Case{"01_01.bvh", 0.1, true}, Case{"01_01.bvh", 1, true}, Case{"01_01.bvh", 10, true},
                                           Case{"01_03.bvh", 0.1, true}, Case{"01_03.bvh", 1, true},
                                           Case{"01_03.bvh", 10, true}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           std::string f = i.param.file;
                           f = f.substr(0, f.find('.'));
                           // e.g. Boxing_Toes_0p1mm_quantized (gtest names allow only letters, digits, _)
                           const int tenths = static_cast<int>(i.param.tolerance_mm * 10 + 0.5);
                           const std::string mm = tenths % 10 ? std::to_string(tenths / 10) + "p" + std::to_string(tenths % 10)
                                                              : std::to_string(tenths / 10);
                           return f + "_" + mm + "mm" + (i.param.quantize ? "_quantized" : "_float");
                         });

TEST(Simplify, P99BoundIsMetToo) {
  Take take = take_of("Boxing_Toes.bvh");
  SimplifyOptions opt;
  opt.tolerance_m = 0.002;
  opt.p99_m = 0.0005;
  auto r = simplify_animation(take, take.animations[0], opt);
  ASSERT_TRUE(r);
  EXPECT_LE(r->error.overall.max_mm, 2.0);
  EXPECT_LE(r->error.overall.p99_mm, 0.5);
}

TEST(Simplify, EachClipOfARepertoireCanBeSimplified) {
  Take take = take_of("Boxing_Toes.bvh");
  auto clip = cut_clip(take, take.animations[0], 3.31, 4.05, "jab");
  ASSERT_TRUE(clip);
  auto r = simplify_animation(take, clip.value(), {.tolerance_m = 0.001, .quantize = true});
  ASSERT_TRUE(r);
  EXPECT_LE(r->error.overall.max_mm, 1.0);
  EXPECT_FLOAT_EQ(static_cast<float>(r->animation.duration()), static_cast<float>(clip->duration()));
  EXPECT_EQ(r->animation.extras, clip->extras);
}

TEST(Simplify, ConstantTracksCollapseToOneKey) {
  std::vector<glm::dquat> still(200, about_y(30));
  EXPECT_EQ(simplify_track(rotation_track(still), 1e-4, false).key_count(), 1u);
  EXPECT_EQ(simplify_track(rotation_track(still), 1e-4, true).key_count(), 1u);
  // Jitter below the tolerance is constant too; above it is not.
  std::vector<glm::dquat> jitter;
  for (int k = 0; k < 200; ++k) jitter.push_back(about_y(30 + 0.01 * ((k * 7919) % 13 - 6) / 6.0));
  EXPECT_EQ(simplify_track(rotation_track(jitter), 0.02 * kPi / 180, false).key_count(), 1u);
  EXPECT_GT(simplify_track(rotation_track(jitter), 0.001 * kPi / 180, false).key_count(), 1u);
  Track pos;
  pos.path = TrackPath::Translation;
  for (int k = 0; k < 50; ++k) {
    pos.times.push_back(k / 100.0f);
    pos.values.insert(pos.values.end(), {0.1f, 0.9f, -0.2f});
  }
  EXPECT_EQ(simplify_track(pos, 1e-5, false).key_count(), 1u);
}

TEST(Simplify, LinearMotionNeedsOnlyItsEnds) {
  std::vector<glm::dquat> turn;
  for (int k = 0; k <= 100; ++k) turn.push_back(about_y(0.9 * k));
  Track t = simplify_track(rotation_track(turn), 1e-6, false);
  EXPECT_EQ(t.key_count(), 2u);
}

TEST(Simplify, SignFlipsBetweenKeysNeverTakeTheLongWay) {
  // A steady 90-degree turn whose samples alternate between q and -q (the same rotations).
  std::vector<glm::dquat> turn;
  for (int k = 0; k <= 100; ++k) turn.push_back((k % 2 ? -1.0 : 1.0) * about_y(0.9 * k));
  const Track src = rotation_track(turn);
  for (bool quantize : {false, true}) {
    Track t = simplify_track(src, 1e-3, quantize);
    EXPECT_LE(t.key_count(), 3u);
    EXPECT_LE(worst_angle(src, t), 1e-3);
    // Consecutive keys are sign-continuous, so even a slerp without the shortest-arc test is right.
    for (size_t k = 1; k < t.key_count(); ++k) {
      const float* a = &t.values[4 * (k - 1)];
      const float* b = &t.values[4 * k];
      EXPECT_GE(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3], 0.0f);
    }
  }
}

TEST(Simplify, HalfTurnFlipBetweenSamplesIsKeptExactly) {
  // Still, then a 180-degree flip between two samples (slerp has no preferred way across it).
  std::vector<glm::dquat> flip;
  for (int k = 0; k < 60; ++k) flip.push_back(about_y(k < 30 ? 0 : 180));
  const Track src = rotation_track(flip);
  Track t = simplify_track(src, 1e-4, true);
  for (float v : t.values) EXPECT_TRUE(std::isfinite(v));
  EXPECT_LE(worst_angle(src, t), 1e-4);
  EXPECT_GE(t.key_count(), 3u);
  EXPECT_LE(t.key_count(), 4u);
}

TEST(Simplify, RejectsBadBudgetsAndBadTracks) {
  Take take = take_of("Boxing_Toes.bvh");
  const Animation& a = take.animations[0];
  for (double tol : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    auto r = simplify_animation(take, a, {.tolerance_m = tol});
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, ringside::ErrorKind::Usage);
  }
  EXPECT_FALSE(simplify_animation(take, a, {.p99_m = -1}));
  EXPECT_FALSE(simplify_animation(take, a, {.virtual_point_m = 0}));
  auto broken = [&](auto mutate) {
    Animation b = a;
    mutate(b.tracks[1]);
    auto r = simplify_animation(take, b, {});
    EXPECT_FALSE(r);
    if (!r) {
      EXPECT_EQ(r.error().kind, ringside::ErrorKind::BadInput) << r.error().format();
    }
  };
  broken([](Track& t) { t.node = 999; });
  broken([](Track& t) { t.times[5] = t.times[4]; });
  broken([](Track& t) { t.values.pop_back(); });
  broken([](Track& t) { t.times.clear(); t.values.clear(); });
  broken([](Track& t) { t.values[7] = std::nanf(""); });
}

TEST(Simplify, MeshoptStageIsLosslessOverTheSimplifiedValues) {
  Take take = take_of("Boxing_Toes.bvh");
  auto r = simplify_animation(take, take.animations[0], {.tolerance_m = 0.001, .quantize = true, .meshopt = true});
  ASSERT_TRUE(r);
  Take simplified = take;
  simplified.animations[0] = r->animation;
  const std::string path = test_out("simplify_meshopt.glb");
  ASSERT_TRUE(write_take_glb(simplified, path, {.meshopt = true}));
  auto back = read_take_gltf(path);
  ASSERT_TRUE(back) << back.error().format();
  ASSERT_EQ(back->animations[0].tracks.size(), r->animation.tracks.size());
  for (size_t i = 0; i < r->animation.tracks.size(); ++i) {
    const Track& want = r->animation.tracks[i];
    const Track& got = back->animations[0].tracks[i];
    EXPECT_EQ(got.times, want.times);
    ASSERT_EQ(got.values.size(), want.values.size());
    for (size_t k = 0; k < want.key_count(); ++k) {
      const int c = components(want.path);
      // Equal up to the quaternion's sign (the filter stores the largest component positive).
      double same = 0, opposite = 0;
      for (int j = 0; j < c; ++j) {
        same = std::max(same, std::abs(got.values[k * c + j] - want.values[k * c + j]) + 0.0);
        opposite = std::max(opposite, std::abs(got.values[k * c + j] + want.values[k * c + j]) + 0.0);
      }
      ASSERT_EQ(std::min(same, want.path == TrackPath::Rotation ? opposite : same), 0.0) << "track " << i << " key " << k;
    }
  }
  ErrorReport e = measure_error(take, take.animations[0], back->animations[0]);
  EXPECT_NEAR(e.overall.max_mm, r->error.overall.max_mm, 1e-9);
}


namespace {
size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The meshopt form of Boxing_Toes at a budget: every animated value view is filtered (QUATERNION on
// the K-bit lattices, K = 16 included, all rotations in one merged view; EXPONENTIAL on the float32
// grids of the hips' rotation or the root translation), the file decoded by meshoptimizer and read by the independent reference
// (tinygltf, its own sampler) meets the bounds, and it is at most `max_bytes` (docs/simplify.md).
void check_meshopt_form(double max_mm, double p99_mm, size_t max_bytes, const std::string& stem) {
  Take take = take_of("Boxing_Toes.bvh");
  auto r = simplify_animation(take, take.animations[0],
                              {.tolerance_m = max_mm / 1000, .p99_m = p99_mm / 1000, .quantize = true, .meshopt = true});
  ASSERT_TRUE(r) << r.error().format();
  const std::string src_path = test_out(stem + "_src.glb"), out_path = test_out(stem + "_meshopt.glb"),
                    plain_path = test_out(stem + "_decoded.glb");
  ASSERT_TRUE(write_take_glb(take, src_path));
  Take simplified = take;
  simplified.animations[0] = r->animation;
  ASSERT_TRUE(write_take_glb(simplified, out_path, {.meshopt = true}));
  auto bytes = read_file(out_path);
  ASSERT_TRUE(bytes);
  EXPECT_LE(bytes->size(), max_bytes);
  // Every animated output's view is compressed with a filter: the rotations' in one merged view.
  const std::uint32_t json_length = static_cast<unsigned char>((*bytes)[12]) | static_cast<unsigned char>((*bytes)[13]) << 8 |
                                    static_cast<unsigned char>((*bytes)[14]) << 16 | static_cast<unsigned char>((*bytes)[15]) << 24;
  const auto j = nlohmann::json::parse(bytes->substr(20, json_length));
  size_t filtered = 0, unfiltered = 0, quaternion_views = 0;
  std::vector<char> seen(j["bufferViews"].size(), 0);
  for (const auto& s : j["animations"][0]["samplers"]) {
    const auto& acc = j["accessors"][s["output"].get<size_t>()];
    if (acc["count"] == 1) continue;
    const size_t v = acc["bufferView"];
    const auto& ext = j["bufferViews"][v]["extensions"]["EXT_meshopt_compression"];
    (ext.contains("filter") ? filtered : unfiltered) += 1;
    if (!seen[v] && ext.value("filter", "") == "QUATERNION") ++quaternion_views;
    seen[v] = 1;
  }
  EXPECT_EQ(unfiltered, 0u);
  EXPECT_GT(filtered, 20u);
  EXPECT_EQ(quaternion_views, 1u);
  EXPECT_GE(count_of(*bytes, "\"filter\":\"EXPONENTIAL\""), 1u);
  auto plain = decode_meshopt(*bytes, out_path);
  ASSERT_TRUE(plain) << plain.error().format();
  ASSERT_TRUE(write_file_atomic(plain_path, *plain));
  const RefError ref = reference_error(src_path, plain_path, take.frame_rate);
  EXPECT_LE(ref.max_mm, max_mm + 1e-6);
  if (p99_mm > 0) {
    EXPECT_LE(ref.p99_mm, p99_mm + 1e-6);
  }
  EXPECT_NEAR(ref.max_mm, r->error.overall.max_mm, 1e-3);
  EXPECT_NEAR(ref.p99_mm, r->error.overall.p99_mm, 1e-3);
  auto back = read_take_gltf(out_path);
  ASSERT_TRUE(back) << back.error().format();
  const ErrorReport e = measure_error(take, take.animations[0], back->animations[0]);
  EXPECT_NEAR(e.overall.max_mm, r->error.overall.max_mm, 1e-9);
  EXPECT_NEAR(e.overall.p99_mm, r->error.overall.p99_mm, 1e-9);
}

}  // namespace

// At ACL 2.1's error on all 26 nodes (max 0.32 mm, p99 0.09 mm): under ACL's 282,289 bytes.
TEST(Simplify, MeshoptAtACLsErrorHoldsUnderTheReferenceAndIsUnderACLsBytes) {
  check_meshopt_form(0.32, 0.09, 282289, "simplify_acl");
}

// At gltfpack -af 0 -cc's max error (1.466 mm): at least 1.25 times smaller than its 215,028 bytes.
// The lattices alone gave 188,840 bytes; rounding each key for its world rotation given its
// ancestors' stored ones (errors no longer compound down the chain) is what makes the margin.
TEST(Simplify, MeshoptAtGltfpacksErrorIsAQuarterSmaller) {
  check_meshopt_form(1.466, 0, 215028 * 4 / 5, "simplify_gltfpack");
}
