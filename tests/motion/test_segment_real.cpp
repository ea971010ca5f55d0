// Segment: clips reproduce the take once the root normalisation is undone; consecutive clips chain
// without a jump; mirroring twice is the identity; yaw warp and retime do what they say.
#include <gtest/gtest.h>

#include <cmath>

#include "ringside/annotations/annotations.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/naming.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

constexpr double kPi = 3.14159265358979323846;

const Take& boxing() {
  static const Take take = [] {
    auto bvh = read_bvh(take_path("Boxing_Toes.bvh"));
    auto text = read_file(take_path("Boxing_Toes.bvh"));
    IngestOptions opt;
    opt.source_sha256 = sha256_hex(text.value());
    return std::move(ingest_bvh(bvh.value(), opt)).value();
  }();
  return take;
}

std::vector<glm::dvec3> positions(const Take& take, const Animation& a, double t, const glm::dquat& rot = {1, 0, 0, 0},
                                  const glm::dvec3& offset = glm::dvec3(0.0)) {
  std::vector<LocalTransform> local, world;
  sample_local_pose(take, a, t, local);
  local_to_world(take, local, world);
  std::vector<glm::dvec3> out;
  for (const auto& w : world) out.push_back(offset + rot * w.translation);
  return out;
}

glm::dquat yaw(double rad) { return glm::dquat(std::cos(rad / 2), 0, std::sin(rad / 2), 0); }

}  // namespace

TEST(Segment, ClipsReproduceTheTakeAfterUndoingTheRootNormalisation) {
  const Take& take = boxing();
  const std::pair<double, double> ranges[] = {{2.0, 3.0}, {5.0, 6.0}, {16.0, 17.6}, {22.8, 24.4}, {29.0, 30.68}};
  for (auto [start, end] : ranges) {
    auto clip = cut_clip(take, take.animations[0], start, end, "c");
    ASSERT_TRUE(clip.ok()) << clip.error().format();
    // The identity start: root at X = Z = 0 with no yaw.
    const Track* rt = clip->find(0, TrackPath::Translation);
    const Track* rr = clip->find(0, TrackPath::Rotation);
    EXPECT_EQ(rt->values[0], 0.0f);
    EXPECT_EQ(rt->values[2], 0.0f);
    EXPECT_NEAR(yaw_of({rr->values[0], rr->values[1], rr->values[2], rr->values[3]}), 0.0, 1e-6);
    // Undo: the take's root yaw and X/Z at the clip's first frame.
    const Track* tr = take.animations[0].find(0, TrackPath::Rotation);
    const Track* tt = take.animations[0].find(0, TrackPath::Translation);
    const glm::dquat q0 = sample_rotation(*tr, start);
    const glm::dvec3 p0 = sample_translation(*tt, start);
    const double yaw0 = yaw_of({float(q0.x), float(q0.y), float(q0.z), float(q0.w)});
    double worst = 0;
    for (size_t k = 0; k < rt->key_count(); ++k) {
      auto a = positions(take, clip.value(), rt->times[k], yaw(yaw0), glm::dvec3(p0.x, 0, p0.z));
      auto b = positions(take, take.animations[0], start + k / take.frame_rate);
      for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, glm::length(a[i] - b[i]));
    }
    std::printf("clip %.2f-%.2f s: largest joint error after undoing the root normalisation %.4f mm\n", start, end, worst * 1000);
    EXPECT_LT(worst, 1e-4) << start << "-" << end;
  }
}

TEST(Segment, ConsecutiveClipsChainWithoutAJump) {
  const Take& take = boxing();
  for (auto [a0, a1, b1] : {std::tuple{3.0, 4.5, 6.0}, std::tuple{16.0, 17.0, 17.6}, std::tuple{9.0, 9.5, 10.4}}) {
    auto A = cut_clip(take, take.animations[0], a0, a1, "a");
    auto B = cut_clip(take, take.animations[0], a1, b1, "b");
    ASSERT_TRUE(A.ok() && B.ok());
    RootMotion m = root_motion(take, A.value());
    // Place B where A ended: rotate by A's net turn, translate by its net displacement.
    const glm::dquat turn = yaw(m.turn * kPi / 180);
    auto end_of_a = positions(take, A.value(), A->duration());
    auto start_of_b = positions(take, B.value(), 0.0, turn, glm::dvec3(m.dx, 0, m.dz));
    double worst = 0;
    for (size_t i = 0; i < end_of_a.size(); ++i) worst = std::max(worst, glm::length(end_of_a[i] - start_of_b[i]));
    EXPECT_LT(worst, 1e-3) << "seam jump at " << a1 << " s";
    const Track* ra = A->find(0, TrackPath::Rotation);
    const Track* rb = B->find(0, TrackPath::Rotation);
    const float* qa = &ra->values[(ra->key_count() - 1) * 4];
    glm::dquat qb = turn * glm::dquat(rb->values[3], rb->values[0], rb->values[1], rb->values[2]);
    double angle = 2 * std::acos(std::min(1.0, std::abs(glm::dot(qb, glm::dquat(qa[3], qa[0], qa[1], qa[2]))))) * 180 / kPi;
    std::printf("seam at %.2f s: largest joint jump %.4f mm, root rotation jump %.5f deg\n", a1, worst * 1000, angle);
    EXPECT_LT(angle, 0.1) << "root rotation jump at " << a1 << " s";
  }
}

TEST(Segment, MirrorTwiceIsTheOriginalAndMirrorReflectsTheBody) {
  const Take& take = boxing();
  auto clip = cut_clip(take, take.animations[0], 5.0, 6.0, "c");
  ASSERT_TRUE(clip.ok());
  auto once = mirror_clip(take, clip.value(), "m");
  ASSERT_TRUE(once.ok()) << once.error().format();
  auto twice = mirror_clip(take, once.value(), "mm");
  ASSERT_TRUE(twice.ok());
  ASSERT_EQ(twice->tracks.size(), clip->tracks.size());
  for (size_t t = 0; t < clip->tracks.size(); ++t) {
    EXPECT_EQ(twice->tracks[t].node, clip->tracks[t].node);
    EXPECT_EQ(twice->tracks[t].values, clip->tracks[t].values);
  }
  // The mirrored body is the reflection (x -> -x) of the original with left and right swapped.
  double worst = 0;
  for (double t : {0.0, 0.33, 0.71, 1.0}) {
    auto a = positions(take, clip.value(), t);
    auto b = positions(take, once.value(), t);
    for (size_t i = 0; i < take.nodes.size(); ++i) {
      int j = take.find_node(mirror_name(take.nodes[i].name));
      ASSERT_GE(j, 0);
      worst = std::max(worst, glm::length(glm::dvec3(-a[i].x, a[i].y, a[i].z) - b[j]));
    }
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(Segment, YawWarpAddsItsAngleAndRetimeScalesTime) {
  const Take& take = boxing();
  auto clip = cut_clip(take, take.animations[0], 16.0, 17.6, "step");
  ASSERT_TRUE(clip.ok());
  const RootMotion before = root_motion(take, clip.value());
  Animation warped = yaw_warp_clip(take, clip.value(), -30, "turn");
  const RootMotion after = root_motion(take, warped);
  EXPECT_NEAR(after.turn, before.turn - 30, 0.01);
  EXPECT_NEAR(std::hypot(after.dx, after.dz), std::hypot(before.dx, before.dz), 1e-5);  // path turned, same length
  Animation slow = retime_clip(clip.value(), 2.0, "slow");
  EXPECT_NEAR(slow.duration(), 2 * clip->duration(), 1e-5);
  EXPECT_EQ(slow.tracks[3].values, clip->tracks[3].values);
}

TEST(Segment, CutRejectsRangesOutsideTheTake) {
  const Take& take = boxing();
  EXPECT_FALSE(cut_clip(take, take.animations[0], 30.0, 31.0, "late").ok());
  EXPECT_FALSE(cut_clip(take, take.animations[0], 2.0, 2.001, "short").ok());
}

TEST(Segment, RepertoireClipsWithTheirAnnotations) {
  const std::string rpath = std::string(RINGSIDE_SOURCE_DIR) + "/tests/data/xml/test_repertoire.xml";
  auto text = read_file(rpath);
  ASSERT_TRUE(text.ok());
  auto doc = XmlDocument::parse(std::move(text).value(), rpath);
  Repertoire rep = read_repertoire(doc);
  auto manifest = load_manifest(rep.manifest_path());
  ASSERT_TRUE(manifest.ok()) << manifest.error().format();
  SegmentReport sr;
  auto clips = segment_take(boxing(), rep, manifest.value(), &sr);
  ASSERT_TRUE(clips.ok()) << clips.error().format();
  EXPECT_EQ(sr.take_id, "boxing_toes");
  EXPECT_EQ(sr.captured, 5);
  EXPECT_EQ(sr.derived, 4);
  ASSERT_EQ(clips->animations.size(), 9u);
  const Animation& punch = clips->animations[2];
  EXPECT_EQ(punch.name, "punch_a");
  const auto& x = punch.extras["ringside"];
  EXPECT_EQ(x["action"], "cross");
  EXPECT_EQ(x["attributes"]["powerful"], 0.8);
  EXPECT_NEAR(x["events"][0]["time"].get<double>(), 0.45, 1e-9);
  EXPECT_EQ(x["events"][0]["joint"], "RightWrist");
  EXPECT_EQ(clips->animations[1].name, "guard_b");  // frames: 450f-600f
  EXPECT_NEAR(clips->animations[1].duration(), 1.5, 1e-6);
  const auto& m = clips->animations[5].extras["ringside"];
  EXPECT_EQ(m["clip"], "punch_a_mirror");
  EXPECT_EQ(m["events"][0]["joint"], "LeftWrist");  // mirrored
  EXPECT_EQ(m["attributes"]["powerful"], 0.8);       // inherited
  EXPECT_NEAR(m["rootMotion"]["turnDegrees"].get<double>(), -x["rootMotion"]["turnDegrees"].get<double>(), 1e-4);
  const auto& slow = clips->animations[8].extras["ringside"];
  EXPECT_NEAR(slow["events"][0]["time"].get<double>(), 0.45 * 1.5, 1e-9);
  ASSERT_TRUE(write_take_glb(clips.value(), test_out("test_clips.glb")).ok());
}

TEST(Segment, TakeNotInTheManifestIsAnError) {
  Take t = boxing();
  t.extras["ringside"]["source"]["sha256"] = "00";
  Manifest m;
  auto r = segment_take(t, Repertoire{}, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().format().find("is not in the manifest"), std::string::npos) << r.error().format();
}

#include "ringside/motion/features.hpp"
#include "ringside/annotations/lint.hpp"
#include "ringside/motion/suggest.hpp"

TEST(Suggest, FindsTheAnnotatedPunchImpactsAndDraftsALintCleanRepertoire) {
  const Take& take = boxing();
  auto body = find_body(take);
  ASSERT_TRUE(body.ok());
  Features f = compute_features(take, body.value());
  SuggestReport sr;
  auto clips = suggest_clips(take, body.value(), f, "boxing_toes", &sr);
  EXPECT_EQ(sr.lead_hand, 1);  // side-on, right side forward
  EXPECT_NEAR(sr.calibration_end, 1.9, 0.1);
  std::vector<double> found;
  for (const auto& c : clips)
    for (const auto& e : c.events)
      if (e.type == "impact") found.push_back(e.time.value);
  // The hand-annotated impacts of the default repertoire.
  const std::string rpath = std::string(RINGSIDE_SOURCE_DIR) + "/annotations/repertoire.xml";
  auto doc = XmlDocument::parse(read_file(rpath).value(), rpath);
  Repertoire rep = read_repertoire(doc);
  std::vector<double> truth;
  for (const auto& c : rep.clips)
    for (const auto& e : c.events)
      if (e.type == "impact" && c.take == "boxing_toes") truth.push_back(e.time.seconds(100));
  ASSERT_FALSE(truth.empty());
  auto matched = [](const std::vector<double>& a, const std::vector<double>& b) {
    int n = 0;
    for (double x : a)
      for (double y : b)
        if (std::abs(x - y) <= 0.1) { ++n; break; }
    return n;
  };
  double offset = 0;
  for (double x : truth) {
    double best = 1e9;
    for (double y : found) best = std::min(best, std::abs(x - y));
    offset += best / truth.size();
  }
  const double recall = double(matched(truth, found)) / truth.size();
  const double precision = found.empty() ? 0 : double(matched(found, truth)) / found.size();
  std::printf("suggest: %zu impacts found, %zu annotated; precision %.2f, recall %.2f (within 0.1 s); mean offset %.3f s\n",
              found.size(), truth.size(), precision, recall, offset);
  EXPECT_GE(recall, 0.8);
  EXPECT_GE(precision, 0.8);
  // The draft lints without errors (a draft's missing actions are warnings).
  const std::string draft = test_out("draft.xml");
  ASSERT_TRUE(write_file_atomic(draft, repertoire_xml(clips, std::string(RINGSIDE_SOURCE_DIR) + "/assets_raw/takes.xml", true,
                                                      "test draft")).ok());
  auto lint = lint_file(draft);
  ASSERT_TRUE(lint.ok());
  EXPECT_EQ(lint->errors(), 0);
  for (const auto& x : lint->findings) EXPECT_NE(x.where.severity, Severity::Error) << x.where.format();
}

TEST(Segment, MirroringAnAsymmetricSkeletonSaysHowFarItIsFromSymmetric) {
  auto path = take_path("01_01.bvh");
  auto bvh = read_bvh(path);
  IngestOptions opt;
  opt.source_sha256 = sha256_hex(read_file(path).value());
  auto take = ingest_bvh(bvh.value(), opt);
  ASSERT_TRUE(take.ok());
  const std::string rpath = test_out("cmu_repertoire.xml");
  {
    std::FILE* f = std::fopen(rpath.c_str(), "wb");
    std::string x = "<?xml version=\"1.0\"?>\n<repertoire version=\"1\" manifest=\"" + std::string(RINGSIDE_SOURCE_DIR) +
                    "/assets_raw/takes.xml\">\n  <clip id=\"walk\" take=\"cmu_01_01\" start=\"1\" end=\"2\" action=\"step_forward\"/>\n"
                    "  <derivedClip id=\"walk_m\" from=\"walk\" action=\"step_forward\" method=\"mirror\"/>\n</repertoire>\n";
    std::fwrite(x.data(), 1, x.size(), f);
    std::fclose(f);
  }
  auto doc = XmlDocument::parse(read_file(rpath).value(), rpath);
  Repertoire rep = read_repertoire(doc);
  auto manifest = load_manifest(rep.manifest_path());
  ASSERT_TRUE(manifest.ok());
  SegmentReport sr;
  auto clips = segment_take(take.value(), rep, manifest.value(), &sr);
  ASSERT_TRUE(clips.ok()) << clips.error().format();
  ASSERT_EQ(sr.warnings.size(), 1u);
  EXPECT_EQ(sr.warnings[0].line, 4);
  EXPECT_NE(sr.warnings[0].message.find("the skeleton is not symmetric"), std::string::npos) << sr.warnings[0].format();
}
