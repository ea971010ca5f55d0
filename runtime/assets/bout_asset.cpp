#include "ringside/assets/bout_asset.hpp"

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ringside/assets/gltf_accessor.hpp"

namespace ringside::assets {

size_t MeshLod::triangle_count() const {
  size_t n = 0;
  for (const auto& p : parts) n += p.indices.size() / 3;
  return n;
}

namespace {

using anim::Float4x4;
using anim::Transform;

Error bad(const std::string& path, const std::string& what) { return Error::input(path, 0, 0, what); }

Result<tinygltf::Model> parse(std::string_view bytes, const std::string& path) {
  tinygltf::TinyGLTF loader;
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);  // extras as JSON text
  tinygltf::Model m;
  std::string err, warn;
  const bool glb = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  const bool ok = glb ? loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                    static_cast<unsigned>(bytes.size()))
                      : loader.LoadASCIIFromString(&m, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), "");
  if (!ok) return bad(path, "not a readable glTF file: " + err);
  return m;
}

nlohmann::json extras_of(const std::string& s) {
  auto j = nlohmann::json::parse(s.empty() ? "{}" : s, nullptr, false);
  return j.is_discarded() ? nlohmann::json::object() : j;
}

// Skeleton nodes: every node except mesh-only leaves; file order must put parents first.
Result<std::vector<int>> read_skeleton(const tinygltf::Model& m, const std::string& path, anim::Skeleton& sk) {
  const int n = static_cast<int>(m.nodes.size());
  std::vector<int> parent(n, -1), remap(n, -1);
  for (int i = 0; i < n; ++i)
    for (int c : m.nodes[i].children) {
      if (c < 0 || c >= n || parent[c] >= 0) return bad(path, "node " + std::to_string(i) + " has a bad or shared child");
      parent[c] = i;
    }
  for (int i = 0; i < n; ++i) {
    const auto& node = m.nodes[i];
    if (node.mesh >= 0 && node.children.empty()) continue;
    if (parent[i] >= i) return bad(path, "node " + std::to_string(i) + " comes before its parent (not a Ringside file?)");
    remap[i] = static_cast<int>(sk.size());
    sk.names.push_back(node.name);
    sk.parents.push_back(static_cast<std::int16_t>(parent[i] < 0 ? -1 : remap[parent[i]]));
    Transform t;
    if (node.translation.size() == 3) t.translation = {float(node.translation[0]), float(node.translation[1]), float(node.translation[2])};
    if (node.rotation.size() == 4)
      t.rotation = {float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]), float(node.rotation[3])};
    sk.rest.push_back(t);
    const auto ex = extras_of(node.extras_json_string);
    sk.end_site.push_back(ex.contains("ringside") && ex["ringside"].value("endSite", false));
  }
  if (sk.size() == 0) return bad(path, "has no skeleton nodes");
  if (sk.size() > 512) return bad(path, "has more than 512 skeleton nodes");
  return remap;
}

Status read_clips(const tinygltf::Model& m, const std::string& path, const std::vector<int>& remap, anim::AnimationSet& set) {
  for (const auto& a : m.animations) {
    anim::Clip clip;
    clip.name = a.name;
    const auto ex = extras_of(a.extras_json_string);
    const auto rs = ex.contains("ringside") ? ex["ringside"] : nlohmann::json::object();
    clip.action = rs.value("action", "");
    clip.attributes.assign(anim::attribute_count(), 0.0f);
    if (rs.contains("attributes"))
      for (const auto& [k, v] : rs["attributes"].items())
        if (const int i = anim::attribute_index(k); i >= 0 && v.is_number()) clip.attributes[i] = v.get<float>();
    for (const auto& ch : a.channels) {
      const bool rot = ch.target_path == "rotation";
      if (!rot && ch.target_path != "translation") continue;
      if (ch.target_node < 0 || ch.target_node >= static_cast<int>(remap.size()) || remap[ch.target_node] < 0 ||
          ch.sampler < 0 || ch.sampler >= static_cast<int>(a.samplers.size()))
        return bad(path, "animation '" + a.name + "' has a channel with a bad node or sampler");
      const auto& s = a.samplers[ch.sampler];
      if (!s.interpolation.empty() && s.interpolation != "LINEAR")
        return bad(path, "animation '" + a.name + "': " + s.interpolation + " interpolation is not supported (LINEAR only)");
      std::vector<float> times, values;
      std::string err;
      if (!read_accessor(m, s.input, 1, times, err) || !read_accessor(m, s.output, rot ? 4 : 3, values, err))
        return bad(path, "animation '" + a.name + "': " + err);
      if (times.empty() || values.size() != times.size() * (rot ? 4 : 3))
        return bad(path, "animation '" + a.name + "': a sampler's input and output disagree in length");
      for (size_t i = 1; i < times.size(); ++i)
        if (!(times[i] > times[i - 1])) return bad(path, "animation '" + a.name + "': key times are not increasing");
      anim::Track t;
      t.node = static_cast<std::uint16_t>(remap[ch.target_node]);
      t.rotation = rot;
      t.first_key = static_cast<std::uint32_t>(clip.times.size());
      t.key_count = static_cast<std::uint32_t>(times.size());
      t.first_value = static_cast<std::uint32_t>(clip.values.size());
      clip.times.insert(clip.times.end(), times.begin(), times.end());
      clip.values.insert(clip.values.end(), values.begin(), values.end());
      clip.duration = std::max(clip.duration, times.back());
      clip.tracks.push_back(t);
    }
    if (rs.contains("events"))
      for (const auto& e : rs["events"]) {
        anim::ClipEvent ce;
        const std::string type = e.value("type", "");
        ce.type = type == "impact" ? anim::EventType::Impact : type == "contact" ? anim::EventType::Contact : anim::EventType::Other;
        ce.time = e.value("time", 0.0f);
        ce.node = set.skeleton.find(e.value("joint", ""));
        ce.target = e.value("target", "");
        clip.events.push_back(ce);
      }
    std::sort(clip.events.begin(), clip.events.end(), [](const auto& x, const auto& y) { return x.time < y.time; });
    clip.build_index();
    set.clips.push_back(std::move(clip));
  }
  set.repertoire = anim::Repertoire::from_clips(set.clips);
  return {};
}

Result<anim::AnimationSet> animation_set(const tinygltf::Model& m, const std::string& path, std::vector<int>* remap_out) {
  anim::AnimationSet set;
  auto remap = read_skeleton(m, path, set.skeleton);
  if (!remap) return remap.error();
  if (m.animations.empty()) return bad(path, "has no animations");
  if (auto st = read_clips(m, path, remap.value(), set); !st) return st.error();
  if (remap_out) *remap_out = remap.value();
  return set;
}

Result<MeshLod> read_lod(const tinygltf::Model& m, const std::string& path, int mesh) {
  MeshLod lod;
  for (const auto& prim : m.meshes[mesh].primitives) {
    const auto attr = [&](const char* name) { auto it = prim.attributes.find(name); return it == prim.attributes.end() ? -1 : it->second; };
    std::vector<float> pos, nrm, jnt, wgt, idx;
    std::string err;
    if (attr("POSITION") < 0 || attr("JOINTS_0") < 0 || attr("WEIGHTS_0") < 0 || prim.indices < 0)
      return bad(path, "a mesh primitive lacks POSITION, JOINTS_0, WEIGHTS_0 or indices");
    if (!read_accessor(m, attr("POSITION"), 3, pos, err) || !read_accessor(m, attr("JOINTS_0"), 4, jnt, err) ||
        !read_accessor(m, attr("WEIGHTS_0"), 4, wgt, err) || !read_accessor(m, prim.indices, 1, idx, err) ||
        (attr("NORMAL") >= 0 && !read_accessor(m, attr("NORMAL"), 3, nrm, err)))
      return bad(path, "mesh: " + err);
    const size_t n = pos.size() / 3;
    // tinygltf does not check its Draco decode: the attribute arrays must agree.
    if (jnt.size() != 4 * n || wgt.size() != 4 * n || (!nrm.empty() && nrm.size() != 3 * n) || idx.size() % 3)
      return bad(path, "a mesh primitive's attributes disagree in length (a failed Draco decode?)");
    const auto base = static_cast<std::uint32_t>(lod.vertex_count());
    lod.positions.insert(lod.positions.end(), pos.begin(), pos.end());
    if (nrm.empty()) nrm.assign(3 * n, 0.0f);
    lod.normals.insert(lod.normals.end(), nrm.begin(), nrm.end());
    for (float j : jnt) lod.joints.push_back(static_cast<std::uint16_t>(j));
    lod.weights.insert(lod.weights.end(), wgt.begin(), wgt.end());
    MeshPart part;
    part.material = std::max(prim.material, 0);
    for (float v : idx) {
      if (v >= n) return bad(path, "a mesh index is outside its primitive");
      part.indices.push_back(base + static_cast<std::uint32_t>(v));
    }
    lod.parts.push_back(std::move(part));
  }
  return lod;
}

std::string read_all(const std::string& path, Status& st) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    st = Error::io(path, std::string("cannot read: ") + std::strerror(errno));
    return {};
  }
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

Result<anim::AnimationSet> load_animation_set_memory(std::string_view bytes, const std::string& name) {
  auto m = parse(bytes, name);
  if (!m) return m.error();
  return animation_set(m.value(), name, nullptr);
}

Result<anim::AnimationSet> load_animation_set(const std::string& path) {
  Status st;
  const std::string bytes = read_all(path, st);
  if (!st) return st.error();
  return load_animation_set_memory(bytes, path);
}

Result<BoutAsset> load_bout_memory(std::string_view bytes, const std::string& path) {
  auto parsed = parse(bytes, path);
  if (!parsed) return parsed.error();
  const auto& m = parsed.value();
  const auto root_extras = extras_of(m.extras_json_string);
  if (!root_extras.contains("ringside") || root_extras["ringside"].value("kind", "") != "bout")
    return bad(path, "not a bout asset (no extras.ringside.kind \"bout\"): make one with `ringside pack`");
  BoutAsset out;
  std::vector<int> remap;
  auto set = animation_set(m, path, &remap);
  if (!set) return set.error();
  out.animation = std::move(set.value());
  // The mesh node: the scene's skinned mesh node; its MSFT_lod ids are the coarser levels.
  int node = -1;
  for (size_t i = 0; i < m.nodes.size() && node < 0; ++i)
    if (m.nodes[i].mesh >= 0 && m.nodes[i].skin >= 0) node = static_cast<int>(i);
  if (node < 0) return bad(path, "has no skinned mesh node");
  const auto& gn = m.nodes[node];
  const auto& skin = m.skins[gn.skin];
  std::vector<float> ibm;
  std::string err;
  if (skin.inverseBindMatrices < 0 || !read_accessor(m, skin.inverseBindMatrices, 16, ibm, err) ||
      ibm.size() != skin.joints.size() * 16)
    return bad(path, "the skin's inverse bind matrices cannot be read " + err);
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    const int jn = skin.joints[j];
    if (jn < 0 || jn >= static_cast<int>(remap.size()) || remap[jn] < 0) return bad(path, "a skin joint is not a skeleton node");
    out.mesh.skin_joints.push_back(static_cast<std::uint16_t>(remap[jn]));
    Float4x4 f;
    std::copy(ibm.begin() + j * 16, ibm.begin() + (j + 1) * 16, f.m);
    out.mesh.inverse_bind.push_back(f);
  }
  for (const auto& gm : m.materials) {
    Material mat;
    mat.name = gm.name;
    const auto& bc = gm.pbrMetallicRoughness.baseColorFactor;
    for (size_t k = 0; k < 4 && k < bc.size(); ++k) mat.base_color[k] = static_cast<float>(bc[k]);
    mat.metallic = static_cast<float>(gm.pbrMetallicRoughness.metallicFactor);
    mat.roughness = static_cast<float>(gm.pbrMetallicRoughness.roughnessFactor);
    out.mesh.materials.push_back(mat);
  }
  std::vector<int> lod_meshes{gn.mesh};
  if (auto it = gn.extensions.find("MSFT_lod"); it != gn.extensions.end() && it->second.Has("ids")) {
    const auto& ids = it->second.Get("ids");
    for (size_t k = 0; k < ids.ArrayLen(); ++k) {
      const int id = ids.Get(static_cast<int>(k)).GetNumberAsInt();
      if (id >= 0 && id < static_cast<int>(m.nodes.size()) && m.nodes[id].mesh >= 0) lod_meshes.push_back(m.nodes[id].mesh);
    }
  }
  for (int mesh : lod_meshes) {
    auto lod = read_lod(m, path, mesh);
    if (!lod) return lod.error();
    for (auto j : lod->joints)
      if (j >= out.mesh.skin_joints.size()) return bad(path, "a JOINTS_0 index is outside the skin");
    out.mesh.lods.push_back(std::move(lod.value()));
  }
  return out;
}

Result<BoutAsset> load_bout(const std::string& path) {
  Status st;
  const std::string bytes = read_all(path, st);
  if (!st) return st.error();
  return load_bout_memory(bytes, path);
}

anim::Actor make_actor(const BoutAsset& asset, const anim::ActorOptions& options) {
  anim::Actor a(asset.animation, options);
  for (const auto& m : asset.mesh.materials) a.colours.push_back(m.base_color);
  return a;
}

}  // namespace ringside::assets
