#include "ringside/mocap/take_gltf.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include <tiny_gltf.h>

#include "ringside/tinygltf/gltf_accessor.hpp"
#include "ringside/tinygltf/gltf_load.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/infra/glb_builder.hpp"
#include "ringside/mesh/meshopt.hpp"

namespace ringside::pipeline {

using assets::read_accessor;

namespace {

// Writes a take's nodes and animations into a document. Pooled: accessors of one component type
// share one bufferView (at their byteOffset), which keeps the JSON of many-clip files small. Pool
// 0 float, 1 int16, 2 int8.
struct TakeWriter {
  GlbBuilder& b;
  nlohmann::json& doc;
  bool pool;
  std::vector<std::uint8_t> pools[3];
  std::vector<std::pair<int, int>> pooled;            // (accessor, pool)
  std::map<std::vector<float>, int> time_accessors;   // shared key-time arrays

  TakeWriter(GlbBuilder& builder, bool pooled_views) : b(builder), doc(builder.doc()), pool(pooled_views) {}

  int pooled_accessor(int which, const void* data, size_t bytes, size_t count, int ctype, const char* type, bool normalized,
                      const std::vector<double>* lo, const std::vector<double>* hi) {
    auto& p = pools[which];
    const size_t offset = p.size();
    p.insert(p.end(), static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + bytes);
    const int acc = b.add_accessor(0, count, ctype, type, normalized, lo, hi);
    doc["accessors"][acc]["byteOffset"] = offset;
    pooled.emplace_back(acc, which);
    return acc;
  }

  int float_accessor(const std::vector<float>& v, const char* type, bool min_max) {
    if (!pool) return b.add_float_accessor(v, type, min_max);
    const int nc = component_count(type);
    std::vector<double> lo(nc, 1e300), hi(nc, -1e300);
    for (size_t i = 0; i < v.size(); ++i) lo[i % nc] = std::min(lo[i % nc], double(v[i])), hi[i % nc] = std::max(hi[i % nc], double(v[i]));
    return pooled_accessor(0, v.data(), v.size() * 4, v.size() / nc, 5126, type, false, min_max ? &lo : nullptr, min_max ? &hi : nullptr);
  }

  // A rotation track stored as normalized int16 or int8.
  int normalized_rotation_accessor(const Track& t) {
    const bool wide = t.storage == Storage::Norm16;
    const double scale = wide ? 32767.0 : 127.0;
    std::vector<std::uint8_t> bytes(t.values.size() * (wide ? 2 : 1));
    for (size_t i = 0; i < t.values.size(); ++i) {
      const long q = std::lround(std::clamp(t.values[i], -1.0f, 1.0f) * scale);
      if (wide) {
        const auto s = static_cast<std::int16_t>(q);
        std::memcpy(bytes.data() + 2 * i, &s, 2);
      } else {
        bytes[i] = static_cast<std::uint8_t>(static_cast<std::int8_t>(q));
      }
    }
    return pool ? pooled_accessor(wide ? 1 : 2, bytes.data(), bytes.size(), t.key_count(), wide ? 5122 : 5120, "VEC4", true, nullptr, nullptr)
                : b.add_accessor(b.add_buffer_view_copy(std::move(bytes)), t.key_count(), wide ? 5122 : 5120, "VEC4", true);
  }

  // A CUBICSPLINE track's output as glTF lays it out: in-tangent, value, out-tangent per key.
  static std::vector<float> cubic_output(const Track& t) {
    const size_t c = static_cast<size_t>(components(t.path));
    std::vector<float> v;
    v.reserve(3 * t.values.size());
    for (size_t k = 0; k < t.key_count(); ++k)
      for (const auto* part : {&t.in_tangents, &t.values, &t.out_tangents}) v.insert(v.end(), part->begin() + k * c, part->begin() + (k + 1) * c);
    return v;
  }

  // The output accessor of a CUBICSPLINE track: built here, so copied into the pool or a view the
  // builder owns (float_accessor outside a pool only references its data).
  int cubic_accessor(const Track& t, const char* type) {
    const std::vector<float> v = cubic_output(t);
    if (t.storage == Storage::Norm16 && t.path == TrackPath::Rotation) {  // values and tangents as normalized int16
      Track all = t;
      all.values = v;
      all.times.resize(v.size() / 4);
      return normalized_rotation_accessor(all);
    }
    if (pool) return float_accessor(v, type, false);
    std::vector<std::uint8_t> bytes(v.size() * 4);
    std::memcpy(bytes.data(), v.data(), bytes.size());
    return b.add_accessor(b.add_buffer_view_copy(std::move(bytes)), v.size() / component_count(type), 5126, type, false);
  }

  void write_nodes(const Take& take) {
    nlohmann::json nodes = nlohmann::json::array();
    std::vector<int> roots;
    const auto children = take.child_lists(&roots);
    for (size_t i = 0; i < take.nodes.size(); ++i) {
      const auto& n = take.nodes[i];
      nlohmann::json j = {{"name", n.name}};
      if (n.translation != Vec3{0, 0, 0}) j["translation"] = n.translation;
      if (n.rotation != Quat{0, 0, 0, 1}) j["rotation"] = n.rotation;
      if (!children[i].empty()) j["children"] = children[i];
      if (n.end_site) j["extras"] = {{"ringside", {{"endSite", true}}}};
      nodes.push_back(std::move(j));
    }
    doc["nodes"] = std::move(nodes);
    doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
  }

  nlohmann::json animation_json(const Animation& a) {
    nlohmann::json samplers = nlohmann::json::array(), channels = nlohmann::json::array();
    for (const auto& t : a.tracks) {
      auto it = time_accessors.find(t.times);
      int input;
      if (it != time_accessors.end()) {
        input = it->second;
      } else {
        input = float_accessor(t.times, "SCALAR", true);
        time_accessors.emplace(t.times, input);
      }
      const char* type = t.path == TrackPath::Rotation ? "VEC4" : "VEC3";
      const int output = t.cubic() ? cubic_accessor(t, type)
                         : t.storage != Storage::Float32 && t.path == TrackPath::Rotation
                             ? normalized_rotation_accessor(t)
                             : float_accessor(t.values, type, false);
      channels.push_back({{"sampler", samplers.size()}, {"target", {{"node", t.node}, {"path", to_string(t.path)}}}});
      samplers.push_back({{"input", input}, {"output", output}, {"interpolation", t.cubic() ? "CUBICSPLINE" : "LINEAR"}});
    }
    nlohmann::json j = {{"name", a.name}, {"samplers", samplers}, {"channels", channels}};
    if (!a.extras.empty()) j["extras"] = a.extras;
    return j;
  }

  void write_extras(const Take& take) {
    if (!take.extras.empty()) doc["extras"] = take.extras;
    if (take.root() >= 0 && doc.contains("extras") && doc["extras"].contains("ringside") &&
        doc["extras"]["ringside"].is_object()) {
      // A take's motionRoot is {joint, evidence}; a bout's is the name (bout format 2).
      auto& m = doc["extras"]["ringside"]["motionRoot"];
      if (m.is_string()) m = take.nodes[take.root()].name;
      else {
        if (!m.is_object()) m = nlohmann::json::object();
        m["joint"] = take.nodes[take.root()].name;
      }
    }
  }

  // The pools' bufferViews, and each pooled accessor pointed at its pool's.
  void finish_pools() {
    int view_of[3] = {-1, -1, -1};
    for (int k = 0; k < 3; ++k)
      if (!pools[k].empty()) view_of[k] = b.add_buffer_view_copy(std::move(pools[k]));
    for (const auto& [acc, which] : pooled) doc["accessors"][acc]["bufferView"] = view_of[which];
  }
};

}  // namespace

void add_take(GlbBuilder& b, const Take& take, bool pool) {
  TakeWriter w(b, pool);
  w.write_nodes(take);
  nlohmann::json anims = nlohmann::json::array();
  for (const auto& a : take.animations) anims.push_back(w.animation_json(a));
  if (!anims.empty()) w.doc["animations"] = std::move(anims);
  w.write_extras(take);
  w.finish_pools();
}

std::vector<std::uint8_t> write_take_glb(const Take& take) {
  GlbBuilder b;
  add_take(b, take);
  return b.finish();
}

Status check_finite(const Take& take, const std::string& path_for_messages) {
  const auto bad = [&](const std::string& what) {
    return Error::input(path_for_messages, 0, 0, what + " is not a finite number; nothing written");
  };
  const auto node_name = [&](int i) {
    return i >= 0 && i < static_cast<int>(take.nodes.size()) ? "'" + printable(take.nodes[static_cast<size_t>(i)].name) + "'"
                                                             : "#" + std::to_string(i);
  };
  for (size_t i = 0; i < take.nodes.size(); ++i) {
    const auto& n = take.nodes[i];
    for (float v : n.translation)
      if (!std::isfinite(v)) return bad("node " + node_name(static_cast<int>(i)) + ": its rest translation");
    for (float v : n.rotation)
      if (!std::isfinite(v)) return bad("node " + node_name(static_cast<int>(i)) + ": its rest rotation");
  }
  for (const auto& a : take.animations)
    for (const auto& t : a.tracks) {
      const std::string channel = "animation '" + printable(a.name) + "', node " + node_name(t.node) + " " + to_string(t.path);
      for (size_t k = 0; k < t.times.size(); ++k)
        if (!std::isfinite(t.times[k])) return bad(channel + ": key " + std::to_string(k) + "'s time");
      const size_t c = static_cast<size_t>(components(t.path));
      for (size_t k = 0; k < t.values.size(); ++k)
        if (!std::isfinite(t.values[k])) return bad(channel + ": key " + std::to_string(k / c) + "'s value");
      if (t.cubic() && (t.in_tangents.size() != t.values.size() || t.out_tangents.size() != t.values.size()))
        return Error::input(path_for_messages, 0, 0, channel + ": a CUBICSPLINE track's tangents do not match its keys; nothing written");
      for (const auto* tangents : {&t.in_tangents, &t.out_tangents})
        for (size_t k = 0; k < tangents->size(); ++k)
          if (!std::isfinite((*tangents)[k])) return bad(channel + ": key " + std::to_string(k / c) + "'s tangent");
    }
  return {};
}

Status write_take_glb(const Take& take, const std::string& path) {
  if (auto st = check_finite(take, path); !st) return st;
  GlbBuilder b;
  add_take(b, take);
  return b.write(path);
}

Status write_take_glb(const Take& take, const std::string& path, const WriteOptions& options) {
  if (!options.meshopt) return write_take_glb(take, path);
  if (auto st = check_finite(take, path); !st) return st;
  const auto plain = write_take_glb(take);
  auto packed = encode_meshopt({reinterpret_cast<const char*>(plain.data()), plain.size()}, path);
  if (!packed) return packed.error();
  return write_file_atomic(path, packed.value());
}

namespace {

nlohmann::json parse_extras(const std::string& s) {
  if (s.empty()) return nlohmann::json::object();
  auto j = nlohmann::json::parse(s, nullptr, false);
  return j.is_discarded() ? nlohmann::json::object() : j;
}

// The types of the Ringside extras the pipeline reads (docs/pack.md): checked once here, so that no
// reader further on meets a string where it expects a number ("frameRate": "fast") or a non-finite
// number. Unknown keys are left alone (other tools may add their own).
enum class Kind { Number, String, Bool, Object, Array, NameOrObject };
struct Expect {
  const char* key;
  Kind kind;
  const Expect* members = nullptr;  // for objects, and for the objects of an array
};
constexpr Expect kEvent[] = {{"type", Kind::String}, {"time", Kind::Number}, {"duration", Kind::Number},
                             {"joint", Kind::String}, {"target", Kind::String}, {nullptr, Kind::Number}};
constexpr Expect kContact[] = {{"joint", Kind::String}, {"foot", Kind::String}, {"start", Kind::Number},
                               {"end", Kind::Number}, {nullptr, Kind::Number}};
constexpr Expect kTrim[] = {{"sourceStart", Kind::Number}, {"sourceEnd", Kind::Number}, {nullptr, Kind::Number}};
constexpr Expect kClean[] = {{"contacts", Kind::Array, kContact}, {"trim", Kind::Object, kTrim}, {nullptr, Kind::Number}};
constexpr Expect kRootMotion[] = {{"duration", Kind::Number}, {"dx", Kind::Number}, {"dz", Kind::Number},
                                  {"turnDegrees", Kind::Number}, {nullptr, Kind::Number}};
constexpr Expect kSource[] = {{"sha256", Kind::String}, {"path", Kind::String}, {nullptr, Kind::Number}};
constexpr Expect kMotionRoot[] = {{"joint", Kind::String}, {"evidence", Kind::String}, {nullptr, Kind::Number}};
constexpr Expect kRingside[] = {{"frameRate", Kind::Number},        {"formatVersion", Kind::Number},
                                {"motionRoot", Kind::NameOrObject, kMotionRoot},
                                {"source", Kind::Object, kSource},  {"clean", Kind::Object, kClean},
                                {"kind", Kind::String},             {"action", Kind::String},
                                {"events", Kind::Array, kEvent},    {"rootMotion", Kind::Object, kRootMotion},
                                {"endSite", Kind::Bool},            {nullptr, Kind::Number}};

Status check_extras(const nlohmann::json& j, const Expect* expect, const std::string& where, const std::string& path) {
  if (!j.is_object()) return Error::input(path, 0, 0, where + " must be an object");
  for (const Expect* e = expect; e->key; ++e) {
    auto it = j.find(e->key);
    if (it == j.end()) continue;
    const std::string at = where + "." + e->key;
    const auto& v = *it;
    bool ok = false;
    switch (e->kind) {
      case Kind::Number: ok = v.is_number() && std::isfinite(v.get<double>()); break;
      case Kind::String: ok = v.is_string(); break;
      case Kind::Bool: ok = v.is_boolean(); break;
      case Kind::Object: ok = v.is_object(); break;
      case Kind::Array: ok = v.is_array(); break;
      case Kind::NameOrObject: ok = v.is_string() || v.is_object(); break;
    }
    static const char* names[] = {"a finite number", "a string", "true or false", "an object", "an array",
                                  "a name or an object"};
    if (!ok) return Error::input(path, 0, 0, at + " must be " + names[static_cast<int>(e->kind)] + ", not " + v.type_name());
    if (e->members && v.is_object())
      if (auto st = check_extras(v, e->members, at, path); !st) return st;
    if (e->members && v.is_array())
      for (size_t i = 0; i < v.size(); ++i)
        if (auto st = check_extras(v[i], e->members, at + "[" + std::to_string(i) + "]", path); !st) return st;
  }
  return {};
}

Status check_ringside(const nlohmann::json& extras, const std::string& where, const std::string& path) {
  if (!extras.is_object() || !extras.contains("ringside")) return {};
  return check_extras(extras["ringside"], kRingside, where + ".extras.ringside", path);
}

// The skeleton's node order: parents before children (the file's order when it already is), mesh
// leaves left out. `remap` gives each file node's index in the take (-1 when left out).
struct NodeOrder {
  std::vector<int> parent, order, remap;
};

Result<NodeOrder> node_order(const tinygltf::Model& m, const std::string& path) {
  const int n = static_cast<int>(m.nodes.size());
  NodeOrder o{std::vector<int>(n, -1), {}, std::vector<int>(n, -1)};
  auto& parent = o.parent;
  auto& order = o.order;
  for (int i = 0; i < n; ++i)
    for (int c : m.nodes[i].children) {
      if (c < 0 || c >= n || parent[c] >= 0 || c == i)
        return Error::input(path, 0, 0, "node " + std::to_string(i) + " has an invalid or shared child " + std::to_string(c));
      parent[c] = i;
    }
  bool parents_first = true;
  for (int i = 0; i < n; ++i) parents_first = parents_first && parent[i] < i;
  if (parents_first) {  // keep the file's order (Ringside writes parents first)
    for (int i = 0; i < n; ++i) order.push_back(i);
  } else {  // a depth-first order from the roots
    for (int r = 0; r < n; ++r) {
      if (parent[r] >= 0) continue;
      std::vector<int> stack{r};
      while (!stack.empty()) {
        int i = stack.back();
        stack.pop_back();
        order.push_back(i);
        const auto& ch = m.nodes[i].children;
        for (auto it = ch.rbegin(); it != ch.rend(); ++it) stack.push_back(*it);
      }
    }
  }
  if (static_cast<int>(order.size()) != n) return Error::input(path, 0, 0, "the node hierarchy has a cycle");
  // Nodes that only place a mesh (a leaf with a mesh, like a bout asset's skinned boxer and its
  // levels of detail) are not part of the skeleton.
  std::vector<int> kept;
  for (int i : order)
    if (!(m.nodes[i].mesh >= 0 && m.nodes[i].children.empty())) kept.push_back(i);
  order = kept;
  for (size_t k = 0; k < order.size(); ++k) o.remap[order[k]] = static_cast<int>(k);
  return o;
}

Status add_nodes(const tinygltf::Model& m, const NodeOrder& o, const std::string& path, Take& take) {
  for (int i : o.order) {
    const auto& src = m.nodes[i];
    Node node;
    node.name = src.name.empty() ? "node" + std::to_string(i) : src.name;
    node.parent = o.parent[i] < 0 ? -1 : o.remap[o.parent[i]];
    if (src.translation.size() == 3)
      node.translation = {static_cast<float>(src.translation[0]), static_cast<float>(src.translation[1]),
                          static_cast<float>(src.translation[2])};
    if (src.rotation.size() == 4)
      node.rotation = {static_cast<float>(src.rotation[0]), static_cast<float>(src.rotation[1]),
                       static_cast<float>(src.rotation[2]), static_cast<float>(src.rotation[3])};
    auto extras = parse_extras(src.extras_json_string);
    if (auto st = check_ringside(extras, "nodes[" + std::to_string(i) + "]", path); !st) return st;
    node.end_site = extras.contains("ringside") && extras["ringside"].value("endSite", false);
    take.nodes.push_back(std::move(node));
  }
  return {};
}

// A CUBICSPLINE output (in-tangent, value, out-tangent per key) split into the track's three arrays.
void split_cubic(Track& t) {
  const size_t c = static_cast<size_t>(components(t.path));
  std::vector<float> all = std::move(t.values);
  t.values.clear();
  t.interpolation = Interpolation::CubicSpline;
  for (size_t k = 0; k < t.times.size(); ++k)
    for (auto* part : {&t.in_tangents, &t.values, &t.out_tangents}) {
      const size_t at = (3 * k + (part == &t.in_tangents ? 0 : part == &t.values ? 1 : 2)) * c;
      part->insert(part->end(), all.begin() + at, all.begin() + at + c);
    }
}

// One animation's rotation and translation channels as tracks (LINEAR or CUBICSPLINE; channels of mesh nodes
// and scale/weights channels are skipped).
Result<Animation> read_animation(const tinygltf::Model& m, const tinygltf::Animation& a, const std::vector<int>& remap,
                                 const std::string& path) {
  const int n = static_cast<int>(m.nodes.size());
  Animation anim;
  anim.name = a.name;
  anim.extras = parse_extras(a.extras_json_string);
  if (auto st = check_ringside(anim.extras, "animation '" + a.name + "'", path); !st) return st.error();
  for (const auto& ch : a.channels) {
    TrackPath path_kind;
    if (ch.target_path == "rotation") path_kind = TrackPath::Rotation;
    else if (ch.target_path == "translation") path_kind = TrackPath::Translation;
    else continue;  // scale and weights are not used by Ringside
    if (ch.target_node < 0 || ch.target_node >= n || ch.sampler < 0 || ch.sampler >= static_cast<int>(a.samplers.size()))
      return Error::input(path, 0, 0, "animation '" + a.name + "' has a channel with a bad node or sampler");
    const auto& smp = a.samplers[ch.sampler];
    const bool cubic = smp.interpolation == "CUBICSPLINE";
    if (smp.interpolation != "LINEAR" && !smp.interpolation.empty() && !cubic)
      return Error::input(path, 0, 0, "animation '" + a.name + "': interpolation " + smp.interpolation +
                                          " is not supported (LINEAR or CUBICSPLINE only)");
    if (remap[ch.target_node] < 0) continue;  // animates a mesh node
    Track t;
    t.node = remap[ch.target_node];
    t.path = path_kind;
    std::string err;
    if (!read_accessor(m, smp.input, 1, t.times, err) ||
        !read_accessor(m, smp.output, components(path_kind), t.values, err))
      return Error::input(path, 0, 0, "animation '" + a.name + "': " + err);
    if (const auto& acc = m.accessors[smp.output]; path_kind == TrackPath::Rotation && acc.normalized)
      t.storage = acc.componentType == TINYGLTF_COMPONENT_TYPE_SHORT  ? Storage::Norm16
                  : acc.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ? Storage::Norm8
                                                                      : Storage::Float32;
    if (cubic) {
      if (t.values.size() != 3 * t.times.size() * components(path_kind))
        return Error::input(path, 0, 0, "animation '" + a.name + "': a CUBICSPLINE sampler's output does not hold three elements (in-tangent, value, out-tangent) per key");
      split_cubic(t);
    }
    if (t.values.size() != t.times.size() * components(path_kind))
      return Error::input(path, 0, 0, "animation '" + a.name + "': sampler input and output counts differ");
    for (size_t k = 1; k < t.times.size(); ++k)
      if (!(t.times[k] > t.times[k - 1]))
        return Error::input(path, 0, 0, "animation '" + a.name + "': key times are not increasing");
    anim.tracks.push_back(std::move(t));
  }
  return anim;
}

// The asset's extras: the motion root it names, and the frame rate (else the first track's).
Status read_take_extras(const tinygltf::Model& m, const std::string& path, Take& take) {
  take.extras = parse_extras(m.extras_json_string);
  if (auto st = check_ringside(take.extras, "asset", path); !st) return st;
  if (take.extras.contains("ringside") && take.extras["ringside"].is_object() &&
      take.extras["ringside"].contains("motionRoot")) {
    const auto& root = take.extras["ringside"]["motionRoot"];
    const bool named = root.is_string() || (root.is_object() && root.contains("joint") && root["joint"].is_string());
    take.motion_root = !named ? -1 : take.find_node(root.is_string() ? root.get<std::string>() : root["joint"].get<std::string>());
    if (take.motion_root < 0)
      return Error::input(path, 0, 0, "extras.ringside.motionRoot.joint does not name a node of the file");
  }
  if (take.extras.contains("ringside") && take.extras["ringside"].contains("frameRate"))
    take.frame_rate = take.extras["ringside"]["frameRate"].get<double>();
  else if (!take.animations.empty() && !take.animations[0].tracks.empty() && take.animations[0].tracks[0].times.size() > 1) {
    const auto& t = take.animations[0].tracks[0].times;
    take.frame_rate = (t.size() - 1) / (t.back() - t.front());
  }
  return {};
}

Result<Take> from_model(const tinygltf::Model& m, const std::string& path) {
  auto order = node_order(m, path);
  if (!order) return order.error();
  Take take;
  if (auto st = add_nodes(m, order.value(), path, take); !st) return st.error();
  for (const auto& a : m.animations) {
    auto anim = read_animation(m, a, order->remap, path);
    if (!anim) return anim.error();
    take.animations.push_back(std::move(anim).value());
  }
  if (auto st = read_take_extras(m, path, take); !st) return st.error();
  return take;
}

}  // namespace

Result<Take> read_take_gltf_memory(std::string_view bytes, const std::string& path) {
  std::string decoded;
  if (uses_meshopt(bytes)) {  // gltfpack -c output: decode to plain glTF first
    auto plain = decode_meshopt(bytes, path);
    if (!plain) return plain.error();
    decoded = std::move(plain).value();
    bytes = decoded;
  }
  // External buffers resolve in the document's folder, and only there (gltf_load.hpp).
  auto model = assets::load_gltf(bytes, path, assets::GltfLoadOptions{assets::folder_of(path)});
  if (!model) return model.error();
  return from_model(model.value(), path);
}

Result<Take> read_take_gltf(const std::string& path) {
  auto bytes = read_file(path);
  if (!bytes) return bytes.error();
  return read_take_gltf_memory(bytes.value(), path);
}

}  // namespace ringside::pipeline
