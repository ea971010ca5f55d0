// What a sound skinned boxer mesh is (shared by the rig's and the pack's real-data tests): closed,
// every vertex weighted to joints of the skeleton, and the inverse bind matrices the rest pose's.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "ringside/mocap/pose.hpp"
#include "ringside/mocap/take.hpp"
#include "ringside/rig/skinned_mesh.hpp"

namespace mesh_checks {

using namespace ringside::pipeline;

inline std::vector<std::array<double, 16>> rest_world(const Take& take) {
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
inline void expect_sound_mesh(const Take& take, const SkinnedMesh& m, const std::string& what) {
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


}  // namespace mesh_checks
