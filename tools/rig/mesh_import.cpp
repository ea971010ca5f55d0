// --mesh: a user's mesh for the bout asset. Polygon files (OpenMesh) and unskinned glTF meshes are
// rigged with the generated body's weighting; a skinned glTF keeps its weights, its joints matched
// to the skeleton by name. Also the reader of Ringside's own bout meshes (Draco or plain).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "ringside/tinygltf/gltf_accessor.hpp"
#include "ringside/tinygltf/gltf_load.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/rig/mesh_import.hpp"
#include "ringside/rig/skinned_mesh.hpp"

namespace ringside::pipeline {

using assets::read_accessor;

namespace {

std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

glm::dmat4 node_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());
  glm::dmat4 m(1.0);
  if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) m *= glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

}  // namespace

namespace {

// The mesh node: the first skinned one, else the first with a mesh; -1 when there is none.
int find_mesh_node(const tinygltf::Model& m) {
  int node = -1;
  for (size_t i = 0; i < m.nodes.size() && node < 0; ++i)
    if (m.nodes[i].mesh >= 0 && m.nodes[i].skin >= 0) node = static_cast<int>(i);
  for (size_t i = 0; i < m.nodes.size() && node < 0; ++i)
    if (m.nodes[i].mesh >= 0) node = static_cast<int>(i);
  return node;
}

// The file's skin over `take`'s skin joints (matched by name): the index of our skin joint per file
// joint, and the file's inverse bind matrices where it has them.
Status map_skin(const tinygltf::Model& m, const tinygltf::Skin& skin, const Take& take, const std::string& path, SkinnedMesh& out,
                std::vector<int>& file_joint_to_ours) {
  std::vector<int> skin_of_node(take.nodes.size(), -1);
  for (size_t j = 0; j < out.skin_joints.size(); ++j) skin_of_node[out.skin_joints[j]] = static_cast<int>(j);
  std::string err;
  std::vector<float> ibm;
  if (skin.inverseBindMatrices >= 0 && !read_accessor(m, skin.inverseBindMatrices, 16, ibm, err))
    return Error::input(path, 0, 0, "skin: " + err);
  for (size_t k = 0; k < skin.joints.size(); ++k) {
    const int jn = skin.joints[k];
    const std::string name = jn >= 0 && jn < static_cast<int>(m.nodes.size()) ? m.nodes[jn].name : "";
    const int ours = take.find_node(name);
    if (ours < 0 || skin_of_node[ours] < 0)
      return Error::input(path, 0, 0, "joint '" + name + "' of the mesh's skin is not a joint of the skeleton");
    file_joint_to_ours.push_back(skin_of_node[ours]);
    if (ibm.size() >= (k + 1) * 16) std::copy(ibm.begin() + k * 16, ibm.begin() + (k + 1) * 16, out.inverse_bind[skin_of_node[ours]].begin());
  }
  return {};
}

// The node's world matrix (unskinned meshes are placed by it).
glm::dmat4 node_world(const tinygltf::Model& m, int node) {
  glm::dmat4 world(1.0);
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children)
      if (c >= 0 && c < static_cast<int>(m.nodes.size())) parent[c] = static_cast<int>(i);
  for (int n = node; n >= 0; n = parent[n]) world = node_matrix(m.nodes[n]) * world;
  return world;
}

// One triangle primitive's attributes and indices, read and checked for complete lengths.
struct PrimitiveData {
  std::vector<float> pos, nrm, uv, joints, weights, idx;
  size_t vertices() const { return pos.size() / 3; }
};

Result<PrimitiveData> read_primitive(const tinygltf::Model& m, const tinygltf::Primitive& prim, bool has_skin, const std::string& path) {
  const auto attr = [&](const char* name) { auto it = prim.attributes.find(name); return it == prim.attributes.end() ? -1 : it->second; };
  PrimitiveData d;
  std::string err;
  if (attr("POSITION") < 0 || !read_accessor(m, attr("POSITION"), 3, d.pos, err)) return Error::input(path, 0, 0, "POSITION: " + (err.empty() ? std::string("missing") : err));
  const size_t n = d.vertices();
  if (attr("NORMAL") >= 0 && !read_accessor(m, attr("NORMAL"), 3, d.nrm, err)) return Error::input(path, 0, 0, "NORMAL: " + err);
  if (attr("TEXCOORD_0") >= 0 && !read_accessor(m, attr("TEXCOORD_0"), 2, d.uv, err)) return Error::input(path, 0, 0, "TEXCOORD_0: " + err);
  if (has_skin) {
    if (attr("JOINTS_0") < 0 || attr("WEIGHTS_0") < 0 || !read_accessor(m, attr("JOINTS_0"), 4, d.joints, err) ||
        !read_accessor(m, attr("WEIGHTS_0"), 4, d.weights, err))
      return Error::input(path, 0, 0, "the skinned mesh's JOINTS_0/WEIGHTS_0 cannot be read: " + err);
  }
  if (prim.indices >= 0) {
    if (!read_accessor(m, prim.indices, 1, d.idx, err)) return Error::input(path, 0, 0, "indices: " + err);
  } else {
    for (size_t i = 0; i < n; ++i) d.idx.push_back(static_cast<float>(i));
  }
  // The decoded data must be complete: tinygltf does not check its Draco decode.
  if ((!d.nrm.empty() && d.nrm.size() != n * 3) || (!d.uv.empty() && d.uv.size() != n * 2) ||
      (has_skin && (d.joints.size() != n * 4 || d.weights.size() != n * 4)) || d.idx.size() % 3)
    return Error::input(path, 0, 0, "a primitive's attributes disagree in length (a failed Draco decode?)");
  return d;
}

// The primitive's vertices appended to `out`, placed by `world`, their influences over our skin.
Status append_vertices(const PrimitiveData& d, const glm::dmat4& world, const std::vector<int>& file_joint_to_ours, bool has_skin,
                       const std::string& path, SkinnedMesh& out) {
  for (size_t i = 0; i < d.vertices(); ++i) {
    glm::dvec4 p = world * glm::dvec4(d.pos[3 * i], d.pos[3 * i + 1], d.pos[3 * i + 2], 1.0);
    out.positions.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
    glm::dvec3 q = d.nrm.empty() ? glm::dvec3(0, 1, 0) : glm::dvec3(d.nrm[3 * i], d.nrm[3 * i + 1], d.nrm[3 * i + 2]);
    q = glm::dmat3(world) * q;
    if (glm::length(q) > 0) q = glm::normalize(q);
    out.normals.push_back({static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)});
    out.uvs.push_back(d.uv.empty() ? std::array<float, 2>{0, 0} : std::array<float, 2>{d.uv[2 * i], d.uv[2 * i + 1]});
    std::vector<std::pair<int, double>> w;
    if (has_skin)
      for (int k = 0; k < 4; ++k) {
        const int fj = static_cast<int>(d.joints[4 * i + k]);
        if (d.weights[4 * i + k] <= 0) continue;
        if (fj < 0 || fj >= static_cast<int>(file_joint_to_ours.size())) return Error::input(path, 0, 0, "a JOINTS_0 index is outside the skin");
        w.emplace_back(file_joint_to_ours[fj], d.weights[4 * i + k]);
      }
    // No weights (an unskinned mesh): everything on skin joint 0 until it is rigged.
    auto qi = quantize_influences(w.empty() ? std::vector<std::pair<int, double>>{{0, 1.0}} : std::move(w));
    out.weights.push_back(qi.weights);
    std::array<std::uint16_t, 4> j{0, 0, 0, 0};
    for (size_t k = 0; k < 4; ++k) j[k] = qi.ids[k] >= 0 ? static_cast<std::uint16_t>(qi.ids[k]) : 0;
    out.joints.push_back(j);
  }
  return {};
}

// The part of `out` for the file's material `mat` (made, with the material, on first use).
MeshPart& part_for_material(const tinygltf::Model& m, int mat, std::map<int, int>& material_of, SkinnedMesh& out) {
  auto it = material_of.find(mat);
  if (it == material_of.end()) {
    Material mm;
    if (mat >= 0 && mat < static_cast<int>(m.materials.size())) {
      const auto& gm = m.materials[mat];
      mm.name = gm.name;
      const auto& bc = gm.pbrMetallicRoughness.baseColorFactor;
      for (int k = 0; k < 4 && k < static_cast<int>(bc.size()); ++k) mm.base_color[k] = static_cast<float>(bc[k]);
      mm.metallic = static_cast<float>(gm.pbrMetallicRoughness.metallicFactor);
      mm.roughness = static_cast<float>(gm.pbrMetallicRoughness.roughnessFactor);
    } else {
      mm.name = "default";
    }
    it = material_of.emplace(mat, static_cast<int>(out.materials.size())).first;
    out.materials.push_back(mm);
    out.parts.push_back({it->second, {}});
  }
  const int material = it->second;
  return *std::find_if(out.parts.begin(), out.parts.end(), [material](const MeshPart& p) { return p.material == material; });
}

}  // namespace

Result<SkinnedMesh> read_gltf_mesh(const std::string& path, const Take& take, bool* skinned) {
  auto file = read_file(path);
  if (!file) return file.error();
  auto loaded = assets::load_gltf(file.value(), path, assets::GltfLoadOptions{assets::folder_of(path), false});
  if (!loaded) return loaded.error();
  const tinygltf::Model& m = loaded.value();
  const int node = find_mesh_node(m);
  if (node < 0 || m.nodes[node].mesh >= static_cast<int>(m.meshes.size())) return Error::input(path, 0, 0, "has no mesh");
  const auto& gn = m.nodes[node];
  const bool has_skin = gn.skin >= 0 && gn.skin < static_cast<int>(m.skins.size());
  if (skinned) *skinned = has_skin;

  SkinnedMesh out;
  rest_skin(take, out.skin_joints, out.inverse_bind);
  std::vector<int> file_joint_to_ours;
  if (has_skin)
    if (auto st = map_skin(m, m.skins[gn.skin], take, path, out, file_joint_to_ours); !st) return st.error();
  const glm::dmat4 world = has_skin ? glm::dmat4(1.0) : node_world(m, node);
  std::map<int, int> material_of;
  for (const auto& prim : m.meshes[gn.mesh].primitives) {
    if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES) continue;
    auto data = read_primitive(m, prim, has_skin, path);
    if (!data) return data.error();
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    if (auto st = append_vertices(data.value(), world, file_joint_to_ours, has_skin, path, out); !st) return st.error();
    auto& part = part_for_material(m, prim.material, material_of, out);
    for (float v : data->idx) {
      const auto k = static_cast<std::uint32_t>(v);
      if (k >= data->vertices()) return Error::input(path, 0, 0, "an index is outside its primitive's vertices");
      part.indices.push_back(base + k);
    }
  }
  if (out.positions.empty()) return Error::input(path, 0, 0, "the mesh has no triangle primitives");
  return out;
}

Result<std::vector<SkinnedMesh>> import_mesh(const std::string& path, const Take& take, const BoxerOptions& boxer) {
  const std::string ext = lower_ext(path);
  TriangleMesh tri;
  if (ext == ".glb" || ext == ".gltf") {
    bool skinned = false;
    auto mesh = read_gltf_mesh(path, take, &skinned);
    if (!mesh) return mesh.error();
    if (skinned) return std::vector<SkinnedMesh>{std::move(mesh.value())};
    tri = weld_vertices(mesh->triangles(), 1e-7);
  } else {
    auto read = read_mesh_file(path);
    if (!read) return read.error();
    tri = std::move(read.value());
  }
  auto roles = find_body_roles(take);
  if (!roles) return roles.error();
  auto body = design_body(take, roles.value());
  if (!body) return body.error();
  std::vector<SkinnedMesh> lods;
  tri.face_labels = face_regions(body.value(), tri);
  lods.push_back(rig_mesh(take, body.value(), tri));
  for (size_t target : boxer.lod_faces) {
    if (target >= tri.triangles.size()) continue;
    tri = decimate(tri, target);
    lods.push_back(rig_mesh(take, body.value(), tri));
  }
  return lods;
}

}  // namespace ringside::pipeline
