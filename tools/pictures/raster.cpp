#include "ringside/pictures/raster.hpp"

#include <algorithm>
#include <cmath>

#include "ringside/infra/file_io.hpp"

// stb with internal linkage: Draco's static library carries its own copy of stb.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
#include <stb_easy_font.h>

namespace ringside::pipeline {

Image::Image(int width, int height, Rgb bg) : w_(width), h_(height), px_(static_cast<size_t>(width) * height * 3) {
  for (size_t i = 0; i < px_.size(); i += 3) {
    px_[i] = bg.r;
    px_[i + 1] = bg.g;
    px_[i + 2] = bg.b;
  }
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
  std::uint8_t* p = &px_[(static_cast<size_t>(y) * w_ + x) * 3];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

Rgb Image::get(int x, int y) const {
  if (x < 0 || y < 0 || x >= w_ || y >= h_) return {};
  const std::uint8_t* p = &px_[(static_cast<size_t>(y) * w_ + x) * 3];
  return {p[0], p[1], p[2]};
}

void Image::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, w_);
  y1 = std::min(y1, h_);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) set(x, y, c);
}

void Image::line(double x0, double y0, double x1, double y1, double thickness, Rgb c) {
  const double r = std::max(0.5, thickness * 0.5);
  const int minx = static_cast<int>(std::floor(std::min(x0, x1) - r)), maxx = static_cast<int>(std::ceil(std::max(x0, x1) + r));
  const int miny = static_cast<int>(std::floor(std::min(y0, y1) - r)), maxy = static_cast<int>(std::ceil(std::max(y0, y1) + r));
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = std::max(miny, 0); y <= std::min(maxy, h_ - 1); ++y)
    for (int x = std::max(minx, 0); x <= std::min(maxx, w_ - 1); ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey <= r * r) set(x, y, c);
    }
}

int Image::text(int x, int y, const std::string& s, Rgb c, int scale) {
  static char buffer[60000];  // stb_easy_font: about 270 bytes per character
  std::string clipped = s.substr(0, 200);
  const int quads = stb_easy_font_print(0, 0, clipped.data(), nullptr, buffer, sizeof buffer);
  const float* v = reinterpret_cast<const float*>(buffer);
  for (int q = 0; q < quads; ++q) {
    const float* k = v + q * 16;  // 4 vertices of x, y, z, rgba (16 bytes each = 4 floats)
    const int qx0 = static_cast<int>(k[0]), qy0 = static_cast<int>(k[1]);
    const int qx1 = static_cast<int>(k[8]), qy1 = static_cast<int>(k[9]);
    fill_rect(x + qx0 * scale, y + qy0 * scale, x + qx1 * scale, y + qy1 * scale, c);
  }
  return stb_easy_font_width(clipped.data()) * scale;
}

std::vector<std::uint8_t> Image::png() const {
  std::vector<std::uint8_t> out;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        auto* o = static_cast<std::vector<std::uint8_t>*>(ctx);
        o->insert(o->end(), static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + size);
      },
      &out, w_, h_, 3, px_.data(), w_ * 3);
  return out;
}

Status Image::write_png(const std::string& path) const {
  auto bytes = png();
  return write_file_atomic(path, bytes);
}

}  // namespace ringside::pipeline
