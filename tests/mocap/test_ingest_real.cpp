// Real takes: joint positions from take.glb (read by tinygltf, posed by the test's own matrices)
// against positions computed from the raw BVH numbers by the test's own parser and Euler matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "../support/gltf_reference.hpp"
#include "../support/reference_bvh.hpp"
#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "test_support.hpp"

using namespace ringside;
using namespace ringside::pipeline;

namespace {

struct RealTake {
  const char* file;
  const char* sha256;
  double metres_per_unit;
  const char* unit;
  int joints;
  int frames;
  double rate;
};

const RealTake kTakes[] = {
    {"Boxing_Toes.bvh", "ad81c1e3bb2349cb8ea5ac5d753b8a199fce9182bf9015bcc45c2f0414bc99af", 0.01, "cm", 21, 3069, 100},
    {"01_01.bvh", "1d9ee909452ee62784306545cf1fcd634243db1173e0c90cecbed793e50361a8", 0.0254 / 0.45, "cmu", 31, 2752, 120},
    {"01_03.bvh", "72d3f37de5af9adfc228dda72422cadb8cfc58d1cd8336076241ba115715c87c", 0.0254 / 0.45, "cmu", 31, 4511, 120},
};

void PrintTo(const RealTake& t, std::ostream* os) { *os << t.file; }

class RealTakes : public ::testing::TestWithParam<RealTake> {};

TEST_P(RealTakes, GlbJointPositionsMatchTheBvhNumbersAtEveryFrame) {
  const RealTake& rt = GetParam();
  const std::string path = take_path(rt.file);
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing: run scripts/setup (package assimp-testmodels)";
  auto text = read_file(path);
  ASSERT_TRUE(text.ok());
  ASSERT_EQ(sha256_hex(text.value()), rt.sha256) << "the installed take differs from assets_raw/takes.xml";

  auto bvh = parse_bvh(text.value(), path);
  ASSERT_TRUE(bvh.ok()) << bvh.error().format();
  IngestOptions opt;
  opt.source_sha256 = rt.sha256;
  IngestReport rep;
  auto take = ingest_bvh(bvh.value(), opt, &rep);
  ASSERT_TRUE(take.ok()) << take.error().format();
  EXPECT_EQ(rep.up, Axis::PosY);
  EXPECT_TRUE(rep.up_detected);
  EXPECT_EQ(rep.unit_name, rt.unit);
  EXPECT_NEAR(rep.metres_per_unit, rt.metres_per_unit, 1e-12);
  EXPECT_EQ(rep.facing_quarter_turns, 0);
  EXPECT_EQ(take->joint_count(), rt.joints);
  EXPECT_NEAR(take->frame_rate, rt.rate, 0.01);

  const std::string out = test_out(std::string(rt.file) + ".glb");
  ASSERT_TRUE(write_take_glb(take.value(), out).ok());

  ref::Bvh rb = ref::load(path);
  ASSERT_EQ(rb.frames, rt.frames);
  ref::GltfPoser glb(out);
  ASSERT_EQ(glb.key_count(), rt.frames);

  // Map the reference's entries (joints and End Sites in file order) onto glTF nodes: joints keep
  // their order, End Sites follow all joints in file order.
  std::vector<int> node_of(rb.joints.size());
  int joint = 0, end = 0, joint_total = 0;
  for (const auto& j : rb.joints) joint_total += j.end_site ? 0 : 1;
  for (size_t i = 0; i < rb.joints.size(); ++i) node_of[i] = rb.joints[i].end_site ? joint_total + end++ : joint++;
  ASSERT_EQ(glb.node_count(), static_cast<int>(rb.joints.size()));
  for (size_t i = 0; i < rb.joints.size(); ++i) {
    if (!rb.joints[i].end_site) { EXPECT_EQ(glb.node_name(node_of[i]), rb.joints[i].name); }
  }

  double worst = 0;
  int worst_frame = -1;
  for (int f = 0; f < rb.frames; ++f) {
    auto expected = ref::world_positions(rb, f);
    auto actual = glb.world_at_key(f);
    for (size_t i = 0; i < rb.joints.size(); ++i) {
      double d2 = 0;
      for (int c = 0; c < 3; ++c) {
        double e = expected[i][c] * rt.metres_per_unit;
        d2 += (e - actual[node_of[i]][c]) * (e - actual[node_of[i]][c]);
      }
      if (std::sqrt(d2) > worst) { worst = std::sqrt(d2); worst_frame = f; }
    }
  }
  RecordProperty("max_error_mm", std::to_string(worst * 1000));
  std::printf("%s: max joint position error %.4f mm (frame %d) over %d frames\n", rt.file, worst * 1000, worst_frame,
              rb.frames);
  EXPECT_LT(worst, 1e-4) << "worst frame " << worst_frame;

  // What ingest records about its choices.
  auto extras = nlohmann::json::parse(glb.root_extras_json());
  const auto& rs = extras.at("ringside");
  EXPECT_EQ(rs.at("source").at("sha256"), rt.sha256);
  EXPECT_EQ(rs.at("source").at("path"), path);
  EXPECT_EQ(rs.at("upAxis").at("source"), "+Y");
  EXPECT_EQ(rs.at("units").at("name"), rt.unit);
  EXPECT_NEAR(rs.at("frameRate").get<double>(), rt.rate, 0.01);
  EXPECT_GT(rs.at("units").at("standingHeightMetres").get<double>(), 1.2);
}

TEST_P(RealTakes, QuaternionsAreUnitAndSignContinuous) {
  const RealTake& rt = GetParam();
  auto bvh = read_bvh(take_path(rt.file));
  ASSERT_TRUE(bvh.ok()) << bvh.error().format();
  auto take = ingest_bvh(bvh.value(), {});
  ASSERT_TRUE(take.ok());
  for (const auto& t : take->animations[0].tracks) {
    if (t.path != TrackPath::Rotation) continue;
    for (size_t k = 0; k < t.key_count(); ++k) {
      const float* q = &t.values[k * 4];
      double n = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] + double(q[3]) * q[3]);
      ASSERT_NEAR(n, 1.0, 2e-7) << "node " << t.node << " key " << k;
      if (k > 0) {
        const float* p = q - 4;
        ASSERT_GE(p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3], 0.0f) << "sign flip at key " << k;
      } else {
        ASSERT_GE(q[3], 0.0f);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Takes, RealTakes, ::testing::ValuesIn(kTakes), [](const auto& info) {
  std::string n = info.param.file;
  n = n.substr(0, n.find('.'));
  for (auto& c : n) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

TEST(RealTakes, BoxingToesDetectsCentimetresAndYUpWithEvidence) {
  auto bvh = read_bvh(take_path("Boxing_Toes.bvh"));
  ASSERT_TRUE(bvh.ok());
  IngestReport rep;
  auto take = ingest_bvh(bvh.value(), {}, &rep);
  ASSERT_TRUE(take.ok());
  EXPECT_EQ(rep.unit_name, "cm");
  EXPECT_EQ(rep.up, Axis::PosY);
  EXPECT_NEAR(rep.standing_height_m, 1.733, 0.001);
  EXPECT_NE(rep.units_evidence.find("173.3 units tall"), std::string::npos) << rep.units_evidence;
  // The file holds one motion line more than its header declares: kept to the declared count.
  EXPECT_EQ(bvh->frame_count, 3069);
  ASSERT_EQ(bvh->warnings.size(), 1u);
  EXPECT_EQ(bvh->warnings[0].line, 3199);
}

}  // namespace
