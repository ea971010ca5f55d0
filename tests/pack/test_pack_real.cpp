// The bout asset on the real takes: Draco round trip against the plain file, import, determinism,
// and lint errors that stop a pack.
#include <gtest/gtest.h>

#include <filesystem>


#include "ringside/mocap/bvh.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/mocap/ingest.hpp"
#include "ringside/pack/pack.hpp"
#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take_gltf.hpp"
#include "test_support.hpp"
#include "mesh_checks.hpp"

using namespace ringside::pipeline;
using mesh_checks::expect_sound_mesh;

TEST(Pack, DracoMatchesPlainAndOutputIsDeterministic) {
  PackOptions o;
  o.repertoire = source_path("annotations/repertoire.xml");
  PackReport rd;
  auto draco = pack_bout(o, &rd);
  ASSERT_TRUE(draco) << draco.error().format();
  // The CLI's pack of the same inputs (cli.pack_draco, fixture bout_glb), in another process: the
  // same bytes (one pack fewer here: the two-performer bout takes a while under the sanitizers).
  auto again = read_file(RINGSIDE_TEST_OUT "/cli/bout.glb");
  ASSERT_TRUE(again) << again.error().format();
  EXPECT_TRUE(std::string(draco->begin(), draco->end()) == again.value()) << "two packs of the same inputs differ";
  o.mesh_options.draco = false;
  auto plain = pack_bout(o);
  ASSERT_TRUE(plain);
  EXPECT_LT(draco->size(), plain->size());
  const std::string dpath = test_out("bout.glb"), ppath = test_out("bout_plain.glb");
  ASSERT_TRUE(write_file_atomic(dpath, draco.value()));
  ASSERT_TRUE(write_file_atomic(ppath, plain.value()));
  // Two performers: Boxing_Toes' 36 clips and 7 uppercuts borrowed from CMU subject 13, his 74 and
  // the 5 actions his takes lack borrowed from Boxing_Toes.
  EXPECT_EQ(rd.clips, 122);
  ASSERT_EQ(rd.performers.size(), 2u);
  EXPECT_EQ(rd.performers[0].clips, 43);
  EXPECT_EQ(rd.performers[0].retargeted, 7);
  EXPECT_EQ(rd.performers[1].clips, 79);
  EXPECT_EQ(rd.performers[1].retargeted, 5);
  EXPECT_EQ(rd.retargeted.size(), 12u);
  EXPECT_LE(rd.max_error_mm, 0.25 + 1e-9);

  // The skeleton and clips read back; mesh nodes are not joints; extras are keyed by animation name.
  auto take = read_take_gltf(dpath);
  ASSERT_TRUE(take) << take.error().format();
  EXPECT_EQ(take->joint_count(), 21 + 31);
  ASSERT_EQ(take->animations.size(), 122u);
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
