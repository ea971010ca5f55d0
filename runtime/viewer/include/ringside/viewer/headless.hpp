// A GL 3.3 core context without a display: EGL on Mesa's surfaceless platform, rendering into an
// offscreen framebuffer (colour + depth) that frames are read back from. docs/viewer.md.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "ringside/core/error.hpp"

namespace ringside::viewer {

class HeadlessContext {
 public:
  static Result<std::unique_ptr<HeadlessContext>> create(int width, int height);
  ~HeadlessContext();
  int width() const { return width_; }
  int height() const { return height_; }
  void bind();                                 // makes the offscreen framebuffer the target
  std::vector<std::uint8_t> read_rgba() const;  // the last frame, top row first, 8-bit RGBA
  // The last frame's depth as distance along the view axis in metres (top row first), for a
  // perspective projection with these planes; `far_m` where nothing was drawn.
  std::vector<float> read_depth(float near_m, float far_m) const;

 private:
  HeadlessContext() = default;
  int width_ = 0, height_ = 0;
  void* display_ = nullptr;
  void* context_ = nullptr;
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
};

}  // namespace ringside::viewer
