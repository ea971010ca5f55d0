#include "ringside/rig/skinned_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "ringside/infra/parallel.hpp"
#include "ringside/mocap/pose.hpp"

namespace ringside::pipeline {

size_t SkinnedMesh::triangle_count() const {
  size_t n = 0;
  for (const auto& p : parts) n += p.indices.size() / 3;
  return n;
}

TriangleMesh SkinnedMesh::triangles() const {
  TriangleMesh m;
  m.vertices.reserve(positions.size());
  for (const auto& p : positions) m.vertices.emplace_back(p[0], p[1], p[2]);
  for (const auto& part : parts)
    for (size_t i = 0; i + 2 < part.indices.size(); i += 3)
      m.triangles.push_back({part.indices[i], part.indices[i + 1], part.indices[i + 2]});
  return m;
}

std::vector<Material> boxer_materials() {
  // Linear base colours; the runtime recolours gloves and trunks per boxer.
  return {
      {"skin", {0.62f, 0.38f, 0.27f, 1}, 0.0f, 0.65f},
      {"hair", {0.035f, 0.025f, 0.02f, 1}, 0.0f, 0.9f},
      {"gloves", {0.70f, 0.03f, 0.03f, 1}, 0.0f, 0.35f},
      {"trunks", {0.72f, 0.05f, 0.05f, 1}, 0.0f, 0.55f},
      {"shoes", {0.03f, 0.03f, 0.035f, 1}, 0.0f, 0.5f},
  };
}

void rest_skin(const Take& take, std::vector<int>& joints, std::vector<std::array<float, 16>>& inverse_bind) {
  std::vector<LocalTransform> local, world;
  rest_local_pose(take, local);
  local_to_world(take, local, world);
  joints.clear();
  inverse_bind.clear();
  for (size_t i = 0; i < take.nodes.size(); ++i) {
    if (take.nodes[i].end_site) continue;
    joints.push_back(static_cast<int>(i));
    const glm::dmat4 m = glm::translate(glm::dmat4(1.0), world[i].translation) * glm::mat4_cast(world[i].rotation);
    const glm::dmat4 inv = glm::inverse(m);
    std::array<float, 16> out{};
    const double* p = glm::value_ptr(inv);
    for (int k = 0; k < 16; ++k) out[k] = static_cast<float>(std::abs(p[k]) < 1e-15 ? 0.0 : p[k]);
    inverse_bind.push_back(out);
  }
}

namespace {

}  // namespace

QuantizedInfluences quantize_influences(std::vector<std::pair<int, double>> w) {
  std::sort(w.begin(), w.end(), [](const auto& a, const auto& b) { return a.second != b.second ? a.second > b.second : a.first < b.first; });
  if (w.size() > 4) w.resize(4);
  double sum = 0;
  for (const auto& e : w) sum += std::max(e.second, 0.0);
  QuantizedInfluences q;
  if (w.empty()) return q;
  if (!(sum > 0)) {
    q.ids[0] = w[0].first;
    q.weights[0] = kWeightOne;
    return q;
  }
  std::array<double, 4> frac{-1, -1, -1, -1};
  int used = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    const double x = std::max(w[i].second, 0.0) / sum * kWeightOne;
    q.weights[i] = static_cast<std::uint16_t>(std::floor(x));
    frac[i] = x - q.weights[i];
    used += q.weights[i];
  }
  for (int left = kWeightOne - used; left > 0; --left) {
    const size_t best = std::max_element(frac.begin(), frac.end()) - frac.begin();
    ++q.weights[best];
    frac[best] = -1;
  }
  for (size_t i = 0; i < w.size(); ++i)
    if (q.weights[i]) q.ids[i] = w[i].first;
  return q;
}

std::vector<int> face_regions(const BodyShape& body, const TriangleMesh& mesh) {
  std::vector<int> out(mesh.triangles.size());
  parallel_for(static_cast<int>((out.size() + 4095) / 4096), [&](int block) {
    for (size_t f = static_cast<size_t>(block) * 4096; f < std::min(out.size(), static_cast<size_t>(block + 1) * 4096); ++f) {
      const auto& t = mesh.triangles[f];
      out[f] = static_cast<int>(region_at(body, (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0));
    }
  });
  return out;
}

SkinnedMesh rig_mesh(const Take& take, const BodyShape& body, const TriangleMesh& mesh) {
  SkinnedMesh out;
  rest_skin(take, out.skin_joints, out.inverse_bind);
  std::vector<int> joint_of(take.nodes.size(), 0);
  for (size_t j = 0; j < out.skin_joints.size(); ++j) joint_of[out.skin_joints[j]] = static_cast<int>(j);
  out.materials = boxer_materials();

  const size_t n = mesh.vertices.size();
  const auto normals = vertex_normals(mesh);
  out.positions.resize(n);
  out.normals.resize(n);
  out.uvs.resize(n);
  out.joints.resize(n);
  out.weights.resize(n);
  glm::dvec3 lo(1e30), hi(-1e30);
  for (const auto& v : mesh.vertices) lo = glm::min(lo, v), hi = glm::max(hi, v);
  const glm::dvec3 ext = glm::max(hi - lo, glm::dvec3(1e-9));
  parallel_for(static_cast<int>((n + 1023) / 1024), [&](int block) {
    for (size_t i = static_cast<size_t>(block) * 1024; i < std::min(n, static_cast<size_t>(block + 1) * 1024); ++i) {
      const auto& p = mesh.vertices[i];
      out.positions[i] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
      out.normals[i] = {static_cast<float>(normals[i].x), static_cast<float>(normals[i].y), static_cast<float>(normals[i].z)};
      out.uvs[i] = {static_cast<float>((p.x - lo.x) / ext.x), static_cast<float>((hi.y - p.y) / ext.y)};
      const auto q = quantize_influences(influences_at(body, p));
      out.weights[i] = q.weights;
      for (size_t k = 0; k < 4; ++k) out.joints[i][k] = q.ids[k] >= 0 ? static_cast<std::uint16_t>(joint_of[q.ids[k]]) : 0;
    }
  });

  std::vector<MeshPart> parts(kBodyRegionCount);
  for (int r = 0; r < kBodyRegionCount; ++r) parts[r].material = r;
  const auto labels = mesh.face_labels.size() == mesh.triangles.size() ? mesh.face_labels : face_regions(body, mesh);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    auto& idx = parts[std::clamp(labels[f], 0, kBodyRegionCount - 1)].indices;
    idx.insert(idx.end(), t.begin(), t.end());
  }
  for (auto& p : parts)
    if (!p.indices.empty()) out.parts.push_back(std::move(p));
  return out;
}

Result<BoxerMesh> build_boxer(const Take& take, const BoxerOptions& options) {
  auto roles = find_body_roles(take);
  if (!roles) return roles.error();
  auto body = design_body(take, roles.value());
  if (!body) return body.error();
  const auto& shape = body.value();
  if (options.lod_faces.empty()) return Error::usage("no level of detail asked for");
  auto surface = isosurface([&](const glm::dvec3& p) { return body_field(shape, p); }, shape.lo, shape.hi, options.spacing_m);
  surface = remove_small_components(surface, 64);
  surface.face_labels = face_regions(shape, surface);
  const auto check = check_mesh(surface);
  if (!check.closed_manifold())
    return Error::input("", 0, 0, "the body's isosurface is not a closed manifold (" + std::to_string(check.boundary_edges) +
                        " boundary edges, " + std::to_string(check.rejected_faces) + " rejected faces)");
  BoxerMesh out;
  out.surface_faces = surface.triangles.size();
  TriangleMesh current = std::move(surface);
  for (size_t target : options.lod_faces) {
    current = decimate(current, target);
    out.lods.push_back(rig_mesh(take, shape, current));
  }
  return out;
}

void skin_vertices(const SkinnedMesh& mesh, const std::vector<std::array<double, 16>>& node_world,
                   std::vector<Vec3>& positions, std::vector<Vec3>* normals) {
  std::vector<glm::dmat4> palette(mesh.skin_joints.size());
  for (size_t j = 0; j < palette.size(); ++j) {
    glm::dmat4 ibm;
    for (int k = 0; k < 16; ++k) glm::value_ptr(ibm)[k] = mesh.inverse_bind[j][k];
    palette[j] = glm::make_mat4(node_world[mesh.skin_joints[j]].data()) * ibm;
  }
  positions.resize(mesh.positions.size());
  if (normals) normals->resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    glm::dmat4 m(0.0);
    for (int k = 0; k < 4; ++k)
      if (mesh.weights[i][k]) m += palette[mesh.joints[i][k]] * (mesh.weights[i][k] / double(kWeightOne));
    const auto& p = mesh.positions[i];
    const glm::dvec4 q = m * glm::dvec4(p[0], p[1], p[2], 1.0);
    positions[i] = {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)};
    if (normals) {
      const auto& nn = mesh.normals[i];
      glm::dvec3 r = glm::dmat3(m) * glm::dvec3(nn[0], nn[1], nn[2]);
      if (glm::length(r) > 0) r = glm::normalize(r);
      (*normals)[i] = {static_cast<float>(r.x), static_cast<float>(r.y), static_cast<float>(r.z)};
    }
  }
}

}  // namespace ringside::pipeline
