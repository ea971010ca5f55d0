// Per-frame motion features of a take, the measurements behind cut suggestions, event detection and
// attribute weights (docs/annotations.md, "Features"): root height, speed and heading; each fist's
// speed relative to the hips and the arm's extension; each foot's height and speed; whole-body speed.
#pragma once

#include <string>
#include <vector>

#include "ringside/core/error.hpp"
#include "ringside/pictures/raster.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

// The body parts features are measured on, found from the skeleton (names' sides and rest pose).
struct BodyMap {
  int root = 0;
  int head_tip = -1;          // highest end site in the rest pose
  int fist[2] = {-1, -1};     // [0] left, [1] right: the hand's farthest end site
  int shoulder[2] = {-1, -1}; // where the arm starts (first side joint below a centre joint)
  int foot[2] = {-1, -1};     // lowest end site of each leg
  double arm_length[2] = {0, 0};  // shoulder to fist in the rest pose, metres
};
Result<BodyMap> find_body(const Take& take);

struct Features {
  double rate = 0;                      // samples per second (the take's frame rate)
  std::vector<double> time;             // seconds
  std::vector<double> root_height;      // metres
  std::vector<double> root_speed;       // horizontal, m/s
  std::vector<double> heading;          // degrees about +Y, unwrapped; 0 = facing +Z
  std::vector<double> fist_speed[2];    // m/s relative to the root
  std::vector<double> extension[2];     // shoulder-fist distance / arm length
  std::vector<double> fist_height[2];   // metres above the floor
  std::vector<double> foot_height[2];   // metres
  std::vector<double> foot_speed[2];    // m/s
  std::vector<double> body_speed;       // mean joint speed relative to the root, m/s
  size_t size() const { return time.size(); }
};

// Samples animation `animation` at every key of its densest track.
Features compute_features(const Take& take, const BodyMap& body, int animation = 0);

// A plot of the features over [from, to] seconds: one panel per signal, left blue / right red.
Image plot_features(const Features& f, double from, double to, int pixels_per_second = 100);

}  // namespace ringside::pipeline
