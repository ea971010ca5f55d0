// Two performers in one bout asset (docs/pack.md, "Performers"): the project's mini boxer (21
// joints) and CMU subject 1 (31 joints, the raw take 01_01.bvh), packed from
// tests/data/bout/duo_repertoire.xml. The asset loads with both; a seeded bout with one performer
// per corner runs, sees and touches the other's body and is deterministic; the replay carries both
// skeletons; inspect lists both.
#include <gtest/gtest.h>

#include "ringside/assets/bout_asset.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "ringside/pack/inspect.hpp"
#include "ringside/pack/pack.hpp"
#include "ringside/pack/replay.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/sim/bout.hpp"
#include "test_support.hpp"
#include "shipped_tree.hpp"

using namespace ringside;

namespace {

const std::vector<std::uint8_t>& duo_bytes() {
  static const std::vector<std::uint8_t> bytes = [] {
    pipeline::PackOptions o;
    o.repertoire = source_path("tests/data/bout/duo_repertoire.xml");
    o.boxer.spacing_m = 0.014;
    auto r = pipeline::pack_bout(o);
    EXPECT_TRUE(r.ok()) << r.error().format();
    return r.ok() ? r.value() : std::vector<std::uint8_t>{};
  }();
  return bytes;
}

const assets::BoutAsset& duo() {
  static const assets::BoutAsset a = [] {
    const auto& b = duo_bytes();
    auto r = assets::load_bout_memory({reinterpret_cast<const char*>(b.data()), b.size()}, "duo_bout.glb");
    EXPECT_TRUE(r.ok()) << r.error().format();
    return r.ok() ? std::move(r).value() : assets::BoutAsset{};
  }();
  return a;
}

sim::BoutResult run_bout(std::uint64_t seed) {
  sim::BoutConfig cfg;
  cfg.rounds = 1;
  cfg.round_s = 60;
  cfg.seed = seed;
  auto b = sim::Bout::create({duo().find("mini")->animation, duo().find("cmu01")->animation}, {}, {},
                             ringside_test::shipped_tree(), cfg);
  EXPECT_TRUE(b.ok()) << b.error().format();
  return b.ok() ? b->run() : sim::BoutResult{};
}

}  // namespace

TEST(Performers, TheAssetLoadsBothWithTheirOwnSkeletonsMeshesAndClips) {
  const auto& a = duo();
  ASSERT_EQ(a.performers.size(), 2u);
  EXPECT_EQ(a.format_version, assets::kBoutFormatVersion);
  const auto* mini = a.find("mini");
  const auto* cmu = a.find("cmu01");
  ASSERT_TRUE(mini && cmu);
  EXPECT_EQ(&a.performers.front(), mini);  // manifest order: the default performer
  EXPECT_EQ(a.performer("").value(), mini);
  EXPECT_FALSE(a.performer("nobody").ok());
  // His own skeleton: 21 joints (+5 end sites) and CMU's 31 (+7).
  EXPECT_EQ(mini->animation->skeleton.size(), 26u);
  EXPECT_EQ(cmu->animation->skeleton.size(), 38u);
  EXPECT_EQ(cmu->animation->skeleton.names[cmu->animation->root], "Hips");
  EXPECT_GE(cmu->animation->skeleton.find("LHipJoint"), 0);
  EXPECT_LT(mini->animation->skeleton.find("LHipJoint"), 0);
  // His clips, named without the performer prefix, every one on his own nodes.
  EXPECT_EQ(mini->animation->clips.size(), 16u);
  EXPECT_EQ(cmu->animation->clips.size(), 16u);
  EXPECT_GE(cmu->animation->find_clip("cmu_jab_01"), 0);
  EXPECT_LT(cmu->animation->find_clip("jab_01"), 0);
  for (const auto* p : {mini, cmu})
    for (const auto& c : p->animation->clips)
      for (const auto& t : c.tracks) ASSERT_LT(t.node, p->animation->skeleton.size()) << p->id << " " << c.name;
  // His body on his nodes, and his own mesh skinned to his skeleton, in his proportions.
  EXPECT_EQ(cmu->animation->skeleton.names[cmu->animation->body.node(anim::BodyPart::LeftFist)], "LeftHand");
  EXPECT_NE(mini->mesh, cmu->mesh);
  EXPECT_EQ(mini->mesh->skin_joints.size(), 21u);
  EXPECT_EQ(cmu->mesh->skin_joints.size(), 31u);
  EXPECT_EQ(cmu->mesh->lods.size(), 3u);
  for (auto j : cmu->mesh->skin_joints) EXPECT_LT(j, cmu->animation->skeleton.size());
  float top[2] = {0, 0};
  for (int k = 0; k < 2; ++k)
    for (size_t v = 1; v < a.performers[k].mesh->lods[0].positions.size(); v += 3)
      top[k] = std::max(top[k], a.performers[k].mesh->lods[0].positions[v]);
  EXPECT_NEAR(top[0], 1.70f, 0.12f);  // the mini boxer, about 1.66 m
  EXPECT_NEAR(top[1], 1.50f, 0.12f);  // CMU subject 1, about 1.45 m: a smaller body, not a copy
  EXPECT_FALSE(cmu->mesh->materials.empty());
  EXPECT_EQ(assets::default_look(*cmu).colours.size(), cmu->mesh->materials.size());
}

TEST(Performers, ABoutOfTwoSkeletonsRunsAndIsDeterministic) {
  const auto a = run_bout(7), b = run_bout(7);
  EXPECT_GT(a.time, 1.0);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.winner, b.winner);
  EXPECT_EQ(a.points, b.points);
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(a.stats[c].thrown, b.stats[c].thrown) << c;
    EXPECT_EQ(a.final_energy[c], b.final_energy[c]) << c;
  }
  int thrown = 0;
  for (int t : a.stats[0].thrown) thrown += t;
  EXPECT_GT(thrown, 0) << "the mini boxer attacks the CMU performer";
}

TEST(Performers, TheReplayCarriesBothSkeletonsAndInspectListsBoth) {
  const auto& a = duo();
  pipeline::ReplayRecording rec;
  rec.looks = {assets::default_look(*a.find("mini")), assets::default_look(*a.find("cmu01"))};
  for (int c = 0; c < 2; ++c) {
    const auto& sk = a.performers[c].animation->skeleton;
    for (int f = 0; f < 3; ++f) rec.poses[c].emplace_back(sk.rest.begin(), sk.rest.end());
  }
  auto glb = pipeline::write_replay({&a.performers[0], &a.performers[1]}, rec, 3.05f);
  ASSERT_TRUE(glb.ok()) << glb.error().format();
  auto take = pipeline::read_take_gltf_memory({reinterpret_cast<const char*>(glb->data()), glb->size()}, "replay.glb");
  ASSERT_TRUE(take.ok()) << take.error().format();
  EXPECT_EQ(take->nodes.size(), 26u + 38u);
  EXPECT_EQ(take->find_node("blue_LHipJoint") >= 0, true);
  EXPECT_LT(take->find_node("red_LHipJoint"), 0);
  // A corner's poses must be his own skeleton's.
  std::swap(rec.poses[0], rec.poses[1]);
  EXPECT_FALSE(pipeline::write_replay({&a.performers[0], &a.performers[1]}, rec, 3.05f).ok());

  const std::string path = std::string(RINGSIDE_TEST_OUT) + "/duo_bout_inspect.glb";
  ASSERT_TRUE(pipeline::write_file_atomic(path, duo_bytes()).ok());
  auto s = pipeline::inspect_file(path, {.bvh = {}, .motion = false});
  ASSERT_TRUE(s.ok()) << s.error().format();
  ASSERT_EQ(s->performers.size(), 2u);
  EXPECT_EQ(s->performers[0].id, "mini");
  EXPECT_EQ(s->performers[0].joints, 21);
  EXPECT_EQ(s->performers[1].id, "cmu01");
  EXPECT_EQ(s->performers[1].joints, 31);
  EXPECT_EQ(s->performers[1].skin_joints, 31);
  EXPECT_EQ(s->performers[1].clip_count(), 16);
  bool derived = false;
  for (const auto& [action, clips] : s->performers[1].actions)
    for (const auto& c : clips) derived = derived || (c.derived && c.name == "cmu01/cmu_guard_02" && action == "guard");
  EXPECT_TRUE(derived) << "the mirrored guard is flagged derived";
}

// Drawing reads the bout, never changes it: a bout whose poses are evaluated for drawing every step
// (as the viewer and the realism meter do) plays exactly as one nobody looks at. (A perception that
// read an opponent's joint nobody had evaluated this step once made the two differ.)
TEST(Performers, DrawingABoutDoesNotChangeIt) {
  sim::BoutConfig cfg;
  cfg.rounds = 1;
  cfg.round_s = 60;
  cfg.seed = 5;
  auto make = [&] {
    return std::move(sim::Bout::create({duo().find("mini")->animation, duo().find("cmu01")->animation}, {}, {},
                                       ringside_test::shipped_tree(), cfg))
        .value();
  };
  auto quiet = make(), drawn = make();
  int punches = 0;
  for (int k = 0; k < 6000 && !quiet.finished(); ++k) {
    quiet.step();
    drawn.step();
    drawn.evaluate_for_drawing();
    for (int c = 0; c < 2; ++c) (void)drawn.boxer(c).actor().pose();
    for (int c = 0; c < 2; ++c) {
      const auto a = quiet.boxer(c).actor().placement(), b = drawn.boxer(c).actor().placement();
      ASSERT_EQ(quiet.boxer(c).actor().clip(), drawn.boxer(c).actor().clip()) << "step " << k << ", corner " << c;
      ASSERT_EQ(a.x, b.x) << "step " << k;
      ASSERT_EQ(a.z, b.z) << "step " << k;
      ASSERT_EQ(a.yaw, b.yaw) << "step " << k;
    }
    ASSERT_EQ(quiet.step_events().size(), drawn.step_events().size()) << "step " << k;
    for (const auto& e : quiet.step_events()) punches += e.type == sim::BoutEvent::Type::Throw;
  }
  EXPECT_GT(punches, 5) << "they fought";
}
