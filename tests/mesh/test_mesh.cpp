// Triangle meshes: the isosurface of a field, and the mesh check's findings.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "ringside/mesh/mesh.hpp"

using namespace ringside::pipeline;

TEST(Isosurface, SphereIsClosedGenusZeroAndOnTheSurface) {
  const double r = 0.3;
  auto mesh = isosurface([&](const glm::dvec3& p) { return glm::length(p) - r; }, glm::dvec3(-r), glm::dvec3(r), 0.02);
  const auto c = check_mesh(mesh);
  EXPECT_TRUE(c.closed_manifold());
  EXPECT_EQ(c.components, 1u);
  EXPECT_EQ(static_cast<long>(c.vertices) - static_cast<long>(3 * c.faces / 2) + static_cast<long>(c.faces), 2);
  for (const auto& v : mesh.vertices) ASSERT_NEAR(glm::length(v), r, 1e-4);
  // Outward orientation: the signed volume is the sphere's (within the chordal error).
  double vol = 0;
  for (const auto& t : mesh.triangles) vol += glm::dot(mesh.vertices[t[0]], glm::cross(mesh.vertices[t[1]], mesh.vertices[t[2]])) / 6;
  EXPECT_NEAR(vol, 4.0 / 3.0 * M_PI * r * r * r, 0.02 * vol);
  // Decimation keeps it closed and near the surface.
  auto small = decimate(mesh, 500);
  EXPECT_LE(small.triangles.size(), 500u);
  EXPECT_TRUE(check_mesh(small).closed_manifold());
}

TEST(MeshCheck, FindsHolesFinsAndDegenerateFaces) {
  TriangleMesh tet;
  tet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  EXPECT_TRUE(check_mesh(tet).closed_manifold());
  auto hole = tet;
  hole.triangles.pop_back();
  EXPECT_EQ(check_mesh(hole).boundary_edges, 3u);
  auto fin = tet;
  fin.vertices.push_back({1, 1, 1});
  fin.triangles.push_back({0, 1, 4});  // a third face on edge 0-1
  EXPECT_FALSE(check_mesh(fin).closed_manifold());
  auto flat = tet;
  flat.vertices[3] = {0.5, 0.5, 0};
  flat.vertices.push_back({0.25, 0.25, 0});
  flat.triangles.push_back({0, 1, 1});
  EXPECT_GE(check_mesh(flat).degenerate_faces, 1u);
  auto lonely = tet;
  lonely.vertices.push_back({5, 5, 5});
  EXPECT_EQ(check_mesh(lonely).unreferenced_vertices, 1u);
}
