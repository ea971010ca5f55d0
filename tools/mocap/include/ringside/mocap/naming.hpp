// Left/right in joint names (Left*, L* before a capital, *_L, ...): used to find the body's facing
// and to mirror clips.
#pragma once

#include <string>

namespace ringside::pipeline {

// +1 for a left joint, -1 for a right one, 0 for neither; `key` is the name without its side marker.
int side_of(const std::string& name, std::string& key);
inline int side_of(const std::string& name) {
  std::string key;
  return side_of(name, key);
}
// The same name with left and right swapped, in the same spelling; unchanged when it has no side.
std::string mirror_name(const std::string& name);

}  // namespace ringside::pipeline
