// Retargeting real clips between the two performers' skeletons: the default repertoire's punches
// (and steps) cut from Boxing_Toes.bvh (21 joints) played on the CMU skeleton of 01_01.bvh (31
// joints, the same topology as CMU subject 13's) and back, with the figures docs/retarget.md
// promises: planted feet slide at most 1 cm per contact, the glove is within 5% of an arm length
// of the source's at each impact, and no knee or elbow bends the wrong way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "ringside/annotations/annotations.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/take_files.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/motion/clean.hpp"
#include "ringside/motion/segment.hpp"
#include "ringside/retarget/retarget.hpp"
#include "real_take.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

// The default repertoire cut from the take cleaned as the manifest says (as pack does).
const Take& boxing_clips() {
  static const Take clips = [] {
    auto bvh = read_bvh(take_path("Boxing_Toes.bvh"));
    IngestOptions io;
    io.source_sha256 = sha256_hex(read_file(take_path("Boxing_Toes.bvh")).value());
    Take take = std::move(ingest_bvh(bvh.value(), io)).value();
    const std::string rp = source_path("annotations/repertoire.xml");
    auto doc = XmlDocument::parse(read_file(rp).value(), rp);
    const Repertoire rep = read_repertoire(doc);
    const Manifest manifest = load_manifest(rep.manifest_path()).value();
    if (const auto* mt = manifest.find("boxing_toes"); mt && mt->clean.present) {
      CleanOptions co = clean_options(mt->clean);
      co.repertoire = &rep;
      co.take_id = mt->id;
      take = std::move(clean_take(take, co)).value();
    }
    return std::move(segment_take(take, rep, manifest)).value();
  }();
  return clips;
}

const Take& cmu() {
  static const Take take = ingested_take("01_01.bvh");
  return take;
}

// The CMU skeleton with other proportions (a taller, shorter-armed performer): thighs 12% and shins
// 6% longer, upper arms 8% and forearms 4% shorter.
const Take& cmu_long_legs() {
  static const Take take = [] {
    Take t = cmu();
    const std::pair<const char*, float> scale[] = {{"LeftLeg", 1.12f}, {"RightLeg", 1.12f}, {"LeftFoot", 1.06f}, {"RightFoot", 1.06f},
                                                   {"LeftForeArm", 0.92f}, {"RightForeArm", 0.92f}, {"LeftHand", 0.96f}, {"RightHand", 0.96f}};
    for (auto [name, f] : scale)
      for (auto& c : t.nodes[t.find_node(name)].translation) c *= f;
    return t;
  }();
  return take;
}

std::string action_of(const Animation& a) { return a.extras["ringside"].value("action", std::string()); }

void expect_figures(const RetargetClipMetrics& m, const char* way) {
  std::printf("%-6s %-18s legs x%.3f  %d contacts: foot slide %.2f mm (source %.2f mm)  %d impacts: glove %.2f%%  flips knee %d elbow %d\n",
              way, m.clip.c_str(), m.leg_scale, m.contacts, m.max_foot_slide_m * 1000, m.source_foot_slide_m * 1000, m.impacts,
              m.glove_path_error * 100, m.knee_flips, m.elbow_flips);
  EXPECT_LE(m.max_foot_slide_m, 0.01) << way << " " << m.clip;
  EXPECT_LE(m.glove_path_error, 0.05) << way << " " << m.clip;
  EXPECT_EQ(m.knee_flips, 0) << way << " " << m.clip;
  EXPECT_EQ(m.elbow_flips, 0) << way << " " << m.clip;
}

}  // namespace

TEST(RetargetReal, TheTwoSkeletonsPairByRole) {
  auto r = retarget_mapping(boxing_clips(), cmu());
  ASSERT_TRUE(r.ok()) << r.error().format();
  for (const auto& m : r->mapped) std::printf("  %-14s -> %-14s %s\n", m.source.c_str(), m.target.c_str(), m.role.c_str());
  auto target_of = [&](const std::string& s) {
    for (const auto& m : r->mapped) if (m.source == s) return m.target;
    return std::string();
  };
  EXPECT_EQ(target_of("RightWrist"), "RightHand");
  EXPECT_EQ(target_of("RightElbow"), "RightForeArm");
  EXPECT_EQ(target_of("RightShoulder"), "RightArm");
  EXPECT_EQ(target_of("RightCollar"), "RightShoulder");
  EXPECT_EQ(target_of("LeftHip"), "LeftUpLeg");
  EXPECT_EQ(target_of("LeftToes"), "LeftToeBase");
  EXPECT_EQ(target_of("Chest"), "Spine1");
  EXPECT_EQ(target_of("Head"), "Head");
  auto has = [](const std::vector<std::string>& v, const std::string& s) { return std::find(v.begin(), v.end(), s) != v.end(); };
  for (const char* j : {"LHipJoint", "RHipJoint", "LeftFingerBase", "RThumb"}) EXPECT_TRUE(has(r->unmapped, j)) << j;
  EXPECT_TRUE(r->dropped.empty());
  auto back = retarget_mapping(cmu(), boxing_clips());
  ASSERT_TRUE(back.ok());
  for (const char* j : {"LHipJoint", "LFingers", "RThumb"}) EXPECT_TRUE(has(back->dropped, j)) << j;
}

TEST(RetargetReal, PunchesAndStepsPlayOnTheCmuSkeletonAndBack) {
  const Take& bt = boxing_clips();
  int punches = 0, steps = 0;
  Take on_cmu{cmu().nodes, {}, bt.frame_rate, nlohmann::json::object(), cmu().motion_root};
  for (const auto& clip : bt.animations) {
    const std::string action = action_of(clip);
    const bool punch = action == "jab" || action == "cross" || action == "hook";
    const bool step = action.rfind("step_", 0) == 0;
    if (!punch && !step) continue;
    punches += punch, steps += step;
    RetargetReport there, back;
    auto out = retarget_clip(bt, clip, cmu(), {}, &there);
    ASSERT_TRUE(out.ok()) << clip.name << ": " << out.error().format();
    expect_figures(there.clips[0], "->cmu");
    if (punch) {
      EXPECT_GE(there.clips[0].impacts, 1) << clip.name;
    }
    EXPECT_GE(there.clips[0].contacts, 1) << clip.name;
    EXPECT_EQ(out->extras["ringside"]["retargeted"]["from"], "boxing_toes");
    on_cmu.animations.push_back(out.value());
    auto home = retarget_clip(on_cmu, out.value(), bt, {}, &back);
    ASSERT_TRUE(home.ok()) << clip.name << ": " << home.error().format();
    expect_figures(back.clips[0], "->bt");
  }
  EXPECT_EQ(punches, 9);
  EXPECT_GE(steps, 10);
  // Without the foot lock and the impact IK, for comparison (the figures the IK has to close).
  for (const auto& clip : bt.animations) {
    if (action_of(clip) != "jab" && action_of(clip) != "hook") continue;
    RetargetOptions none;
    none.lock_feet = none.keep_impact = false;
    RetargetReport r;
    ASSERT_TRUE(retarget_clip(bt, clip, cmu(), none, &r).ok());
    std::printf("no IK  %-18s foot slide %.2f mm, glove %.2f%%\n", clip.name.c_str(), r.clips[0].max_foot_slide_m * 1000,
                r.clips[0].glove_path_error * 100);
  }
  // The retargeted clips are a valid take over the CMU skeleton (the validator reads test_out).
  ASSERT_TRUE(write_take_glb(on_cmu, test_out("retarget_bt_on_cmu.glb")).ok());
}

TEST(RetargetReal, PunchesPlayOnACmuSkeletonOfOtherProportions) {
  const Take& bt = boxing_clips();
  int n = 0;
  double worst_free_glove = 0, worst_free_slide = 0;
  for (const auto& clip : bt.animations) {
    const std::string action = action_of(clip);
    if (action != "jab" && action != "cross" && action != "hook" && action.rfind("step_", 0) != 0) continue;
    RetargetReport r, free, plain;
    auto out = retarget_clip(bt, clip, cmu_long_legs(), {}, &r);
    ASSERT_TRUE(out.ok()) << clip.name << ": " << out.error().format();
    expect_figures(r.clips[0], "->tall");
    ASSERT_TRUE(retarget_clip(bt, clip, cmu(), {}, &plain).ok());
    EXPECT_GT(r.clips[0].leg_scale, plain.clips[0].leg_scale * 1.05);
    RetargetOptions none;
    none.lock_feet = none.keep_impact = false;
    ASSERT_TRUE(retarget_clip(bt, clip, cmu_long_legs(), none, &free).ok());
    worst_free_glove = std::max(worst_free_glove, free.clips[0].glove_path_error);
    worst_free_slide = std::max(worst_free_slide, free.clips[0].max_foot_slide_m);
    ++n;
  }
  std::printf("other proportions, without the IK: worst foot slide %.2f mm, worst glove error %.2f%% over %d clips\n",
              worst_free_slide * 1000, worst_free_glove * 100, n);
  EXPECT_GE(n, 19);
}

// Onto CMU subject 13 himself (ASF/AMC, committed in assets_raw/cmu): every clip of the default
// repertoire, the reactions and falls the CMU takes lack included, with the same figures.
TEST(RetargetReal, EveryDefaultClipPlaysOnCmuSubject13) {
  const Take& bt = boxing_clips();
  auto s13 = ingest_take_files({source_path("assets_raw/cmu/13.asf"), source_path("assets_raw/cmu/13_17.amc")}, {});
  ASSERT_TRUE(s13.ok()) << s13.error().format();
  int n = 0, impacts = 0;
  for (const auto& clip : bt.animations) {
    RetargetReport r;
    auto out = retarget_clip(bt, clip, s13.value(), {}, &r);
    ASSERT_TRUE(out.ok()) << clip.name << ": " << out.error().format();
    expect_figures(r.clips[0], "->13");
    impacts += r.clips[0].impacts;
    ++n;
  }
  EXPECT_EQ(n, static_cast<int>(bt.animations.size()));
  EXPECT_GE(impacts, 9);
}
