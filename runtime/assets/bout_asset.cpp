#include "ringside/assets/bout_asset.hpp"

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ringside/tinygltf/gltf_accessor.hpp"
#include "ringside/tinygltf/gltf_load.hpp"
#include "ringside/core/file.hpp"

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

// A bout asset is self-contained: read from memory, it may name no external file (gltf_load.hpp).
Result<tinygltf::Model> parse(std::string_view bytes, const std::string& path) {
  return load_gltf(bytes, path, GltfLoadOptions{});
}

nlohmann::json extras_of(const std::string& s) {
  auto j = nlohmann::json::parse(s.empty() ? "{}" : s, nullptr, false);
  return j.is_discarded() || !j.is_object() ? nlohmann::json::object() : j;
}

// Typed reads of extras that never throw: a value of the wrong type reads as absent.
const nlohmann::json* member(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}
std::string str(const nlohmann::json& j, const char* key) {
  const auto* v = member(j, key);
  return v && v->is_string() ? v->get<std::string>() : std::string();
}
double num(const nlohmann::json& j, const char* key, double fallback) {
  const auto* v = member(j, key);
  return v && v->is_number() && std::isfinite(v->get<double>()) ? v->get<double>() : fallback;
}
bool flag(const nlohmann::json& j, const char* key) {
  const auto* v = member(j, key);
  return v && v->is_boolean() && v->get<bool>();
}
const nlohmann::json& ringside_of(const nlohmann::json& extras) {
  static const nlohmann::json empty = nlohmann::json::object();
  const auto* r = member(extras, "ringside");
  return r && r->is_object() ? *r : empty;
}

// Skeleton nodes: every node except mesh-only leaves (with `root` >= 0: those of root's subtree, one
// performer's); file order must put parents first.
Result<std::vector<int>> read_skeleton(const tinygltf::Model& m, const std::string& path, anim::Skeleton& sk, int root = -1) {
  const int n = static_cast<int>(m.nodes.size());
  std::vector<int> parent(n, -1), remap(n, -1);
  for (int i = 0; i < n; ++i)
    for (int c : m.nodes[i].children) {
      if (c < 0 || c >= n || parent[c] >= 0) return bad(path, "node " + std::to_string(i) + " has a bad or shared child");
      parent[c] = i;
    }
  if (root >= n) return bad(path, "a performer's root node " + std::to_string(root) + " is not in the file");
  if (root >= 0 && parent[root] >= 0) return bad(path, "a performer's root node " + std::to_string(root) + " has a parent");
  for (int i = 0; i < n; ++i) {
    const auto& node = m.nodes[i];
    if (node.mesh >= static_cast<int>(m.meshes.size()) || node.skin >= static_cast<int>(m.skins.size()))
      return bad(path, "node " + std::to_string(i) + " names a mesh or skin the file lacks");
    if (node.mesh >= 0 && node.children.empty()) continue;
    if (parent[i] >= i) return bad(path, "node " + std::to_string(i) + " comes before its parent (not a Ringside file?)");
    if (root >= 0 && i != root && (parent[i] < 0 || remap[parent[i]] < 0)) continue;  // not his (parents come first)
    remap[i] = static_cast<int>(sk.size());
    sk.names.push_back(node.name);
    sk.parents.push_back(static_cast<std::int16_t>(parent[i] < 0 ? -1 : remap[parent[i]]));
    Transform t;
    if (node.translation.size() == 3) t.translation = {float(node.translation[0]), float(node.translation[1]), float(node.translation[2])};
    if (node.rotation.size() == 4)
      t.rotation = {float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]), float(node.rotation[3])};
    sk.rest.push_back(t);
    sk.end_site.push_back(flag(ringside_of(extras_of(node.extras_json_string)), "endSite"));
    for (float v : {t.translation.x, t.translation.y, t.translation.z, t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w})
      if (!std::isfinite(v)) return bad(path, "node " + std::to_string(i) + " has a transform that is not finite");
    if (!(anim::dot(t.rotation, t.rotation) > 1e-12f)) return bad(path, "node " + std::to_string(i) + " has a zero rotation");
    t.rotation = anim::normalize(t.rotation);
    sk.rest.back() = t;
  }
  if (sk.size() == 0) return bad(path, "has no skeleton nodes");
  if (sk.size() > 512) return bad(path, "has more than 512 skeleton nodes");
  return remap;
}

// The animations `which` (all when null) as the set's clips; a name starting with `prefix` loses it.
Status read_clips(const tinygltf::Model& m, const std::string& path, const std::vector<int>& remap, anim::AnimationSet& set,
                  const std::vector<int>* which = nullptr, const std::string& prefix = {}) {
  std::vector<int> all;
  if (!which) {
    for (size_t k = 0; k < m.animations.size(); ++k) all.push_back(static_cast<int>(k));
    which = &all;
  }
  for (int index : *which) {
    if (index < 0 || index >= static_cast<int>(m.animations.size()))
      return bad(path, "a performer names animation " + std::to_string(index) + ", which the file lacks");
    const auto& a = m.animations[index];
    anim::Clip clip;
    clip.name = !prefix.empty() && a.name.rfind(prefix, 0) == 0 ? a.name.substr(prefix.size()) : a.name;
    const auto ex = extras_of(a.extras_json_string);
    const auto& rs = ringside_of(ex);
    clip.action = str(rs, "action");
    clip.hand = str(rs, "hand");
    clip.attributes.assign(anim::attribute_count(), 0.0f);
    if (const auto* attrs = member(rs, "attributes"); attrs && attrs->is_object())
      for (const auto& [k, v] : attrs->items())
        if (const int i = anim::attribute_index(k); i >= 0 && v.is_number() && std::isfinite(v.get<double>()))
          clip.attributes[i] = v.get<float>();
    for (const auto& ch : a.channels) {
      const bool rot = ch.target_path == "rotation";
      if (!rot && ch.target_path != "translation") continue;
      if (ch.target_node < 0 || ch.target_node >= static_cast<int>(remap.size()) || remap[ch.target_node] < 0 ||
          ch.sampler < 0 || ch.sampler >= static_cast<int>(a.samplers.size()))
        return bad(path, "animation '" + a.name + "' has a channel with a bad node or sampler");
      const auto& s = a.samplers[ch.sampler];
      const bool cubic = s.interpolation == "CUBICSPLINE";  // per key: in-tangent, value, out-tangent
      if (!s.interpolation.empty() && s.interpolation != "LINEAR" && !cubic)
        return bad(path, "animation '" + a.name + "': " + s.interpolation + " interpolation is not supported (LINEAR or CUBICSPLINE)");
      std::vector<float> times, values;
      std::string err;
      if (!read_accessor(m, s.input, 1, times, err) || !read_accessor(m, s.output, rot ? 4 : 3, values, err))
        return bad(path, "animation '" + a.name + "': " + err);
      if (times.empty() || values.size() != times.size() * (rot ? 4 : 3) * (cubic ? 3 : 1))
        return bad(path, "animation '" + a.name + "': a sampler's input and output disagree in length");
      for (size_t i = 1; i < times.size(); ++i)
        if (!(times[i] > times[i - 1])) return bad(path, "animation '" + a.name + "': key times are not increasing");
      if (!(times.front() >= 0) || !std::isfinite(times.back()) || times.back() > 3600)
        return bad(path, "animation '" + a.name + "': key times must lie in [0, 3600] s");
      for (float v : values)
        if (!std::isfinite(v)) return bad(path, "animation '" + a.name + "': a key value is not finite");
      if (clip.tracks.size() >= 4096) return bad(path, "animation '" + a.name + "' has more than 4096 tracks");
      anim::Track t;
      t.node = static_cast<std::uint16_t>(remap[ch.target_node]);
      t.rotation = rot;
      t.cubic = cubic;
      t.first_key = static_cast<std::uint32_t>(clip.times.size());
      t.key_count = static_cast<std::uint32_t>(times.size());
      t.first_value = static_cast<std::uint32_t>(clip.values.size());
      clip.times.insert(clip.times.end(), times.begin(), times.end());
      clip.values.insert(clip.values.end(), values.begin(), values.end());
      clip.duration = std::max(clip.duration, times.back());
      clip.tracks.push_back(t);
    }
    if (const auto* events = member(rs, "events"); events && events->is_array())
      for (const auto& e : *events) {
        anim::ClipEvent ce;
        const std::string type = str(e, "type");
        ce.type = type == "impact" ? anim::EventType::Impact : type == "contact" ? anim::EventType::Contact : anim::EventType::Other;
        ce.time = static_cast<float>(num(e, "time", 0.0));
        ce.duration = static_cast<float>(num(e, "duration", 0.0));
        if (!(ce.duration >= 0 && ce.duration < 1e6f))
          return bad(path, "animation '" + a.name + "' has an event whose duration is negative or not finite");
        ce.node = set.skeleton.find(str(e, "joint"));
        const std::string target = str(e, "target");
        ce.target = target == "head" ? anim::HitTarget::Head : target == "body" ? anim::HitTarget::Body : anim::HitTarget::None;
        if (clip.events.size() >= 256) return bad(path, "animation '" + a.name + "' has more than 256 events");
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
  // The node that carries root motion: named by the file (bout assets), else the first root.
  set.root = -1;
  const std::string motion_root = str(ringside_of(extras_of(m.extras_json_string)), "motionRoot");
  if (!motion_root.empty()) {
    set.root = set.skeleton.find(motion_root);
    if (set.root < 0) return bad(path, "extras.ringside.motionRoot names '" + motion_root + "', which is not a skeleton node");
  } else {
    for (size_t i = 0; i < set.skeleton.size() && set.root < 0; ++i)
      if (set.skeleton.parents[i] < 0) set.root = static_cast<int>(i);
  }
  if (m.animations.empty()) return bad(path, "has no animations");
  if (auto st = read_clips(m, path, remap.value(), set); !st) return st.error();
  if (remap_out) *remap_out = remap.value();
  return set;
}

Result<MeshLod> read_lod(const tinygltf::Model& m, const std::string& path, int mesh) {
  MeshLod lod;
  if (mesh < 0 || mesh >= static_cast<int>(m.meshes.size())) return bad(path, "mesh " + std::to_string(mesh) + " is not in the file");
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
    for (float j : jnt) {
      if (!(j >= 0 && j < 65536)) return bad(path, "a JOINTS_0 value is not a joint index");
      lod.joints.push_back(static_cast<std::uint16_t>(j));
    }
    for (const auto* a : {&pos, &nrm, &wgt})
      for (float v : *a)
        if (!std::isfinite(v)) return bad(path, "a mesh attribute value is not finite");
    lod.weights.insert(lod.weights.end(), wgt.begin(), wgt.end());
    MeshPart part;
    if (prim.material >= static_cast<int>(m.materials.size()))
      return bad(path, "a mesh primitive names material " + std::to_string(prim.material) + ", which the file lacks");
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
  auto bytes = read_input_file(path);
  if (!bytes) {
    st = bytes.error();
    return {};
  }
  return std::move(bytes).value();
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

namespace {

Result<anim::Float3> vec3(const nlohmann::json& j, const char* key, const std::string& path) {
  const auto* v = member(j, key);
  if (!v || !v->is_array() || v->size() != 3) return bad(path, std::string("extras.ringside.body: '") + key + "' is not 3 numbers");
  float f[3];
  for (int k = 0; k < 3; ++k) {
    if (!(*v)[k].is_number() || !std::isfinite((*v)[k].get<double>()))
      return bad(path, std::string("extras.ringside.body: '") + key + "' is not 3 finite numbers");
    f[k] = (*v)[k].get<float>();
  }
  return anim::Float3{f[0], f[1], f[2]};
}

// extras.ringside.body: parts and hit volumes by node name, the left/right pairs (ringside pack).
Status read_body(const nlohmann::json& rs, const std::string& path, anim::AnimationSet& set) {
  const auto* body = member(rs, "body");
  if (!body || !body->is_object()) return bad(path, "a performer has no body (body parts, hit volumes, mirror map): repack it");
  const auto node_of = [&](const std::string& name, const char* what) -> Result<int> {
    const int n = set.skeleton.find(name);
    if (n < 0) return bad(path, std::string("extras.ringside.body: ") + what + " names '" + name + "', which is not a skeleton node");
    return n;
  };
  const auto* parts = member(*body, "parts");
  for (int p = 0; p < anim::kBodyPartCount; ++p) {
    const std::string key(anim::kBodyPartNames[p]);
    const std::string name = parts ? str(*parts, key.c_str()) : std::string();
    if (name.empty()) return bad(path, "extras.ringside.body.parts lacks '" + key + "'");
    auto n = node_of(name, key.c_str());
    if (!n) return n.error();
    set.body.nodes[p] = n.value();
  }
  set.body.mirror.resize(set.skeleton.size());
  for (size_t i = 0; i < set.body.mirror.size(); ++i) set.body.mirror[i] = static_cast<std::int16_t>(i);
  if (const auto* pairs = member(*body, "mirror"); pairs && pairs->is_array()) {
    for (const auto& pr : *pairs) {
      if (!pr.is_array() || pr.size() != 2 || !pr[0].is_string() || !pr[1].is_string())
        return bad(path, "extras.ringside.body.mirror: each entry is a pair of node names");
      auto l = node_of(pr[0].get<std::string>(), "mirror"), r = node_of(pr[1].get<std::string>(), "mirror");
      if (!l) return l.error();
      if (!r) return r.error();
      if (set.body.mirror[l.value()] != l.value() || set.body.mirror[r.value()] != r.value() || l.value() == r.value())
        return bad(path, "extras.ringside.body.mirror: node '" + pr[0].get<std::string>() + "' or '" + pr[1].get<std::string>() + "' is paired twice");
      set.body.mirror[l.value()] = static_cast<std::int16_t>(r.value());
      set.body.mirror[r.value()] = static_cast<std::int16_t>(l.value());
    }
  } else {
    return bad(path, "extras.ringside.body has no 'mirror' pairs");
  }
  if (const auto* vols = member(*body, "hitVolumes"); vols && vols->is_array()) {
    for (const auto& v : *vols) {
      anim::HitVolume h;
      const std::string part = str(v, "part");
      int p = 0;
      while (p < anim::kBodyPartCount && anim::kBodyPartNames[p] != part) ++p;
      if (p == anim::kBodyPartCount) return bad(path, "extras.ringside.body.hitVolumes: unknown part '" + part + "'");
      h.part = static_cast<anim::BodyPart>(p);
      auto n = node_of(str(v, "node"), "a hit volume");
      if (!n) return n.error();
      h.node = n.value();
      auto a = vec3(v, "a", path), b = vec3(v, "b", path);
      if (!a) return a.error();
      if (!b) return b.error();
      h.a = a.value(), h.b = b.value();
      h.radius = static_cast<float>(num(v, "radius", -1));
      if (!(h.radius > 0 && h.radius < 2)) return bad(path, "extras.ringside.body.hitVolumes: a radius must be in (0, 2) m");
      set.body.volumes.push_back(h);
    }
  }
  if (set.body.volumes.empty()) return bad(path, "extras.ringside.body has no hit volumes");
  return {};
}

}  // namespace

namespace {

int integer(const nlohmann::json& j, const char* key) {
  const auto* v = member(j, key);
  return v && v->is_number_integer() ? static_cast<int>(std::clamp<std::int64_t>(v->get<std::int64_t>(), -1, 1 << 30)) : -1;
}

// One performer's skinned mesh: the node `node` (his, with a skin on his skeleton; its MSFT_lod ids
// are the coarser levels), the materials his primitives use, in file order.
Result<std::shared_ptr<SkinnedMesh>> read_mesh(const tinygltf::Model& m, const std::string& path, int node, const std::vector<int>& remap) {
  auto mesh = std::make_shared<SkinnedMesh>();
  if (node < 0 || node >= static_cast<int>(m.nodes.size()) || m.nodes[node].mesh < 0 || m.nodes[node].skin < 0)
    return bad(path, "has no skinned mesh node" + (node >= 0 ? " " + std::to_string(node) : std::string()));
  const auto& gn = m.nodes[node];
  const auto& skin = m.skins[gn.skin];  // node.skin was range-checked with the skeleton
  std::vector<float> ibm;
  std::string err;
  if (skin.inverseBindMatrices < 0 || !read_accessor(m, skin.inverseBindMatrices, 16, ibm, err) ||
      ibm.size() != skin.joints.size() * 16)
    return bad(path, "the skin's inverse bind matrices cannot be read " + err);
  for (float v : ibm)
    if (!std::isfinite(v)) return bad(path, "the skin's inverse bind matrices are not finite");
  for (size_t j = 0; j < skin.joints.size(); ++j) {
    const int jn = skin.joints[j];
    if (jn < 0 || jn >= static_cast<int>(remap.size()) || remap[jn] < 0) return bad(path, "a skin joint is not a skeleton node");
    mesh->skin_joints.push_back(static_cast<std::uint16_t>(remap[jn]));
    Float4x4 f;
    std::copy(ibm.begin() + j * 16, ibm.begin() + (j + 1) * 16, f.m);
    mesh->inverse_bind.push_back(f);
  }
  std::vector<int> lod_meshes{gn.mesh};
  if (auto it = gn.extensions.find("MSFT_lod"); it != gn.extensions.end() && it->second.Has("ids")) {
    const auto& ids = it->second.Get("ids");
    if (!ids.IsArray() || ids.ArrayLen() > 8) return bad(path, "the mesh node's MSFT_lod ids are not a list of at most 8 nodes");
    for (size_t k = 0; k < ids.ArrayLen(); ++k) {
      const auto& v = ids.Get(static_cast<int>(k));
      const int id = v.IsNumber() || v.IsInt() ? v.GetNumberAsInt() : -1;
      if (id < 0 || id >= static_cast<int>(m.nodes.size()) || m.nodes[id].mesh < 0)
        return bad(path, "MSFT_lod names node " + std::to_string(id) + ", which is not a mesh node of the file");
      lod_meshes.push_back(m.nodes[id].mesh);
    }
  }
  for (int lm : lod_meshes) {
    auto lod = read_lod(m, path, lm);
    if (!lod) return lod.error();
    for (auto j : lod->joints)
      if (j >= mesh->skin_joints.size()) return bad(path, "a JOINTS_0 index is outside the skin");
    mesh->lods.push_back(std::move(lod.value()));
  }
  // The materials his parts use, renumbered in file order.
  std::vector<int> local(m.materials.size(), -1);
  for (const auto& lod : mesh->lods)
    for (const auto& part : lod.parts)
      if (part.material < static_cast<int>(local.size())) local[part.material] = 0;
  for (size_t k = 0; k < m.materials.size(); ++k) {
    if (local[k] < 0 && !m.materials.empty()) continue;
    local[k] = static_cast<int>(mesh->materials.size());
    const auto& gm = m.materials[k];
    Material mat;
    mat.name = gm.name;
    const auto& bc = gm.pbrMetallicRoughness.baseColorFactor;
    for (size_t c = 0; c < 4 && c < bc.size(); ++c) mat.base_color[c] = std::clamp(static_cast<float>(bc[c]), 0.0f, 1.0f);
    mat.metallic = std::clamp(static_cast<float>(gm.pbrMetallicRoughness.metallicFactor), 0.0f, 1.0f);
    mat.roughness = std::clamp(static_cast<float>(gm.pbrMetallicRoughness.roughnessFactor), 0.0f, 1.0f);
    mesh->materials.push_back(mat);
  }
  for (auto& lod : mesh->lods)
    for (auto& part : lod.parts) part.material = part.material < static_cast<int>(local.size()) ? std::max(local[part.material], 0) : 0;
  return mesh;
}

// One entry of extras.ringside.performers: his skeleton (the subtree of his root), motion root,
// clips (prefix "<id>/" dropped from their names), body and mesh.
Result<Performer> read_performer(const tinygltf::Model& m, const std::string& path, const nlohmann::json& entry, size_t count) {
  Performer out;
  out.id = str(entry, "id");
  if (out.id.empty()) return bad(path, "an entry of extras.ringside.performers has no id");
  const std::string where = "performer '" + out.id + "': ";
  anim::AnimationSet set;
  // With several performers, each must say where his nodes start (-1 would take everyone's).
  const int root = integer(entry, "root");
  if (count > 1 && root < 0) return bad(path, where + "has no root node (extras.ringside.performers[].root)");
  auto remap = read_skeleton(m, path, set.skeleton, root);
  if (!remap) return remap.error();
  const std::string motion_root = str(entry, "motionRoot");
  set.root = set.skeleton.find(motion_root);
  if (set.root < 0) return bad(path, where + "motionRoot names '" + motion_root + "', which is not one of his nodes");
  std::vector<int> clips;
  if (const auto* c = member(entry, "clips"); c && c->is_array())
    for (const auto& v : *c) clips.push_back(v.is_number_integer() ? static_cast<int>(std::clamp<std::int64_t>(v.get<std::int64_t>(), -1, 1 << 30)) : -1);
  if (clips.empty()) return bad(path, where + "has no clips");
  if (auto st = read_clips(m, path, remap.value(), set, &clips, count > 1 ? out.id + "/" : std::string()); !st) return st.error();
  if (auto st = read_body(entry, path, set); !st) return st.error();
  auto mesh = read_mesh(m, path, integer(entry, "mesh"), remap.value());
  if (!mesh) return mesh.error();
  out.animation = std::make_shared<const anim::AnimationSet>(std::move(set));
  out.mesh = std::move(mesh).value();
  return out;
}

}  // namespace

Result<BoutAsset> load_bout_memory(std::string_view bytes, const std::string& path) {
  auto parsed = parse(bytes, path);
  if (!parsed) return parsed.error();
  const auto& m = parsed.value();
  const auto root_extras = extras_of(m.extras_json_string);
  const auto& rs = ringside_of(root_extras);
  if (str(rs, "kind") != "bout")
    return bad(path, "not a bout asset (no extras.ringside.kind \"bout\"): make one with `ringside pack`");
  const int version = static_cast<int>(num(rs, "formatVersion", 0));
  if (version != kBoutFormatVersion)
    return bad(path, "bout asset format version " + std::to_string(version) + " is not the one this runtime reads (" +
                         std::to_string(kBoutFormatVersion) + "): repack it with `ringside pack`");
  BoutAsset out;
  out.format_version = version;
  const auto* list = member(rs, "performers");
  if (!list || !list->is_array() || list->empty()) return bad(path, "has no extras.ringside.performers: repack it with `ringside pack`");
  if (list->size() > 16) return bad(path, "has more than 16 performers");
  for (const auto& entry : *list) {
    auto p = read_performer(m, path, entry, list->size());
    if (!p) return p.error();
    if (out.find(p->id)) return bad(path, "performer '" + p->id + "' is listed twice");
    out.performers.push_back(std::move(p).value());
  }
  return out;
}

const Performer* BoutAsset::find(std::string_view id) const {
  for (const auto& p : performers)
    if (p.id == id) return &p;
  return nullptr;
}

Result<const Performer*> BoutAsset::performer(std::string_view id) const {
  if (performers.empty()) return Error::usage("the bout asset has no performers");
  if (id.empty()) return &performers.front();
  if (const auto* p = find(id)) return p;
  std::string ids;
  for (const auto& p : performers) ids += (ids.empty() ? "" : ", ") + p.id;
  return Error::input("", 0, 0, "the bout asset has no performer '" + std::string(id) + "' (it has " + ids + ")");
}

Result<BoutAsset> load_bout(const std::string& path) {
  Status st;
  const std::string bytes = read_all(path, st);
  if (!st) return st.error();
  return load_bout_memory(bytes, path);
}

ActorLook default_look(const Performer& performer) {
  ActorLook look;
  for (const auto& m : performer.mesh->materials) look.colours.push_back(m.base_color);
  return look;
}

Result<anim::Actor> make_actor(const Performer& performer, const anim::ActorOptions& options) {
  return anim::Actor::create(performer.animation, options);
}

}  // namespace ringside::assets
