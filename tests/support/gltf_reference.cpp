#include "gltf_reference.hpp"

#include <algorithm>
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
  std::map<int, std::vector<std::pair<std::vector<float>, std::vector<float>>>> inputs;  // times, values
};

namespace {

// Float, or normalized signed byte/short per the glTF 2.0 specification (max(c / (2^(n-1) - 1), -1)).
std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors.at(accessor);
  const auto& v = m.bufferViews.at(a.bufferView);
  const auto& b = m.buffers.at(v.buffer);
  int nc = tinygltf::GetNumComponentsInType(a.type);
  int size = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? 4 : a.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ? 2
           : a.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ? 1 : 0;
  if (size == 0 || (size < 4 && !a.normalized)) throw std::runtime_error("reference reader: unsupported accessor type");
  size_t stride = v.byteStride ? v.byteStride : nc * size;
  std::vector<float> out(a.count * nc);
  for (size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < nc; ++c) {
      const unsigned char* p = b.data.data() + v.byteOffset + a.byteOffset + i * stride + c * size;
      if (size == 4) {
        std::memcpy(&out[i * nc + c], p, 4);
      } else if (size == 2) {
        int16_t s;
        std::memcpy(&s, p, 2);
        out[i * nc + c] = std::max(s / 32767.0f, -1.0f);
      } else {
        out[i * nc + c] = std::max(static_cast<int8_t>(*p) / 127.0f, -1.0f);
      }
    }
  return out;
}

M3 quat_matrix(double x, double y, double z, double w) {
  double n = std::sqrt(x * x + y * y + z * z + w * w);
  x /= n; y /= n; z /= n; w /= n;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

// Every node's rest translation and rotation.
void rest_transforms(const tinygltf::Model& m, std::vector<V3>& t, std::vector<M3>& r) {
  const size_t n = m.nodes.size();
  t.assign(n, V3{0, 0, 0});
  r.assign(n, identity());
  for (size_t i = 0; i < n; ++i) {
    const auto& node = m.nodes[i];
    if (node.translation.size() == 3) t[i] = {node.translation[0], node.translation[1], node.translation[2]};
    if (node.rotation.size() == 4) r[i] = quat_matrix(node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]);
  }
}

// World transforms from local ones, composed from the roots down (any node order).
std::vector<GltfPoser::Frame> compose(const std::vector<int>& parent, const std::vector<V3>& t, const std::vector<M3>& r) {
  const size_t n = t.size();
  std::vector<GltfPoser::Frame> f(n);
  std::vector<char> done(n, 0);
  std::function<void(int)> solve = [&](int i) {
    if (done[i]) return;
    int p = parent[i];
    if (p < 0) {
      f[i] = {t[i], r[i]};
    } else {
      solve(p);
      V3 d = mul(f[p].rotation, t[i]);
      for (int c = 0; c < 3; ++c) f[i].position[c] = f[p].position[c] + d[c];
      f[i].rotation = mul(f[p].rotation, r[i]);
    }
    done[i] = 1;
  };
  for (size_t i = 0; i < n; ++i) solve(static_cast<int>(i));
  return f;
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

double GltfPoser::duration(int animation) const {
  double d = 0;
  for (const auto& s : impl->model.animations.at(animation).samplers) {
    auto in = floats(impl->model, s.input);
    d = std::max(d, static_cast<double>(in.back()));
  }
  return d;
}

std::vector<GltfPoser::Frame> GltfPoser::world_at_time(double time, int animation) const {
  const auto& m = impl->model;
  std::vector<V3> t;
  std::vector<M3> r;
  rest_transforms(m, t, r);
  const auto& a = m.animations.at(animation);
  auto& cache = impl->inputs[animation];
  if (cache.empty())
    for (const auto& ch : a.channels)
      cache.push_back({floats(m, a.samplers.at(ch.sampler).input), floats(m, a.samplers.at(ch.sampler).output)});
  for (size_t c = 0; c < a.channels.size(); ++c) {
    const auto& ch = a.channels[c];
    const auto& in = cache[c].first;
    const auto& out = cache[c].second;
    const int nc = ch.target_path == "rotation" ? 4 : 3;
    // Linear search from the start: slow and obviously right.
    size_t k = 0;
    double u = 0;
    if (time >= in.back()) {
      k = in.size() - 1;
    } else if (time > in.front()) {
      while (!(time >= in[k] && time < in[k + 1])) ++k;
      u = (time - in[k]) / (static_cast<double>(in[k + 1]) - in[k]);
    }
    double v[4];
    if (a.samplers.at(ch.sampler).interpolation == "CUBICSPLINE") {
      // glTF 2.0 appendix C: elements (a_k in-tangent, v_k value, b_k out-tangent) per key, and
      // p(s) = (2s^3 - 3s^2 + 1) v_k + td (s^3 - 2s^2 + s) b_k + (-2s^3 + 3s^2) v_k+1 + td (s^3 - s^2) a_k+1.
      const auto element = [&](size_t key, int part, int i) { return static_cast<double>(out[(3 * key + part) * nc + i]); };
      const double s1 = u, s2 = u * u, s3 = u * u * u;
      const double td = u > 0 ? static_cast<double>(in[k + 1]) - in[k] : 0;
      for (int i = 0; i < nc; ++i) {
        v[i] = element(k, 1, i);
        if (u > 0)
          v[i] = (2 * s3 - 3 * s2 + 1) * element(k, 1, i) + td * (s3 - 2 * s2 + s1) * element(k, 2, i) +
                 (-2 * s3 + 3 * s2) * element(k + 1, 1, i) + td * (s3 - s2) * element(k + 1, 0, i);
      }
      if (nc == 4) r[ch.target_node] = quat_matrix(v[0], v[1], v[2], v[3]);  // normalizes
      else t[ch.target_node] = {v[0], v[1], v[2]};
      continue;
    }
    for (int i = 0; i < nc; ++i) v[i] = out[k * nc + i];
    if (u > 0) {
      double w[4];
      for (int i = 0; i < nc; ++i) w[i] = out[(k + 1) * nc + i];
      if (nc == 3) {
        for (int i = 0; i < 3; ++i) v[i] = (1 - u) * v[i] + u * w[i];
      } else {
        double la = 0, lb = 0, d = 0;
        for (int i = 0; i < 4; ++i) { la += v[i] * v[i]; lb += w[i] * w[i]; }
        la = std::sqrt(la); lb = std::sqrt(lb);
        for (int i = 0; i < 4; ++i) { v[i] /= la; w[i] /= lb; d += v[i] * w[i]; }
        if (d < 0) { d = -d; for (double& x : w) x = -x; }
        double s0 = 1 - u, s1 = u;
        if (d < 1 - 1e-9) {
          const double th = std::acos(d);
          s0 = std::sin((1 - u) * th) / std::sin(th);
          s1 = std::sin(u * th) / std::sin(th);
        }
        for (int i = 0; i < 4; ++i) v[i] = s0 * v[i] + s1 * w[i];
      }
    }
    if (nc == 4) r[ch.target_node] = quat_matrix(v[0], v[1], v[2], v[3]);
    else t[ch.target_node] = {v[0], v[1], v[2]};
  }
  return compose(impl->parent, t, r);
}

std::vector<V3> GltfPoser::world_at_key(int k, int animation) const {
  const auto& m = impl->model;
  std::vector<V3> t;
  std::vector<M3> r;
  rest_transforms(m, t, r);
  const auto& a = m.animations.at(animation);
  auto& cache = impl->outputs[animation];
  if (cache.empty())
    for (const auto& ch : a.channels) cache.push_back(floats(m, a.samplers.at(ch.sampler).output));
  for (size_t c = 0; c < a.channels.size(); ++c) {
    const auto& ch = a.channels[c];
    const auto& out = cache[c];
    // CUBICSPLINE outputs hold (in-tangent, value, out-tangent) per key: the value is the middle one.
    const int e = a.samplers.at(ch.sampler).interpolation == "CUBICSPLINE" ? 3 * k + 1 : k;
    if (ch.target_path == "rotation")
      r[ch.target_node] = quat_matrix(out[e * 4], out[e * 4 + 1], out[e * 4 + 2], out[e * 4 + 3]);
    else if (ch.target_path == "translation")
      t[ch.target_node] = {out[e * 3], out[e * 3 + 1], out[e * 3 + 2]};
  }
  std::vector<V3> pos;
  for (const auto& f : compose(impl->parent, t, r)) pos.push_back(f.position);
  return pos;
}

}  // namespace ref
