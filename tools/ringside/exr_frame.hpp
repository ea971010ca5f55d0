// OpenEXR frames for compositing: linear half-float RGBA and a float depth channel Z (metres along
// the view axis). OpenEXR writes by file name (and would follow a link), so `path` is a new file in a
// private staging folder of pipeline::OutputSet::add_folder, which puts it in place all or none.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ringside/core/error.hpp"

namespace ringside::cli {

// rgba: 8-bit sRGB, top row first (converted to linear); depth: metres, top row first.
Status write_exr_frame(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
                       const std::vector<float>& depth);

}  // namespace ringside::cli
