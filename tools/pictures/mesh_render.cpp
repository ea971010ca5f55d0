#include "ringside/pictures/mesh_render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace ringside::pipeline {

namespace {

std::uint8_t to_srgb8(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(s * 255));
}

}  // namespace

MeshCanvas::MeshCanvas(Image& image)
    : image_(image), depth_(static_cast<size_t>(image.width()) * image.height(), -std::numeric_limits<float>::infinity()) {}

void MeshCanvas::draw(const MeshView& v, std::span<const MeshDrawPart> parts, std::span<const float> positions,
                      std::span<const float> normals) {
  const glm::dvec3 look = glm::normalize(v.look);
  const glm::dvec3 right = glm::normalize(glm::cross(look, v.up));
  const glm::dvec3 up = glm::cross(right, look);
  const double cx = v.x0 + 0.5 * v.width, cy = v.y0 + 0.5 * v.height;
  // Key light from above the camera's right shoulder, fill from the left, ambient from the sky.
  const glm::dvec3 key = glm::normalize(-look + 0.6 * up + 0.5 * right), fill = glm::normalize(-look - 0.8 * right);
  struct S { double x, y, z; glm::dvec3 n; };
  const size_t n = positions.size() / 3;
  std::vector<S> sp(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    const glm::dvec3 d = p - v.centre;
    const glm::dvec3 nrm = 3 * i + 2 < normals.size() ? glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]) : glm::dvec3(0.0);
    sp[i] = {cx + glm::dot(d, right) * v.pixels_per_metre, cy - glm::dot(d, up) * v.pixels_per_metre, -glm::dot(d, look), nrm};
  }
  const int W = image_.width();
  for (const auto& part : parts) {
    const auto& col = part.colour;
    for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      if (part.indices[t] >= n || part.indices[t + 1] >= n || part.indices[t + 2] >= n) continue;
      const S& a = sp[part.indices[t]];
      const S& b = sp[part.indices[t + 1]];
      const S& c = sp[part.indices[t + 2]];
      const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (area >= 0) continue;  // back face (screen y points down, so front faces have negative area)
      const int minx = std::max(v.x0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
      const int maxx = std::min(v.x0 + v.width - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
      const int miny = std::max(v.y0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
      const int maxy = std::min(v.y0 + v.height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
      for (int y = miny; y <= maxy; ++y)
        for (int x = minx; x <= maxx; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          const double w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
          const double w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
          const double w2 = 1 - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          const double z = w0 * a.z + w1 * b.z + w2 * c.z;
          float& dz = depth_[static_cast<size_t>(y) * W + x];
          if (z <= dz) continue;
          dz = static_cast<float>(z);
          glm::dvec3 n = w0 * a.n + w1 * b.n + w2 * c.n;
          if (glm::length(n) > 0) n = glm::normalize(n);
          const double light = 0.18 + 0.25 * (0.5 + 0.5 * n.y) + 0.75 * std::max(0.0, glm::dot(n, key)) +
                               0.2 * std::max(0.0, glm::dot(n, fill));
          image_.set(x, y, {to_srgb8(col[0] * light), to_srgb8(col[1] * light), to_srgb8(col[2] * light)});
          ++drawn_;
        }
    }
  }
}

}  // namespace ringside::pipeline
