#include "ringside/mocap/take.hpp"

#include <algorithm>
#include <cmath>

namespace ringside::pipeline {

const char* to_string(TrackPath p) { return p == TrackPath::Rotation ? "rotation" : "translation"; }

const char* track_keys_problem(const Track& t) {
  if (t.times.empty()) return " has no keys";
  if (t.values.size() != t.times.size() * components(t.path)) return "'s value count does not match its keys";
  for (size_t k = 1; k < t.times.size(); ++k)
    if (!(t.times[k] > t.times[k - 1])) return "'s key times are not increasing";
  for (float v : t.values)
    if (!std::isfinite(v)) return " has a non-finite value";
  return nullptr;
}

double Animation::duration() const {
  double d = 0;
  for (const auto& t : tracks)
    if (!t.times.empty()) d = std::max(d, static_cast<double>(t.times.back()));
  return d;
}

const Track* Animation::find(int node, TrackPath path) const {
  for (const auto& t : tracks)
    if (t.node == node && t.path == path) return &t;
  return nullptr;
}

int Take::joint_count() const {
  return static_cast<int>(std::count_if(nodes.begin(), nodes.end(), [](const Node& n) { return !n.end_site; }));
}

std::vector<int> Take::children(int node) const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
    if (nodes[i].parent == node) out.push_back(i);
  return out;
}

std::vector<std::vector<int>> Take::child_lists(std::vector<int>* roots) const {
  std::vector<std::vector<int>> kids(nodes.size());
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (nodes[i].parent >= 0) kids[nodes[i].parent].push_back(i);
    else if (roots) roots->push_back(i);
  }
  return kids;
}

int Take::find_node(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
    if (nodes[i].name == name) return i;
  return -1;
}

int value_bytes(Storage s) { return s == Storage::Float32 ? 4 : s == Storage::Norm16 ? 2 : 1; }

}  // namespace ringside::pipeline
