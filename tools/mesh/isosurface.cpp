// Marching tetrahedra. Each grid cube is split into the six tetrahedra of the Kuhn triangulation
// (all sharing the cube's main diagonal), which tiles space consistently across neighbouring cubes,
// so every crossing edge is shared by all the cells around it and the surface comes out closed and
// manifold with no ambiguous cases (unlike marching cubes' table). Grid values exactly zero count as
// outside, which keeps every crossing strictly inside its edge.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "ringside/mesh/mesh.hpp"
#include "ringside/infra/parallel.hpp"

namespace ringside::pipeline {

namespace {

// The six tetrahedra of a cube: corner bit 0 = +x, 1 = +y, 2 = +z; each path 000 -> 111 along the
// axes in one order.
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

}  // namespace

namespace {

// The sample grid: one cell of margin on each side of the box so the border samples are outside.
struct Grid {
  glm::dvec3 origin;
  double spacing;
  int nx, ny, nz;
  size_t index(int x, int y, int z) const { return (static_cast<size_t>(z) * ny + y) * nx + x; }
  glm::dvec3 point(size_t i) const {
    const int x = static_cast<int>(i % nx), y = static_cast<int>((i / nx) % ny), z = static_cast<int>(i / (static_cast<size_t>(nx) * ny));
    return origin + glm::dvec3(x, y, z) * spacing;
  }
};

// The field at every grid point (the border forced outside), in parallel over z slices.
std::vector<float> sample_field(const std::function<double(const glm::dvec3&)>& field, const Grid& g) {
  std::vector<float> value(static_cast<size_t>(g.nx) * g.ny * g.nz);
  parallel_for(g.nz, [&](int z) {
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const bool border = x == 0 || y == 0 || z == 0 || x == g.nx - 1 || y == g.ny - 1 || z == g.nz - 1;
        value[g.index(x, y, z)] =
            border ? static_cast<float>(g.spacing) : static_cast<float>(field(g.origin + glm::dvec3(x, y, z) * g.spacing));
      }
  });
  return value;
}

// Marching tetrahedra over the grid: one vertex per crossed grid edge (`edges` holds its inside
// and outside ends), triangles oriented outwards.
struct Triangulation {
  const Grid& g;
  const std::vector<float>& value;
  TriangleMesh& mesh;
  std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex;
  std::vector<std::pair<size_t, size_t>> edges;

  Triangulation(const Grid& grid, const std::vector<float>& v, TriangleMesh& m) : g(grid), value(v), mesh(m) {}

  std::uint32_t vertex_on(size_t a, size_t b) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    auto [it, fresh] = edge_vertex.try_emplace(key, static_cast<std::uint32_t>(edges.size()));
    if (fresh) edges.emplace_back(value[a] < 0 ? a : b, value[a] < 0 ? b : a);
    return it->second;
  }

  // One tetrahedron of a cell (its four grid corners): a triangle or a quad where it is crossed.
  void tetrahedron(const size_t (&corner)[8], const int (&tet)[4]) {
    size_t in[4], out[4];
    int ni = 0, no = 0;
    for (int k = 0; k < 4; ++k) {
      const size_t c = corner[tet[k]];
      (value[c] < 0 ? in[ni++] : out[no++]) = c;
    }
    if (ni == 0 || no == 0) return;
    // Outward direction: from the inside corners towards the outside ones.
    glm::dvec3 ci(0.0), co(0.0);
    for (int k = 0; k < ni; ++k) ci += g.point(in[k]);
    for (int k = 0; k < no; ++k) co += g.point(out[k]);
    const glm::dvec3 outward = co / double(no) - ci / double(ni);
    std::uint32_t poly[4];
    int np = 0;
    if (ni == 1) {
      for (int k = 0; k < 3; ++k) poly[np++] = vertex_on(in[0], out[k]);
    } else if (no == 1) {
      for (int k = 0; k < 3; ++k) poly[np++] = vertex_on(in[k], out[0]);
    } else {  // two and two: a quad, in cyclic order
      poly[0] = vertex_on(in[0], out[0]);
      poly[1] = vertex_on(in[0], out[1]);
      poly[2] = vertex_on(in[1], out[1]);
      poly[3] = vertex_on(in[1], out[0]);
      np = 4;
    }
    // Orientation is fixed from the grid corners (positions are refined later).
    const auto grid_mid = [&](std::uint32_t v) { return 0.5 * (g.point(edges[v].first) + g.point(edges[v].second)); };
    const glm::dvec3 n = glm::cross(grid_mid(poly[1]) - grid_mid(poly[0]), grid_mid(poly[2]) - grid_mid(poly[0]));
    const bool flip = glm::dot(n, outward) < 0;
    for (int k = 1; k + 1 < np; ++k) {
      std::array<std::uint32_t, 3> t{poly[0], poly[k], poly[k + 1]};
      if (flip) std::swap(t[1], t[2]);
      mesh.triangles.push_back(t);
    }
  }

  void run() {
    size_t corner[8];
    for (int z = 0; z + 1 < g.nz; ++z)
      for (int y = 0; y + 1 < g.ny; ++y)
        for (int x = 0; x + 1 < g.nx; ++x) {
          int inside_count = 0;
          for (int c = 0; c < 8; ++c) {
            corner[c] = g.index(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1));
            inside_count += value[corner[c]] < 0;
          }
          if (inside_count == 0 || inside_count == 8) continue;
          for (const auto& tet : kTets) tetrahedron(corner, tet);
        }
  }
};

// Places each vertex on the field's zero along its edge: regula falsi from the grid values.
void place_vertices(const std::function<double(const glm::dvec3&)>& field, const Grid& g, const std::vector<float>& value,
                    const std::vector<std::pair<size_t, size_t>>& edges, TriangleMesh& mesh) {
  mesh.vertices.resize(edges.size());
  parallel_for(static_cast<int>((edges.size() + 4095) / 4096), [&](int block) {
    const size_t end = std::min(edges.size(), static_cast<size_t>(block + 1) * 4096);
    for (size_t i = static_cast<size_t>(block) * 4096; i < end; ++i) {
      glm::dvec3 a = g.point(edges[i].first), b = g.point(edges[i].second);
      double fa = value[edges[i].first], fb = value[edges[i].second];  // fa < 0 <= fb
      glm::dvec3 p = a;
      for (int it = 0; it < 4; ++it) {
        const double t = std::clamp(fa / (fa - fb), 0.02, 0.98);
        p = a + (b - a) * t;
        if (it == 3) break;
        const double fp = field(p);
        if (fp < 0) a = p, fa = fp;
        else b = p, fb = fp;
      }
      mesh.vertices[i] = p;
    }
  });
}

}  // namespace

TriangleMesh isosurface(const std::function<double(const glm::dvec3&)>& field, const glm::dvec3& lo,
                        const glm::dvec3& hi, double spacing) {
  const Grid g{lo - spacing, spacing, static_cast<int>(std::ceil((hi.x - lo.x) / spacing)) + 3,
               static_cast<int>(std::ceil((hi.y - lo.y) / spacing)) + 3, static_cast<int>(std::ceil((hi.z - lo.z) / spacing)) + 3};
  const std::vector<float> value = sample_field(field, g);
  TriangleMesh mesh;
  Triangulation tri(g, value, mesh);
  tri.run();
  place_vertices(field, g, value, tri.edges, mesh);
  return mesh;
}

}  // namespace ringside::pipeline
