#include "exr_frame.hpp"

#include <cmath>
#include <cstdio>

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

namespace ringside::cli {

Status write_exr_frame(const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgba, const std::vector<float>& depth) {
  const size_t n = static_cast<size_t>(w) * h;
  if (rgba.size() != 4 * n || depth.size() != n) return Error::usage("exr: the colour and depth buffers do not match the size");
  std::vector<Imath::half> r(n), g(n), b(n), a(n);
  const auto lin = [](std::uint8_t v) {
    const float c = v / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  };
  for (size_t i = 0; i < n; ++i) r[i] = lin(rgba[4 * i]), g[i] = lin(rgba[4 * i + 1]), b[i] = lin(rgba[4 * i + 2]), a[i] = rgba[4 * i + 3] / 255.0f;
  try {
    Imf::Header header(w, h);
    for (const char* c : {"R", "G", "B", "A"}) header.channels().insert(c, Imf::Channel(Imf::HALF));
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    Imf::FrameBuffer fb;
    const auto slice_h = [&](std::vector<Imath::half>& v) { return Imf::Slice(Imf::HALF, reinterpret_cast<char*>(v.data()), sizeof(Imath::half), sizeof(Imath::half) * w); };
    fb.insert("R", slice_h(r));
    fb.insert("G", slice_h(g));
    fb.insert("B", slice_h(b));
    fb.insert("A", slice_h(a));
    fb.insert("Z", Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(depth.data())), sizeof(float), sizeof(float) * w));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(h);
  } catch (const std::exception& e) {
    std::remove(path.c_str());
    return Error::io(path, std::string("cannot write the EXR frame: ") + e.what());
  }
  return {};
}

}  // namespace ringside::cli
