#include "ringside/tinygltf/gltf_load.hpp"

#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <nlohmann/json.hpp>

#include "ringside/core/file.hpp"

namespace ringside::assets {

namespace {

Error bad(const std::string& path, int line, int col, const std::string& what) {
  return Error::input(path, line, col, what);
}

// The JSON text of a .glb (its first chunk) or a .gltf (all of it); empty when a .glb is too short.
std::string_view json_text(std::string_view bytes, bool glb) {
  if (!glb) return bytes;
  if (bytes.size() < 20) return {};
  std::uint32_t len;
  std::memcpy(&len, bytes.data() + 12, 4);
  return bytes.substr(20, std::min<size_t>(len, bytes.size() - 20));
}

void line_col(std::string_view text, size_t at, int& line, int& col) {
  line = 1;
  size_t start = 0;
  for (size_t i = 0; i < at && i < text.size(); ++i)
    if (text[i] == '\n') { ++line; start = i + 1; }
  col = static_cast<int>(at - start) + 1;
}

// Offset of the first bracket nested deeper than `limit`, or npos. Linear, no recursion.
size_t too_deep(std::string_view t, int limit) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > limit) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

// The file-system callbacks tinygltf uses for external URIs, confined to one folder.
struct Confined {
  std::string base;       // as given ("" = nothing external may be read)
  std::string base_real;  // canonical
  std::string refused;    // why the last external file was refused
};

std::string real_path(const std::string& p) {
  char buf[PATH_MAX];
  return ::realpath(p.c_str(), buf) ? std::string(buf) : std::string();
}

// Whether `joined` (tinygltf's base + "/" + uri) may be read; sets c.refused when not.
bool allowed(const std::string& joined, Confined& c) {
  std::string uri = joined;
  if (!c.base.empty() && uri.rfind(c.base, 0) == 0) {
    uri = uri.substr(c.base.size());
    if (!uri.empty() && uri[0] == '/' && c.base.back() != '/') uri = uri.substr(1);
  }
  auto refuse = [&](const std::string& why) {
    c.refused = "buffer URI '" + uri + "' " + why;
    return false;
  };
  if (c.base.empty()) return refuse("names an external file, which a document read from memory may not");
  if (uri.empty()) return refuse("is empty");
  if (uri[0] == '/') return refuse("is an absolute path; external files must lie in the document's folder");
  if (uri.find(':') != std::string::npos) return refuse("has a scheme or drive; only relative paths and data: URIs are read");
  for (size_t s = 0; s <= uri.size();) {
    const size_t e = std::min(uri.find('/', s), uri.size());
    if (uri.compare(s, e - s, "..") == 0) return refuse("leaves the document's folder ('..')");
    s = e + 1;
  }
  const std::string real = real_path(joined);
  if (real.empty()) return refuse("names no file in the document's folder");
  if (c.base_real.empty() || real.rfind(c.base_real + "/", 0) != 0)
    return refuse("resolves outside the document's folder (through a link)");
  return true;
}

bool file_exists(const std::string& abs, void* ud) { return allowed(abs, *static_cast<Confined*>(ud)); }
std::string expand_path(const std::string& p, void*) { return p; }  // never a shell expansion
bool read_whole(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* ud) {
  auto& c = *static_cast<Confined*>(ud);
  if (!allowed(path, c)) {
    if (err) *err += c.refused + "\n";
    return false;
  }
  auto bytes = read_input_file(path);
  if (!bytes) {
    c.refused = "buffer '" + path + "': " + bytes.error().where.message;
    if (err) *err += c.refused + "\n";
    return false;
  }
  out->assign(bytes->begin(), bytes->end());
  return true;
}
bool write_whole(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not allowed while loading\n";
  return false;
}

// --- KHR_draco_mesh_compression, decoded with every index checked ------------------------------

template <class T>
bool convert_points(const draco::PointAttribute& a, const draco::Mesh& mesh, int nc, std::vector<unsigned char>& out) {
  out.resize(static_cast<size_t>(mesh.num_points()) * nc * sizeof(T));
  T* dst = reinterpret_cast<T*>(out.data());
  for (draco::PointIndex p(0); p < mesh.num_points(); ++p)
    if (!a.ConvertValue<T>(a.mapped_index(p), static_cast<int8_t>(nc), dst + static_cast<size_t>(p.value()) * nc))
      return false;
  return true;
}

// A new buffer and bufferView holding `bytes` (tinygltf decodes each attribute into its own).
int add_view(tinygltf::Model& m, std::vector<unsigned char> bytes) {
  tinygltf::Buffer b;
  b.data = std::move(bytes);
  m.buffers.push_back(std::move(b));
  tinygltf::BufferView bvw;
  bvw.buffer = static_cast<int>(m.buffers.size() - 1);
  bvw.byteOffset = 0;
  bvw.byteLength = m.buffers.back().data.size();
  m.bufferViews.push_back(bvw);
  return static_cast<int>(m.bufferViews.size() - 1);
}

// The compressed mesh a primitive's extension names, decoded once per bufferView into `decoded`.
Result<std::shared_ptr<draco::Mesh>> decoded_mesh(const tinygltf::Model& m, const tinygltf::Value& v, const std::string& path,
                                                  const std::string& where, std::map<int, std::shared_ptr<draco::Mesh>>& decoded) {
  const auto bv = v.Get("bufferView");
  if (!bv.IsInt() || !v.Get("attributes").IsObject())
    return bad(path, 0, 0, where + " needs an integer bufferView and an attributes object");
  const int view_index = bv.Get<int>();
  if (view_index < 0 || view_index >= static_cast<int>(m.bufferViews.size()))
    return bad(path, 0, 0, where + " names bufferView " + std::to_string(view_index) + ", which the file lacks");
  const auto& view = m.bufferViews[view_index];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size()))
    return bad(path, 0, 0, where + ": its bufferView names a missing buffer");
  const auto& buf = m.buffers[view.buffer].data;
  if (view.byteOffset > buf.size() || view.byteLength > buf.size() - view.byteOffset)
    return bad(path, 0, 0, where + ": its bufferView lies outside its buffer");
  auto& mesh = decoded[view_index];
  if (!mesh) {
    draco::DecoderBuffer in;
    in.Init(reinterpret_cast<const char*>(buf.data() + view.byteOffset), view.byteLength);
    draco::Decoder decoder;
    auto r = decoder.DecodeMeshFromBuffer(&in);
    if (!r.ok()) return bad(path, 0, 0, where + ": the compressed mesh does not decode (" + r.status().error_msg_string() + ")");
    mesh = std::shared_ptr<draco::Mesh>(std::move(r).value());
  }
  return mesh;
}

// The primitive's indices accessor filled from the decoded faces, each index checked against the
// accessor's component type.
Status decode_indices(tinygltf::Model& m, const tinygltf::Primitive& prim, const draco::Mesh& mesh, const std::string& path,
                      const std::string& where) {
  if (prim.indices < 0) return {};
  if (prim.indices >= static_cast<int>(m.accessors.size())) return bad(path, 0, 0, where + ": the indices accessor is missing");
  auto& acc = m.accessors[prim.indices];
  const int cs = tinygltf::GetComponentSizeInBytes(acc.componentType);
  if (cs != 1 && cs != 2 && cs != 4) return bad(path, 0, 0, where + ": the indices have an unknown component type");
  const size_t n = static_cast<size_t>(mesh.num_faces()) * 3;
  std::vector<unsigned char> bytes(n * cs);
  size_t k = 0;
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c, ++k) {
      const std::uint32_t idx = mesh.face(f)[c].value();
      if (cs < 4 && idx >> (8 * cs)) return bad(path, 0, 0, where + ": an index does not fit the indices' component type");
      std::memcpy(bytes.data() + k * cs, &idx, cs);  // little-endian: the low bytes
    }
  acc.bufferView = add_view(m, std::move(bytes));
  acc.byteOffset = 0;
  acc.count = n;
  return {};
}

// One attribute's accessor filled from the decoded points in the accessor's own component type.
Status decode_attribute(tinygltf::Model& m, const tinygltf::Primitive& prim, const draco::Mesh& mesh, const std::string& key,
                        const tinygltf::Value& id, const std::string& path, const std::string& where) {
  if (!id.IsInt()) return bad(path, 0, 0, where + ": attribute " + key + " needs an integer id");
  auto pa = prim.attributes.find(key);
  if (pa == prim.attributes.end()) return bad(path, 0, 0, where + ": attribute " + key + " is not an attribute of the primitive");
  if (pa->second < 0 || pa->second >= static_cast<int>(m.accessors.size()))
    return bad(path, 0, 0, where + ": attribute " + key + " names a missing accessor");
  const draco::PointAttribute* a = mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(id.Get<int>()));
  if (!a) return bad(path, 0, 0, where + ": attribute " + key + " names id " + std::to_string(id.Get<int>()) + ", which the compressed mesh lacks");
  auto& acc = m.accessors[pa->second];
  const int nc = tinygltf::GetNumComponentsInType(acc.type);
  if (nc < 1 || nc > 16) return bad(path, 0, 0, where + ": attribute " + key + " has an unknown accessor type");
  std::vector<unsigned char> bytes;
  bool ok = false;
  switch (acc.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: ok = convert_points<float>(*a, mesh, nc, bytes); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: ok = convert_points<std::uint8_t>(*a, mesh, nc, bytes); break;
    case TINYGLTF_COMPONENT_TYPE_BYTE: ok = convert_points<std::int8_t>(*a, mesh, nc, bytes); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: ok = convert_points<std::uint16_t>(*a, mesh, nc, bytes); break;
    case TINYGLTF_COMPONENT_TYPE_SHORT: ok = convert_points<std::int16_t>(*a, mesh, nc, bytes); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: ok = convert_points<std::uint32_t>(*a, mesh, nc, bytes); break;
    default: break;
  }
  if (!ok) return bad(path, 0, 0, where + ": attribute " + key + " does not convert to its accessor's type");
  acc.bufferView = add_view(m, std::move(bytes));
  acc.byteOffset = 0;
  acc.count = static_cast<size_t>(mesh.num_points());
  return {};
}

Status decode_draco(tinygltf::Model& m, const std::string& path) {
  std::map<int, std::shared_ptr<draco::Mesh>> decoded;  // by bufferView: LODs may share none, but a view decodes once
  for (size_t mi = 0; mi < m.meshes.size(); ++mi) {
    for (auto& prim : m.meshes[mi].primitives) {
      auto ext = prim.extensions.find("KHR_draco_mesh_compression");
      if (ext == prim.extensions.end()) continue;
      const std::string where = "mesh " + std::to_string(mi) + ": KHR_draco_mesh_compression";
      auto mesh = decoded_mesh(m, ext->second, path, where, decoded);
      if (!mesh) return mesh.error();
      if (auto st = decode_indices(m, prim, *mesh.value(), path, where); !st) return st;
      const auto attrs = ext->second.Get("attributes");
      for (const auto& key : attrs.Keys())
        if (auto st = decode_attribute(m, prim, *mesh.value(), key, attrs.Get(key), path, where); !st) return st;
    }
  }
  return {};
}

// tinygltf without its own Draco decoder insists that an indices accessor has a bufferView, which
// the Draco extension lets a file leave out. Such accessors get bufferView 0 in a rewritten copy of
// the document (their indices are listed in `patched`, and reset after loading, before decode_draco
// fills them). Returns the bytes to load: `bytes` itself when nothing needed rewriting.
std::string_view give_draco_indices_a_view(std::string_view bytes, bool glb, std::string& storage, std::vector<int>& patched) {
  const std::string_view text = json_text(bytes, glb);
  if (text.find("KHR_draco_mesh_compression") == std::string_view::npos) return bytes;
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("meshes") || !j["meshes"].is_array() ||
      !j.contains("accessors") || !j["accessors"].is_array())
    return bytes;
  auto& accessors = j["accessors"];
  for (auto& mesh : j["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (auto& prim : mesh["primitives"]) {
      if (!prim.is_object() || !prim.contains("extensions") || !prim["extensions"].is_object() ||
          !prim["extensions"].contains("KHR_draco_mesh_compression") || !prim.contains("indices") ||
          !prim["indices"].is_number_integer())
        continue;
      const auto i = prim["indices"].get<std::int64_t>();
      if (i < 0 || i >= static_cast<std::int64_t>(accessors.size()) || !accessors[i].is_object() ||
          accessors[i].contains("bufferView"))
        continue;
      accessors[i]["bufferView"] = 0;
      patched.push_back(static_cast<int>(i));
    }
  }
  if (patched.empty()) return bytes;
  std::string doc = j.dump();
  if (!glb) {
    storage = std::move(doc);
    return storage;
  }
  while (doc.size() % 4) doc += ' ';
  const size_t old_end = 20 + text.size();
  const std::string_view rest = bytes.substr(std::min(old_end, bytes.size()));
  storage.clear();
  auto u32 = [&](std::uint32_t v) { storage.append(reinterpret_cast<const char*>(&v), 4); };
  storage.append(bytes.substr(0, 8));
  u32(static_cast<std::uint32_t>(20 + doc.size() + rest.size()));
  u32(static_cast<std::uint32_t>(doc.size()));
  storage.append("JSON");
  storage += doc;
  storage.append(rest);
  return storage;
}

// The GLB container itself: the header's length is the file's, and each chunk lies inside it.
// tinygltf 2.8 checks the BIN chunk's length without its 8-byte header, so a BIN chunk that
// claims up to 8 bytes more than the file holds is read past the end (found by the fuzz smoke run
// under ASan); checking the layout here keeps such files out.
Status check_glb_layout(std::string_view bytes, const std::string& path) {
  auto u32 = [&](size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return static_cast<std::uint64_t>(v);
  };
  if (bytes.size() < 20) return bad(path, 0, 0, "not a readable glTF 2.0 file: a GLB header needs 20 bytes, the file has " + std::to_string(bytes.size()));
  if (u32(4) != 2) return bad(path, 0, 0, "not a readable glTF 2.0 file: GLB version " + std::to_string(u32(4)) + ", expected 2");
  if (u32(8) != bytes.size())
    return bad(path, 0, 0, "not a readable glTF 2.0 file: the GLB header says " + std::to_string(u32(8)) +
                               " bytes, the file has " + std::to_string(bytes.size()));
  const std::uint64_t json_end = 20 + u32(12);
  if (bytes.substr(16, 4) != "JSON" || json_end > bytes.size() || u32(12) % 4)
    return bad(path, 0, 0, "not a readable glTF 2.0 file: the first GLB chunk must be JSON, a multiple of 4 bytes, inside the file");
  if (json_end == bytes.size()) return {};
  if (json_end + 8 > bytes.size() || bytes.substr(json_end + 4, 4) != std::string_view("BIN\0", 4) ||
      json_end + 8 + u32(json_end) > bytes.size() || u32(json_end) % 4)
    return bad(path, 0, 0, "not a readable glTF 2.0 file: the second GLB chunk must be BIN, a multiple of 4 bytes, inside the file");
  return {};
}

}  // namespace

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

Result<tinygltf::Model> load_gltf(std::string_view bytes, const std::string& path, const GltfLoadOptions& options) {
  const bool glb = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  if (glb)
    if (auto st = check_glb_layout(bytes, path); !st) return st.error();
  const std::string_view text = json_text(bytes, glb);
  if (const size_t at = too_deep(text, kMaxJsonDepth); at != std::string_view::npos) {
    int line, col;
    line_col(text, at, line, col);
    return bad(path, line, col, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (the limit, docs/reliability.md)");
  }
  std::string rewritten;
  std::vector<int> patched;
  bytes = give_draco_indices_a_view(bytes, glb, rewritten, patched);
  Confined confined{options.base_dir, options.base_dir.empty() ? std::string() : real_path(options.base_dir), {}};
  tinygltf::TinyGLTF loader;
  loader.SetStoreOriginalJSONForExtrasAndExtensions(options.store_extras_json);
  tinygltf::FsCallbacks fs{&file_exists, &expand_path, &read_whole, &write_whole, &confined};
  loader.SetFsCallbacks(fs);
  tinygltf::Model m;
  std::string err, warn;
  const bool ok = glb ? loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                    static_cast<unsigned>(bytes.size()), options.base_dir)
                      : loader.LoadASCIIFromString(&m, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()),
                                                   options.base_dir);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    if (!confined.refused.empty()) return bad(path, 0, 0, confined.refused);
    if (err.find("parse_error") != std::string::npos) {  // name the line and column of the syntax error
      try {
        const auto parsed = nlohmann::json::parse(text);
        (void)parsed;
      } catch (const nlohmann::json::parse_error& e) {
        int line, col;
        line_col(text, e.byte > 0 ? e.byte - 1 : 0, line, col);
        std::string what = e.what();
        if (const size_t c = what.find(": "); c != std::string::npos) what = what.substr(c + 2);
        return bad(path, line, col, "not a readable glTF 2.0 file: JSON " + what);
      } catch (...) {
      }
    }
    return bad(path, 0, 0, "not a readable glTF 2.0 file: " + (err.empty() ? std::string("unknown error") : err));
  }
  if (m.nodes.size() > kMaxGltfNodes)
    return bad(path, 0, 0, "has " + std::to_string(m.nodes.size()) + " nodes, more than the limit of " +
                               std::to_string(kMaxGltfNodes) + " (docs/reliability.md)");
  for (int i : patched)
    if (i < static_cast<int>(m.accessors.size())) m.accessors[i].bufferView = -1;
  if (auto st = decode_draco(m, path); !st) return st.error();
  return m;
}

}  // namespace ringside::assets
