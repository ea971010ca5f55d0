#include "ringside/infra/glb_builder.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "ringside/infra/file_io.hpp"

namespace ringside::pipeline {

namespace {
const std::uint8_t kZeros[4] = {0, 0, 0, 0};
}

int component_count(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  throw std::invalid_argument("unknown accessor type " + type);
}

int component_size(int component_type) {
  switch (component_type) {
    case 5120: case 5121: return 1;
    case 5122: case 5123: return 2;
    case 5125: case 5126: return 4;
  }
  throw std::invalid_argument("unknown component type");
}

GlbBuilder::GlbBuilder() {
  doc_["asset"] = {{"version", "2.0"}, {"generator", "Ringside"}};
}

int GlbBuilder::add_buffer_view(std::span<const std::uint8_t> bytes, int target) {
  if (bin_size_ % 4) {
    size_t pad = 4 - bin_size_ % 4;
    pieces_.emplace_back(kZeros, pad);
    bin_size_ += pad;
  }
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", bin_size_}, {"byteLength", bytes.size()}};
  if (target) view["target"] = target;
  if (!bytes.empty()) pieces_.push_back(bytes);
  bin_size_ += bytes.size();
  auto& views = doc_["bufferViews"];
  views.push_back(std::move(view));
  return static_cast<int>(views.size()) - 1;
}

int GlbBuilder::add_buffer_view_copy(std::vector<std::uint8_t> bytes, int target) {
  owned_.push_back(std::move(bytes));
  return add_buffer_view(owned_.back(), target);
}

namespace {

// The shortest decimal that reads back as the same float: a float accessor's bound 0.37f is
// written "0.37", not "0.3700000047683716" (a readers' float of either is the same number).
double shortest_float(double v) {
  const float f = static_cast<float>(v);
  char buf[32];
  for (int digits = 6; digits <= 9; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, static_cast<double>(f));
    const double back = std::strtod(buf, nullptr);
    if (static_cast<float>(back) == f) return back;
  }
  return static_cast<double>(f);
}

nlohmann::json bounds(const std::vector<double>& v, int component_type) {
  if (component_type != 5126) return v;
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(shortest_float(x));
  return out;
}

}  // namespace

int GlbBuilder::add_accessor(int buffer_view, size_t count, int component_type, const char* type, bool normalized,
                             const std::vector<double>* min, const std::vector<double>* max) {
  nlohmann::json acc = {{"bufferView", buffer_view}, {"componentType", component_type}, {"count", count}, {"type", type}};
  if (normalized) acc["normalized"] = true;
  if (min) acc["min"] = bounds(*min, component_type);
  if (max) acc["max"] = bounds(*max, component_type);
  auto& accs = doc_["accessors"];
  accs.push_back(std::move(acc));
  return static_cast<int>(accs.size()) - 1;
}

int GlbBuilder::add_float_accessor(std::span<const float> values, const char* type, bool min_max) {
  const int nc = component_count(type);
  const size_t count = values.size() / nc;
  int view = add_buffer_view({reinterpret_cast<const std::uint8_t*>(values.data()), values.size() * 4});
  if (!min_max) return add_accessor(view, count, 5126, type, false);
  std::vector<double> lo(nc, std::numeric_limits<double>::infinity()), hi(nc, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < nc; ++c) {
      double v = values[i * nc + c];
      lo[c] = std::min(lo[c], v);
      hi[c] = std::max(hi[c], v);
    }
  return add_accessor(view, count, 5126, type, false, &lo, &hi);
}

std::string GlbBuilder::header_and_json() {
  if (bin_size_ % 4) {
    size_t pad = 4 - bin_size_ % 4;
    pieces_.emplace_back(kZeros, pad);
    bin_size_ += pad;
  }
  if (bin_size_) doc_["buffers"] = nlohmann::json::array({{{"byteLength", bin_size_}}});
  std::string json = doc_.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  while (json.size() % 4) json.push_back(' ');
  const std::uint32_t json_len = static_cast<std::uint32_t>(json.size());
  const std::uint32_t bin_len = static_cast<std::uint32_t>(bin_size_);
  const std::uint32_t total = 12 + 8 + json_len + (bin_len ? 8 + bin_len : 0);
  std::string out;
  out.reserve(28 + json.size());
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(v >> (8 * i)));
  };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(total);
  u32(json_len);
  u32(0x4E4F534A);  // "JSON"
  out += json;
  if (bin_len) {
    u32(bin_len);
    u32(0x004E4942);  // "BIN\0"
  }
  return out;
}

std::vector<std::uint8_t> GlbBuilder::finish() {
  std::string head = header_and_json();
  std::vector<std::uint8_t> out;
  out.reserve(head.size() + bin_size_);
  out.insert(out.end(), head.begin(), head.end());
  for (auto p : pieces_) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Status GlbBuilder::write(const std::string& path) {
  std::string head = header_and_json();
  std::vector<std::span<const std::uint8_t>> all;
  all.reserve(pieces_.size() + 1);
  all.emplace_back(reinterpret_cast<const std::uint8_t*>(head.data()), head.size());
  all.insert(all.end(), pieces_.begin(), pieces_.end());
  return write_file_atomic(path, all);
}

}  // namespace ringside::pipeline
