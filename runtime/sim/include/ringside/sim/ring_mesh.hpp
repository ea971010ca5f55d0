// The ring as triangles (GL-free, so the viewer draws it and a replay glTF carries it): canvas and
// apron, four corner posts, three ropes a side, in parts of one colour each.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace ringside::sim {

struct RingPart {
  std::string name;
  std::array<float, 3> colour;       // linear RGB
  std::vector<float> triangles;      // position xyz, normal xyz per vertex, 3 vertices a triangle
};

inline void add_box(std::vector<float>& out, std::array<float, 3> lo, std::array<float, 3> hi) {
  const std::array<float, 3> c[8] = {{lo[0], lo[1], lo[2]}, {hi[0], lo[1], lo[2]}, {hi[0], hi[1], lo[2]}, {lo[0], hi[1], lo[2]},
                                     {lo[0], lo[1], hi[2]}, {hi[0], lo[1], hi[2]}, {hi[0], hi[1], hi[2]}, {lo[0], hi[1], hi[2]}};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 4, 7, 3}, {1, 2, 6, 5}, {3, 7, 6, 2}, {0, 1, 5, 4}};
  const float n[6][3] = {{0, 0, -1}, {0, 0, 1}, {-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  for (int i = 0; i < 6; ++i)
    for (int k : {0, 1, 2, 0, 2, 3}) {
      const auto& p = c[f[i][k]];
      out.insert(out.end(), {p[0], p[1], p[2], n[i][0], n[i][1], n[i][2]});
    }
}

// The ring of half-size h (metres inside the ropes from the centre).
inline std::vector<RingPart> ring_mesh(float h) {
  std::vector<RingPart> parts = {{"canvas", {0.55f, 0.58f, 0.62f}, {}}, {"apron", {0.10f, 0.12f, 0.30f}, {}},
                                 {"posts", {0.75f, 0.75f, 0.78f}, {}}, {"ropes", {0.70f, 0.05f, 0.05f}, {}}};
  add_box(parts[0].triangles, {-h, -0.02f, -h}, {h, 0, h});
  add_box(parts[1].triangles, {-h - 0.6f, -0.9f, -h - 0.6f}, {h + 0.6f, -0.021f, h + 0.6f});
  for (float x : {-h, h})
    for (float z : {-h, h}) add_box(parts[2].triangles, {x - 0.06f, 0, z - 0.06f}, {x + 0.06f, 1.45f, z + 0.06f});
  for (float y : {0.45f, 0.85f, 1.25f}) {
    const float t = 0.02f;
    add_box(parts[3].triangles, {-h, y - t, -h - t}, {h, y + t, -h + t});
    add_box(parts[3].triangles, {-h, y - t, h - t}, {h, y + t, h + t});
    add_box(parts[3].triangles, {-h - t, y - t, -h}, {-h + t, y + t, h});
    add_box(parts[3].triangles, {h - t, y - t, -h}, {h + t, y + t, h});
  }
  return parts;
}

}  // namespace ringside::sim
