// Triangle meshes for the boxer: a plain indexed mesh, the isosurface of a field (marching
// tetrahedra), and the OpenMesh work on it (checks, small-part cleanup, decimation, normals).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "ringside/core/error.hpp"

namespace ringside::pipeline {

struct TriangleMesh {
  std::vector<glm::dvec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<int> face_labels;  // per triangle (material region), or empty; kept by the operations below
};

// The zero set of `field` (negative inside) over the box [lo, hi] sampled every `spacing` metres,
// by marching tetrahedra on the Kuhn split of each cube: a closed, consistently oriented 2-manifold
// wherever the field is positive on the box's border. Edge crossings are refined on the field itself
// (a few regula-falsi steps), so vertices lie on the surface, not on the grid's linear guess.
// `field` is called from several threads.
TriangleMesh isosurface(const std::function<double(const glm::dvec3&)>& field, const glm::dvec3& lo,
                        const glm::dvec3& hi, double spacing);

struct MeshCheck {
  size_t vertices = 0, faces = 0;
  size_t rejected_faces = 0;       // faces OpenMesh could not add: non-manifold edges or vertices
  size_t boundary_edges = 0;       // edges with one face: holes
  size_t nonmanifold_vertices = 0; // vertices whose faces do not form one fan
  size_t degenerate_faces = 0;     // repeated vertices or area below 1e-12 m^2
  size_t components = 0;           // connected pieces
  size_t unreferenced_vertices = 0;
  bool closed_manifold() const {
    return rejected_faces == 0 && boundary_edges == 0 && nonmanifold_vertices == 0 && unreferenced_vertices == 0;
  }
};
// Loads the mesh into OpenMesh's half-edge structure and counts what is wrong with it.
MeshCheck check_mesh(const TriangleMesh& mesh);

// Welds vertices closer than `tolerance` (meshes split into parts, or decoded from a file).
TriangleMesh weld_vertices(const TriangleMesh& mesh, double tolerance);
// Drops connected pieces with fewer than `min_faces` faces and vertices no face uses.
TriangleMesh remove_small_components(const TriangleMesh& mesh, size_t min_faces);
// Edge-collapse decimation down to about `target_faces`: OpenMesh's quadric decimater with a
// normal-flip limit, borders between face labels kept as feature lines (their vertices slide only
// along them). Keeps a closed manifold closed. Deterministic. (meshoptimizer's simplifier is ten
// times faster but was measured to leave non-manifold edges on these meshes.)
TriangleMesh decimate(const TriangleMesh& mesh, size_t target_faces);
// Area-weighted vertex normals (OpenMesh), unit length.
std::vector<glm::dvec3> vertex_normals(const TriangleMesh& mesh);

// Reads a polygon mesh (OBJ, PLY, OFF, STL) with OpenMesh; polygons are triangulated.
Result<TriangleMesh> read_mesh_file(const std::string& path);
// Writes the mesh as OBJ (for inspection and for the import tests).
Status write_mesh_obj(const TriangleMesh& mesh, const std::string& path);

}  // namespace ringside::pipeline
