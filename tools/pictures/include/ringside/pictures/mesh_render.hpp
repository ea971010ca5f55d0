// A small software rasteriser for skinned meshes: orthographic views with a depth buffer and
// per-pixel Lambert shading, into the pipeline's Image. For pictures a person can judge (docs, the
// pack report) and for tests that look at pixels without a GPU; the viewer renders with OpenGL.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "ringside/pictures/raster.hpp"

namespace ringside::pipeline {

struct MeshView {
  int x0 = 0, y0 = 0, width = 0, height = 0;  // viewport in the image, pixels
  glm::dvec3 look{0, 0, -1};                  // viewing direction (from the camera into the scene)
  glm::dvec3 up{0, 1, 0};
  glm::dvec3 centre{0.0};                     // world point at the viewport's centre
  double pixels_per_metre = 200;
};

// One triangle list in one colour (linear RGBA).
struct MeshDrawPart {
  std::array<float, 4> colour{1, 1, 1, 1};
  std::span<const std::uint32_t> indices;
};

class MeshCanvas {
 public:
  explicit MeshCanvas(Image& image);
  // Draws triangle lists over posed positions and normals (3 floats per vertex, e.g. the runtime's
  // SkinningJob output).
  void draw(const MeshView& view, std::span<const MeshDrawPart> parts, std::span<const float> positions,
            std::span<const float> normals);
  // Number of pixels drawn so far (tests check that a view is not empty).
  size_t pixels_drawn() const { return drawn_; }

 private:
  Image& image_;
  std::vector<float> depth_;
  size_t drawn_ = 0;
};

}  // namespace ringside::pipeline
