// A small RGB canvas for the pipeline's pictures (contact sheets, plots): lines, rectangles, text
// (stb_easy_font) and PNG output (stb_image_write), written atomically.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ringside/core/error.hpp"

namespace ringside::pipeline {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class Image {
 public:
  Image(int width, int height, Rgb background = {255, 255, 255});
  int width() const { return w_; }
  int height() const { return h_; }
  void set(int x, int y, Rgb c);
  Rgb get(int x, int y) const;
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);  // inclusive-exclusive, clipped
  // A line of the given thickness in pixels (round caps), clipped to `clip` when given.
  void line(double x0, double y0, double x1, double y1, double thickness, Rgb c);
  // Text with its top-left at (x, y); `scale` whole-pixel magnification. Returns the width drawn.
  int text(int x, int y, const std::string& s, Rgb c, int scale = 1);
  std::vector<std::uint8_t> png() const;
  Status write_png(const std::string& path) const;

 private:
  int w_, h_;
  std::vector<std::uint8_t> px_;
};

}  // namespace ringside::pipeline
