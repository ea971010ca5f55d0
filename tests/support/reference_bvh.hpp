// An independent BVH reader and forward kinematics for tests: token-by-token parsing with
// std::istringstream and plain 3x3 matrices, sharing no code with the pipeline (bvh_reader.cpp,
// ingest.cpp), so that tests compare two computations rather than one with itself.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace ref {

using V3 = std::array<double, 3>;
using M3 = std::array<std::array<double, 3>, 3>;

struct Joint {
  std::string name;
  int parent = -1;
  V3 offset{};
  std::vector<std::string> channels;  // as written, e.g. "Zrotation"
  int first = 0;                       // first channel index in a frame
  bool end_site = false;               // End Site pseudo-joint (no channels)
};

struct Bvh {
  std::vector<Joint> joints;           // joints and end sites, in file order
  int channels = 0;
  int frames = 0;
  double frame_time = 0;
  std::vector<std::vector<double>> motion;
};

Bvh load(const std::string& path);     // aborts the test (throws) on anything unexpected

M3 identity();
M3 mul(const M3& a, const M3& b);
V3 mul(const M3& a, const V3& v);
M3 transpose(const M3& a);
M3 axis_rotation(char axis, double degrees);  // axis 'X', 'Y' or 'Z'

// Local rotation of joint j at frame f: product of its rotation channels in file order.
M3 local_rotation(const Bvh& b, const Joint& j, int f);
// Local translation: OFFSET with position channels replacing components.
V3 local_translation(const Bvh& b, const Joint& j, int f);
// World positions of every entry of b.joints (joints and end sites) at frame f, file units and axes.
std::vector<V3> world_positions(const Bvh& b, int f);

// Euler angles (degrees) in the given rotation order (e.g. "ZXY") such that
// R = R(order[0]) * R(order[1]) * R(order[2]).
V3 to_euler(const M3& r, const std::string& order);

// Writes BVH text (numbers with 12 significant digits).
std::string write(const Bvh& b);

}  // namespace ref
