// libringside_openmesh.so: the work done with OpenMesh (half-edge checks, decimation, normals, file
// reading) behind the C interface of openmesh_module.h. mesh_ops.cpp opens it on first use.
#include "openmesh_module.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cstdio>
#include <exception>
#include <vector>

namespace {

struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

// Builds the OpenMesh mesh; returns the number of faces it refused (bad indices, repeated vertices,
// non-manifold configurations).
size_t to_openmesh(const RsMeshIn& m, OMesh& om) {
  std::vector<OMesh::VertexHandle> vh(m.vertex_count);
  for (size_t i = 0; i < m.vertex_count; ++i)
    vh[i] = om.add_vertex(OMesh::Point(m.xyz[3 * i], m.xyz[3 * i + 1], m.xyz[3 * i + 2]));
  size_t rejected = 0;
  for (size_t f = 0; f < m.triangle_count; ++f) {
    const uint32_t* t = m.triangles + 3 * f;
    if (t[0] >= vh.size() || t[1] >= vh.size() || t[2] >= vh.size() || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++rejected;
      continue;
    }
    if (!om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid()) ++rejected;
  }
  return rejected;
}

// Hands the live vertices and faces over, renumbered past the deleted ones.
void from_openmesh(const OMesh& om, const RsMeshOut& out, const OpenMesh::FPropHandleT<int>* label) {
  std::vector<uint32_t> remap(om.n_vertices(), UINT32_MAX);
  uint32_t next = 0;
  for (auto v : om.vertices()) {
    if (om.has_vertex_status() && om.status(v).deleted()) continue;
    remap[v.idx()] = next++;
    const auto& p = om.point(v);
    out.vertex(out.context, p[0], p[1], p[2]);
  }
  for (auto f : om.faces()) {
    if (om.has_face_status() && om.status(f).deleted()) continue;
    uint32_t t[3] = {0, 0, 0};
    int k = 0;
    for (auto v : om.fv_range(f)) t[k++] = remap[v.idx()];
    out.face(out.context, t[0], t[1], t[2], label ? om.property(*label, f) : 0);
  }
}

// Runs `work`, turning an exception into the error text and a non-zero return.
template <typename Work>
int guarded(char* error, size_t error_size, Work&& work) {
  try {
    work();
    return 0;
  } catch (const std::exception& e) {
    std::snprintf(error, error_size, "OpenMesh: %s", e.what());
  } catch (...) {
    std::snprintf(error, error_size, "OpenMesh: an unknown exception");
  }
  return 1;
}

}  // namespace

extern "C" {

int ringside_openmesh_abi(void) { return RINGSIDE_OPENMESH_ABI; }

int ringside_openmesh_check(const RsMeshIn* m, RsMeshCounts* c, char* error, size_t error_size) {
  return guarded(error, error_size, [&] {
    OMesh om;
    *c = RsMeshCounts{};
    c->rejected_faces = to_openmesh(*m, om);
    for (auto e : om.edges())
      if (om.is_boundary(e)) ++c->boundary_edges;
    for (auto v : om.vertices()) {
      if (om.is_isolated(v)) ++c->unreferenced_vertices;
      else if (!om.is_manifold(v)) ++c->nonmanifold_vertices;
    }
  });
}

int ringside_openmesh_decimate(const RsMeshIn* m, size_t target_faces, const RsMeshOut* out, char* error,
                               size_t error_size) {
  return guarded(error, error_size, [&] {
    OMesh om;
    to_openmesh(*m, om);
    OpenMesh::FPropHandleT<int> label;
    om.add_property(label);
    om.request_vertex_status();
    om.request_edge_status();
    om.request_face_status();
    for (auto f : om.faces()) om.property(label, f) = m->labels ? m->labels[f.idx()] : 0;
    // Borders between labels are features: their vertices may only slide along them.
    for (auto e : om.edges()) {
      if (om.is_boundary(e)) continue;
      const auto h = om.halfedge_handle(e, 0);
      if (om.property(label, om.face_handle(h)) == om.property(label, om.opposite_face_handle(h))) continue;
      om.status(e).set_feature(true);
      om.status(om.to_vertex_handle(h)).set_feature(true);
      om.status(om.from_vertex_handle(h)).set_feature(true);
    }
    om.request_face_normals();
    om.update_face_normals();
    using Decimater = OpenMesh::Decimater::DecimaterT<OMesh>;
    Decimater dec(om);
    OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle flipping;
    dec.add(quadric);
    dec.add(flipping);
    dec.module(flipping).set_max_normal_deviation(60.0);
    dec.initialize();
    dec.decimate_to_faces(0, target_faces);
    om.garbage_collection();
    from_openmesh(om, *out, m->labels ? &label : nullptr);
  });
}

int ringside_openmesh_normals(const RsMeshIn* m, double* n, char* error, size_t error_size) {
  return guarded(error, error_size, [&] {
    OMesh om;
    to_openmesh(*m, om);
    om.request_face_normals();
    om.request_vertex_normals();
    om.update_normals();
    for (size_t i = 0; i < m->vertex_count; ++i) n[3 * i] = 0, n[3 * i + 1] = 1, n[3 * i + 2] = 0;
    for (auto v : om.vertices()) {
      const auto& q = om.normal(v);
      glm::dvec3 d(q[0], q[1], q[2]);
      if (glm::length(d) > 0) d = glm::normalize(d);
      else continue;
      n[3 * v.idx()] = d.x, n[3 * v.idx() + 1] = d.y, n[3 * v.idx() + 2] = d.z;
    }
  });
}

int ringside_openmesh_read(const char* path, const RsMeshOut* out, char* error, size_t error_size) {
  int status = 0;
  const int thrown = guarded(error, error_size, [&] {
    OMesh om;
    OpenMesh::IO::Options opt;
    // OpenMesh writes its own diagnostics to stderr; the caller's say what failed, with the path.
    omerr().disable();
    omlog().disable();
    omout().disable();
    if (!OpenMesh::IO::read_mesh(om, path, opt)) {
      std::snprintf(error, error_size, "cannot read the mesh (OpenMesh reads OBJ, PLY, OFF and STL; is it one?)");
      status = 1;
      return;
    }
    from_openmesh(om, *out, nullptr);
  });
  return thrown ? thrown : status;
}

}  // extern "C"
