#include "reference_bvh.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace ref {

namespace {

const double kPi = 3.14159265358979323846;

void expect(std::istream& in, const std::string& want) {
  std::string tok;
  if (!(in >> tok) || tok != want) throw std::runtime_error("reference BVH: expected " + want + ", got " + tok);
}

void read_joint(std::istream& in, Bvh& b, int parent, bool end_site) {
  Joint j;
  j.parent = parent;
  j.end_site = end_site;
  std::string name;
  std::getline(in, name);
  size_t s = name.find_first_not_of(" \t"), e = name.find_last_not_of(" \t\r");
  j.name = s == std::string::npos ? "" : name.substr(s, e - s + 1);
  expect(in, "{");
  int index = static_cast<int>(b.joints.size());
  b.joints.push_back(j);
  std::string tok;
  while (in >> tok) {
    if (tok == "}") return;
    if (tok == "OFFSET") {
      in >> b.joints[index].offset[0] >> b.joints[index].offset[1] >> b.joints[index].offset[2];
    } else if (tok == "CHANNELS") {
      int n;
      in >> n;
      b.joints[index].first = b.channels;
      for (int i = 0; i < n; ++i) {
        std::string c;
        in >> c;
        b.joints[index].channels.push_back(c);
      }
      b.channels += n;
    } else if (tok == "JOINT") {
      read_joint(in, b, index, false);
    } else if (tok == "End") {
      expect(in, "Site");
      read_joint(in, b, index, true);
    } else {
      throw std::runtime_error("reference BVH: unexpected " + tok);
    }
  }
  throw std::runtime_error("reference BVH: truncated");
}

}  // namespace

Bvh load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("reference BVH: cannot open " + path);
  Bvh b;
  expect(in, "HIERARCHY");
  expect(in, "ROOT");
  read_joint(in, b, -1, false);
  expect(in, "MOTION");
  expect(in, "Frames:");
  in >> b.frames;
  expect(in, "Frame");
  expect(in, "Time:");
  in >> b.frame_time;
  b.motion.assign(b.frames, std::vector<double>(b.channels));
  for (int f = 0; f < b.frames; ++f)
    for (int c = 0; c < b.channels; ++c)
      if (!(in >> b.motion[f][c])) throw std::runtime_error("reference BVH: short motion data");
  return b;
}

M3 identity() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

M3 mul(const M3& a, const M3& b) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) r[i][j] += a[i][k] * b[k][j];
  return r;
}

V3 mul(const M3& a, const V3& v) {
  V3 r{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r[i] += a[i][k] * v[k];
  return r;
}

M3 transpose(const M3& a) {
  M3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[j][i];
  return r;
}

M3 axis_rotation(char axis, double degrees) {
  double t = degrees * kPi / 180.0, c = std::cos(t), s = std::sin(t);
  switch (axis) {
    case 'X': return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
    case 'Y': return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
    case 'Z': return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  }
  throw std::runtime_error("bad axis");
}

M3 local_rotation(const Bvh& b, const Joint& j, int f) {
  M3 r = identity();
  for (size_t k = 0; k < j.channels.size(); ++k)
    if (j.channels[k].find("rotation") != std::string::npos)
      r = mul(r, axis_rotation(j.channels[k][0], b.motion[f][j.first + k]));
  return r;
}

V3 local_translation(const Bvh& b, const Joint& j, int f) {
  V3 t = j.offset;
  for (size_t k = 0; k < j.channels.size(); ++k)
    if (j.channels[k].find("position") != std::string::npos) t[j.channels[k][0] - 'X'] = b.motion[f][j.first + k];
  return t;
}

std::vector<V3> world_positions(const Bvh& b, int f) {
  std::vector<V3> pos(b.joints.size());
  std::vector<M3> rot(b.joints.size());
  for (size_t i = 0; i < b.joints.size(); ++i) {
    const Joint& j = b.joints[i];
    V3 t = local_translation(b, j, f);
    M3 r = local_rotation(b, j, f);
    if (j.parent < 0) {
      pos[i] = t;
      rot[i] = r;
    } else {
      V3 d = mul(rot[j.parent], t);
      for (int k = 0; k < 3; ++k) pos[i][k] = pos[j.parent][k] + d[k];
      rot[i] = mul(rot[j.parent], r);
    }
  }
  return pos;
}

V3 to_euler(const M3& r, const std::string& order) {
  int a = order[0] - 'X', b = order[1] - 'X', c = order[2] - 'X';
  // +1 for cyclic orders (XYZ, YZX, ZXY), -1 for the others.
  double s = ((b - a + 3) % 3 == 1) ? 1.0 : -1.0;
  double sb = std::max(-1.0, std::min(1.0, s * r[a][c]));
  double beta = std::asin(sb);
  double alpha = std::atan2(-s * r[b][c], r[c][c]);
  double gamma = std::atan2(-s * r[a][b], r[a][a]);
  return {alpha * 180 / kPi, beta * 180 / kPi, gamma * 180 / kPi};
}

std::string write(const Bvh& b) {
  std::ostringstream o;
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return std::string(buf);
  };
  std::vector<int> depth(b.joints.size(), 0);
  std::vector<std::vector<int>> kids(b.joints.size());
  for (size_t i = 0; i < b.joints.size(); ++i)
    if (b.joints[i].parent >= 0) kids[b.joints[i].parent].push_back(static_cast<int>(i));
  o << "HIERARCHY\n";
  std::function<void(int, int)> emit = [&](int i, int d) {
    const Joint& j = b.joints[i];
    std::string pad(d * 2, ' ');
    if (j.end_site) o << pad << "End Site\n";
    else o << pad << (j.parent < 0 ? "ROOT " : "JOINT ") << j.name << "\n";
    o << pad << "{\n" << pad << "  OFFSET " << num(j.offset[0]) << " " << num(j.offset[1]) << " " << num(j.offset[2]) << "\n";
    if (!j.end_site) {
      o << pad << "  CHANNELS " << j.channels.size();
      for (const auto& c : j.channels) o << " " << c;
      o << "\n";
    }
    for (int k : kids[i]) emit(k, d + 1);
    o << pad << "}\n";
  };
  emit(0, 0);
  o << "MOTION\nFrames: " << b.frames << "\nFrame Time: " << num(b.frame_time) << "\n";
  for (int f = 0; f < b.frames; ++f) {
    for (int c = 0; c < b.channels; ++c) o << (c ? " " : "") << num(b.motion[f][c]);
    o << "\n";
  }
  return o.str();
}

}  // namespace ref
