// The boxer mesh and the bout asset on the real takes: body generation, skin weights, Draco round
// trip against the plain file, import, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/pack/pack.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "test_support.hpp"

using namespace ringside::pipeline;

namespace {

Take take_of(const char* file) {
  auto bvh = read_bvh(take_path(file));
  return std::move(ingest_bvh(bvh.value(), {})).value();
}

std::vector<std::array<double, 16>> rest_world(const Take& take) {
  std::vector<LocalTransform> local, world;
  rest_local_pose(take, local);
  local_to_world(take, local, world);
  std::vector<std::array<double, 16>> out(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    const glm::dmat4 m = glm::translate(glm::dmat4(1.0), world[i].translation) * glm::mat4_cast(world[i].rotation);
    std::copy(glm::value_ptr(m), glm::value_ptr(m) + 16, out[i].begin());
  }
  return out;
}

// Every property a bout mesh must have, checked with OpenMesh and by recomputation.
void expect_sound_mesh(const Take& take, const SkinnedMesh& m, const std::string& what) {
  SCOPED_TRACE(what);
  const auto c = check_mesh(weld_vertices(m.triangles(), 1e-6));
  EXPECT_TRUE(c.closed_manifold()) << c.boundary_edges << " boundary edges, " << c.rejected_faces << " rejected faces, "
                                   << c.nonmanifold_vertices << " non-manifold vertices";
  EXPECT_EQ(c.degenerate_faces, 0u);
  EXPECT_EQ(c.components, 1u);
  // V - E + F = 2 for a closed surface of genus 0 (E = 3F/2).
  EXPECT_EQ(static_cast<long>(c.vertices) - static_cast<long>(3 * c.faces / 2) + static_cast<long>(c.faces), 2);
  ASSERT_EQ(m.joints.size(), m.vertex_count());
  ASSERT_EQ(m.weights.size(), m.vertex_count());
  for (size_t i = 0; i < m.vertex_count(); ++i) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      sum += m.weights[i][k] / double(kWeightOne);
      ASSERT_LT(m.joints[i][k], m.skin_joints.size());
      if (m.weights[i][k] == 0) {
        ASSERT_EQ(m.joints[i][k], 0) << "vertex " << i;
      }
    }
    ASSERT_NEAR(sum, 1.0, 1e-6) << "vertex " << i;
    const auto& n = m.normals[i];
    ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-3);
  }
  // Inverse bind matrices are exact inverses of the rest pose, so skinning the rest pose gives the bind mesh.
  const auto W = rest_world(take);
  for (size_t j = 0; j < m.skin_joints.size(); ++j) {
    glm::dmat4 ibm;
    for (int k = 0; k < 16; ++k) glm::value_ptr(ibm)[k] = m.inverse_bind[j][k];
    const glm::dmat4 id = glm::make_mat4(W[m.skin_joints[j]].data()) * ibm;
    for (int r = 0; r < 4; ++r)
      for (int col = 0; col < 4; ++col) ASSERT_NEAR(id[col][r], r == col ? 1.0 : 0.0, 1e-6);
  }
  std::vector<Vec3> posed;
  skin_vertices(m, W, posed);
  double worst = 0;
  for (size_t i = 0; i < posed.size(); ++i)
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(posed[i][k]) - m.positions[i][k]));
  EXPECT_LT(worst, 1e-6) << "rest-pose skinning moves a vertex by " << worst << " m";
}

}  // namespace


TEST(Boxer, BoxingToesBodyIsClosedSkinnedAndRegioned) {
  const Take take = take_of("Boxing_Toes.bvh");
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
  const Take take = take_of("01_01.bvh");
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

TEST(Pack, DracoMatchesPlainAndOutputIsDeterministic) {
  PackOptions o;
  o.repertoire = source_path("annotations/repertoire.xml");
  PackReport rd;
  auto draco = pack_bout(o, &rd);
  ASSERT_TRUE(draco) << draco.error().format();
  auto again = pack_bout(o);
  ASSERT_TRUE(again);
  EXPECT_TRUE(draco.value() == again.value()) << "two packs of the same inputs differ";
  o.mesh_options.draco = false;
  auto plain = pack_bout(o);
  ASSERT_TRUE(plain);
  EXPECT_LT(draco->size(), plain->size());
  const std::string dpath = test_out("bout.glb"), ppath = test_out("bout_plain.glb");
  ASSERT_TRUE(write_file_atomic(dpath, draco.value()));
  ASSERT_TRUE(write_file_atomic(ppath, plain.value()));
  EXPECT_EQ(rd.clips, 36);
  EXPECT_LE(rd.max_error_mm, 0.25 + 1e-9);

  // The skeleton and clips read back; mesh nodes are not joints; extras are keyed by animation name.
  auto take = read_take_gltf(dpath);
  ASSERT_TRUE(take) << take.error().format();
  EXPECT_EQ(take->joint_count(), 21);
  ASSERT_EQ(take->animations.size(), 36u);
  const auto& rep = take->extras["ringside"]["repertoire"]["clips"];
  for (const auto& a : take->animations) {
    ASSERT_TRUE(rep.contains(a.name)) << a.name;
    EXPECT_EQ(rep[a.name]["action"], a.extras["ringside"]["action"]);
  }

  // Draco (decoded by tinygltf + Draco) against the plain file: same triangles, joints exact,
  // weights exact (integers), positions within the 14-bit step, normals and UVs within theirs.
  auto dm = read_gltf_mesh(dpath, take.value());
  auto pm = read_gltf_mesh(ppath, take.value());
  ASSERT_TRUE(dm) << dm.error().format();
  ASSERT_TRUE(pm) << pm.error().format();
  EXPECT_EQ(dm->triangle_count(), pm->triangle_count());
  EXPECT_EQ(dm->triangle_count(), 16000u);
  glm::dvec3 lo(1e9), hi(-1e9);
  for (const auto& p : pm->positions) lo = glm::min(lo, glm::dvec3(p[0], p[1], p[2])), hi = glm::max(hi, glm::dvec3(p[0], p[1], p[2]));
  const double step = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / ((1 << 14) - 1);
  std::map<std::array<long long, 3>, std::vector<size_t>> grid;
  const double cell = 0.002;
  for (size_t i = 0; i < pm->vertex_count(); ++i) {
    const auto& p = pm->positions[i];
    grid[{std::llround(p[0] / cell), std::llround(p[1] / cell), std::llround(p[2] / cell)}].push_back(i);
  }
  double worst_pos = 0, worst_nrm = 0, worst_uv = 0;
  for (size_t i = 0; i < dm->vertex_count(); ++i) {
    const auto& p = dm->positions[i];
    size_t best = SIZE_MAX;
    double bd = 1e9;
    const std::array<long long, 3> key{std::llround(p[0] / cell), std::llround(p[1] / cell), std::llround(p[2] / cell)};
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == grid.end()) continue;
          for (size_t j : it->second) {
            const auto& q = pm->positions[j];
            const double d = std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
            if (d < bd) bd = d, best = j;
          }
        }
    ASSERT_NE(best, SIZE_MAX);
    worst_pos = std::max(worst_pos, bd);
    ASSERT_EQ(dm->joints[i], pm->joints[best]) << "vertex " << i;
    ASSERT_EQ(dm->weights[i], pm->weights[best]) << "vertex " << i;
    const auto &a = dm->normals[i], &b = pm->normals[best];
    worst_nrm = std::max(worst_nrm, glm::distance(glm::dvec3(a[0], a[1], a[2]), glm::dvec3(b[0], b[1], b[2])));
    worst_uv = std::max({worst_uv, std::abs(double(dm->uvs[i][0]) - pm->uvs[best][0]), std::abs(double(dm->uvs[i][1]) - pm->uvs[best][1])});
  }
  EXPECT_LE(worst_pos, step) << "position error " << worst_pos << " m, step " << step;
  EXPECT_LT(worst_nrm, 0.01);
  EXPECT_LT(worst_uv, 1.0 / (1 << 11));
  expect_sound_mesh(take.value(), dm.value(), "decoded Draco mesh");
  expect_sound_mesh(take.value(), pm.value(), "plain mesh");

  // A skinned glTF given as --mesh keeps its weights.
  auto kept = import_mesh(ppath, take.value(), {});
  ASSERT_TRUE(kept) << kept.error().format();
  ASSERT_EQ(kept->size(), 1u);
  EXPECT_EQ(kept->front().weights, pm->weights);
  EXPECT_EQ(kept->front().joints, pm->joints);
}

TEST(Pack, LintErrorsStopThePack) {
  const std::string bad = test_out("bad_repertoire.xml");
  auto text = read_file(source_path("annotations/repertoire.xml"));
  ASSERT_TRUE(text);
  std::string s = text.value();
  s.replace(s.find("action=\"jab\""), 12, "action=\"kick\"");
  s.replace(s.find("manifest=\"../assets_raw/takes.xml\""), 34, "manifest=\"" + source_path("assets_raw/takes.xml") + "\"");
  ASSERT_TRUE(write_file_atomic(bad, s));
  PackOptions o;
  o.repertoire = bad;
  auto r = pack_bout(o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ringside::ErrorKind::BadInput);
  EXPECT_NE(r.error().format().find("bad_repertoire.xml:"), std::string::npos) << r.error().format();
  o.repertoire = source_path("annotations/repertoire.xml");
  o.tolerance_mm = 0;
  auto z = pack_bout(o);
  ASSERT_FALSE(z);
  EXPECT_EQ(z.error().kind, ringside::ErrorKind::Usage);
}
