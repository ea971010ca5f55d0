#include "gltf_reference.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <stdexcept>

#include <tiny_gltf.h>

namespace ref {

struct GltfPoser::Impl {
  tinygltf::Model model;
  std::vector<int> parent;
  std::map<int, std::vector<std::vector<float>>> outputs;  // per animation, per channel
};

namespace {

std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors.at(accessor);
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) throw std::runtime_error("reference reader: float accessors only");
  const auto& v = m.bufferViews.at(a.bufferView);
  const auto& b = m.buffers.at(v.buffer);
  int nc = tinygltf::GetNumComponentsInType(a.type);
  size_t stride = v.byteStride ? v.byteStride : nc * 4;
  std::vector<float> out(a.count * nc);
  for (size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i * nc], b.data.data() + v.byteOffset + a.byteOffset + i * stride, nc * 4);
  return out;
}

M3 quat_matrix(double x, double y, double z, double w) {
  double n = std::sqrt(x * x + y * y + z * z + w * w);
  x /= n; y /= n; z /= n; w /= n;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

}  // namespace

GltfPoser::GltfPoser(const std::string& path) : impl(std::make_shared<Impl>()) {
  tinygltf::TinyGLTF loader;
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
  std::string err, warn;
  if (!loader.LoadBinaryFromFile(&impl->model, &err, &warn, path))
    throw std::runtime_error("reference reader: cannot load " + path + ": " + err);
  impl->parent.assign(impl->model.nodes.size(), -1);
  for (size_t i = 0; i < impl->model.nodes.size(); ++i)
    for (int c : impl->model.nodes[i].children) impl->parent.at(c) = static_cast<int>(i);
}

int GltfPoser::node_count() const { return static_cast<int>(impl->model.nodes.size()); }
const std::string& GltfPoser::node_name(int i) const { return impl->model.nodes.at(i).name; }
std::string GltfPoser::root_extras_json() const { return impl->model.extras_json_string; }

int GltfPoser::key_count(int animation) const {
  const auto& a = impl->model.animations.at(animation);
  return static_cast<int>(impl->model.accessors.at(a.samplers.at(a.channels.at(0).sampler).input).count);
}

std::vector<V3> GltfPoser::world_at_key(int k, int animation) const {
  const auto& m = impl->model;
  const size_t n = m.nodes.size();
  std::vector<V3> t(n);
  std::vector<M3> r(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& node = m.nodes[i];
    t[i] = node.translation.size() == 3 ? V3{node.translation[0], node.translation[1], node.translation[2]} : V3{0, 0, 0};
    r[i] = node.rotation.size() == 4 ? quat_matrix(node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3])
                                     : identity();
  }
  const auto& a = m.animations.at(animation);
  auto& cache = impl->outputs[animation];
  if (cache.empty())
    for (const auto& ch : a.channels) cache.push_back(floats(m, a.samplers.at(ch.sampler).output));
  for (size_t c = 0; c < a.channels.size(); ++c) {
    const auto& ch = a.channels[c];
    const auto& out = cache[c];
    if (ch.target_path == "rotation")
      r[ch.target_node] = quat_matrix(out[k * 4], out[k * 4 + 1], out[k * 4 + 2], out[k * 4 + 3]);
    else if (ch.target_path == "translation")
      t[ch.target_node] = {out[k * 3], out[k * 3 + 1], out[k * 3 + 2]};
  }
  // Compose from the roots down (any node order).
  std::vector<V3> pos(n);
  std::vector<M3> rot(n);
  std::vector<char> done(n, 0);
  std::function<void(int)> solve = [&](int i) {
    if (done[i]) return;
    int p = impl->parent[i];
    if (p < 0) {
      pos[i] = t[i];
      rot[i] = r[i];
    } else {
      solve(p);
      V3 d = mul(rot[p], t[i]);
      for (int c = 0; c < 3; ++c) pos[i][c] = pos[p][c] + d[c];
      rot[i] = mul(rot[p], r[i]);
    }
    done[i] = 1;
  };
  for (size_t i = 0; i < n; ++i) solve(static_cast<int>(i));
  return pos;
}

}  // namespace ref
