#include "ringside/mocap/naming.hpp"

#include <cctype>
#include <cstring>
#include <utility>

namespace ringside::pipeline {

namespace {
// Prefix and suffix markers, as (left, right) pairs so that mirroring keeps the spelling.
const std::pair<const char*, const char*> kPrefixes[] = {{"Left", "Right"}, {"left", "right"}, {"LEFT", "RIGHT"},
                                                         {"L_", "R_"},      {"l_", "r_"},      {"L.", "R."},
                                                         {"l.", "r."}};
const std::pair<const char*, const char*> kSuffixes[] = {{"_L", "_R"}, {"_l", "_r"}, {".L", ".R"}, {".l", ".r"},
                                                         {"Left", "Right"}, {"_left", "_right"}};

// The Acclaim/CMU spelling: a lower-case l or r glued to the bone's name ("lfemur", "rhumerus").
// Only these bone names, so that "leg" or "root" are not read as sides.
const char* const kAcclaimBones[] = {"hipjoint", "femur", "tibia", "foot", "toes", "clavicle", "humerus",
                                     "radius", "wrist", "hand", "fingers", "thumb"};
bool acclaim_side(const std::string& name, std::string& key) {
  if (name.size() < 2 || (name[0] != 'l' && name[0] != 'r')) return false;
  for (const char* b : kAcclaimBones)
    if (name.compare(1, std::string::npos, b) == 0) { key = name.substr(1); return true; }
  return false;
}

bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
bool ends(const std::string& s, const char* x) {
  size_t n = std::strlen(x);
  return s.size() > n && s.compare(s.size() - n, n, x) == 0;
}
}  // namespace

int side_of(const std::string& name, std::string& key) {
  for (auto [l, r] : kPrefixes) {
    if (starts(name, l)) { key = name.substr(std::strlen(l)); return 1; }
    if (starts(name, r)) { key = name.substr(std::strlen(r)); return -1; }
  }
  for (auto [l, r] : kSuffixes) {
    if (ends(name, l)) { key = name.substr(0, name.size() - std::strlen(l)); return 1; }
    if (ends(name, r)) { key = name.substr(0, name.size() - std::strlen(r)); return -1; }
  }
  if (name.size() >= 2 && (name[0] == 'L' || name[0] == 'R') && std::isupper(static_cast<unsigned char>(name[1]))) {
    key = name.substr(1);
    return name[0] == 'L' ? 1 : -1;
  }
  if (acclaim_side(name, key)) return name[0] == 'l' ? 1 : -1;
  return 0;
}

std::string mirror_name(const std::string& name) {
  for (auto [l, r] : kPrefixes) {
    if (starts(name, l)) return r + name.substr(std::strlen(l));
    if (starts(name, r)) return l + name.substr(std::strlen(r));
  }
  for (auto [l, r] : kSuffixes) {
    if (ends(name, l)) return name.substr(0, name.size() - std::strlen(l)) + r;
    if (ends(name, r)) return name.substr(0, name.size() - std::strlen(r)) + l;
  }
  if (name.size() >= 2 && (name[0] == 'L' || name[0] == 'R') && std::isupper(static_cast<unsigned char>(name[1])))
    return (name[0] == 'L' ? "R" : "L") + name.substr(1);
  std::string key;
  if (acclaim_side(name, key)) return (name[0] == 'l' ? "r" : "l") + key;
  return name;
}

}  // namespace ringside::pipeline
