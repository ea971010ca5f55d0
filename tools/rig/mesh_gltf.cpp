#include "ringside/rig/mesh_gltf.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <map>

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

namespace ringside::pipeline {

namespace {

constexpr int kFloat = 5126, kUByte = 5121, kUShort = 5123, kUInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

template <class T>
std::vector<std::uint8_t> bytes_of(const std::vector<T>& v) {
  std::vector<std::uint8_t> out(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(out.data(), v.data(), out.size());
  return out;
}

// Joint indices as bytes when every index fits, else as shorts.
bool joints_fit_bytes(const SkinnedMesh& m) { return m.skin_joints.size() <= 256; }

nlohmann::json material_json(const Material& m) {
  return {{"name", m.name},
          {"pbrMetallicRoughness",
           {{"baseColorFactor", m.base_color}, {"metallicFactor", m.metallic}, {"roughnessFactor", m.roughness}}}};
}

// One primitive's vertices: the mesh's vertices its triangles use, in first-use order.
struct PartVertices {
  std::vector<std::uint32_t> source;   // mesh vertex per part vertex
  std::vector<std::uint32_t> indices;  // triangles over part vertices
};

PartVertices part_vertices(const SkinnedMesh& m, const MeshPart& part) {
  PartVertices pv;
  std::vector<std::uint32_t> local(m.vertex_count(), UINT32_MAX);
  for (auto v : part.indices) {
    if (local[v] == UINT32_MAX) {
      local[v] = static_cast<std::uint32_t>(pv.source.size());
      pv.source.push_back(v);
    }
    pv.indices.push_back(local[v]);
  }
  return pv;
}

struct DracoPrimitive {
  std::vector<std::uint8_t> data;
  int position = 0, normal = 1, uv = 2, joints = 3, weights = 4;  // Draco attribute unique ids
  size_t points = 0, faces = 0;
  std::vector<double> min, max;  // dequantised POSITION bounds
};

Result<DracoPrimitive> encode_draco(const SkinnedMesh& m, const PartVertices& pv, const MeshWriteOptions& o) {
  draco::Mesh dm;
  const size_t n = pv.source.size();
  dm.set_num_points(static_cast<std::uint32_t>(n));
  const bool small = joints_fit_bytes(m);
  const auto add = [&](draco::GeometryAttribute::Type type, int comps, draco::DataType dt, bool normalized, int bytes) {
    draco::GeometryAttribute ga;
    ga.Init(type, nullptr, static_cast<std::int8_t>(comps), dt, normalized, static_cast<std::int64_t>(comps) * bytes, 0);
    return dm.AddAttribute(ga, true, static_cast<std::uint32_t>(n));
  };
  DracoPrimitive out;
  out.position = add(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32, false, 4);
  out.normal = add(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32, false, 4);
  out.uv = add(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32, false, 4);
  out.joints = add(draco::GeometryAttribute::GENERIC, 4, small ? draco::DT_UINT8 : draco::DT_UINT16, false, small ? 1 : 2);
  out.weights = add(draco::GeometryAttribute::GENERIC, 4, draco::DT_UINT16, true, 2);
  for (size_t i = 0; i < n; ++i) {
    const auto v = pv.source[i];
    const draco::AttributeValueIndex at(static_cast<std::uint32_t>(i));
    dm.attribute(out.position)->SetAttributeValue(at, m.positions[v].data());
    dm.attribute(out.normal)->SetAttributeValue(at, m.normals[v].data());
    dm.attribute(out.uv)->SetAttributeValue(at, m.uvs[v].data());
    if (small) {
      std::uint8_t j[4];
      for (int k = 0; k < 4; ++k) j[k] = static_cast<std::uint8_t>(m.joints[v][k]);
      dm.attribute(out.joints)->SetAttributeValue(at, j);
    } else {
      dm.attribute(out.joints)->SetAttributeValue(at, m.joints[v].data());
    }
    dm.attribute(out.weights)->SetAttributeValue(at, m.weights[v].data());
  }
  for (size_t f = 0; f + 2 < pv.indices.size(); f += 3)
    dm.AddFace({draco::PointIndex(pv.indices[f]), draco::PointIndex(pv.indices[f + 1]), draco::PointIndex(pv.indices[f + 2])});

  draco::Encoder enc;
  // Every primitive on the same position grid (the whole mesh's bounds), so the vertices that two
  // materials share decode to the same point and the mesh stays watertight.
  std::array<float, 3> lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  for (const auto& p : m.positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const float range = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-6f});
  enc.SetAttributeExplicitQuantization(draco::GeometryAttribute::POSITION, o.position_bits, 3, lo.data(), range);
  enc.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, o.normal_bits);
  enc.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, o.uv_bits);
  enc.SetSpeedOptions(o.draco_speed, o.draco_speed);
  draco::EncoderBuffer buffer;
  if (auto st = enc.EncodeMeshToBuffer(dm, &buffer); !st.ok())
    return Error::input("", 0, 0, std::string("Draco could not encode the mesh: ") + st.error_msg());
  out.data.assign(buffer.data(), buffer.data() + buffer.size());

  // Decode once: the accessors must describe what a decoder produces (counts, POSITION bounds).
  draco::DecoderBuffer db;
  db.Init(reinterpret_cast<const char*>(out.data.data()), out.data.size());
  draco::Decoder dec;
  auto decoded = dec.DecodeMeshFromBuffer(&db);
  if (!decoded.ok()) return Error::input("", 0, 0, "Draco cannot decode its own output: " + decoded.status().error_msg_string());
  const auto& mesh = *decoded.value();
  out.points = mesh.num_points();
  out.faces = mesh.num_faces();
  const auto* pa = mesh.GetAttributeByUniqueId(out.position);
  if (!pa) return Error::input("", 0, 0, "Draco lost the POSITION attribute");
  out.min.assign(3, std::numeric_limits<double>::infinity());
  out.max.assign(3, -std::numeric_limits<double>::infinity());
  for (std::uint32_t i = 0; i < mesh.num_points(); ++i) {
    float p[3];
    pa->ConvertValue<float, 3>(pa->mapped_index(draco::PointIndex(i)), p);
    for (int k = 0; k < 3; ++k) out.min[k] = std::min(out.min[k], double(p[k])), out.max[k] = std::max(out.max[k], double(p[k]));
  }
  return out;
}

// Adds an accessor with no bufferView (its data is in a Draco buffer).
int add_draco_accessor(GlbBuilder& b, size_t count, int component_type, const char* type, bool normalized,
                       const std::vector<double>* min = nullptr, const std::vector<double>* max = nullptr) {
  nlohmann::json acc = {{"componentType", component_type}, {"count", count}, {"type", type}};
  if (normalized) acc["normalized"] = true;
  if (min) acc["min"] = *min;
  if (max) acc["max"] = *max;
  auto& accs = b.doc()["accessors"];
  accs.push_back(std::move(acc));
  return static_cast<int>(accs.size()) - 1;
}

Result<nlohmann::json> write_mesh(GlbBuilder& b, const SkinnedMesh& m, const std::string& name, const MeshWriteOptions& o,
                                  MeshWriteStats* stats) {
  const bool small = joints_fit_bytes(m);
  nlohmann::json prims = nlohmann::json::array();
  if (!o.draco) {
    // Each primitive has its own vertices (those its triangles use), as with Draco: loaders upload
    // a primitive's attribute arrays whole, so shared arrays would be uploaded once per material.
    for (const auto& part : m.parts) {
      const auto pv = part_vertices(m, part);
      std::vector<float> pos, nrm, uv;
      std::vector<std::uint8_t> j8;
      std::vector<std::uint16_t> j16, w16;
      std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
      for (auto i : pv.source) {
        pos.insert(pos.end(), m.positions[i].begin(), m.positions[i].end());
        nrm.insert(nrm.end(), m.normals[i].begin(), m.normals[i].end());
        uv.insert(uv.end(), m.uvs[i].begin(), m.uvs[i].end());
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], double(m.positions[i][k])), hi[k] = std::max(hi[k], double(m.positions[i][k]));
        for (int k = 0; k < 4; ++k) {
          if (small) j8.push_back(static_cast<std::uint8_t>(m.joints[i][k]));
          else j16.push_back(m.joints[i][k]);
          w16.push_back(m.weights[i][k]);
        }
      }
      const size_t n = pv.source.size();
      auto view = [&](std::vector<std::uint8_t> bytes, int target) {
        if (stats) stats->vertex_bytes += bytes.size();
        return b.add_buffer_view_copy(std::move(bytes), target);
      };
      nlohmann::json attrs;
      attrs["POSITION"] = b.add_accessor(view(bytes_of(pos), kArrayBuffer), n, kFloat, "VEC3", false, &lo, &hi);
      attrs["NORMAL"] = b.add_accessor(view(bytes_of(nrm), kArrayBuffer), n, kFloat, "VEC3", false);
      attrs["TEXCOORD_0"] = b.add_accessor(view(bytes_of(uv), kArrayBuffer), n, kFloat, "VEC2", false);
      attrs["JOINTS_0"] = small ? b.add_accessor(view(j8, kArrayBuffer), n, kUByte, "VEC4", false)
                                : b.add_accessor(view(bytes_of(j16), kArrayBuffer), n, kUShort, "VEC4", false);
      attrs["WEIGHTS_0"] = b.add_accessor(view(bytes_of(w16), kArrayBuffer), n, kUShort, "VEC4", true);
      int acc;
      if (n <= 65535) {
        std::vector<std::uint16_t> idx(pv.indices.begin(), pv.indices.end());
        acc = b.add_accessor(view(bytes_of(idx), kElementArrayBuffer), idx.size(), kUShort, "SCALAR", false);
      } else {
        acc = b.add_accessor(view(bytes_of(pv.indices), kElementArrayBuffer), pv.indices.size(), kUInt, "SCALAR", false);
      }
      prims.push_back({{"attributes", attrs}, {"indices", acc}, {"material", part.material}, {"mode", 4}});
    }
  } else {
    for (const auto& part : m.parts) {
      const auto pv = part_vertices(m, part);
      auto enc = encode_draco(m, pv, o);
      if (!enc) return enc.error();
      auto& d = enc.value();
      if (stats) stats->vertex_bytes += d.data.size();
      const int view = b.add_buffer_view_copy(std::move(d.data));
      nlohmann::json attrs;
      attrs["POSITION"] = add_draco_accessor(b, d.points, kFloat, "VEC3", false, &d.min, &d.max);
      attrs["NORMAL"] = add_draco_accessor(b, d.points, kFloat, "VEC3", false);
      attrs["TEXCOORD_0"] = add_draco_accessor(b, d.points, kFloat, "VEC2", false);
      attrs["JOINTS_0"] = add_draco_accessor(b, d.points, small ? kUByte : kUShort, "VEC4", false);
      attrs["WEIGHTS_0"] = add_draco_accessor(b, d.points, kUShort, "VEC4", true);
      const int indices = add_draco_accessor(b, d.faces * 3, d.points <= 65535 ? kUShort : kUInt, "SCALAR", false);
      nlohmann::json ext = {{"bufferView", view},
                            {"attributes", {{"POSITION", d.position}, {"NORMAL", d.normal}, {"TEXCOORD_0", d.uv},
                                            {"JOINTS_0", d.joints}, {"WEIGHTS_0", d.weights}}}};
      prims.push_back({{"attributes", attrs}, {"indices", indices}, {"material", part.material}, {"mode", 4},
                       {"extensions", {{"KHR_draco_mesh_compression", ext}}}});
    }
  }
  if (stats) stats->vertices += m.vertex_count(), stats->triangles += m.triangle_count();
  return nlohmann::json{{"name", name}, {"primitives", prims}};
}

void add_extension(nlohmann::json& doc, const char* key, const std::string& name) {
  auto& list = doc[key];
  if (!list.is_array()) list = nlohmann::json::array();
  if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
}

}  // namespace

Status add_skinned_mesh(GlbBuilder& b, const std::vector<SkinnedMesh>& lods, const std::string& name,
                        const MeshWriteOptions& o, MeshWriteStats* stats) {
  if (lods.empty()) return Error::usage("no mesh to write");
  auto& doc = b.doc();
  const auto& top = lods.front();
  for (const auto& l : lods)
    if (l.skin_joints != top.skin_joints || l.materials.size() != top.materials.size())
      return Error::usage("levels of detail must share the skin and the materials");
  if (top.skin_joints.empty()) return Error::usage("the mesh has no skin joints");

  // Materials (appended to any the document has).
  auto& mats = doc["materials"];
  if (!mats.is_array()) mats = nlohmann::json::array();
  const int first_material = static_cast<int>(mats.size());
  for (const auto& m : top.materials) mats.push_back(material_json(m));

  // Skin: joints and inverse bind matrices.
  std::vector<float> ibm;
  for (const auto& m : top.inverse_bind) ibm.insert(ibm.end(), m.begin(), m.end());
  const int ibm_acc = b.add_accessor(b.add_buffer_view_copy(bytes_of(ibm)), top.inverse_bind.size(), kFloat, "MAT4", false);
  auto& skins = doc["skins"];
  if (!skins.is_array()) skins = nlohmann::json::array();
  skins.push_back({{"name", name}, {"joints", top.skin_joints}, {"inverseBindMatrices", ibm_acc}, {"skeleton", 0}});
  const int skin = static_cast<int>(skins.size()) - 1;

  auto& meshes = doc["meshes"];
  if (!meshes.is_array()) meshes = nlohmann::json::array();
  auto& nodes = doc["nodes"];
  std::vector<int> lod_nodes;
  const size_t levels = o.lods ? lods.size() : 1;
  for (size_t level = 0; level < levels; ++level) {
    SkinnedMesh m = lods[level];
    for (auto& p : m.parts) p.material += first_material;
    const std::string mesh_name = level ? name + "_lod" + std::to_string(level) : name;
    auto mj = write_mesh(b, m, mesh_name, o, stats);
    if (!mj) return mj.error();
    meshes.push_back(std::move(mj.value()));
    nodes.push_back({{"name", mesh_name}, {"mesh", meshes.size() - 1}, {"skin", skin}});
    lod_nodes.push_back(static_cast<int>(nodes.size()) - 1);
  }
  doc["scenes"][0]["nodes"].push_back(lod_nodes.front());
  if (lod_nodes.size() > 1) {
    std::vector<int> rest(lod_nodes.begin() + 1, lod_nodes.end());
    nodes[lod_nodes.front()]["extensions"] = {{"MSFT_lod", {{"ids", rest}}}};
    add_extension(doc, "extensionsUsed", "MSFT_lod");
  }
  if (o.draco) {
    add_extension(doc, "extensionsUsed", "KHR_draco_mesh_compression");
    add_extension(doc, "extensionsRequired", "KHR_draco_mesh_compression");
  }
  return {};
}

}  // namespace ringside::pipeline
