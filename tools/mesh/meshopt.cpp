#include "ringside/mesh/meshopt.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "ringside/infra/on_demand.hpp"

namespace ringside::pipeline {

namespace {

// meshoptimizer is opened on first use, not linked: it is the last library that brought the shared
// C++ library into every command's start (docs/ingest.md, "Start-up"), and only the commands that
// read or write EXT_meshopt_compression call it. The declarations come from its header.
using DecodeIndices = int (*)(void* destination, size_t count, size_t size, const unsigned char* buffer, size_t buffer_size);
struct Meshoptimizer {
  decltype(&::meshopt_decodeVertexBuffer) decodeVertexBuffer = nullptr;
  DecodeIndices decodeIndexBuffer = nullptr;  // the C function, not the header's C++ templates
  DecodeIndices decodeIndexSequence = nullptr;  // the C function, not the header's C++ templates
  decltype(&::meshopt_decodeFilterOct) decodeFilterOct = nullptr;
  decltype(&::meshopt_decodeFilterQuat) decodeFilterQuat = nullptr;
  decltype(&::meshopt_decodeFilterExp) decodeFilterExp = nullptr;
  decltype(&::meshopt_encodeFilterQuat) encodeFilterQuat = nullptr;
  decltype(&::meshopt_encodeFilterExp) encodeFilterExp = nullptr;
  decltype(&::meshopt_encodeVertexBufferBound) encodeVertexBufferBound = nullptr;
  decltype(&::meshopt_encodeVertexBuffer) encodeVertexBuffer = nullptr;
  std::string error;
};

const Meshoptimizer& meshopt() {
  static const Meshoptimizer loaded = [] {
    Meshoptimizer m;
    OnDemandLibrary lib = open_on_demand("libmeshoptimizer.so.2d", "Debian's libmeshoptimizer, which codes EXT_meshopt_compression");
    lib.resolve("meshopt_decodeVertexBuffer", m.decodeVertexBuffer);
    lib.resolve("meshopt_decodeIndexBuffer", m.decodeIndexBuffer);
    lib.resolve("meshopt_decodeIndexSequence", m.decodeIndexSequence);
    lib.resolve("meshopt_decodeFilterOct", m.decodeFilterOct);
    lib.resolve("meshopt_decodeFilterQuat", m.decodeFilterQuat);
    lib.resolve("meshopt_decodeFilterExp", m.decodeFilterExp);
    lib.resolve("meshopt_encodeFilterQuat", m.encodeFilterQuat);
    lib.resolve("meshopt_encodeFilterExp", m.encodeFilterExp);
    lib.resolve("meshopt_encodeVertexBufferBound", m.encodeVertexBufferBound);
    lib.resolve("meshopt_encodeVertexBuffer", m.encodeVertexBuffer);
    m.error = lib.error;
    return m;
  }();
  return loaded;
}

// For the calls that return no Result (a lattice for the simplifier): a missing library is a broken
// installation, reported by the command's last-resort handler.
const Meshoptimizer& meshopt_or_throw() {
  if (!meshopt().error.empty()) throw std::runtime_error(meshopt().error);
  return meshopt();
}

struct Glb {
  nlohmann::json json;
  std::string_view bin;
};

size_t align4(size_t n) { return (n + 3) & ~size_t(3); }

std::uint32_t u32(std::string_view s, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

Result<Glb> split(std::string_view glb, const std::string& path) {
  auto bad = [&](const std::string& why) { return Error::input(path, 0, 0, "not a valid GLB: " + why); };
  if (glb.size() < 20 || glb.substr(0, 4) != "glTF") return bad("no glTF header");
  if (u32(glb, 8) > glb.size()) return bad("the header's length exceeds the file");
  const std::uint32_t json_len = u32(glb, 12);
  if (u32(glb, 16) != 0x4E4F534Au || 20 + static_cast<size_t>(json_len) > glb.size()) return bad("the JSON chunk is malformed");
  Glb out;
  out.json = nlohmann::json::parse(glb.substr(20, json_len), nullptr, false);
  if (out.json.is_discarded() || !out.json.is_object()) return bad("the JSON chunk does not parse");
  size_t at = 20 + json_len;
  if (at + 8 <= glb.size() && u32(glb, at + 4) == 0x004E4942u) {
    const std::uint32_t len = u32(glb, at);
    if (at + 8 + static_cast<size_t>(len) > glb.size()) return bad("the BIN chunk runs past the file");
    out.bin = glb.substr(at + 8, len);
  }
  return out;
}

std::string assemble(const nlohmann::json& j, std::string bin) {
  bin.resize(align4(bin.size()), '\0');
  std::string json = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  json.resize(align4(json.size()), ' ');
  std::string out;
  auto put = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  out.append("glTF");
  put(2);
  put(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put(static_cast<std::uint32_t>(json.size()));
  put(0x4E4F534Au);
  out += json;
  put(static_cast<std::uint32_t>(bin.size()));
  put(0x004E4942u);
  out += bin;
  return out;
}

}  // namespace

bool uses_meshopt(std::string_view glb) {
  if (glb.size() < 20 || glb.substr(0, 4) != "glTF") return false;
  const std::uint32_t json_len = u32(glb, 12);
  if (20 + static_cast<size_t>(json_len) > glb.size()) return false;
  return glb.substr(20, json_len).find("\"EXT_meshopt_compression\"") != std::string_view::npos;
}

Result<std::string> decode_meshopt(std::string_view glb, const std::string& path) {
  const Meshoptimizer& MO = meshopt();
  if (!MO.error.empty()) return Error::io(path, MO.error);
  auto parts = split(glb, path);
  if (!parts) return parts.error();
  nlohmann::json& j = parts->json;
  auto bad = [&](const std::string& why) { return Error::input(path, 0, 0, "EXT_meshopt_compression: " + why); };
  if (!j.contains("buffers") || !j["buffers"].is_array() || j["buffers"].empty()) return bad("no buffers");
  auto& buffers = j["buffers"];
  // The GLB's own buffer is buffer 0 (no uri); other buffers must be fallbacks with no data.
  if (buffers[0].contains("uri")) return bad("buffer 0 is not the GLB's BIN chunk");
  std::vector<size_t> base(buffers.size(), 0);  // where each buffer starts in the new BIN
  std::string bin(parts->bin);
  bin.resize(align4(bin.size()), '\0');
  for (size_t b = 1; b < buffers.size(); ++b) {
    const auto& buf = buffers[b];
    const bool fallback = buf.contains("extensions") && buf["extensions"].contains("EXT_meshopt_compression") &&
                          buf["extensions"]["EXT_meshopt_compression"].value("fallback", false);
    if (!fallback || buf.contains("uri")) return bad("buffer " + std::to_string(b) + " has external data (only GLB with fallback buffers is read)");
    base[b] = bin.size();
    bin.resize(align4(bin.size() + buf.value("byteLength", size_t(0))), '\0');
  }
  if (j.contains("bufferViews"))
    for (auto& view : j["bufferViews"]) {
      const size_t b = view.value("buffer", size_t(0));
      if (b >= buffers.size()) return bad("a bufferView names a missing buffer");
      const size_t offset = base[b] + view.value("byteOffset", size_t(0));
      const size_t length = view.value("byteLength", size_t(0));
      if (offset + length > bin.size()) return bad("a bufferView runs past its buffer");
      if (view.contains("extensions") && view["extensions"].contains("EXT_meshopt_compression")) {
        const auto& e = view["extensions"]["EXT_meshopt_compression"];
        const size_t src_buffer = e.value("buffer", size_t(0));
        if (src_buffer != 0) return bad("compressed data outside the GLB's BIN chunk is not supported");
        const size_t src_off = e.value("byteOffset", size_t(0)), src_len = e.value("byteLength", size_t(0));
        const size_t stride = e.value("byteStride", size_t(0)), count = e.value("count", size_t(0));
        const std::string mode = e.value("mode", std::string()), filter = e.value("filter", std::string("NONE"));
        if (src_off + src_len > parts->bin.size()) return bad("compressed data runs past the BIN chunk");
        if (stride == 0 || count * stride > length) return bad("count and byteStride do not fit the bufferView");
        auto* dst = reinterpret_cast<unsigned char*>(bin.data() + offset);
        const auto* src = reinterpret_cast<const unsigned char*>(parts->bin.data() + src_off);
        int rc;
        if (mode == "ATTRIBUTES") rc = MO.decodeVertexBuffer(dst, count, stride, src, src_len);
        else if (mode == "TRIANGLES") rc = MO.decodeIndexBuffer(dst, count, stride, src, src_len);
        else if (mode == "INDICES") rc = MO.decodeIndexSequence(dst, count, stride, src, src_len);
        else return bad("unknown mode '" + mode + "'");
        if (rc != 0) return bad("corrupt compressed data (decoder returned " + std::to_string(rc) + ")");
        if (filter == "OCTAHEDRAL") MO.decodeFilterOct(dst, count, stride);
        else if (filter == "QUATERNION") MO.decodeFilterQuat(dst, count, stride);
        else if (filter == "EXPONENTIAL") MO.decodeFilterExp(dst, count, stride);
        else if (filter != "NONE") return bad("unknown filter '" + filter + "'");
        view["extensions"].erase("EXT_meshopt_compression");
        if (view["extensions"].empty()) view.erase("extensions");
      }
      view["buffer"] = 0;
      view["byteOffset"] = offset;
    }
  j["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}}});
  for (const char* list : {"extensionsUsed", "extensionsRequired"})
    if (j.contains(list)) {
      auto& l = j[list];
      l.erase(std::remove(l.begin(), l.end(), "EXT_meshopt_compression"), l.end());
      if (l.empty()) j.erase(list);
    }
  return assemble(j, bin);
}

std::array<float, 4> quat_lattice(const std::array<float, 4>& q, int bits) {
  const Meshoptimizer& MO = meshopt_or_throw();
  std::int16_t enc[4], dec[4];
  MO.encodeFilterQuat(enc, 1, 8, bits, q.data());
  std::memcpy(dec, enc, sizeof enc);
  MO.decodeFilterQuat(dec, 1, 8);
  std::array<float, 4> out;
  for (int c = 0; c < 4; ++c) out[c] = std::max(dec[c] / 32767.0f, -1.0f);
  return out;
}

namespace {

// q and -q are the same rotation: equal up to sign.
bool same_rotation(const std::int16_t* a, const std::int16_t* b) {
  return (a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3]) ||
         (a[0] == -b[0] && a[1] == -b[1] && a[2] == -b[2] && a[3] == -b[3]);
}

// The filtered form of one int16 quaternion at K bits that decodes to exactly it, or false. The
// filter's encoder, fed the decoded value, usually gives it back; where it does not (K = 16, or two
// near-equal largest components at small K) a neighbour of its output does: the three stored
// components nudged by up to 2, with each near-largest component as the dropped one.
bool encode_quat_exact(const std::int16_t* v, int bits, std::int16_t* out) {
  const Meshoptimizer& MO = meshopt_or_throw();
  float f[4];
  for (int c = 0; c < 4; ++c) f[c] = std::max(v[c] / 32767.0f, -1.0f);
  std::int16_t enc[4], dec[4];
  MO.encodeFilterQuat(enc, 1, 8, bits, f);
  std::memcpy(dec, enc, sizeof dec);
  MO.decodeFilterQuat(dec, 1, 8);
  if (same_rotation(dec, v)) {
    std::memcpy(out, enc, sizeof enc);
    return true;
  }
  // Near a tie of the two largest components the encoder may drop the other one: encode with
  // each component made the largest by a hair, then search the neighbours of that.
  for (int index = 0; index < 4; ++index) {
    float g[4] = {f[0], f[1], f[2], f[3]};
    float largest = 0;
    for (int c = 0; c < 4; ++c)
      if (c != index) largest = std::max(largest, std::abs(g[c]));
    if (std::abs(g[index]) < largest * 0.99f) continue;
    g[index] = std::copysign(largest * 1.001f, g[index] == 0 ? 1.0f : g[index]);
    std::int16_t base[4];
    MO.encodeFilterQuat(base, 1, 8, bits, g);
    for (int da = -2; da <= 2; ++da)
      for (int db = -2; db <= 2; ++db)
        for (int dc = -2; dc <= 2; ++dc) {
          std::int16_t cand[4] = {static_cast<std::int16_t>(base[0] + da), static_cast<std::int16_t>(base[1] + db),
                                  static_cast<std::int16_t>(base[2] + dc), base[3]};
          std::memcpy(dec, cand, sizeof dec);
          MO.decodeFilterQuat(dec, 1, 8);
          if (same_rotation(dec, v)) {
            std::memcpy(out, cand, sizeof cand);
            return true;
          }
        }
  }
  return false;
}

// The smallest K at which every int16 quaternion of the view has an exact filtered form (written to
// `out`), or 0.
int lattice_bits(const std::int16_t* v, size_t count, std::int16_t* out) {
  for (int bits = 4; bits <= 16; ++bits) {
    bool all = true;
    for (size_t i = 0; i < count && all; ++i) all = encode_quat_exact(v + 4 * i, bits, out + 4 * i);
    if (all) return bits;
  }
  return 0;
}

// The smallest mantissa width K (1..24) at which meshopt's EXPONENTIAL filter (one exponent per
// vector of `stride` bytes) gives back every float of the view exactly, its filtered form in
// `out`; 0 when none does. Values on a coarse grid (simplify's float32 tracks under --meshopt)
// need few bits, and the filter's integers delta-code better than the floats' bytes.
int exponent_bits(const float* v, size_t count, size_t stride, std::vector<unsigned char>& out) {
  const Meshoptimizer& MO = meshopt_or_throw();
  const size_t floats = count * stride / 4;
  std::vector<float> back(floats);
  out.resize(floats * 4);
  for (int bits = 1; bits <= 24; ++bits) {
    MO.encodeFilterExp(out.data(), count, stride, bits, v);
    std::memcpy(back.data(), out.data(), out.size());
    MO.decodeFilterExp(back.data(), count, stride);
    bool same = true;
    for (size_t i = 0; i < floats && same; ++i) same = back[i] == v[i];
    if (same) return bits;
  }
  return 0;
}

// Animation outputs stored as normalized int16 quaternions, each in a view of its own, are moved
// into one view (each accessor at its offset there), as gltfpack does: one compressed stream and
// one bufferView's JSON instead of one per track. Meshopt's QUATERNION filter carries its K in
// every element, so each accessor's range keeps its own lattice. Returns the merged view's ranges
// (byte offset and count of each accessor), empty when fewer than two views qualify.
std::vector<std::pair<size_t, size_t>> merge_quaternion_views(nlohmann::json& j, std::string_view original, std::string& bin) {
  std::vector<std::pair<size_t, size_t>> ranges;
  auto& views = j["bufferViews"];
  auto& accessors = j["accessors"];
  std::vector<char> output(accessors.size(), 0);
  if (j.contains("animations"))
    for (const auto& a : j["animations"])
      if (a.contains("samplers"))
        for (const auto& s : a["samplers"])
          if (s.contains("output") && s["output"].is_number_unsigned() && s["output"] < accessors.size()) output[s["output"].get<size_t>()] = 1;
  std::vector<int> reader(views.size(), -1);
  for (size_t a = 0; a < accessors.size(); ++a) {
    const auto& acc = accessors[a];
    if (acc.contains("sparse")) return ranges;  // keep it simple: no merging beside sparse accessors
    if (!acc.contains("bufferView")) continue;
    const size_t v = acc["bufferView"];
    if (v < views.size()) reader[v] = reader[v] == -1 ? static_cast<int>(a) : -2;
  }
  std::vector<size_t> merged;
  for (size_t v = 0; v < views.size(); ++v) {
    if (reader[v] < 0 || !output[reader[v]]) continue;
    const auto& acc = accessors[reader[v]];
    const auto& view = views[v];
    const size_t count = acc.value("count", size_t(0)), offset = view.value("byteOffset", size_t(0));
    if (acc.value("componentType", 0) == 5122 && acc.value("normalized", false) && acc.value("type", "") == "VEC4" &&
        acc.value("byteOffset", size_t(0)) == 0 && !view.contains("byteStride") && view.value("buffer", 0) == 0 &&
        view.value("byteLength", size_t(0)) == count * 8 && offset + count * 8 <= original.size())
      merged.push_back(v);
  }
  if (merged.size() < 2) return ranges;
  // The merged data goes at the end of the BIN chunk; the old views' bytes are left unreferenced
  // (encode_meshopt writes only what views reference).
  bin.assign(original.data(), original.size());
  bin.resize(align4(bin.size()), '\0');
  const size_t start = bin.size();
  std::vector<int> remap(views.size(), -1);
  nlohmann::json kept = nlohmann::json::array();
  std::vector<char> is_merged(views.size(), 0);
  for (size_t v : merged) is_merged[v] = 1;
  for (size_t v = 0; v < views.size(); ++v)
    if (!is_merged[v]) {
      remap[v] = static_cast<int>(kept.size());
      kept.push_back(views[v]);
    }
  const int merged_index = static_cast<int>(kept.size());
  for (size_t v : merged) {
    auto& acc = accessors[reader[v]];
    const size_t offset = views[v].value("byteOffset", size_t(0)), length = views[v]["byteLength"];
    const size_t at = bin.size() - start;
    bin.append(original.data() + offset, length);
    acc["byteOffset"] = at;
    ranges.emplace_back(at, acc["count"].get<size_t>());
    remap[v] = merged_index;
  }
  kept.push_back({{"buffer", 0}, {"byteOffset", start}, {"byteLength", bin.size() - start}});
  for (auto& acc : accessors)
    if (acc.contains("bufferView")) acc["bufferView"] = remap[acc["bufferView"].get<size_t>()];
  views = std::move(kept);
  return ranges;
}

}  // namespace

Result<std::string> encode_meshopt(std::string_view glb, const std::string& path) {
  const Meshoptimizer& MO = meshopt();
  if (!MO.error.empty()) return Error::io(path, MO.error);
  auto parts = split(glb, path);
  if (!parts) return parts.error();
  nlohmann::json& j = parts->json;
  if (!j.contains("bufferViews") || !j.contains("accessors")) return std::string(glb);
  std::string merged_bin;
  const auto merged_ranges = merge_quaternion_views(j, parts->bin, merged_bin);
  if (!merged_ranges.empty()) parts->bin = merged_bin;
  const size_t merged_view = merged_ranges.empty() ? SIZE_MAX : j["bufferViews"].size() - 1;
  auto& views = j["bufferViews"];
  // The one accessor that reads each view (views several accessors share stay uncompressed).
  std::vector<int> reader(views.size(), -1);
  for (size_t a = 0; a < j["accessors"].size(); ++a) {
    const auto& acc = j["accessors"][a];
    if (!acc.contains("bufferView") || acc.contains("sparse")) continue;
    const size_t v = acc["bufferView"];
    if (v < views.size()) reader[v] = reader[v] == -1 ? static_cast<int>(a) : -2;
  }
  std::string packed;
  size_t fallback = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    auto& view = views[v];
    const size_t offset = view.value("byteOffset", size_t(0)), length = view.value("byteLength", size_t(0));
    if (view.value("buffer", 0) != 0 || offset + length > parts->bin.size())
      return Error::input(path, 0, 0, "bufferView " + std::to_string(v) + " is outside the BIN chunk");
    const unsigned char* data = reinterpret_cast<const unsigned char*>(parts->bin.data()) + offset;
    nlohmann::json ext;
    std::vector<unsigned char> src(data, data + length);
    size_t stride = 0, count = 0;
    if (v == merged_view) {
      // Every range on its own lattice; the view unfiltered if one range has none.
      stride = 8;
      count = length / 8;
      std::vector<std::int16_t> q(count * 4), filtered(count * 4);
      std::memcpy(q.data(), src.data(), length);
      bool all = true;
      for (const auto& [at, n] : merged_ranges) all = all && lattice_bits(q.data() + at / 2, n, filtered.data() + at / 2);
      if (all) {
        std::memcpy(src.data(), filtered.data(), length);
        ext["filter"] = "QUATERNION";
      }
    } else if (reader[v] >= 0 && !view.contains("byteStride")) {
      const auto& acc = j["accessors"][reader[v]];
      const int csize = acc["componentType"] == 5126 || acc["componentType"] == 5125 ? 4
                        : acc["componentType"] == 5122 || acc["componentType"] == 5123 ? 2 : 1;
      const std::string type = acc["type"];
      const int nc = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
      stride = static_cast<size_t>(csize) * nc;
      count = acc["count"];
      if (acc.value("byteOffset", size_t(0)) != 0 || stride % 4 != 0 || stride > 256 || count * stride != length) stride = 0;
      if (stride && acc["componentType"] == 5122 && acc.value("normalized", false) && nc == 4) {
        std::vector<std::int16_t> q(count * 4);
        std::memcpy(q.data(), src.data(), length);
        std::vector<std::int16_t> filtered(count * 4);
        if (lattice_bits(q.data(), count, filtered.data())) {
          std::memcpy(src.data(), filtered.data(), length);
          ext["filter"] = "QUATERNION";
        }
      }
      // Float vectors: the EXPONENTIAL filter where it is exact and the result smaller.
      if (stride && acc["componentType"] == 5126 && (nc == 3 || nc == 4)) {
        std::vector<float> f(count * nc);
        std::memcpy(f.data(), src.data(), length);
        std::vector<unsigned char> filtered;
        if (exponent_bits(f.data(), count, stride, filtered)) {
          auto size_of = [&](const std::vector<unsigned char>& data) {
            std::vector<unsigned char> out(MO.encodeVertexBufferBound(count, stride));
            return MO.encodeVertexBuffer(out.data(), out.size(), data.data(), count, stride);
          };
          if (size_of(filtered) < size_of(src)) {
            src = std::move(filtered);
            ext["filter"] = "EXPONENTIAL";
          }
        }
      }
    }
    fallback = align4(fallback);
    const size_t fallback_offset = fallback;
    fallback += length;
    packed.resize(align4(packed.size()), '\0');
    if (stride) {
      std::vector<unsigned char> out(MO.encodeVertexBufferBound(count, stride));
      out.resize(MO.encodeVertexBuffer(out.data(), out.size(), src.data(), count, stride));
      ext["buffer"] = 0;
      ext["byteOffset"] = packed.size();
      ext["byteLength"] = out.size();
      ext["byteStride"] = stride;
      ext["mode"] = "ATTRIBUTES";
      ext["count"] = count;
      packed.append(reinterpret_cast<const char*>(out.data()), out.size());
      view["buffer"] = 1;
      view["byteOffset"] = fallback_offset;
      view["extensions"]["EXT_meshopt_compression"] = ext;
    } else {  // stays plain, in buffer 0
      view["byteOffset"] = packed.size();
      packed.append(reinterpret_cast<const char*>(data), length);
    }
  }
  j["buffers"] = nlohmann::json::array({{{"byteLength", packed.size()}},
                                        {{"byteLength", std::max<size_t>(fallback, 1)},
                                         {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}});
  for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
    auto& l = j[list];
    if (!l.is_array()) l = nlohmann::json::array();
    if (std::find(l.begin(), l.end(), "EXT_meshopt_compression") == l.end()) l.push_back("EXT_meshopt_compression");
  }
  return assemble(j, packed);
}

}  // namespace ringside::pipeline
