// The boxer mesh on the real takes: body generation from each skeleton, skin weights, regions.
#include <gtest/gtest.h>

#include "ringside/infra/file_io.hpp"
#include "ringside/rig/mesh_import.hpp"
#include "ringside/rig/skinned_mesh.hpp"
#include "mesh_checks.hpp"
#include "real_take.hpp"

using namespace ringside::pipeline;
using mesh_checks::expect_sound_mesh;

TEST(Boxer, BoxingToesBodyIsClosedSkinnedAndRegioned) {
  const Take take = ingested_take("Boxing_Toes.bvh");
  auto roles = find_body_roles(take);
  ASSERT_TRUE(roles) << roles.error().format();
  EXPECT_EQ(take.nodes[roles->arms[0].lower].name, "LeftWrist");
  EXPECT_EQ(take.nodes[roles->arms[1].middle].name, "RightElbow");
  EXPECT_EQ(take.nodes[roles->legs[0].lower].name, "LeftAnkle");
  EXPECT_EQ(take.nodes[roles->head].name, "Head");
  auto boxer = build_boxer(take);
  ASSERT_TRUE(boxer) << boxer.error().format();
  ASSERT_EQ(boxer->lods.size(), 3u);
  EXPECT_GT(boxer->surface_faces, 100000u);
  const size_t targets[] = {16000, 5000, 1500};
  for (size_t l = 0; l < 3; ++l) {
    EXPECT_LE(boxer->lods[l].triangle_count(), targets[l]);
    EXPECT_GE(boxer->lods[l].triangle_count(), targets[l] * 9 / 10);
    expect_sound_mesh(take, boxer->lods[l], "lod " + std::to_string(l));
  }
  const auto& m = boxer->lods[0];
  EXPECT_EQ(m.skin_joints.size(), 21u);
  // Regions sit where they belong: every glove triangle near a wrist, shoe triangle near an ankle.
  std::vector<LocalTransform> local, world;
  rest_local_pose(take, local);
  local_to_world(take, local, world);
  const auto near_any = [&](const glm::dvec3& p, std::initializer_list<const char*> names, double within) {
    for (auto* n : names)
      if (glm::distance(p, world[take.find_node(n)].translation) < within) return true;
    return false;
  };
  std::map<std::string, size_t> tris;
  for (const auto& part : m.parts) {
    const std::string region = m.materials[part.material].name;
    tris[region] += part.indices.size() / 3;
    for (size_t i = 0; i < part.indices.size(); i += 3) {
      const auto& a = m.positions[part.indices[i]];
      const glm::dvec3 p(a[0], a[1], a[2]);
      if (region == "gloves") {
        ASSERT_TRUE(near_any(p, {"LeftWrist", "RightWrist"}, 0.25)) << p.x << " " << p.y;
      }
      if (region == "shoes") {
        ASSERT_TRUE(near_any(p, {"LeftAnkle", "RightAnkle", "LeftToes", "RightToes"}, 0.25));
      }
      if (region == "hair") {
        ASSERT_GT(p.y, world[take.find_node("Head")].translation.y);
      }
      if (region == "trunks") {
        ASSERT_LT(std::abs(p.y - world[0].translation.y), 0.45);
      }
    }
  }
  for (const char* r : {"skin", "hair", "gloves", "trunks", "shoes"}) EXPECT_GT(tris[r], 50u) << r;
  // Weights blend across the elbow: vertices within 4 cm of it have both the upper arm and the forearm.
  const int elbow_node = take.find_node("LeftElbow");
  int blended = 0;
  for (size_t i = 0; i < m.vertex_count(); ++i) {
    const glm::dvec3 p(m.positions[i][0], m.positions[i][1], m.positions[i][2]);
    if (glm::distance(p, world[elbow_node].translation) > 0.07) continue;
    bool has_upper = false, has_fore = false;
    for (int k = 0; k < 4; ++k) {
      if (!m.weights[i][k]) continue;
      const std::string& n = take.nodes[m.skin_joints[m.joints[i][k]]].name;
      has_upper |= n == "LeftShoulder";
      has_fore |= n == "LeftElbow";
    }
    blended += has_upper && has_fore;
  }
  EXPECT_GT(blended, 10);

  // Import: the same mesh as OBJ, rigged by the body's weighting, gets the same weights.
  const std::string obj = test_out("boxer_lod1.obj");
  auto lod1 = boxer->lods[1].triangles();
  ASSERT_TRUE(write_mesh_obj(lod1, obj));
  BoxerOptions no_lods;
  no_lods.lod_faces = {};
  auto imported = import_mesh(obj, take, no_lods);
  ASSERT_TRUE(imported) << imported.error().format();
  ASSERT_EQ(imported->size(), 1u);
  const auto& im = imported->front();
  ASSERT_EQ(im.vertex_count(), boxer->lods[1].vertex_count());
  size_t same = 0;
  for (size_t i = 0; i < im.vertex_count(); ++i) same += im.weights[i] == boxer->lods[1].weights[i] && im.joints[i] == boxer->lods[1].joints[i];
  EXPECT_GT(same, im.vertex_count() * 99 / 100);  // OBJ rounds positions to 9 digits
  expect_sound_mesh(take, im, "imported OBJ");

  // The same mesh as ASCII PLY (OpenMesh's PLY reader) imports the same way.
  const std::string ply = test_out("boxer_lod1.ply");
  // A header, then a line per vertex and a line per face (the body of both PLY and OFF).
  auto with_body = [&](std::string text) {
    char line[128];
    for (const auto& v : lod1.vertices) {
      std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", v.x, v.y, v.z);
      text += line;
    }
    for (const auto& t : lod1.triangles) text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
    return text;
  };
  ASSERT_TRUE(write_file_atomic(ply, with_body("ply\nformat ascii 1.0\nelement vertex " + std::to_string(lod1.vertices.size()) +
                                               "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                                               std::to_string(lod1.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n")));
  auto from_ply = import_mesh(ply, take, no_lods);
  ASSERT_TRUE(from_ply) << from_ply.error().format();
  EXPECT_EQ(from_ply->front().vertex_count(), im.vertex_count());
  EXPECT_EQ(from_ply->front().triangle_count(), im.triangle_count());
  expect_sound_mesh(take, from_ply->front(), "imported PLY");

  // And as OFF (the checks before OpenMesh's OFF reader accept a plain one).
  const std::string off = test_out("boxer_lod1.off");
  ASSERT_TRUE(write_file_atomic(off, with_body("OFF\n" + std::to_string(lod1.vertices.size()) + " " +
                                               std::to_string(lod1.triangles.size()) + " 0\n")));
  auto from_off = import_mesh(off, take, no_lods);
  ASSERT_TRUE(from_off) << from_off.error().format();
  EXPECT_EQ(from_off->front().vertex_count(), im.vertex_count());
  EXPECT_EQ(from_off->front().triangle_count(), im.triangle_count());
  expect_sound_mesh(take, from_off->front(), "imported OFF");
}

TEST(Boxer, CmuSkeletonWithFingersAndHipJoints) {
  const Take take = ingested_take("01_01.bvh");
  auto roles = find_body_roles(take);
  ASSERT_TRUE(roles) << roles.error().format();
  EXPECT_EQ(take.nodes[roles->arms[0].upper].name, "LeftArm");
  EXPECT_EQ(take.nodes[roles->arms[0].lower].name, "LeftHand");
  EXPECT_EQ(take.nodes[roles->legs[1].middle].name, "RightLeg");
  BoxerOptions o;
  o.spacing_m = 0.012;
  o.lod_faces = {6000};
  auto boxer = build_boxer(take, o);
  ASSERT_TRUE(boxer) << boxer.error().format();
  expect_sound_mesh(take, boxer->lods[0], "cmu 01_01");
}

TEST(Boxer, NonHumanoidSkeletonIsABadInputError) {
  Take take;
  take.nodes = {{"root", -1, {0, 0, 0}}, {"a", 0, {0, 1, 0}}, {"b", 1, {0, 1, 0}}};
  auto roles = find_body_roles(take);
  ASSERT_FALSE(roles);
  EXPECT_EQ(roles.error().kind, ringside::ErrorKind::BadInput);
  EXPECT_NE(roles.error().format().find("cannot find the left arm"), std::string::npos) << roles.error().format();
}

