// A skinned mesh ready for glTF: vertex attributes, up to four normalised influences per vertex,
// one triangle list per material, and the skin (joint nodes and inverse bind matrices). The boxer
// generator and the mesh importer produce it; mesh_gltf.hpp writes it, plain or Draco-compressed.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/motion/body.hpp"
#include "ringside/mesh/mesh.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

struct Material {
  std::string name;
  std::array<float, 4> base_color{1, 1, 1, 1};  // linear RGBA
  float metallic = 0, roughness = 1;
};

struct MeshPart {
  int material = 0;
  std::vector<std::uint32_t> indices;  // triangles into the mesh's vertex arrays
};

// Weights are stored as normalised unsigned 16-bit integers that sum to exactly 65535 per vertex,
// so they survive Draco (integer attributes are lossless there) and still sum to 1; a zero weight
// has joint index 0 (glTF's rule).
inline constexpr int kWeightOne = 65535;

struct SkinnedMesh {
  std::vector<Vec3> positions, normals;
  std::vector<std::array<float, 2>> uvs;
  std::vector<std::array<std::uint16_t, 4>> joints;   // indices into skin_joints
  std::vector<std::array<std::uint16_t, 4>> weights;  // sum kWeightOne, largest first
  std::vector<MeshPart> parts;
  std::vector<Material> materials;
  std::vector<int> skin_joints;                       // Take node per skin joint
  std::vector<std::array<float, 16>> inverse_bind;    // column-major, per skin joint

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const;
  // The whole mesh as one indexed triangle mesh over the shared vertices.
  TriangleMesh triangles() const;
};

// Up to four influences as stored: the (id, weight) pairs sorted by weight (then id), the four
// largest kept, normalised and rounded to integers summing to exactly kWeightOne (largest
// remainder). ids[k] is -1 where weights[k] is 0. No positive weight: all on the first id.
struct QuantizedInfluences {
  std::array<int, 4> ids{-1, -1, -1, -1};
  std::array<std::uint16_t, 4> weights{0, 0, 0, 0};
};
QuantizedInfluences quantize_influences(std::vector<std::pair<int, double>> influences);

// The boxer's materials, one per BodyRegion, in BodyRegion order.
std::vector<Material> boxer_materials();

// The skin joints of a take (its nodes that are not end sites, in node order) and their inverse
// bind matrices: inverses of the rest-pose world transforms, computed in double.
void rest_skin(const Take& take, std::vector<int>& joints, std::vector<std::array<float, 16>>& inverse_bind);

// The body region (BodyRegion as int) of each triangle: region_at its centroid.
std::vector<int> face_regions(const BodyShape& body, const TriangleMesh& mesh);

// Rigs a triangle mesh given in the rest pose: weights from the body's parts (influences_at),
// materials from its face labels (face_regions when it has none), normals from OpenMesh, UVs by a
// front projection, and the rest skin.
SkinnedMesh rig_mesh(const Take& take, const BodyShape& body, const TriangleMesh& mesh);

struct BoxerOptions {
  double spacing_m = 0.008;                               // isosurface grid
  std::vector<size_t> lod_faces{16000, 5000, 1500};       // triangle targets, finest first
};

struct BoxerMesh {
  std::vector<SkinnedMesh> lods;  // finest first
  size_t surface_faces = 0;       // faces of the isosurface before decimation
};

// Builds the boxer for the take's rest pose: body design, isosurface, OpenMesh cleanup and
// decimation to each LOD, rigging. Bad input when the skeleton is not a humanoid.
Result<BoxerMesh> build_boxer(const Take& take, const BoxerOptions& options = {});

// Skins the rest pose's positions with the mesh's own weights and matrices (joint world x inverse
// bind), for tests and pictures: positions and normals for the pose given as world matrices of every
// Take node (column-major 4x4, double).
void skin_vertices(const SkinnedMesh& mesh, const std::vector<std::array<double, 16>>& node_world,
                   std::vector<Vec3>& positions, std::vector<Vec3>* normals = nullptr);

}  // namespace ringside::pipeline
