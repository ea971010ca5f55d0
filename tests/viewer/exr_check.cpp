// Reads an EXR frame of `ringside bout --exr` back through OpenEXR and checks what a compositor
// relies on: half RGBA and a float Z channel, Z between the camera's planes, nearer on the boxers
// (the middle of the frame) than on the background (its top corners).
//   exr_check FILE NEAR FAR
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <Imath/ImathBox.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  const float n = std::strtof(argv[2], nullptr), f = std::strtof(argv[3], nullptr);
  Imf::InputFile file(argv[1]);
  const auto dw = file.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  for (const char* c : {"R", "G", "B", "A"})
    if (!file.header().channels().findChannel(c) || file.header().channels().findChannel(c)->type != Imf::HALF) {
      std::printf("no half channel %s\n", c);
      return 1;
    }
  const auto* z = file.header().channels().findChannel("Z");
  if (!z || z->type != Imf::FLOAT) {
    std::printf("no float Z channel\n");
    return 1;
  }
  std::vector<float> depth(static_cast<size_t>(w) * h);
  Imf::FrameBuffer fb;
  fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(depth.data()), sizeof(float), sizeof(float) * w));
  file.setFrameBuffer(fb);
  file.readPixels(dw.min.y, dw.max.y);
  float lo = 1e30f, hi = -1e30f, centre = 1e30f;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = depth[static_cast<size_t>(y) * w + x];
      lo = std::min(lo, v), hi = std::max(hi, v);
      if (x > w / 4 && x < 3 * w / 4 && y > h / 4 && y < 3 * h / 4) centre = std::min(centre, v);
    }
  const float corner = std::min(depth[0], depth[w - 1]);
  std::printf("%dx%d: Z %.3f .. %.3f m, nearest in the middle %.3f m, top corners %.3f m\n", w, h, lo, hi, centre, corner);
  if (!(lo >= n - 1e-3f && hi <= f + 1e-3f)) return 1;
  if (!(centre < corner)) return 1;
  return 0;
}
